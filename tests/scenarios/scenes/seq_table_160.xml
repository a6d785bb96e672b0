<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dining table (0.75 m, front edge 0.20 m); Carla (1.60 m). Two glasses: one
  30 cm ahead on her right, one 50 cm ahead in the middle.
-->
<scene version="1" name="seq_table_160" tolerance="2mm">
  <!-- dining table: the library table, top 75 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 0.20 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.6"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 1 1"/>
    <part name="top"><pose position="0 0.7300 0"/><box size="1.2 0.0400 0.8"/></part>
  </object>
  <object name="glass_a" mass="250g" friction="0.5">
    <pose position="-0.15 0.75 0.3"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="glass_b" mass="250g" friction="0.5">
    <pose position="-0.02 0.75 0.5"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="carla" stature="1.6m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
