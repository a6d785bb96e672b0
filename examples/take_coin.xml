<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up the coin lying flat on the desk: thumb and index come down on
     either side of it, meet the desk, and slide along it onto the rim. -->
<plan version="1" name="take the coin" scene="../assets/scenes/desk_coin.xml" human="sam" time_limit="10s">
  <take object="coin" height="8cm"/>
</plan>
