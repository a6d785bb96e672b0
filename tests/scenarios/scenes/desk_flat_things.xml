<?xml version="1.0" encoding="UTF-8"?>
<!--
  Desk (the library table, 0.75 m, front edge 0.20 m); Rosa (1.75 m). Lying flat
  and well apart: a coin, a key (a thin plate), a credit card, a smartphone (long
  side away from her), and a jar lid upside down.
-->
<scene version="1" name="desk_flat_things" tolerance="2mm">
  <!-- desk: the library table, top 75 cm high (scaled in height), 1.2 m x 0.8 m, front edge at z = 0.20 m -->
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.6"/>
    <mesh file="../../../assets/objects/table.obj" scale="1 1 1"/>
    <part name="top"><pose position="0 0.7300 0"/><box size="1.2 0.0400 0.8"/></part>
  </object>
  <!-- 2-euro-sized coin -->
  <object name="coin" mass="7g" friction="0.3">
    <pose position="-0.15 0.751 0.3"/>
    <cylinder radius="12mm" height="2mm"/>
  </object>
  <!-- house key, as a thin plate -->
  <object name="key" mass="10g" friction="0.4">
    <pose position="0 0.7512 0.36"/>
    <box size="60mm 2.5mm 25mm"/>
  </object>
  <!-- credit card -->
  <object name="credit_card" mass="5g" friction="0.4">
    <pose position="-0.32 0.7504 0.42"/>
    <box size="85.6mm 0.76mm 54mm"/>
  </object>
  <!-- smartphone face up -->
  <object name="smartphone" mass="0.17kg" friction="0.5">
    <pose position="0.22 0.7539 0.34"/>
    <box size="71.5mm 7.8mm 147mm"/>
  </object>
  <!-- jar lid (76 mm across, 12 mm high) -->
  <object name="jar_lid" mass="25g" friction="0.5">
    <pose position="-0.06 0.756 0.52"/>
    <cylinder radius="38mm" height="12mm"/>
  </object>
  <!-- another coin, on the left -->
  <object name="coin_left" mass="7g" friction="0.3">
    <pose position="0.35 0.751 0.48"/>
    <cylinder radius="12mm" height="2mm"/>
  </object>
  <human name="rosa" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
