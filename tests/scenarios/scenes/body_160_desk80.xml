<?xml version="1.0" encoding="UTF-8"?>
<!--
  Jon, 1.60 m, hand 170 mm, at an 0.80 m desk (front edge 0.20 m): a 1 kg bottle
  40 cm ahead on his right.
-->
<scene version="1" name="body_160_desk80" tolerance="2mm">
  <!-- desk: top 80 cm high, 1.4 m wide, 0.7 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.4 0.55"/>
    <box size="1.4 0.8 0.7"/>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="-0.18 0.8 0.4"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <human name="jon" stature="1.6m" hand_length="170mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
