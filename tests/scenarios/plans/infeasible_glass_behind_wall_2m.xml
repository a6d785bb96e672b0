<?xml version="1.0" encoding="UTF-8"?>
<!-- The glass is 2 m away behind a wall: out of reach and blocked; must fail: cannot reach. -->
<plan version="1" name="infeasible glass behind wall 2m" scene="../scenes/inf_wall_2m.xml" time_limit="12s">
  <take object="glass"/>
</plan>
