<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dining table (0.75 m, front edge at z = 0.20 m) with six glasses-and-cans at
  different places in front of Cleo (1.75 m) at the origin facing +Z. The far
  ones (58-60 cm) need a lean over the table. All at least 20 cm apart.
-->
<scene version="1" name="dining_table_positions" tolerance="2mm">
  <!-- dining table: the library table, top 75 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 0.20 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.6"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 1 1"/>
    <part name="top"><pose position="0 0.7300 0"/><box size="1.2 0.0400 0.8"/></part>
  </object>
  <object name="glass_near" mass="250g" friction="0.5">
    <pose position="-0.15 0.75 0.25"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="glass_centre" mass="250g" friction="0.5">
    <pose position="-0.05 0.75 0.42"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="glass_far" mass="250g" friction="0.5">
    <pose position="-0.25 0.75 0.58"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="glass_left" mass="250g" friction="0.5">
    <pose position="0.3 0.75 0.35"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="glass_left_far" mass="250g" friction="0.5">
    <pose position="0.22 0.75 0.6"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <!-- soda can far to the right -->
  <object name="can_right" mass="0.35kg" friction="0.5">
    <pose position="-0.48 0.811 0.32"/>
    <cylinder radius="33mm" height="122mm"/>
  </object>
  <human name="cleo" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
