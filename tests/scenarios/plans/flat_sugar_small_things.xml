<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a sugar cube (15 mm, 4 g) from the table; feasible. -->
<plan version="1" name="take sugar" scene="../scenes/table_small_things.xml" time_limit="12s">
  <take object="sugar"/>
</plan>
