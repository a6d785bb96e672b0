<?xml version="1.0" encoding="UTF-8"?>
<!--
  Otto, 2.05 m, hand 220 mm, at a low 0.70 m table (front edge 0.20 m): a glass
  40 cm ahead on his right and a soda can on his left. He must bend well forward.
-->
<scene version="1" name="body_205_table70" tolerance="2mm">
  <!-- dining table: the library table, top 70 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 0.20 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.6"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 0.9333 1"/>
    <part name="top"><pose position="0 0.6813 0"/><box size="1.2 0.0373 0.8"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.22 0.7 0.4"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="can" mass="0.35kg" friction="0.5">
    <pose position="0.25 0.761 0.35"/>
    <cylinder radius="33mm" height="122mm"/>
  </object>
  <human name="otto" stature="2.05m" hand_length="220mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
