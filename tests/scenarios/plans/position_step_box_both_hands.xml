<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the large box (both hands) standing away from it: two steps up to it, then both
     hands take it, the trunk not turned (feasible). -->
<plan version="1" name="position step box both hands" scene="../scenes/storeroom_box_far.xml" time_limit="15s">
  <take object="large_box" height="8cm"/>
</plan>
