<?xml version="1.0" encoding="UTF-8"?>
<!--
  A deep work table (0.75 m high, 1.4 m deep, front edge z = 0.20 m). Gina
  (1.60 m) wants a glass 1.20 m ahead, near the far side: beyond her arm even
  bent over the table; a person would walk round or step and climb.
-->
<scene version="1" name="deep_table_step" tolerance="2mm">
  <!-- deep work table: top 75 cm high, 1.6 m wide, 1.4 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.375 0.9"/>
    <box size="1.6 0.75 1.4"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.15 0.75 1.2"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="gina" stature="1.6m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
