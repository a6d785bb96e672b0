<?xml version="1.0" encoding="UTF-8"?>
<!-- The 2.05 m man takes the can on his left from the low table with the left hand: feasible. -->
<plan version="1" name="body 205 hand220 can left" scene="../scenes/body_205_table70.xml" time_limit="12s">
  <take object="can"/>
</plan>
