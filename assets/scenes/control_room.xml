<?xml version="1.0" encoding="UTF-8"?>
<!--
  Control room: a switch panel mounted on a wall in front of Alice (1.75 m,
  at the origin facing +Z), the workshop's panel (its face towards her), a push button at
  chest height in front of her right shoulder (examples/press_button.xml).
-->
<scene version="1" name="control room" tolerance="2mm">
  <object name="panel" mass="4kg" friction="0.6" fixed="true">
    <pose position="-0.12 1.20 0.42"/>
    <mesh file="../objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>
  <human name="alice" stature="1.75m"><pose position="0 0 0" facing="0"/></human>
</scene>
