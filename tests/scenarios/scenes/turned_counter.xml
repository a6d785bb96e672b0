<?xml version="1.0" encoding="UTF-8"?>
<!--
  Eve (1.75 m) stands at (-0.6, 0, 0.5) facing +X (facing = 90 deg), at a kitchen
  counter turned to face her (front edge at x = -0.40 m). Her right is +Z. The
  glass is 35 cm in front of her and 18 cm to her right: the kitchen task in
  another frame.
-->
<scene version="1" name="turned_counter" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="-0.1 0 0.5" rotation="0 90 0"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.25 0.9 0.68"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="eve" stature="1.75m">
    <pose position="-0.6 0 0.5" facing="90"/>
  </human>
</scene>
