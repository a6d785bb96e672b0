<?xml version="1.0" encoding="UTF-8"?>
<!-- Bottle 36 cm ahead, 26 cm left on the bar counter with the left hand: feasible. -->
<plan version="1" name="position bar bottle left" scene="../scenes/bar_counter_100.xml" time_limit="12s">
  <take object="bottle" part="body" hand="left"/>
</plan>
