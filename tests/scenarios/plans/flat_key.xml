<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up a key lying flat (2.5 mm thick): feasible. -->
<plan version="1" name="flat key" scene="../scenes/desk_flat_things.xml" time_limit="12s">
  <take object="key" height="5cm"/>
</plan>
