<?xml version="1.0" encoding="UTF-8"?>
<!--
  Kitchen counter (0.90 m, front edge z = 0.20 m); Alice (1.75 m). A credit card
  lies flat with 25 mm of it over the front edge (the way people make it easy to
  pick up), and a book lies flat on the left.
-->
<scene version="1" name="counter_card_edge" tolerance="2mm">
  <!-- kitchen counter (library mesh), top 90 cm high, 1.5 m wide, 0.6 m deep -->
  <object name="counter" mass="80kg" friction="0.6" support="true">
    <pose position="0 0 0.5"/>
    <mesh file="../../../assets/objects/counter.obj"/>
    <part name="top"><pose position="0 0.8800 0"/><box size="1.5 0.0400 0.6"/></part>
  </object>
  <!-- card overhanging the front edge by 25 mm -->
  <object name="credit_card" mass="5g" friction="0.4">
    <pose position="-0.15 0.9004 0.202"/>
    <box size="85.6mm 0.76mm 54mm"/>
  </object>
  <!-- paperback lying flat, 160 mm wide, 30 mm thick -->
  <object name="book" mass="0.5kg" friction="0.5">
    <pose position="0.22 0.915 0.4"/>
    <box size="160mm 30mm 235mm"/>
  </object>
  <human name="alice" stature="1.75m">
    <pose position="0 0 0" facing="0"/>
  </human>
</scene>
