<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 58 cm ahead on the right: the arm alone is short, a lean forward does it; feasible. -->
<plan version="1" name="position far 58cm lean" scene="../scenes/dining_table_positions.xml" time_limit="12s">
  <take object="glass_far"/>
</plan>
