<?xml version="1.0" encoding="UTF-8"?>
<!-- The same small person takes the 7 cm ball 40 cm ahead with the right hand: feasible. -->
<plan version="1" name="body 145 hand160 ball" scene="../scenes/body_145_table70.xml" time_limit="12s">
  <take object="ball" hand="right"/>
</plan>
