<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its handle, handle to the right: the natural right-hand case; feasible. -->
<plan version="1" name="handled mug handle right" scene="../scenes/mug_handle_right.xml" time_limit="12s">
  <take object="mug" part="handle" hand="right"/>
</plan>
