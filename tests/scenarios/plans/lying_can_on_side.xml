<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a soda can lying on its side far right: feasible. -->
<plan version="1" name="lying can on side" scene="../scenes/lying_counter.xml" time_limit="12s">
  <take object="can"/>
</plan>
