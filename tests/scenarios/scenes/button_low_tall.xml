<?xml version="1.0" encoding="UTF-8"?>
<!--
  Otto (2.05 m) presses a button on a cabinet front at 0.95 m, 40 cm ahead (a
  cabinet 0.40 m deep under it, its front at z = 0.40 m).
-->
<scene version="1" name="button_low_tall" tolerance="2mm">
  <!-- cabinet, front face at z = 0.40 m -->
  <object name="cabinet" mass="60kg" friction="0.5" fixed="true">
    <pose position="-0.1 0.55 0.6"/>
    <box size="800mm 1100mm 400mm"/>
  </object>
  <object name="panel" mass="1.5kg" friction="0.6" fixed="true">
    <pose position="-0.12 0.95 0.4"/>
    <mesh file="../../../assets/objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>
  <human name="otto" stature="2.05m" hand_length="220mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
