<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the racket by its handle with the left hand: feasible. -->
<plan version="1" name="handled racket left" scene="../scenes/bench_hammer.xml" time_limit="12s">
  <take object="racket" part="handle" hand="left"/>
</plan>
