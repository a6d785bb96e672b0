<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the 7 cm ball from the counter with the hand on its side. -->
<plan version="1" name="take the ball" scene="../assets/scenes/kitchen.xml" time_limit="10s">
  <take object="ball"/>
</plan>
