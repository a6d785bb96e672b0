<?xml version="1.0" encoding="UTF-8"?>
<!--
  A solid steel cylinder (100 mm across, 650 mm tall, 40 kg) standing on a 0.75 m
  bench 35 cm in front of Alice (1.75 m), on her right. Its diameter suits a hand,
  its mass does not: nobody lifts 40 kg off a bench with one hand's grip.
-->
<scene version="1" name="inf_heavy_steel" tolerance="2mm">
  <!-- steel bench: top 75 cm high, 1.4 m wide, 0.7 m deep, front edge at z = 0.20 m -->
  <object name="desk" mass="40kg" friction="0.6" support="true">
    <pose position="0 0.375 0.55"/>
    <box size="1.4 0.75 0.7"/>
  </object>
  <!-- 40 kg steel bar -->
  <object name="steel_bar" mass="40kg" friction="0.4">
    <pose position="-0.18 1.075 0.35"/>
    <cylinder radius="50mm" height="650mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
