<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass, then carry it 1.20 m further away (to 1.52 m): beyond reach; the move must
     fail: cannot reach. -->
<plan version="1" name="infeasible move glass 1m20 forward" scene="../scenes/kitchen_counter.xml" time_limit="15s">
  <take object="glass"/>
  <move offset="0 0 1.2m"/>
</plan>
