<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass with the right hand, then the bottle 1.15 m to the left with the left
     hand: steps to the left, the held glass kept clear of the cereal box on the way
     (feasible). -->
<plan version="1" name="sequence step holding glass past box" scene="../scenes/step_counter_holding.xml" time_limit="20s">
  <take object="glass" hand="right"/>
  <take object="bottle" part="body" hand="left"/>
</plan>
