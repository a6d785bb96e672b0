<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kim, 1.60 m, hand 180 mm, at a 1.00 m high counter (at her lower chest); a glass
  38 cm ahead on her right.
-->
<scene version="1" name="body_160_counter100" tolerance="2mm">
  <!-- high counter: top 100 cm high, 1.4 m wide, 0.6 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.5 0.5"/>
    <box size="1.4 1 0.6"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.16 1 0.38"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="kim" stature="1.6m" hand_length="180mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
