<?xml version="1.0" encoding="UTF-8"?>
<!--
  Workbench (0.90 m, front edge 0.25 m); Bob (1.80 m). The hammer's handle 10 cm
  over the front edge on his right, and a flashlight lying across the bench in
  the middle.
-->
<scene version="1" name="seq_workshop" tolerance="2mm">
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
  <object name="flashlight" mass="0.25kg" friction="0.5">
    <pose position="0.1 0.918 0.42" rotation="0 0 90"/>
    <cylinder radius="18mm" height="180mm"/>
  </object>
  <human name="bob" stature="1.8m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
