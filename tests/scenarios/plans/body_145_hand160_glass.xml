<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.45 m woman with 16 cm hands takes a glass (67 mm across, within her grip) 32 cm away:
     feasible. -->
<plan version="1" name="body 145 hand160 glass" scene="../scenes/body_145_table70.xml" time_limit="12s">
  <take object="glass"/>
</plan>
