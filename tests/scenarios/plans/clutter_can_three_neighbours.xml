<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the can boxed in on three sides (5 cm gaps), open towards the person: feasible. -->
<plan version="1" name="clutter can three neighbours" scene="../scenes/clutter_can_three.xml" time_limit="12s">
  <take object="can" hand="right"/>
</plan>
