<?xml version="1.0" encoding="UTF-8"?>
<!-- "Take the glass" on a cluttered counter: a box stands in front of the
     glass and a bottle beside it; the reach goes round them. -->
<plan version="1" name="take the glass behind the box" scene="../assets/scenes/cluttered_counter.xml" human="alice" time_limit="10s">
  <take object="glass"/>
</plan>
