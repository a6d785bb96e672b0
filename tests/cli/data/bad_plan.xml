<?xml version="1.0" encoding="UTF-8"?>
<!-- There is no cup in the kitchen: refused at line 5, nothing written. -->
<plan version="1" scene="../../../assets/scenes/kitchen.xml">
  <sequence>
    <take object="cup"/>
  </sequence>
</plan>
