<?xml version="1.0" encoding="UTF-8"?>
<!-- A glass on a side table 0.95 m to the left, taken with the left hand: a step to the left
     (feasible). -->
<plan version="1" name="position step side table left hand" scene="../scenes/step_side_table_left.xml" time_limit="12s">
  <take object="glass" hand="left"/>
</plan>
