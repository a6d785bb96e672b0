<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.60 m woman at a 1.00 m counter takes a glass 38 cm away, arm raised: feasible. -->
<plan version="1" name="body 160 counter100 glass" scene="../scenes/body_160_counter100.xml" time_limit="12s">
  <take object="glass"/>
</plan>
