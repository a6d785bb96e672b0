<?xml version="1.0" encoding="UTF-8"?>
<!-- Large 22 cm fingers pinch a 10 mm pen lying on the counter: feasible (people with big hands
     do it). -->
<plan version="1" name="body 175 hand220 pen" scene="../scenes/body_175_hand220.xml" time_limit="12s">
  <take object="pen" part="barrel" hand="right" height="8cm"/>
</plan>
