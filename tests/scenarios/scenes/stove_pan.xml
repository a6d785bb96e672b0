<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m) as a cooktop; Alice (1.75 m). A 1.2 kg frying pan
  (tests/scenarios/meshes/pan.obj) 48 cm ahead, its handle (2.8 cm above the
  counter) pointing towards her front right, the handle's end 1 cm inside the
  front edge.
-->
<scene version="1" name="stove_pan" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="pan" mass="1.2kg" friction="0.6">
    <pose position="-0.05 0.9 0.48" rotation="0 110 0"/>
    <mesh file="../meshes/pan.obj"/>
    <part name="body"><pose position="0 22.5mm 0"/><cylinder radius="110mm" height="45mm"/></part>
    <part name="handle"><pose position="200mm 38mm 0"/><box size="170mm 20mm 24mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
