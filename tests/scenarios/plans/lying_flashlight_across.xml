<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a flashlight lying across the desk: fingers round it from above; feasible. -->
<plan version="1" name="lying flashlight across" scene="../scenes/lying_desk80.xml" time_limit="12s">
  <take object="flashlight"/>
</plan>
