<?xml version="1.0" encoding="UTF-8"?>
<!-- Incoming edges are named <arm>2C, outgoing ones C2<arm>. With the sidewalk as lane 0, the
     vehicle lanes are 1 (rightmost), 2 and 3 (leftmost). -->
<edges>
    <edge id="N2C" from="N" to="C" type="urban3"/>
    <edge id="C2N" from="C" to="N" type="urban3"/>
    <edge id="S2C" from="S" to="C" type="urban3"/>
    <edge id="C2S" from="C" to="S" type="urban3"/>
    <edge id="E2C" from="E" to="C" type="urban3"/>
    <edge id="C2E" from="C" to="E" type="urban3"/>
    <edge id="W2C" from="W" to="C" type="urban3"/>
    <edge id="C2W" from="C" to="W" type="urban3"/>
</edges>
