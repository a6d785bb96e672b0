<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a hammer lying on the bench by its handle (fingers under the round handle): feasible. -->
<plan version="1" name="handled hammer on bench" scene="../scenes/bench_hammer.xml" time_limit="12s">
  <take object="hammer" part="handle"/>
</plan>
