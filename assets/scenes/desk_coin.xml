<?xml version="1.0" encoding="UTF-8"?>
<!--
  The desk of desk.xml (top at y = 0.80 m, front edge at z = 0.20 m) with
  Sam (1.75 m) at the origin, facing +Z, and on it, lying flat: a coin in
  front of his right hand and a house key in the middle. Both are lower than
  a fingertip is thick: they are pinched by their edges, the fingertips
  meeting the desk beside them.
-->
<scene version="1" name="desk_coin" tolerance="2mm">
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.4 0.55"/>
    <box size="1.4 0.8 0.7"/>
  </object>
  <!-- a 2-euro-sized coin -->
  <object name="coin" mass="7g" friction="0.3">
    <pose position="-0.14 0.801 0.32"/>
    <cylinder radius="12mm" height="2mm"/>
  </object>
  <!-- a house key, as a thin plate -->
  <object name="key" mass="10g" friction="0.4">
    <pose position="0.02 0.80125 0.36" rotation="0 30 0"/>
    <box size="60mm 2.5mm 25mm"/>
  </object>
  <human name="sam" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
