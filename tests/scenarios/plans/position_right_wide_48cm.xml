<?xml version="1.0" encoding="UTF-8"?>
<!-- Can 48 cm to the right and 32 cm ahead: a reach out to the side; feasible. -->
<plan version="1" name="position right wide 48cm" scene="../scenes/dining_table_positions.xml" time_limit="12s">
  <take object="can_right"/>
</plan>
