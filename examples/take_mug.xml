<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the mug by its body, lift it, hold it for a moment and put it back. -->
<plan version="1" name="take the mug" scene="../assets/scenes/kitchen.xml" time_limit="15s">
  <sequence>
    <take object="mug" part="body"/>
    <wait duration="0.5s"/>
    <place/>
  </sequence>
</plan>
