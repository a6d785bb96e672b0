<?xml version="1.0" encoding="UTF-8"?>
<!--
  A cluttered kitchen counter (top at y = 0.90 m, front edge at z = 0.20 m)
  in front of Alice (1.75 m) at the origin, facing +Z. The glass stands 42 cm
  ahead on her right with a cardboard box (160 x 100 x 80 mm, lower than the
  glass) 2.4 cm in front of it, hiding its right two thirds from her; a
  bottle stands 15 cm to the glass's left. Meshes are in ../objects/.
-->
<scene version="1" name="cluttered counter" tolerance="2mm">
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.50"/>
    <mesh file="../objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.16 0.90 0.42"/>
    <mesh file="../objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="box" mass="0.3kg" friction="0.5">
    <pose position="-0.23 0.95 0.32"/>
    <box size="160mm 100mm 80mm"/>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="0.0 0.90 0.45"/>
    <mesh file="../objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
