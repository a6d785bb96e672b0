<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dining table (0.75 m, front edge at z = 0.20 m); Cleo (1.75 m) at the
  origin facing +Z. A glass 35 cm to her left and 35 cm ahead: her right
  hand reaches it across the body by turning the trunk to the left.
-->
<scene version="1" name="dining_table_across" tolerance="2mm">
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.6"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 1 1"/>
    <part name="top"><pose position="0 0.7300 0"/><box size="1.2 0.0400 0.8"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="0.35 0.75 0.35"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="cleo" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
