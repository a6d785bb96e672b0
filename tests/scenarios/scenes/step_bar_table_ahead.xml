<?xml version="1.0" encoding="UTF-8"?>
<!--
  A high bar table (top 1.0 m, 0.6 m across) standing free 0.85 m in front of
  Omar (1.80 m), a bottle 15 cm in from its near edge: 1.0 m ahead, beyond
  his arm. A person steps up to the table.
-->
<scene version="1" name="step_bar_table_ahead" tolerance="2mm">
  <object name="bar_table" mass="20kg" friction="0.6" support="true">
    <pose position="-0.1 0.5 1.15"/>
    <box size="0.6 1.0 0.6"/>
  </object>
  <object name="bottle" mass="800g" friction="0.5">
    <pose position="-0.15 1.0 1.0"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <human name="omar" stature="1.80m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
