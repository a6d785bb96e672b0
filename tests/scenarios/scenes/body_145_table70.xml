<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hana, 1.45 m, small hands (160 mm x 72 mm), at a 0.70 m table (front edge
  0.20 m): a glass 32 cm ahead on her right and a ball in the middle.
-->
<scene version="1" name="body_145_table70" tolerance="2mm">
  <!-- dining table: the library table, top 70 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 0.20 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.6"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 0.9333 1"/>
    <part name="top"><pose position="0 0.6813 0"/><box size="1.2 0.0373 0.8"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.16 0.7 0.32"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="ball" mass="60g" friction="0.8">
    <pose position="0.05 0.735 0.4"/>
    <sphere radius="35mm"/>
  </object>
  <human name="hana" stature="1.45m" hand_length="160mm" hand_breadth="72mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
