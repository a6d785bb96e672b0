<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its handle pointing left with the right hand: the hand goes round the front
     of the mug; awkward, feasible. -->
<plan version="1" name="handled mug handle left" scene="../scenes/mug_handle_left.xml" time_limit="12s">
  <take object="mug" part="handle" hand="right"/>
</plan>
