<?xml version="1.0" encoding="UTF-8"?>
<!--
  Small things on a 0.75 m table in front of Alice (1.75 m): a marble, a
  sugar cube, a 1.2 kg wine bottle, a 5 cm cube, a book standing upright
  (the issue "Grasps that would hold in reality": takes written fresh).
-->
<scene version="1" name="table_small_things" tolerance="2mm">
  <object name="table" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.375 0.55"/>
    <box size="1.4 0.75 0.7"/>
  </object>
  <object name="marble" mass="5g" friction="0.4">
    <pose position="-0.15 0.758 0.35"/>
    <sphere radius="8mm"/>
  </object>
  <object name="sugar" mass="4g" friction="0.6">
    <pose position="0.05 0.7575 0.35"/>
    <box size="15mm 15mm 15mm"/>
  </object>
  <object name="wine" mass="1.2kg" friction="0.4">
    <pose position="-0.30 0.90 0.40"/>
    <cylinder radius="38mm" height="300mm"/>
  </object>
  <object name="cube" mass="0.3kg" friction="0.5">
    <pose position="0.20 0.775 0.35"/>
    <box size="50mm 50mm 50mm"/>
  </object>
  <object name="book" mass="0.5kg" friction="0.5">
    <pose position="-0.05 0.85 0.45"/>
    <box size="30mm 200mm 150mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
