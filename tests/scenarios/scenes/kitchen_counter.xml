<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (top 0.90 m, front edge at z = 0.20 m). Alice (1.75 m, hand
  sizes from her stature) stands at the origin facing +Z; her right is -X.
  Standing on the counter, at least 18 cm apart: a glass in front of her right
  shoulder, a soda can in the middle, a jar far right, a bottle and a cereal
  box on her left.
-->
<scene version="1" name="kitchen_counter" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.18 0.9 0.32"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <!-- soda can, full -->
  <object name="can" mass="0.35kg" friction="0.5">
    <pose position="0.02 0.961 0.46"/>
    <cylinder radius="33mm" height="122mm"/>
  </object>
  <!-- jam jar with its lid on -->
  <object name="jar" mass="0.6kg" friction="0.5">
    <pose position="-0.42 0.965 0.48"/>
    <cylinder radius="45mm" height="130mm"/>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="0.3 0.9 0.4"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <!-- cereal box standing, its narrow side (70 mm) towards Alice -->
  <object name="cereal_box" mass="0.45kg" friction="0.5">
    <pose position="0.56 1.04 0.42"/>
    <box size="70mm 280mm 190mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
