<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the bottle between two glasses 5 cm away on each side: feasible. -->
<plan version="1" name="clutter bottle between two glasses" scene="../scenes/clutter_bottle_between_glasses.xml" time_limit="12s">
  <take object="bottle" part="body" hand="right"/>
</plan>
