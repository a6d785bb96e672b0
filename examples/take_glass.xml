<?xml version="1.0" encoding="UTF-8"?>
<!-- "Take the glass on the table": Alice reaches for the glass on the kitchen
     counter, closes her right hand around it and lifts it 10 cm. -->
<plan version="1" name="take the glass" scene="../assets/scenes/kitchen.xml" human="alice" time_limit="10s">
  <take object="glass"/>
</plan>
