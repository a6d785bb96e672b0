<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the 6 kg 500 x 350 x 400 mm box with the right hand alone: no hand spans 40 cm; must
     fail. -->
<plan version="1" name="infeasible large box one hand" scene="../scenes/storeroom_box.xml" time_limit="15s">
  <take object="large_box" hand="right" height="8cm"/>
</plan>
