<?xml version="1.0" encoding="UTF-8"?>
<!-- The standard glass task with the human and counter turned 90 degrees in the world: feasible
     (frame handling). -->
<plan version="1" name="position turned 90 glass" scene="../scenes/turned_counter.xml" time_limit="12s">
  <take object="glass"/>
</plan>
