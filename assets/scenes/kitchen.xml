<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen: the demo scene for "take the glass on the table" with the right
  hand. Alice (1.75 m) stands at the origin facing +Z, in front of a kitchen
  counter whose front edge is at z = 0.20 m and whose top is at y = 0.90 m.
  The glass is on the counter in front of her right shoulder (the right side
  is -X); a mug, a bottle, a pen, a ball and a coin stand around it. Meshes
  are in ../objects/ (regenerate with python3 assets/tools/make_meshes.py).
-->
<scene version="1" name="kitchen" tolerance="2mm">
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.50"/>
    <mesh file="../objects/counter.obj"/>
    <part name="top"><pose position="0 0.88 0"/><box size="1.5 0.04 0.6"/></part>
  </object>

  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.18 0.90 0.30"/>
    <mesh file="../objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>

  <object name="mug" mass="0.35kg" friction="0.6">
    <pose position="0.20 0.90 0.40"/>
    <mesh file="../objects/mug.obj"/>
    <part name="body"><pose position="0 47.5mm 0"/><cylinder radius="41mm" height="95mm"/></part>
    <part name="handle"><pose position="61.5mm 50mm 0"/><box size="41mm 72mm 12mm"/></part>
  </object>

  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="0.42 0.90 0.55"/>
    <mesh file="../objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>

  <object name="pen" mass="15g" friction="0.4">
    <pose position="-0.04 0.90 0.24"/>
    <mesh file="../objects/pen.obj"/>
    <!-- the barrel only (the cone tip is the last 15 mm at +X) -->
    <part name="barrel">
      <pose position="-7.5mm 5mm 0" rotation="0 0 90"/>
      <cylinder radius="5mm" height="125mm"/>
    </part>
  </object>

  <object name="ball" mass="60g" friction="0.8">
    <pose position="0.06 0.935 0.34"/>
    <sphere radius="35mm"/>
  </object>

  <object name="coin" mass="7g" friction="0.3">
    <pose position="-0.35 0.901 0.35"/>
    <cylinder radius="12mm" height="2mm"/>
  </object>

  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
