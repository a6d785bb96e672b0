<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its body between a glass and a can 6 cm away: feasible. -->
<plan version="1" name="clutter mug two neighbours" scene="../scenes/clutter_mug_two.xml" time_limit="12s">
  <take object="mug" part="body"/>
</plan>
