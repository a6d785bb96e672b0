<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a marble (16 mm, 5 g) from the table; feasible. -->
<plan version="1" name="take marble" scene="../scenes/table_small_things.xml" time_limit="12s">
  <take object="marble"/>
</plan>
