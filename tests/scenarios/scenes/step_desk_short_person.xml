<?xml version="1.0" encoding="UTF-8"?>
<!--
  A long desk (top 75 cm, 2.4 m wide, front edge 0.2 m ahead); Mia (1.50 m,
  hand 0.165 m) stands at its left end, a can 0.85 m to her right: beyond her
  arm. A person takes a step along the desk.
-->
<scene version="1" name="step_desk_short_person" tolerance="2mm">
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="-0.8 0.375 0.5"/>
    <box size="2.4 0.75 0.6"/>
  </object>
  <object name="can" mass="350g" friction="0.5">
    <pose position="-0.85 0.811 0.32"/>
    <cylinder radius="33mm" height="122mm"/>
  </object>
  <human name="mia" stature="1.50m" hand_length="0.165m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
