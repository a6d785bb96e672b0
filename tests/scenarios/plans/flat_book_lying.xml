<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up a paperback lying flat (30 mm thick) by its edges: feasible. -->
<plan version="1" name="flat book lying" scene="../scenes/counter_card_edge.xml" time_limit="12s">
  <take object="book" height="5cm"/>
</plan>
