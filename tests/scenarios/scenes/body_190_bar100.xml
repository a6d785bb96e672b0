<?xml version="1.0" encoding="UTF-8"?>
<!--
  Nils, 1.90 m, hand 205 mm, at a 1.00 m bar counter; a glass 45 cm ahead on his
  right.
-->
<scene version="1" name="body_190_bar100" tolerance="2mm">
  <!-- bar counter: top 100 cm high, 1.6 m wide, 0.6 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.5 0.5"/>
    <box size="1.6 1 0.6"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.2 1 0.45"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="nils" stature="1.9m" hand_length="205mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
