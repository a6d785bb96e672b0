<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the glass, put it down (both fine), then take a bottle 1.90 m to the right: the third
     step must fail: cannot reach. -->
<plan version="1" name="infeasible sequence then bottle 1m90 away" scene="../scenes/inf_second_far.xml" time_limit="20s">
  <take object="glass"/>
  <place/>
  <take object="bottle" part="body"/>
</plan>
