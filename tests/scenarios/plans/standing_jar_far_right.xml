<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the jam jar (9 cm across, 0.6 kg) 48 cm ahead and 42 cm to the right: a wide but
     ordinary reach, feasible. -->
<plan version="1" name="standing jar far right" scene="../scenes/kitchen_counter.xml" time_limit="12s">
  <take object="jar"/>
</plan>
