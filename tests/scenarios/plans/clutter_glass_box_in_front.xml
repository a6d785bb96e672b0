<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass behind a box partly in front of it: over the box or from the open left front;
     feasible. -->
<plan version="1" name="clutter glass box in front" scene="../scenes/clutter_glass_box_front.xml" time_limit="12s">
  <take object="glass"/>
</plan>
