<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the cereal box (70 mm thick, 0.45 kg) on the far left with the left hand: grip across
     its narrow sides, feasible. -->
<plan version="1" name="standing cereal box left" scene="../scenes/kitchen_counter.xml" time_limit="12s">
  <take object="cereal_box" hand="left"/>
</plan>
