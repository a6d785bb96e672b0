<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 1.20 m ahead for a 1.60 m person: needs a step or two, not a lean; must fail: cannot
     reach. -->
<plan version="1" name="position step glass deep table 1m20" scene="../scenes/deep_table_step.xml" time_limit="12s">
  <take object="glass"/>
</plan>
