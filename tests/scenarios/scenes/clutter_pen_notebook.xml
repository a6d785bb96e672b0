<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m), Alice 1.75 m. A notebook lying flat, a pen lying 3 cm
  from its right edge pointing away from Alice, and a mug 7 cm to the pen's right.
-->
<scene version="1" name="clutter_pen_notebook" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <!-- A5 notebook lying flat -->
  <object name="notebook" mass="0.3kg" friction="0.5">
    <pose position="-0.1 0.906 0.4"/>
    <box size="148mm 12mm 210mm"/>
  </object>
  <object name="pen" mass="15g" friction="0.4">
    <pose position="-0.209 0.9 0.4" rotation="0 90 0"/>
    <mesh file="../../../assets/objects/pen.obj"/>
    <part name="barrel"><pose position="-7.5mm 5mm 0" rotation="0 0 90"/><cylinder radius="5mm" height="125mm"/></part>
  </object>
  <object name="mug" mass="0.35kg" friction="0.6">
    <pose position="-0.33 0.9 0.45" rotation="0 180 0"/>
    <mesh file="../../../assets/objects/mug.obj"/>
    <part name="body"><pose position="0 47.5mm 0"/><cylinder radius="41mm" height="95mm"/></part>
    <part name="handle"><pose position="61.5mm 50mm 0"/><box size="41mm 72mm 12mm"/></part>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
