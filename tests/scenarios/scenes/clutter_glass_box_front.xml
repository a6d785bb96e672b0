<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m), Alice 1.75 m. A glass 42 cm ahead; a cardboard box
  (160 x 100 x 80 mm, lower than the glass) stands 2.4 cm in front of it, hiding
  its right two thirds from the front.
-->
<scene version="1" name="clutter_glass_box_front" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="-0.16 0.9 0.42"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <!-- small box partly in front of the glass -->
  <object name="box" mass="0.3kg" friction="0.5">
    <pose position="-0.23 0.95 0.32"/>
    <box size="160mm 100mm 80mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
