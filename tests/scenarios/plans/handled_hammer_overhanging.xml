<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the hammer by the handle sticking out over the bench edge: the easy case; feasible. -->
<plan version="1" name="handled hammer overhanging" scene="../scenes/bench_hammer_overhang.xml" time_limit="12s">
  <take object="hammer" part="handle"/>
</plan>
