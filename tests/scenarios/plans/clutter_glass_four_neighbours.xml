<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass ringed by four objects, through the open front right: feasible. -->
<plan version="1" name="clutter glass four neighbours" scene="../scenes/clutter_glass_four.xml" time_limit="12s">
  <take object="glass"/>
</plan>
