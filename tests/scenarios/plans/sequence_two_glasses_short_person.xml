<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.60 m woman moves glass A 20 cm left and puts it down, then takes glass B (4 steps):
     feasible. -->
<plan version="1" name="sequence two glasses short person" scene="../scenes/seq_table_160.xml" time_limit="25s">
  <take object="glass_a" hand="right" height="5cm"/>
  <move offset="20cm 0 0"/>
  <place/>
  <take object="glass_b" hand="right"/>
</plan>
