<?xml version="1.0" encoding="UTF-8"?>
<!--
  A panel standing free (mounted on a post) 45 cm ahead, 28 cm to the left of
  Alice (1.75 m), button at 1.10 m.
-->
<scene version="1" name="button_left" tolerance="2mm">
  <object name="panel" mass="1.5kg" friction="0.6" fixed="true">
    <pose position="0.28 1.1 0.45"/>
    <mesh file="../../../assets/objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
