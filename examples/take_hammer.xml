<?xml version="1.0" encoding="UTF-8"?>
<!-- Take the hammer by its handle: a cylindrical wrap on the handle, which sticks out over the bench's front edge. -->
<plan version="1" name="take the hammer" scene="../assets/scenes/workshop.xml" time_limit="10s">
  <take object="hammer" part="handle"/>
</plan>
