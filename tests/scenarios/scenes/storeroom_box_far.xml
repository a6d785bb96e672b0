<?xml version="1.0" encoding="UTF-8"?>
<!--
  Storeroom: a large cardboard box (500 x 350 x 400 mm, 6 kg) on a 0.90 m
  counter; Alice (1.75 m) stands 0.6 m to its right and 0.3 m further back
  than at the counter: both hands are needed, and neither reaches it from
  there. A person steps up to the box first.
-->
<scene version="1" name="storeroom_box_far" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="large_box" mass="6kg" friction="0.5">
    <pose position="0 1.075 0.45"/>
    <box size="500mm 350mm 400mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="-0.6 0 -0.3" facing="0"/>
  </human>
</scene>
