<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up the coin on the left with the left hand: feasible. -->
<plan version="1" name="flat coin left hand" scene="../scenes/desk_flat_things.xml" time_limit="12s">
  <take object="coin_left" height="5cm"/>
</plan>
