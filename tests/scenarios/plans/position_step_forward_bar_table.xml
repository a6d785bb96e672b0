<?xml version="1.0" encoding="UTF-8"?>
<!-- A bottle on a free-standing bar table 1.0 m ahead: a step up to the table (feasible). -->
<plan version="1" name="position step forward bar table" scene="../scenes/step_bar_table_ahead.xml" time_limit="12s">
  <take object="bottle" part="body"/>
</plan>
