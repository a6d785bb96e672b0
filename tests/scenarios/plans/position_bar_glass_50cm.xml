<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 50 cm ahead on a 1.00 m bar counter: feasible. -->
<plan version="1" name="position bar glass 50cm" scene="../scenes/bar_counter_100.xml" time_limit="12s">
  <take object="glass"/>
</plan>
