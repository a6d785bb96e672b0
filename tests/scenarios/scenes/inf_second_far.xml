<?xml version="1.0" encoding="UTF-8"?>
<!--
  A 4 m long counter (a solid block, 0.90 m); Alice (1.75 m). A glass on her right
  within reach, and a bottle 1.90 m to her right.
-->
<scene version="1" name="inf_second_far" tolerance="2mm">
  <!-- long counter: top 90 cm high, 4 m wide, 0.6 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="-1 0.45 0.5"/>
    <box size="4 0.9 0.6"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.2 0.9 0.32"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="-1.9 0.9 0.4"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
