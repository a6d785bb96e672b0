<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 35 cm ahead, 30 cm to the left: the left hand; feasible. -->
<plan version="1" name="position left 35cm" scene="../scenes/dining_table_positions.xml" time_limit="12s">
  <take object="glass_left"/>
</plan>
