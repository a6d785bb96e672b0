<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass with a bottle 5 cm to its right: the hand comes in from the front-left of the
     bottle; feasible. -->
<plan version="1" name="clutter glass bottle 5cm right" scene="../scenes/clutter_glass_bottle_right.xml" time_limit="12s">
  <take object="glass"/>
</plan>
