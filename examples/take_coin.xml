<?xml version="1.0" encoding="UTF-8"?>
<!-- Pick up the coin lying flat on the desk: thumb and index come down on
     either side of it, meet the desk, and slide along it onto the rim. -->
<!-- Its grasp would slip (the fingertips meet the coin's rim from above): the holding check says so, and
     slip="report" lifts it all the same (docs/grasp-quality.md). -->
<plan version="1" name="take the coin" scene="../assets/scenes/desk_coin.xml" human="sam" slip="report" time_limit="10s">
  <take object="coin" height="8cm"/>
</plan>
