<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand at the OpenStreetMap example: Poisson arrivals (exponential headways, mean 1/rate s)
     over the junction's movements, and three kinds of vehicle that take none of them — the side
     street's traffic, which never reaches the junction, a U-turn at it, a trip that ends on its
     western approach — and pedestrians crossing both roads. Edge ids are netconvert's from the
     OSM ways: 10#0 and 10#1 are way 10 split at the side street's node, "-" its other direction. -->
<routes>
    <vType id="car" length="4.5" width="1.8" maxSpeed="16.7" accel="2.6" decel="4.5" sigma="0.5"/>
    <vType id="van" length="6.0" width="2.1" maxSpeed="15.0" accel="2.0" decel="4.0" sigma="0.5"/>
    <vType id="ped" vClass="pedestrian" length="0.3" width="0.5"/>
    <flow id="we" type="car" from="10#0" to="11" begin="0" end="100000" period="exp(0.08)" departLane="best"/>
    <flow id="ew" type="car" from="-11" to="-10#0" begin="0" end="100000" period="exp(0.08)" departLane="best"/>
    <flow id="ns" type="car" from="12" to="13" begin="0" end="100000" period="exp(0.05)" departLane="best"/>
    <flow id="sn" type="van" from="-13" to="-12" begin="0" end="100000" period="exp(0.05)" departLane="best"/>
    <flow id="wn" type="car" from="10#0" to="-12" begin="0" end="100000" period="exp(0.03)" departLane="best"/>
    <flow id="sw" type="car" from="-13" to="-10#0" begin="0" end="100000" period="exp(0.03)" departLane="best"/>
    <flow id="ws" type="van" from="10#0" to="13" begin="0" end="100000" period="exp(0.03)" departLane="best"/>
    <flow id="se" type="car" from="-13" to="11" begin="0" end="100000" period="exp(0.03)" departLane="best"/>
    <flow id="side" type="car" from="-14" to="-10#0" begin="0" end="100000" period="exp(0.03)"/>
    <flow id="uturn" type="car" from="12" to="-12" begin="0" end="100000" period="exp(0.02)" departLane="best"/>
    <flow id="short" type="car" from="10#0" to="10#1" begin="0" end="100000" period="exp(0.03)" departLane="best"/>
    <personFlow id="pw" type="ped" begin="0" end="100000" period="exp(0.02)"><walk from="10#0" to="11"/></personFlow>
    <personFlow id="pn" type="ped" begin="0" end="100000" period="exp(0.02)"><walk from="12" to="13"/></personFlow>
</routes>
