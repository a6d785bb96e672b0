<?xml version="1.0" encoding="UTF-8"?>
<!--
  Thresholds of the automatic grasp choice (paper 001 §4.2), with their
  defaults: the program has these built in; a plan may name its own file with
  <plan grasp_config="my_choice.xml">, and any threshold it leaves out keeps
  its default. B is the virtual human's hand breadth (across the knuckles),
  L its hand length (wrist crease to the middle fingertip); masses in kg.
  The rules, first match wins (docs/grasp-choice.md):
    1. mounted, a support, or mass >= fixed-mass: not lifted; button-press
       (largest extent <= button-max-size B), hook (a bar of diameter
       <= hook-max-diameter B, at least B long), else platform-push;
    2. two hands: a cylinder or sphere wider than one-hand-max-diameter L, a
       box wider than one-hand-max-width L between its narrowest faces, or
       mass >= two-hands-mass;
    3. largest extent < pinch-max-length B: room for two fingers only: pinch;
    4. a box thinner than flat-max-thickness B: lateral pinch;
    5. power when mass >= power-mass (or the task says so), else precision;
       a light cylinder thinner than thin-max-diameter B: pinch;
    6. spheres: power sphere; light ones tripod (<= tripod-max-diameter B),
       precision sphere (<= precision-sphere-max-diameter B), else power sphere;
    7. cylinders lower than disk-max-height x their diameter: power / precision disk;
    8. power: small-diameter wrap (<= small-wrap-max-diameter B), large-diameter
       wrap (>= large-wrap-min-diameter B), else medium wrap;
       precision: light-tool wrap for a cylinder <= small-wrap-max-diameter B,
       else thumb and as many fingers (1-4) as fit along it, B/4 each.
-->
<grasp-choice version="1"
  power-mass="0.2"
  two-hands-mass="6"
  fixed-mass="30"
  pinch-max-length="0.4"
  thin-max-diameter="0.2"
  flat-max-thickness="0.08"
  small-wrap-max-diameter="0.45"
  large-wrap-min-diameter="1.0"
  disk-max-height="0.5"
  tripod-max-diameter="0.6"
  precision-sphere-max-diameter="0.7"
  one-hand-max-diameter="1.3"
  one-hand-max-width="1.0"
  button-max-size="0.35"
  hook-max-diameter="0.4"/>
