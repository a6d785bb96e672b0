<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m); Alice (1.75 m). One mug 36 cm ahead, 18 cm to her
  right, handle pointing away from her (+Z), behind the mug.
-->
<scene version="1" name="mug_handle_away" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <object name="mug" mass="0.35kg" friction="0.6">
    <pose position="-0.18 0.9 0.36" rotation="0 -90 0"/>
    <mesh file="../../../assets/objects/mug.obj"/>
    <part name="body"><pose position="0 47.5mm 0"/><cylinder radius="41mm" height="95mm"/></part>
    <part name="handle"><pose position="61.5mm 50mm 0"/><box size="41mm 72mm 12mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
