<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane use per approach (paper Fig. 2). Lane 0 is the sidewalk; the vehicle lanes are
       lane 3 = L2 {forward, left}   lane 2 = L1 {forward}   lane 1 = L3 {forward, right}.
     A right turn lands in lane 1 of the cross street, which also takes that street's straight
     traffic: the right-turn merge. Left turns share the straight phase (permissive). One
     crosswalk over each arm. -->
<connections>
    <connection from="N2C" to="C2E" fromLane="3" toLane="3"/>
    <connection from="N2C" to="C2S" fromLane="3" toLane="3"/>
    <connection from="N2C" to="C2S" fromLane="2" toLane="2"/>
    <connection from="N2C" to="C2S" fromLane="1" toLane="1"/>
    <connection from="N2C" to="C2W" fromLane="1" toLane="1"/>
    <connection from="E2C" to="C2S" fromLane="3" toLane="3"/>
    <connection from="E2C" to="C2W" fromLane="3" toLane="3"/>
    <connection from="E2C" to="C2W" fromLane="2" toLane="2"/>
    <connection from="E2C" to="C2W" fromLane="1" toLane="1"/>
    <connection from="E2C" to="C2N" fromLane="1" toLane="1"/>
    <connection from="S2C" to="C2W" fromLane="3" toLane="3"/>
    <connection from="S2C" to="C2N" fromLane="3" toLane="3"/>
    <connection from="S2C" to="C2N" fromLane="2" toLane="2"/>
    <connection from="S2C" to="C2N" fromLane="1" toLane="1"/>
    <connection from="S2C" to="C2E" fromLane="1" toLane="1"/>
    <connection from="W2C" to="C2N" fromLane="3" toLane="3"/>
    <connection from="W2C" to="C2E" fromLane="3" toLane="3"/>
    <connection from="W2C" to="C2E" fromLane="2" toLane="2"/>
    <connection from="W2C" to="C2E" fromLane="1" toLane="1"/>
    <connection from="W2C" to="C2S" fromLane="1" toLane="1"/>
    <crossing node="C" edges="N2C C2N" width="4.0"/>
    <crossing node="C" edges="E2C C2E" width="4.0"/>
    <crossing node="C" edges="S2C C2S" width="4.0"/>
    <crossing node="C" edges="W2C C2W" width="4.0"/>
</connections>
