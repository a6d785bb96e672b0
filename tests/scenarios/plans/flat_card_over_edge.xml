<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up a card that overhangs the counter edge by 25 mm: thumb above, finger below;
     feasible. -->
<plan version="1" name="flat card over edge" scene="../scenes/counter_card_edge.xml" time_limit="12s">
  <take object="credit_card" height="5cm"/>
</plan>
