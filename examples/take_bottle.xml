<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the bottle by its body with the left hand (it stands on the left). -->
<plan version="1" name="take the bottle" scene="../assets/scenes/kitchen.xml" time_limit="10s">
  <take object="bottle" part="body" hand="auto"/>
</plan>
