<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a 1.2 kg wine bottle (76 mm, 30 cm) from the table; feasible. -->
<plan version="1" name="take wine" scene="../scenes/table_small_things.xml" time_limit="12s">
  <take object="wine"/>
</plan>
