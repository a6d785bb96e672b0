<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.75 m man with small 16 cm hands takes the same glass: feasible. -->
<plan version="1" name="body 175 hand160 glass" scene="../scenes/body_175_hand160.xml" time_limit="12s">
  <take object="glass"/>
</plan>
