<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.60 m woman presses a button at her eye height (1.50 m): feasible. -->
<plan version="1" name="button eye height short person" scene="../scenes/button_high_short.xml" time_limit="8s">
  <reach object="panel" part="button" approach="4cm"/>
  <grasp object="panel" part="button"/>
  <retract/>
</plan>
