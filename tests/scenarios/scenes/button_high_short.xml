<?xml version="1.0" encoding="UTF-8"?>
<!--
  Gina (1.60 m) in front of a wall panel whose button is at 1.50 m (her eye
  height), 40 cm ahead.
-->
<scene version="1" name="button_high_short" tolerance="2mm">
  <!-- a wall: its face towards the human at z = 0.40 m -->
  <object name="wall" mass="500kg" friction="0.6" fixed="true">
    <pose position="0 1.25 0.45"/>
    <box size="3 2.5 0.1"/>
  </object>
  <object name="panel" mass="1.5kg" friction="0.6" fixed="true">
    <pose position="-0.1 1.5 0.4"/>
    <mesh file="../../../assets/objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>
  <human name="gina" stature="1.6m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
