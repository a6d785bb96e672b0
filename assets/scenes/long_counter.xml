<?xml version="1.0" encoding="UTF-8"?>
<!--
  A long kitchen counter (two counters side by side, 3 m; front edge at
  z = 0.20 m, top at y = 0.90 m). Finn (1.75 m) stands at the origin facing
  +Z; the glass is 1.10 m to his right and 30 cm ahead, beyond his arm even
  leaning: he steps towards it.
-->
<scene version="1" name="long_counter" tolerance="2mm">
  <object name="counter_left" mass="80kg" friction="0.6" support="true">
    <pose position="-0.6 0 0.5"/>
    <mesh file="../objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>
  <object name="counter_right" mass="80kg" friction="0.6" support="true">
    <pose position="-2.1 0 0.5"/>
    <mesh file="../objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-1.1 0.9 0.3"/>
    <mesh file="../objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="finn" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
