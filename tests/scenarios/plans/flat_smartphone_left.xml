<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up a smartphone lying flat with the left hand (fingers on its long sides): feasible. -->
<plan version="1" name="flat smartphone left" scene="../scenes/desk_flat_things.xml" time_limit="12s">
  <take object="smartphone" height="5cm"/>
</plan>
