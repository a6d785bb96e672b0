<?xml version="1.0" encoding="UTF-8"?>
<!-- The glass is fully enclosed in a closed box: no collision-free way to it; must fail (not
     with an out-of-reach message). -->
<plan version="1" name="infeasible glass in closed box" scene="../scenes/inf_closed_box.xml" time_limit="12s">
  <take object="glass"/>
</plan>
