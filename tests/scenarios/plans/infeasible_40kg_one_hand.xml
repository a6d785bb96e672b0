<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a 40 kg steel bar with the right hand alone: too heavy for one hand; must fail with a
     reason about the weight or not holding it. -->
<plan version="1" name="infeasible 40kg one hand" scene="../scenes/inf_heavy_steel.xml" time_limit="12s">
  <take object="steel_bar" hand="right"/>
</plan>
