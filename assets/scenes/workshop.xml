<?xml version="1.0" encoding="UTF-8"?>
<!--
  Workshop: grasps of many shapes and a push. Bob (1.80 m) stands at
  z = -0.05 m facing +Z at a 0.90 m workbench (the table mesh scaled 1.2 in
  height) whose front edge is at z = 0.12 m. Within reach of his right hand (the right side is -X):
  a hammer (power grasp on the handle), a tennis racket with its handle
  towards him, a credit card lying flat (a hard pinch), a handheld appliance
  standing upright (no annotated part: the engine fits one) and, behind
  them, a wall panel facing him with a push button. To his left: a large
  ball and a large box (two-handed). Meshes are in ../objects/ (regenerate
  with python3 assets/tools/make_meshes.py).
-->
<scene version="1" name="workshop" tolerance="2mm">
  <object name="table" mass="25kg" friction="0.6" support="true">
    <pose position="0 0 0.520"/>
    <mesh file="../objects/table.obj" scale="1 1.2 1"/>
    <part name="top"><pose position="0 0.876 0"/><box size="1.2 0.048 0.8"/></part>
  </object>

  <!-- handle along X (x -0.15 .. 0.15), head standing up at its +X end; the rotation turns +X to +Z (away from Bob) -->
  <object name="hammer" mass="0.6kg" friction="0.6">
    <!-- Head on the bench, handle towards Bob: z 0.01 .. 0.31, over the front edge (z = 0.12) by 11 cm, so fingers can wrap round it. -->
    <pose position="-0.16 0.90000 0.16" rotation="0 -90 0"/>
    <mesh file="../objects/hammer.glb"/>
    <part name="handle"><pose position="0 15mm 0" rotation="0 0 90"/><cylinder radius="15mm" height="300mm"/></part>
    <part name="head"><pose position="162.5mm 50mm 0"/><box size="25mm 100mm 25mm"/></part>
  </object>

  <!-- butt at z = 0.21 m, frame z 0.575 .. 0.895 m -->
  <object name="racket" mass="300g" friction="0.7">
    <pose position="-0.355 0.90000 0.130"/>
    <mesh file="../objects/racket.obj"/>
    <part name="handle"><pose position="0 13.86mm 95mm" rotation="90 0 0"/><cylinder radius="13.8mm" height="190mm"/></part>
    <part name="frame"><pose position="0 13.86mm 525mm"/><box size="250mm 22mm 320mm"/></part>
  </object>

  <object name="card" mass="5g" friction="0.4">
    <pose position="0.05 0.90038 0.260"/>
    <box size="85.6mm 0.76mm 54mm"/>
  </object>

  <object name="appliance" mass="0.25kg" friction="0.6">
    <pose position="-0.07 0.90000 0.240"/>
    <mesh file="../objects/appliance.stl"/>
  </object>

  <!-- stands on its lower edge; back face at z = 0.45 m, front (and button) towards Bob -->
  <object name="panel" mass="1.5kg" friction="0.6" fixed="true">
    <pose position="-0.05 1.00000 0.370"/>
    <mesh file="../objects/panel.ply"/>
    <part name="button"><pose position="0 0 -24mm" rotation="90 0 0"/><cylinder radius="10mm" height="8mm"/></part>
  </object>

  <object name="large_ball" mass="450g" friction="0.7">
    <pose position="0.40 1.02500 0.280"/>
    <sphere radius="125mm"/>
  </object>

  <object name="large_box" mass="6kg" friction="0.5">
    <pose position="0.33 1.07500 0.690"/>
    <box size="500mm 350mm 400mm"/>
  </object>

  <human name="bob" stature="180cm">
    <pose position="0 0 -0.05" facing="0"/>
  </human>
</scene>
