<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug, put it down, then take the glass (3 steps, one hand): feasible. -->
<plan version="1" name="sequence mug place then glass" scene="../scenes/seq_kitchen.xml" time_limit="20s">
  <take object="mug" part="body" hand="right"/>
  <place/>
  <take object="glass" hand="right"/>
</plan>
