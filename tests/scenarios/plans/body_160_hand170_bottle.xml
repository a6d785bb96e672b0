<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.60 m man with 17 cm hands takes a 1 kg bottle 40 cm away from an 0.80 m desk: feasible. -->
<plan version="1" name="body 160 hand170 bottle" scene="../scenes/body_160_desk80.xml" time_limit="12s">
  <take object="bottle" part="body"/>
</plan>
