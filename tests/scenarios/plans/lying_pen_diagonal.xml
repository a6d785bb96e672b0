<?xml version="1.0" encoding="UTF-8"?>
<!-- Pinch a pen lying at 45 degrees: feasible. -->
<plan version="1" name="lying pen diagonal" scene="../scenes/lying_desk80.xml" time_limit="12s">
  <take object="pen" part="barrel" hand="right" height="8cm"/>
</plan>
