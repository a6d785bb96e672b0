<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hana (1.45 m) at a wall with a shelf board at 2.10 m (0.30 m deep, wall face at
  z = 0.55 m); a jar stands on it. Her fingertips reach about 1.85 m: she needs
  a stool.
-->
<scene version="1" name="inf_high_shelf" tolerance="2mm">
  <!-- a wall: its face towards the human at z = 0.55 m -->
  <object name="wall" mass="500kg" friction="0.6" fixed="true">
    <pose position="0 1.25 0.6"/>
    <box size="3 2.5 0.1"/>
  </object>
  <!-- shelf board, top at 2.10 m -->
  <object name="shelf" mass="5kg" friction="0.5" fixed="true" support="true">
    <pose position="0 2.09 0.4"/>
    <box size="1000mm 20mm 300mm"/>
  </object>
  <object name="jar" mass="0.6kg" friction="0.5">
    <pose position="-0.12 2.165 0.42"/>
    <cylinder radius="45mm" height="130mm"/>
  </object>
  <human name="hana" stature="1.45m" hand_length="160mm">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
