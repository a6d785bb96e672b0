<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the can, hold it a second, put it back, retract (4 steps): feasible. -->
<plan version="1" name="sequence can wait place retract" scene="../scenes/seq_kitchen.xml" time_limit="20s">
  <take object="can" hand="right"/>
  <wait duration="1s"/>
  <place/>
  <retract/>
</plan>
