<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the flashlight lying across the desk: the hand comes from above and
     wraps it, the fingertips curling round as far as the desk lets them. -->
<!-- Its grasp would slip (the fingers and thumb all close on its far side): the holding check says so, and
     slip="report" lifts it all the same (docs/grasp-quality.md). -->
<plan version="1" name="take the lying flashlight" scene="../assets/scenes/desk.xml" human="sam" slip="report" time_limit="10s">
  <take object="flashlight"/>
</plan>
