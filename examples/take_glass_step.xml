<?xml version="1.0" encoding="UTF-8"?>
<!-- "Take the glass" 1.10 m along the counter: two steps to the right, the
     take, the glass set down again, the hand back and two steps back. -->
<plan version="1" name="take the glass along the counter" scene="../assets/scenes/long_counter.xml" time_limit="20s">
  <take object="glass"/>
  <place/>
  <retract/>
</plan>
