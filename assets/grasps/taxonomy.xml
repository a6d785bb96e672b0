<?xml version="1.0" encoding="UTF-8"?>
<!--
  The grasp taxonomy: Cutkosky's (1989), extended as paper 000 §3.1 does
  (Kang & Ikeuchi's volar / non-volar distinction, flat and non-prehensile
  grasps). One file read by grasp synthesis (the reach and grasp behaviours,
  the automatic choice) and by grasp analysis; it is compiled into the
  program, and `prehend taxonomy` prints what it holds.

  Each <type>:
    name, aliases      how plans name it (type="medium-wrap" or an alias)
    class              power | precision | non-prehensile
    shape              prismatic | circular | flat | none (the object shape it suits)
    opposition         pad | palm | side (Iberall); the virtual fingers say
                       who opposes whom: groups separated by "/", "palm" or
                       finger numbers (1 thumb ... 5 little)
    fingers            the active fingers: they close until they touch
    palm               the palm touches the object
    holds              the grasp holds the object (it is attached to the hand)
    reference          the hand reference point (paper 001 §4.3)
    frame              how the reach places it: "palm" (the palm surface point
                       under the palm sensor faces the part, at palm_clearance)
                       or "pinch" (the point between the thumb tip and
                       `meets`, across the part)
    meets              pinch frame: index-tip | fingertips (the centroid of the
                       active fingers' tips) | index-side (the radial side of
                       the index's middle phalanx) | none (the index tip alone)
  Postures in degrees, one <finger> per finger, in each chain's DOF order:
    thumb: CMC flexion, CMC abduction, MCP flexion, IP flexion;
    others: MCP flexion, MCP abduction, PIP flexion, DIP flexion (coupled to PIP).
  wide: the largest aperture (at 2/3 of the reach); preshape: at the end of
  the reach; closed: the end of each finger's closing path (paper 002 §3.3).
  The closing paths end with the fingers adducted (MCP abduction 0): the
  abduction narrows as the fingers flex (paper 001 §3.2), and a path that
  ends spread makes neighbouring fingers close onto each other's place.
  <thumb-variant>: other thumb placements the reach may try.
-->
<taxonomy version="1">

  <!-- Power, prehensile, prismatic: wraps (palm opposition) -->
  <type name="large-diameter-wrap" class="power" shape="prismatic" opposition="palm"
        virtual-fingers="palm / 1 2 3 4 5" fingers="1 2 3 4 5" palm="true" holds="true"
        reference="index-mcp" frame="palm" palm-clearance="3mm">
    <description>palm on a thick part, fingers and thumb spread round it</description>
    <finger n="1" wide="-20 -10 -10 -10" preshape="-20 -10 0 0"  closed="50 40 40 60"/>
    <finger n="2" wide="-20 8 0 0"       preshape="-15 6 0 0"    closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"       preshape="-15 0 0 0"    closed="90 0 100 67"/>
    <finger n="4" wide="-20 8 0 0"       preshape="-15 6 0 0"    closed="90 0 100 67"/>
    <finger n="5" wide="-20 12 0 0"      preshape="-15 8 0 0"    closed="90 0 100 67"/>
    <thumb-variant wide="0 65 0 0" preshape="0 60 0 0" closed="20 65 40 60"/>
    <thumb-variant wide="-10 30 0 0" preshape="-10 30 0 0" closed="45 45 40 60"/>
  </type>

  <type name="medium-wrap" aliases="cylindrical" class="power" shape="prismatic" opposition="palm"
        virtual-fingers="palm / 2 3 4 5 / 1" fingers="1 2 3 4 5" palm="true" holds="true"
        reference="index-mcp" frame="palm" palm-clearance="3mm">
    <description>medium wrap: palm on the part, fingers around it, thumb opposing</description>
    <finger n="1" wide="-20 -10 -10 -10" preshape="-20 -10 0 0"  closed="50 40 40 60"/>
    <finger n="2" wide="-20 8 0 0"       preshape="-5 4 10 7"    closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"       preshape="-5 0 10 7"    closed="90 0 100 67"/>
    <finger n="4" wide="-20 8 0 0"       preshape="-5 4 10 7"    closed="90 0 100 67"/>
    <finger n="5" wide="-20 12 0 0"      preshape="-5 6 10 7"    closed="90 0 100 67"/>
    <thumb-variant wide="0 65 0 0" preshape="0 60 0 0" closed="20 65 40 60"/>
    <thumb-variant wide="-10 30 0 0" preshape="-10 30 0 0" closed="45 45 40 60"/>
  </type>

  <type name="small-diameter-wrap" class="power" shape="prismatic" opposition="palm"
        virtual-fingers="palm / 2 3 4 5 / 1" fingers="1 2 3 4 5" palm="true" holds="true"
        reference="index-mcp" frame="palm" palm-clearance="3mm">
    <description>fingers curled tight round a thin handle, thumb over them</description>
    <finger n="1" wide="-20 -10 -10 -10" preshape="-20 -10 0 0"  closed="50 40 40 60"/>
    <finger n="2" wide="-20 8 0 0"       preshape="5 2 25 17"    closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"       preshape="5 0 25 17"    closed="90 0 100 67"/>
    <finger n="4" wide="-20 8 0 0"       preshape="5 2 25 17"    closed="90 0 100 67"/>
    <finger n="5" wide="-20 12 0 0"      preshape="5 3 25 17"    closed="90 0 100 67"/>
    <thumb-variant wide="0 65 0 0" preshape="0 60 0 0" closed="20 65 40 60"/>
    <thumb-variant wide="-10 30 0 0" preshape="-10 30 0 0" closed="45 45 40 60"/>
  </type>

  <type name="adducted-thumb-wrap" class="power" shape="prismatic" opposition="palm"
        virtual-fingers="palm / 2 3 4 5" fingers="2 3 4 5" palm="true" holds="true"
        reference="index-mcp" frame="palm" palm-clearance="3mm">
    <description>a wrap with the thumb lying along the part (a racket, a knife handle in use)</description>
    <finger n="1" wide="0 0 0 0"     preshape="0 0 0 0"     closed="10 5 10 10"/>
    <finger n="2" wide="-20 8 0 0"   preshape="-5 4 10 7"   closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"   preshape="-5 0 10 7"   closed="90 0 100 67"/>
    <finger n="4" wide="-20 8 0 0"   preshape="-5 4 10 7"   closed="90 0 100 67"/>
    <finger n="5" wide="-20 12 0 0"  preshape="-5 6 10 7"   closed="90 0 100 67"/>
  </type>

  <type name="light-tool-wrap" class="power" shape="prismatic" opposition="palm"
        virtual-fingers="palm / 2 3 4 5 / 1" fingers="1 2 3 4 5" palm="true" holds="true"
        reference="index-mcp" frame="palm" palm-clearance="3mm">
    <description>a light handle held in the fingers against the palm, thumb pad on it</description>
    <finger n="1" wide="-20 -10 -10 -10" preshape="-20 -10 0 0"  closed="45 45 40 60"/>
    <finger n="2" wide="-20 8 0 0"       preshape="5 2 25 17"    closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"       preshape="5 0 25 17"    closed="90 0 100 67"/>
    <finger n="4" wide="-20 8 0 0"       preshape="5 2 25 17"    closed="90 0 100 67"/>
    <finger n="5" wide="-20 12 0 0"      preshape="5 3 25 17"    closed="90 0 100 67"/>
    <thumb-variant wide="-10 30 0 0" preshape="-10 30 0 0" closed="45 45 40 60"/>
  </type>

  <!-- Power, prehensile, circular -->
  <type name="power-sphere" class="power" shape="circular" opposition="palm"
        virtual-fingers="palm / 1 2 3 4 5" fingers="1 2 3 4 5" palm="true" holds="true"
        reference="open-hand-centre" frame="palm" palm-clearance="3mm">
    <description>palm on a ball, fingers spread round it</description>
    <finger n="1" wide="-20 -10 -10 -10" preshape="-20 -10 0 0"  closed="50 40 40 60"/>
    <finger n="2" wide="-20 10 0 0"      preshape="-5 6 10 7"    closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"       preshape="-5 0 10 7"    closed="90 0 100 67"/>
    <finger n="4" wide="-20 10 0 0"      preshape="-5 6 10 7"    closed="90 0 100 67"/>
    <finger n="5" wide="-20 14 0 0"      preshape="-5 8 10 7"    closed="90 0 100 67"/>
    <thumb-variant wide="0 65 0 0" preshape="0 60 0 0" closed="20 65 40 60"/>
    <thumb-variant wide="-10 30 0 0" preshape="-10 30 0 0" closed="45 45 40 60"/>
  </type>

  <type name="power-disk" class="power" shape="circular" opposition="palm"
        virtual-fingers="palm / 1 2 3 4 5" fingers="1 2 3 4 5" palm="true" holds="true"
        reference="open-hand-centre" frame="palm" palm-clearance="3mm">
    <description>palm on a lid or a disk, thumb and fingers spread round its rim</description>
    <finger n="1" wide="0 65 0 0"   preshape="0 60 0 0"    closed="20 65 40 60"/>
    <finger n="2" wide="-20 15 0 0" preshape="-10 12 5 3"  closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"  preshape="-10 0 5 3"   closed="90 0 100 67"/>
    <finger n="4" wide="-20 12 0 0" preshape="-10 10 5 3"  closed="90 0 100 67"/>
    <finger n="5" wide="-20 20 0 0" preshape="-10 16 5 3"  closed="90 0 100 67"/>
  </type>

  <!-- Power, prehensile, thin and flat -->
  <type name="lateral-pinch" class="power" shape="flat" opposition="side"
        virtual-fingers="1 / 2" fingers="1 2" palm="false" holds="true"
        reference="index-side" frame="pinch" meets="index-side">
    <description>thumb pad against the side of the curled index (a key, a card)</description>
    <finger n="1" wide="-10 20 0 0" preshape="0 25 5 5"   closed="0 0 0 0"/>
    <finger n="2" wide="40 0 50 33" preshape="50 0 60 40" closed="55 0 70 47"/>
    <finger n="3" wide="60 0 80 53" preshape="65 0 85 57" closed="65 0 85 57"/>
    <finger n="4" wide="65 0 85 57" preshape="70 0 85 57" closed="70 0 85 57"/>
    <finger n="5" wide="70 0 85 57" preshape="70 0 85 57" closed="70 0 85 57"/>
  </type>

  <!-- Precision, prehensile, circular (pad opposition) -->
  <type name="precision-disk" class="precision" shape="circular" opposition="pad"
        virtual-fingers="1 / 2 3 4 5" fingers="1 2 3 4 5" palm="false" holds="true"
        reference="open-hand-centre" frame="palm" palm-clearance="15mm">
    <description>fingertips round the rim of a disk, thumb opposing</description>
    <finger n="1" wide="0 60 0 0"    preshape="0 55 10 10"  closed="30 60 40 50"/>
    <finger n="2" wide="-10 15 0 0"  preshape="10 12 20 13" closed="70 0 70 47"/>
    <finger n="3" wide="-10 0 0 0"   preshape="10 0 20 13"  closed="70 0 70 47"/>
    <finger n="4" wide="-10 12 0 0"  preshape="10 10 20 13" closed="70 0 70 47"/>
    <finger n="5" wide="-10 20 0 0"  preshape="10 16 20 13" closed="70 0 70 47"/>
  </type>

  <type name="precision-sphere" class="precision" shape="circular" opposition="pad"
        virtual-fingers="1 / 2 3 4 5" fingers="1 2 3 4 5" palm="false" holds="true"
        reference="open-hand-centre" frame="palm" palm-clearance="5mm">
    <description>fingertips spread over a ball, thumb opposing, the palm off it</description>
    <finger n="1" wide="0 65 0 0"    preshape="0 60 0 0"    closed="20 65 40 60"/>
    <finger n="2" wide="-20 12 0 0"  preshape="-5 10 10 7"  closed="90 0 100 67"/>
    <finger n="3" wide="-20 0 0 0"   preshape="-5 0 10 7"   closed="90 0 100 67"/>
    <finger n="4" wide="-20 10 0 0"  preshape="-5 8 10 7"   closed="90 0 100 67"/>
    <finger n="5" wide="-20 16 0 0"  preshape="-5 12 10 7"  closed="90 0 100 67"/>
    <thumb-variant wide="-10 30 0 0" preshape="-10 30 0 0" closed="45 45 40 60"/>
    <thumb-variant wide="-20 -10 -10 -10" preshape="-20 -10 0 0" closed="50 40 40 60"/>
  </type>

  <type name="tripod" class="precision" shape="circular" opposition="pad"
        virtual-fingers="1 / 2 3" fingers="1 2 3" palm="false" holds="true"
        reference="tripod-centre" frame="pinch" meets="fingertips">
    <description>thumb, index and middle fingertips meet on a small part</description>
    <finger n="1" wide="-10 20 0 0" preshape="0 25 5 5"   closed="0 0 0 0"/>
    <finger n="2" wide="0 5 5 3"    preshape="25 3 30 20" closed="50 0 60 40"/>
    <finger n="3" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="4" wide="65 0 85 57" preshape="65 0 85 57" closed="65 0 85 57"/>
    <finger n="5" wide="70 0 85 57" preshape="70 0 85 57" closed="70 0 85 57"/>
  </type>

  <!-- Precision, prehensile, prismatic (pad opposition): thumb and n fingers -->
  <type name="thumb-4-finger" class="precision" shape="prismatic" opposition="pad"
        virtual-fingers="1 / 2 3 4 5" fingers="1 2 3 4 5" palm="false" holds="true"
        reference="pinch-midpoint" frame="pinch" meets="fingertips">
    <description>thumb opposing four fingertips along a long part</description>
    <finger n="1" wide="-10 20 0 0" preshape="0 25 5 5"   closed="0 0 0 0"/>
    <finger n="2" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="3" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="4" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="5" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
  </type>

  <type name="thumb-3-finger" class="precision" shape="prismatic" opposition="pad"
        virtual-fingers="1 / 2 3 4" fingers="1 2 3 4" palm="false" holds="true"
        reference="pinch-midpoint" frame="pinch" meets="fingertips">
    <description>thumb opposing three fingertips</description>
    <finger n="1" wide="-10 20 0 0" preshape="0 25 5 5"   closed="0 0 0 0"/>
    <finger n="2" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="3" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="4" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="5" wide="70 0 85 57" preshape="70 0 85 57" closed="70 0 85 57"/>
  </type>

  <type name="thumb-2-finger" class="precision" shape="prismatic" opposition="pad"
        virtual-fingers="1 / 2 3" fingers="1 2 3" palm="false" holds="true"
        reference="pinch-midpoint" frame="pinch" meets="fingertips">
    <description>thumb opposing the index and middle fingertips</description>
    <finger n="1" wide="-10 20 0 0" preshape="0 25 5 5"   closed="0 0 0 0"/>
    <finger n="2" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="3" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="4" wide="65 0 85 57" preshape="65 0 85 57" closed="65 0 85 57"/>
    <finger n="5" wide="70 0 85 57" preshape="70 0 85 57" closed="70 0 85 57"/>
  </type>

  <type name="thumb-index-pinch" aliases="pinch" class="precision" shape="prismatic" opposition="pad"
        virtual-fingers="1 / 2" fingers="1 2" palm="false" holds="true"
        reference="pinch-midpoint" frame="pinch" meets="index-tip">
    <description>thumb-index pinch: the pads of thumb and index meet across the part</description>
    <finger n="1" wide="-10 20 0 0" preshape="0 25 5 5"   closed="0 0 0 0"/>
    <finger n="2" wide="0 0 5 3"    preshape="25 0 30 20" closed="50 0 60 40"/>
    <finger n="3" wide="60 0 80 53" preshape="60 0 80 53" closed="60 0 80 53"/>
    <finger n="4" wide="65 0 85 57" preshape="65 0 85 57" closed="65 0 85 57"/>
    <finger n="5" wide="70 0 85 57" preshape="70 0 85 57" closed="70 0 85 57"/>
  </type>

  <!-- Non-prehensile and flat -->
  <type name="hook" class="non-prehensile" shape="prismatic" opposition="palm"
        virtual-fingers="2 3 4 5" fingers="2 3 4 5" palm="false" holds="true"
        reference="index-mcp" frame="palm" palm-clearance="20mm">
    <description>fingers hooked round a bar or a handle, no thumb (a bag, a drawer handle)</description>
    <finger n="1" wide="0 0 0 0"     preshape="0 0 0 0"    closed="0 0 0 0"/>
    <finger n="2" wide="-10 0 0 0"   preshape="0 0 20 13"  closed="30 0 100 67"/>
    <finger n="3" wide="-10 0 0 0"   preshape="0 0 20 13"  closed="30 0 100 67"/>
    <finger n="4" wide="-10 0 0 0"   preshape="0 0 20 13"  closed="30 0 100 67"/>
    <finger n="5" wide="-10 0 0 0"   preshape="0 0 20 13"  closed="30 0 100 67"/>
  </type>

  <type name="platform-push" class="non-prehensile" shape="flat" opposition="palm"
        virtual-fingers="palm" fingers="" palm="true" holds="false"
        reference="palm-centre" frame="palm" palm-clearance="0mm">
    <description>the flat hand pushes on a face (a door, a heavy box)</description>
    <finger n="1" wide="0 0 0 0" preshape="0 0 0 0" closed="0 0 0 0"/>
    <finger n="2" wide="0 3 0 0" preshape="0 3 0 0" closed="0 0 0 0"/>
    <finger n="3" wide="0 0 0 0" preshape="0 0 0 0" closed="0 0 0 0"/>
    <finger n="4" wide="0 3 0 0" preshape="0 3 0 0" closed="0 0 0 0"/>
    <finger n="5" wide="0 5 0 0" preshape="0 5 0 0" closed="0 0 0 0"/>
  </type>

  <type name="button-press" class="non-prehensile" shape="none" opposition="pad"
        virtual-fingers="2" fingers="2" palm="false" holds="false"
        reference="fingertip" frame="pinch" meets="none">
    <description>the index fingertip presses a button, the other fingers curled</description>
    <finger n="1" wide="20 20 30 30" preshape="20 20 30 30" closed="20 20 30 30"/>
    <finger n="2" wide="0 0 5 3"     preshape="5 0 10 7"    closed="20 0 30 20"/>
    <finger n="3" wide="70 0 90 60"  preshape="70 0 90 60"  closed="70 0 90 60"/>
    <finger n="4" wide="70 0 90 60"  preshape="70 0 90 60"  closed="70 0 90 60"/>
    <finger n="5" wide="70 0 90 60"  preshape="70 0 90 60"  closed="70 0 90 60"/>
  </type>
</taxonomy>
