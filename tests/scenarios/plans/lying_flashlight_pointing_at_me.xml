<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a flashlight lying with its axis towards the person, left hand: feasible. -->
<plan version="1" name="lying flashlight pointing at me" scene="../scenes/lying_counter.xml" time_limit="12s">
  <take object="flashlight" hand="left"/>
</plan>
