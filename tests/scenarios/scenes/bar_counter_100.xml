<?xml version="1.0" encoding="UTF-8"?>
<!--
  Bar counter (a solid block, 1.00 m high, front edge z = 0.20 m). Dan (1.75 m)
  reaches a glass 50 cm ahead and a bottle on his left; a high counter puts
  them near elbow height.
-->
<scene version="1" name="bar_counter_100" tolerance="2mm">
  <!-- bar counter: top 100 cm high, 1.6 m wide, 0.6 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.5 0.5"/>
    <box size="1.6 1 0.6"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.2 1 0.5"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="0.26 1 0.36"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <human name="dan" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
