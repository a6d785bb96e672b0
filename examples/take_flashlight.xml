<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the flashlight lying across the desk: the hand comes from above and
     wraps it, the fingertips curling round as far as the desk lets them. -->
<plan version="1" name="take the lying flashlight" scene="../assets/scenes/desk.xml" human="sam" time_limit="10s">
  <take object="flashlight"/>
</plan>
