<?xml version="1.0" encoding="UTF-8"?>
<!--
  Storeroom: a large box on a counter that needs both hands (examples/carry_box.xml).
  Alice (1.75 m) stands at the origin facing +Z; the box's front face is at z = 0.25 m.
-->
<scene version="1" name="storeroom" tolerance="2mm">
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.50"/>
    <mesh file="../objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>
  <object name="large_box" mass="6kg" friction="0.5">
    <pose position="0 1.075 0.45"/>
    <box size="500mm 350mm 400mm"/>
  </object>
  <human name="alice" stature="1.75m"><pose position="0 0 0" facing="0"/></human>
</scene>
