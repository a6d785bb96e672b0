<?xml version="1.0" encoding="UTF-8"?>
<!--
  A glass inside a closed storage box (six 8 mm boards, lid on) on the kitchen
  counter, 42 cm in front of Alice (1.75 m). Within reach, but fully enclosed:
  nobody takes it without opening the box first.
-->
<scene version="1" name="inf_closed_box" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <!-- closed storage box, 8 mm walls, 240 x 200 x 220 mm outside: bottom -->
  <object name="box_bottom" mass="0.3kg" friction="0.5" support="true">
    <pose position="-0.15 0.904 0.42"/>
    <box size="240mm 8mm 220mm"/>
  </object>
  <!-- lid, on -->
  <object name="box_lid" mass="0.3kg" friction="0.5">
    <pose position="-0.15 1.096 0.42"/>
    <box size="240mm 8mm 220mm"/>
  </object>
  <!-- front wall -->
  <object name="box_front" mass="0.2kg" friction="0.5">
    <pose position="-0.15 1 0.314"/>
    <box size="240mm 184mm 8mm"/>
  </object>
  <!-- back wall -->
  <object name="box_back" mass="0.2kg" friction="0.5">
    <pose position="-0.15 1 0.526"/>
    <box size="240mm 184mm 8mm"/>
  </object>
  <!-- right wall -->
  <object name="box_right" mass="0.2kg" friction="0.5">
    <pose position="-0.266 1 0.42"/>
    <box size="8mm 184mm 204mm"/>
  </object>
  <!-- left wall -->
  <object name="box_left" mass="0.2kg" friction="0.5">
    <pose position="-0.034 1 0.42"/>
    <box size="8mm 184mm 204mm"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.15 0.908 0.42"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
