<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the 7 cm ball from the low table with the right hand: feasible. -->
<plan version="1" name="standing ball low table" scene="../scenes/coffee_table_70.xml" time_limit="12s">
  <take object="ball" hand="right"/>
</plan>
