<?xml version="1.0" encoding="UTF-8"?>
<!--
  A glass on a table 2 m in front of Alice (1.75 m), behind a wall (3 m wide,
  2.5 m high) at z = 1.20 m. Nobody reaches it without walking round the wall.
-->
<scene version="1" name="inf_wall_2m" tolerance="2mm">
  <!-- a wall: its face towards the human at z = 1.20 m -->
  <object name="wall" mass="500kg" friction="0.6" fixed="true">
    <pose position="0 1.25 1.25"/>
    <box size="3 2.5 0.1"/>
  </object>
  <!-- dining table: the library table, top 75 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 1.60 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 2"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 1 1"/>
    <part name="top"><pose position="0 0.7300 0"/><box size="1.2 0.0400 0.8"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.18 0.75 2"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
