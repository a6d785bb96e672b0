<?xml version="1.0" encoding="UTF-8"?>
<!-- A box too large for one hand: both palms on its sides, lift it 8 cm,
     set it down again and let go. -->
<plan version="1" name="carry the box" scene="../assets/scenes/storeroom.xml" time_limit="15s">
  <take object="large_box" hand="both" height="8cm"/>
  <move hand="both" offset="0 -8cm 0" duration="1s"/>
  <release hand="both"/>
  <retract hand="both"/>
</plan>
