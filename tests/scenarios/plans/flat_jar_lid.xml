<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up a jar lid (a short wide cylinder) by its rim: feasible. -->
<plan version="1" name="flat jar lid" scene="../scenes/desk_flat_things.xml" time_limit="12s">
  <take object="jar_lid" height="5cm"/>
</plan>
