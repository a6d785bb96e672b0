<?xml version="1.0" encoding="UTF-8"?>
<!-- A glass 35 cm to the left, taken with the right hand across the body
     (the trunk turns towards it): feasible. -->
<plan version="1" name="position across left right hand" scene="../scenes/dining_table_across.xml" time_limit="12s">
  <take object="glass" hand="right"/>
</plan>
