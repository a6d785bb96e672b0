<scene version="1" name="bad">
  <!-- The handle sticks out of the mug by 60 mm: refused with this line. -->
  <object name="mug"><cylinder radius="4cm" height="10cm"/>
    <part name="handle"><pose position="0.09 0 0"/><box size="0.02 0.06 0.01"/></part>
  </object>
</scene>
