<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its handle on the far side with the right hand: reach over/around the mug;
     awkward, feasible. -->
<plan version="1" name="handled mug handle away" scene="../scenes/mug_handle_away.xml" time_limit="12s">
  <take object="mug" part="handle" hand="right"/>
</plan>
