<?xml version="1.0" encoding="UTF-8"?>
<!-- Pinch the pen lying between a notebook (3 cm) and a mug (7 cm): feasible. -->
<plan version="1" name="clutter pen beside notebook" scene="../scenes/clutter_pen_notebook.xml" time_limit="12s">
  <take object="pen" part="barrel" hand="right" height="8cm"/>
</plan>
