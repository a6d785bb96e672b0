<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 1.10 m to the right: needs a step sideways, which is not allowed (the human keeps his
     feet); must fail: cannot reach. -->
<plan version="1" name="position step glass 1m10 right" scene="../scenes/long_counter_step.xml" time_limit="12s">
  <take object="glass"/>
</plan>
