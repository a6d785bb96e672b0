<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.50 m person with a small hand takes a can 0.85 m to her right along a desk: a step
     to the right (feasible). -->
<plan version="1" name="body 150 step along desk" scene="../scenes/step_desk_short_person.xml" time_limit="12s">
  <take object="can"/>
</plan>
