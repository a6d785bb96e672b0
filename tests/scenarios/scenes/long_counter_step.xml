<?xml version="1.0" encoding="UTF-8"?>
<!--
  A long counter (two library counters side by side, 3 m) with a glass 1.10 m
  to the right of Finn (1.75 m), 30 cm ahead. Even leaning sideways his right
  hand stays ~25 cm short: a person takes a step to the right.
-->
<scene version="1" name="long_counter_step" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter_left" mass="80kg" friction="0.6" support="true">
    <pose position="-0.6 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter_right" mass="80kg" friction="0.6" support="true">
    <pose position="-2.1 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-1.1 0.9 0.3"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="finn" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
