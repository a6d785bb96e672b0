<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.90 m woman with 21 cm hands takes a mug by the handle pointing to her right: feasible. -->
<plan version="1" name="body 190 hand210 mug handle" scene="../scenes/body_190_counter90.xml" time_limit="12s">
  <take object="mug" part="handle"/>
</plan>
