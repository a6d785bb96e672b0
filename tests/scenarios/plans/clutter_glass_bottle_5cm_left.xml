<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass with a bottle 5 cm to its left (the fingers' side): fingers fit in 5 cm;
     feasible. -->
<plan version="1" name="clutter glass bottle 5cm left" scene="../scenes/clutter_glass_bottle_left.xml" time_limit="12s">
  <take object="glass"/>
</plan>
