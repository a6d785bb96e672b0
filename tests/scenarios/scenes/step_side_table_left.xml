<?xml version="1.0" encoding="UTF-8"?>
<!--
  A side table (top 75 cm) 1 m to the left of Lena (1.70 m): a glass on its
  near corner, 0.95 m left of her and 25 cm ahead, beyond her left arm even
  leaning. A person takes a step to the left.
-->
<scene version="1" name="step_side_table_left" tolerance="2mm">
  <object name="side_table" mass="15kg" friction="0.6" support="true">
    <pose position="1.2 0.375 0.3"/>
    <box size="0.6 0.75 0.5"/>
  </object>
  <object name="glass" mass="250g" friction="0.5">
    <pose position="0.95 0.75 0.25"/>
    <mesh file="../../../assets/objects/glass.obj"/>
    <part name="body"><pose position="0 60mm 0"/><cylinder radius="33.5mm" height="120mm"/></part>
  </object>
  <human name="lena" stature="1.70m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
