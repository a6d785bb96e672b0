<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a book standing upright (30 x 200 x 150 mm, 0.5 kg) from the table; feasible. -->
<plan version="1" name="take book" scene="../scenes/table_small_things.xml" time_limit="12s">
  <take object="book"/>
</plan>
