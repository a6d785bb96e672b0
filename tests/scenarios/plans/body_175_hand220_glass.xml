<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.75 m man with large 22 cm hands takes the glass (67 mm is a small object for him):
     feasible. -->
<plan version="1" name="body 175 hand220 glass" scene="../scenes/body_175_hand220.xml" time_limit="12s">
  <take object="glass"/>
</plan>
