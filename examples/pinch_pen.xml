<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up the pen between thumb and index (a precision pinch) and lift it. -->
<plan version="1" name="pinch the pen" scene="../assets/scenes/kitchen.xml" time_limit="10s">
  <take object="pen" part="barrel" hand="right" height="8cm"/>
</plan>
