<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 60 cm ahead, 22 cm left, with the left hand and a lean: feasible. -->
<plan version="1" name="position left far 60cm lean" scene="../scenes/dining_table_positions.xml" time_limit="12s">
  <take object="glass_left_far" hand="left"/>
</plan>
