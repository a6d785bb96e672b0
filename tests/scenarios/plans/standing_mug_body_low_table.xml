<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its body from a low 0.70 m table, 42 cm ahead: bend and wrap, feasible. -->
<plan version="1" name="standing mug body low table" scene="../scenes/coffee_table_70.xml" time_limit="12s">
  <take object="mug" part="body"/>
</plan>
