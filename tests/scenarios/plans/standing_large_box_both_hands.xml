<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the large box with both hands (the program should choose both): a normal two-handed
     lift, feasible. -->
<plan version="1" name="standing large box both hands" scene="../scenes/storeroom_box.xml" time_limit="15s">
  <take object="large_box" height="8cm"/>
</plan>
