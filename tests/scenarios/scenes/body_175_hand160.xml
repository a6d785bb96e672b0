<?xml version="1.0" encoding="UTF-8"?>
<!--
  Max, 1.75 m, with small hands (160 mm x 72 mm), at the kitchen counter
  (0.90 m): a glass on his right.
-->
<scene version="1" name="body_175_hand160" tolerance="2mm">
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
  <human name="max" stature="1.75m" hand_length="160mm" hand_breadth="72mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
