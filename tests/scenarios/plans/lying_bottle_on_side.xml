<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a 1 kg bottle lying on its side by its body: feasible. -->
<plan version="1" name="lying bottle on side" scene="../scenes/lying_counter.xml" time_limit="12s">
  <take object="bottle" part="body" hand="right"/>
</plan>
