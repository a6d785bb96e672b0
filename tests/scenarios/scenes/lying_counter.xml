<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m); Alice (1.75 m). A bottle lying on its side (neck to
  her right), a flashlight pointing at her on the left and a soda can on its
  side far right.
-->
<scene version="1" name="lying_counter" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="0.02 0.935 0.4" rotation="0 0 90"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <!-- flashlight pointing at Alice -->
  <object name="flashlight" mass="0.25kg" friction="0.5">
    <pose position="0.3 0.918 0.36" rotation="90 0 0"/>
    <cylinder radius="18mm" height="180mm"/>
  </object>
  <!-- soda can on its side -->
  <object name="can" mass="0.35kg" friction="0.5">
    <pose position="-0.45 0.933 0.36" rotation="0 0 90"/>
    <cylinder radius="33mm" height="122mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
