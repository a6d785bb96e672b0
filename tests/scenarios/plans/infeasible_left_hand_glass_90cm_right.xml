<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a glass 90 cm to the right with the LEFT hand (1.1 m from the left shoulder): must
     fail: cannot reach. -->
<plan version="1" name="infeasible left hand glass 90cm right" scene="../scenes/inf_far_right.xml" time_limit="12s">
  <take object="glass" hand="left"/>
</plan>
