<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.45 m woman cannot take a jar from a 2.10 m shelf without a stool; must fail: cannot
     reach. -->
<plan version="1" name="infeasible high shelf short person" scene="../scenes/inf_high_shelf.xml" time_limit="12s">
  <take object="jar"/>
</plan>
