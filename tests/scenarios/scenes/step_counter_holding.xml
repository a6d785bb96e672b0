<?xml version="1.0" encoding="UTF-8"?>
<!--
  Three counters in a row (4.5 m; front edge z = 0.20 m, top 0.90 m). Finn
  (1.75 m) has a glass before his right shoulder, a cereal box 25 cm to his
  left and a bottle 1.15 m to his left: beyond his left arm. Holding the
  glass in his right hand, he must step to the bottle without carrying the
  glass into the box.
-->
<scene version="1" name="step_counter_holding" tolerance="2mm">
  <object name="counter_left" mass="80kg" friction="0.6" support="true">
    <pose position="-0.6 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>
  <object name="counter_right" mass="80kg" friction="0.6" support="true">
    <pose position="-2.1 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.25 0.9 0.3"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="bottle" mass="800g" friction="0.5">
    <pose position="1.15 0.9 0.35"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <object name="counter_far_left" mass="80kg" friction="0.6" support="true">
    <pose position="0.9 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>
  <object name="cereal_box" mass="500g" friction="0.5">
    <pose position="0.25 1.05 0.3"/>
    <box size="0.07 0.3 0.2"/>
  </object>
  <human name="finn" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
