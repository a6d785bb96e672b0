<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass in front of the right shoulder (32 cm away, 0.90 m counter): the everyday
     case, feasible. -->
<plan version="1" name="standing glass right" scene="../scenes/kitchen_counter.xml" time_limit="12s">
  <take object="glass"/>
</plan>
