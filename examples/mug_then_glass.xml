<?xml version="1.0" encoding="UTF-8"?>
<!-- A sequence of two takes with one hand: the right hand takes the mug,
     sets it down again, and takes the glass from where the first take left
     the arm (each reach is planned from the posture the last step left). -->
<plan version="1" name="the mug, then the glass" scene="../assets/scenes/kitchen.xml" human="alice" time_limit="20s">
  <take object="mug" part="body" hand="right"/>
  <place/>
  <take object="glass" hand="right"/>
</plan>
