<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m), Alice 1.75 m. A soda can 40 cm ahead with three
  neighbours 5 cm away: a glass on its right, a jar on its left, a bottle behind.
-->
<scene version="1" name="clutter_can_three" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="can" mass="0.35kg" friction="0.5">
    <pose position="-0.12 0.961 0.4"/>
    <cylinder radius="33mm" height="122mm"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.239 0.9 0.4"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="jar" mass="0.6kg" friction="0.5">
    <pose position="0.008 0.965 0.4"/>
    <cylinder radius="45mm" height="130mm"/>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="-0.12 0.9 0.518"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
