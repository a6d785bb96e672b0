<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.45 m woman takes a mug by its body from a 0.90 m counter 35 cm ahead: feasible. -->
<plan version="1" name="body 145 mug counter90" scene="../scenes/body_145_counter90.xml" time_limit="12s">
  <take object="mug" part="body"/>
</plan>
