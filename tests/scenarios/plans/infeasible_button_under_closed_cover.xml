<?xml version="1.0" encoding="UTF-8"?>
<!-- Press a button under a closed protective cover: within reach but enclosed; must fail
     (blocked, not out of reach). -->
<plan version="1" name="infeasible button under closed cover" scene="../scenes/inf_button_covered.xml" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
