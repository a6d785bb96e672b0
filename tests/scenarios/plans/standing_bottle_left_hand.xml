<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the 1 kg bottle on the left with the hand the program chooses (the left): feasible. -->
<plan version="1" name="standing bottle left hand" scene="../scenes/kitchen_counter.xml" time_limit="12s">
  <take object="bottle" part="body"/>
</plan>
