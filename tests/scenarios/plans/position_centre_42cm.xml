<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass on the midline 42 cm ahead, right hand: feasible. -->
<plan version="1" name="position centre 42cm" scene="../scenes/dining_table_positions.xml" time_limit="12s">
  <take object="glass_centre" hand="right"/>
</plan>
