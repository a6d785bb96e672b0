<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a glass 90 cm to the right with the LEFT hand (1.1 m from the left shoulder): beyond
     the arm even leaning; two steps to the right and a lean with the trunk turned towards it
     (feasible). -->
<plan version="1" name="position step left hand glass 90cm right" scene="../scenes/inf_far_right.xml" time_limit="12s">
  <take object="glass" hand="left"/>
</plan>
