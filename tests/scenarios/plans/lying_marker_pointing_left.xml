<?xml version="1.0" encoding="UTF-8"?>
<!-- Take a marker lying on the left pointing away, with the left hand: feasible. -->
<plan version="1" name="lying marker pointing left" scene="../scenes/lying_desk80.xml" time_limit="12s">
  <take object="marker"/>
</plan>
