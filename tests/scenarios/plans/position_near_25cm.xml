<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 25 cm ahead, 15 cm to the right: close to the body, elbow bent; feasible. -->
<plan version="1" name="position near 25cm" scene="../scenes/dining_table_positions.xml" time_limit="12s">
  <take object="glass_near"/>
</plan>
