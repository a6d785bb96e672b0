<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up a credit card lying flat (0.76 mm): awkward but any person manages; feasible. -->
<plan version="1" name="flat credit card" scene="../scenes/desk_flat_things.xml" time_limit="12s">
  <take object="credit_card" height="5cm"/>
</plan>
