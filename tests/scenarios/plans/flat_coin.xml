<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up a coin lying on the desk: slide a fingernail under or pinch its rim; people do it
     daily; feasible. -->
<plan version="1" name="flat coin" scene="../scenes/desk_flat_things.xml" time_limit="12s">
  <take object="coin" height="5cm"/>
</plan>
