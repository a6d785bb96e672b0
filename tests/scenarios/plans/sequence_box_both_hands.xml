<?xml version="1.0" encoding="UTF-8"?>
<!-- Lift the large box with both hands, lower it back, let go, retract (4 steps): feasible. -->
<plan version="1" name="sequence box both hands" scene="../scenes/storeroom_box.xml" time_limit="20s">
  <take object="large_box" hand="both" height="8cm"/>
  <move hand="both" offset="0 -8cm 0" duration="1s"/>
  <release hand="both"/>
  <retract hand="both"/>
</plan>
