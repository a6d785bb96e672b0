<?xml version="1.0" encoding="UTF-8"?>
<!--
  A panel lying flat on a 0.75 m desk, its button facing up (like a call bell),
  35 cm ahead on the right of Alice (1.75 m). The panel's front is turned to
  +Y by rotation 90 about X; the button part's axis is then along -Y.
-->
<scene version="1" name="button_desk_face_up" tolerance="2mm">
  <!-- desk: the library table, top 75 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 0.20 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.6"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 1 1"/>
    <part name="top"><pose position="0 0.7300 0"/><box size="1.2 0.0400 0.8"/></part>
  </object>
  <object name="panel" mass="1.5kg" friction="0.6" fixed="true">
    <pose position="-0.15 0.75 0.35" rotation="90 0 0"/>
    <mesh file="../../../assets/objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
