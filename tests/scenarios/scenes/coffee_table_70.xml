<?xml version="1.0" encoding="UTF-8"?>
<!--
  Low side table (0.70 m) in front of Ben (1.75 m); he must bend a little. A mug
  (handle to his right) and a tennis-ball-sized ball stand on it.
-->
<scene version="1" name="coffee_table_70" tolerance="2mm">
  <!-- side table: top 70 cm high, 1 m wide, 0.6 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.35 0.5"/>
    <box size="1 0.7 0.6"/>
  </object>
  <object name="mug" mass="0.35kg" friction="0.6">
    <pose position="-0.16 0.7 0.42" rotation="0 180 0"/>
    <mesh file="../../../assets/objects/mug.obj"/>
    <part name="body"><pose position="0 47.5mm 0"/><cylinder radius="41mm" height="95mm"/></part>
    <part name="handle"><pose position="61.5mm 50mm 0"/><box size="41mm 72mm 12mm"/></part>
  </object>
  <object name="ball" mass="60g" friction="0.8">
    <pose position="0.12 0.735 0.36"/>
    <sphere radius="35mm"/>
  </object>
  <human name="ben" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
