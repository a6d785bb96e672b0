<?xml version="1.0" encoding="UTF-8"?>
<!--
  A polished steel block (6 cm cube, 4 kg, friction 0.2) on a 0.75 m bench
  35 cm in front of Alice (1.75 m), on her right. Under the mass a hand may
  lift, but pinched between thumb and index its two pads hold at most
  2 x 0.2 x 66 N = 26 N of its 39 N.
-->
<scene version="1" name="inf_slippery_block" tolerance="2mm">
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.375 0.55"/>
    <box size="1.4 0.75 0.7"/>
  </object>
  <object name="block" mass="4kg" friction="0.2">
    <pose position="-0.18 0.78 0.35"/>
    <box size="60mm 60mm 60mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
