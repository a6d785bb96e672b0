<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.90 m man with 20.5 cm hands takes a glass 45 cm away from a 1.00 m bar: feasible. -->
<plan version="1" name="body 190 hand205 glass bar" scene="../scenes/body_190_bar100.xml" time_limit="12s">
  <take object="glass"/>
</plan>
