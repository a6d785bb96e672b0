<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass with the right hand, then the bottle with the left, holding both (2 steps):
     feasible. -->
<plan version="1" name="sequence right glass left bottle" scene="../scenes/seq_kitchen.xml" time_limit="20s">
  <take object="glass" hand="right"/>
  <take object="bottle" part="body" hand="left"/>
</plan>
