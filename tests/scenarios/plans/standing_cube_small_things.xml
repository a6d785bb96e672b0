<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a 5 cm cube (0.3 kg) from the table; feasible. -->
<plan version="1" name="take cube" scene="../scenes/table_small_things.xml" time_limit="12s">
  <take object="cube"/>
</plan>
