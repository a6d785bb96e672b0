<?xml version="1.0" encoding="UTF-8"?>
<!--
  Workbench (0.90 m, front edge z = 0.25 m); Bob (1.80 m) stands back a little.
  The hammer's handle sticks out 10 cm over the front edge, towards him (as in
  the workshop scene; its butt 15 cm in front of his feet, clear of his belly),
  18 cm to his right.
-->
<scene version="1" name="bench_hammer_overhang" tolerance="2mm">
  <!-- workbench: the library table, top 90 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 0.25 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.65"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 1.2 1"/>
    <part name="top"><pose position="0 0.8760 0"/><box size="1.2 0.0480 0.8"/></part>
  </object>
  <object name="hammer" mass="0.6kg" friction="0.6">
    <pose position="-0.18 0.9 0.30" rotation="0 -90 0"/>
    <mesh file="../../../assets/objects/hammer.glb"/>
    <part name="handle"><pose position="0 15mm 0" rotation="0 0 90"/><cylinder radius="15mm" height="300mm"/></part>
    <part name="head"><pose position="162.5mm 50mm 0"/><box size="25mm 100mm 25mm"/></part>
  </object>
  <human name="bob" stature="1.8m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
