<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the bottle by its neck with the left hand, as people do to pour: feasible. -->
<plan version="1" name="standing bottle by neck" scene="../scenes/kitchen_counter.xml" time_limit="12s">
  <take object="bottle" part="neck" hand="left"/>
</plan>
