<?xml version="1.0" encoding="UTF-8"?>
<!--
  A wall panel (as button_wall_axis_plus) under a closed clear protective cover:
  five 6 mm acrylic plates screwed to the wall round it, 4 cm in front of the
  panel's face. The button cannot be touched with the cover shut.
-->
<scene version="1" name="inf_button_covered" tolerance="2mm">
  <!-- a wall: its face towards the human at z = 0.47 m -->
  <object name="wall" mass="500kg" friction="0.6" fixed="true">
    <pose position="0 1.25 0.52"/>
    <box size="3 2.5 0.1"/>
  </object>
  <object name="panel" mass="1.5kg" friction="0.6" fixed="true">
    <pose position="-0.12 1.2 0.47"/>
    <mesh file="../../../assets/objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>
  <!-- cover: front plate, 4 cm in front of the panel -->
  <object name="cover_front" mass="0.5kg" friction="0.5" fixed="true">
    <pose position="-0.12 1.2 0.407"/>
    <box size="400mm 300mm 6mm"/>
  </object>
  <!-- top -->
  <object name="cover_top" mass="0.2kg" friction="0.5" fixed="true">
    <pose position="-0.12 1.347 0.44"/>
    <box size="400mm 6mm 60mm"/>
  </object>
  <!-- bottom -->
  <object name="cover_bottom" mass="0.2kg" friction="0.5" fixed="true">
    <pose position="-0.12 1.053 0.44"/>
    <box size="400mm 6mm 60mm"/>
  </object>
  <!-- right side -->
  <object name="cover_right" mass="0.2kg" friction="0.5" fixed="true">
    <pose position="-0.317 1.2 0.44"/>
    <box size="6mm 288mm 60mm"/>
  </object>
  <!-- left side -->
  <object name="cover_left" mass="0.2kg" friction="0.5" fixed="true">
    <pose position="0.077 1.2 0.44"/>
    <box size="6mm 288mm 60mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
