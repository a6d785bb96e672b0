<?xml version="1.0" encoding="UTF-8"?>
<!-- Glass 1.20 m ahead for a 1.60 m person, 1.0 m in from the near edge of a 1.4 m deep desk
     she stands against: beyond her arm bent over the desk, and no step gets her nearer (the
     desk is in the way); a person would walk round it, more than a step or two. Must fail:
     cannot reach. -->
<plan version="1" name="position step glass deep table 1m20" scene="../scenes/deep_table_step.xml" time_limit="12s">
  <take object="glass"/>
</plan>
