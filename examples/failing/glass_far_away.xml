<?xml version="1.0" encoding="UTF-8"?>
<!-- The glass moved 2 m away: the plan must end in "cannot reach", exit code 1. -->
<plan version="1" name="glass out of reach" scene="far_glass_scene.xml" time_limit="10s">
  <take object="glass"/>
</plan>
