<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the soda can standing on the midline 46 cm away with the right hand: an easy reach,
     feasible. -->
<plan version="1" name="standing can middle" scene="../scenes/kitchen_counter.xml" time_limit="12s">
  <take object="can" hand="right"/>
</plan>
