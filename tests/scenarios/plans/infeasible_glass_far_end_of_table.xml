<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 1.80 m ahead on a deep table: beyond any lean; must fail: cannot reach. -->
<plan version="1" name="infeasible glass far end of table" scene="../scenes/inf_conference_table.xml" time_limit="12s">
  <take object="glass"/>
</plan>
