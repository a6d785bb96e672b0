<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up the pen between thumb and index (a precision pinch) and lift it. -->
<!-- Its grasp would slip (thumb and index meet the barrel above its middle and 9 mm apart along it): the holding check says so, and
     slip="report" lifts it all the same (docs/grasp-quality.md). -->
<plan version="1" name="pinch the pen" scene="../assets/scenes/kitchen.xml" slip="report" time_limit="10s">
  <take object="pen" part="barrel" hand="right" height="8cm"/>
</plan>
