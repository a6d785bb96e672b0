<?xml version="1.0" encoding="UTF-8"?>
<!--
  A conference table 2.4 m deep (0.75 m high, front edge 0.20 m); a glass 1.80 m
  in front of Alice (1.75 m). Far beyond reach even lying over the table.
-->
<scene version="1" name="inf_conference_table" tolerance="2mm">
  <!-- conference table: top 75 cm high, 1.8 m wide, 2.4 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.375 1.4"/>
    <box size="1.8 0.75 2.4"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.1 0.75 1.8"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
