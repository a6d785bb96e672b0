<?xml version="1.0" encoding="UTF-8"?>
<!--
  A desk (a solid block, top at y = 0.80 m, front edge at z = 0.20 m) in
  front of Sam (1.75 m) at the origin, facing +Z. Lying on it: a flashlight
  across his right (its axis along X), a pen at 45 degrees in the middle and
  a marker on the left pointing away from him. Meshes are in ../objects/.
-->
<scene version="1" name="desk" tolerance="2mm">
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.4 0.55"/>
    <box size="1.4 0.8 0.7"/>
  </object>
  <object name="flashlight" mass="0.25kg" friction="0.5">
    <pose position="-0.2 0.818 0.36" rotation="0 0 90"/>
    <cylinder radius="18mm" height="180mm"/>
  </object>
  <object name="pen" mass="15g" friction="0.4">
    <pose position="0.02 0.8 0.32" rotation="0 45 0"/>
    <mesh file="../objects/pen.obj"/>
    <part name="barrel"><pose position="-7.5mm 5mm 0" rotation="0 0 90"/><cylinder radius="5mm" height="125mm"/></part>
  </object>
  <object name="marker" mass="20g" friction="0.5">
    <pose position="0.26 0.809 0.4" rotation="90 0 0"/>
    <cylinder radius="9mm" height="135mm"/>
  </object>
  <human name="sam" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
