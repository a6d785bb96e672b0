<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its handle pointing at the person: feasible. -->
<plan version="1" name="handled mug handle towards" scene="../scenes/mug_handle_towards.xml" time_limit="12s">
  <take object="mug" part="handle" hand="right"/>
</plan>
