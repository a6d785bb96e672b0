<?xml version="1.0" encoding="UTF-8"?>
<!-- A 2.05 m man takes a glass from a 0.70 m table (the glass is at his knee height): bending,
     feasible. -->
<plan version="1" name="body 205 hand220 glass low" scene="../scenes/body_205_table70.xml" time_limit="12s">
  <take object="glass"/>
</plan>
