<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m), Alice 1.75 m. A glass 34 cm ahead on her right with a
  bottle standing 5 cm beside it (gap between their surfaces), on the outer
  (right) side.
-->
<scene version="1" name="clutter_glass_bottle_right" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.15 0.9 0.34"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <object name="bottle" mass="1kg" friction="0.5">
    <pose position="-0.271 0.9 0.34"/>
    <mesh file="../../../assets/objects/bottle.stl"/>
    <part name="body"><pose position="0 100mm 0"/><cylinder radius="35mm" height="200mm"/></part>
    <part name="neck"><pose position="0 262mm 0"/><cylinder radius="13mm" height="40mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
