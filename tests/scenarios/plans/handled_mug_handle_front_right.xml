<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its handle turned 45 deg to the front right: feasible. -->
<plan version="1" name="handled mug handle front right" scene="../scenes/mug_handle_front_right.xml" time_limit="12s">
  <take object="mug" part="handle" hand="right"/>
</plan>
