<?xml version="1.0" encoding="UTF-8"?>
<!--
  A switch panel on a wall (wall face at z = 0.47 m), button at 1.20 m high in
  front of the right shoulder of Alice (1.75 m). The button part's axis points
  into the wall (+Z: rotation 90 about X).
-->
<scene version="1" name="button_wall_axis_plus" tolerance="2mm">
  <!-- a wall: its face towards the human at z = 0.47 m -->
  <object name="wall" mass="500kg" friction="0.6" fixed="true">
    <pose position="0 1.25 0.52"/>
    <box size="3 2.5 0.1"/>
  </object>
  <object name="panel" mass="1.5kg" friction="0.6" fixed="true">
    <pose position="-0.12 1.2 0.47"/>
    <mesh file="../../../assets/objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
