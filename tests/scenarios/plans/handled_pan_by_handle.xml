<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the frying pan by its handle with the right hand (1.2 kg at 20 cm: a firm grip,
     ordinary): feasible. -->
<plan version="1" name="handled pan by handle" scene="../scenes/stove_pan.xml" time_limit="12s">
  <take object="pan" part="handle" hand="right" height="5cm"/>
</plan>
