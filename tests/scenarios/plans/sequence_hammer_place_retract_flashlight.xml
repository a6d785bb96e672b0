<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the hammer, put it back, retract, then take the flashlight (4 steps): feasible. -->
<plan version="1" name="sequence hammer place retract flashlight" scene="../scenes/seq_workshop.xml" time_limit="25s">
  <take object="hammer" part="handle"/>
  <place/>
  <retract/>
  <take object="flashlight" hand="right"/>
</plan>
