<?xml version="1.0" encoding="UTF-8"?>
<!-- Pinch a 4 kg polished steel block between thumb and index and lift it:
     the pads cannot hold it up; must fail saying it would slip. -->
<plan version="1" name="infeasible slippery block pinched" scene="../scenes/inf_slippery_block.xml" time_limit="12s">
  <take object="block" hand="right" type="thumb-index-pinch"/>
</plan>
