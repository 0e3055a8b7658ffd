<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<connections>
    <connection from="A2J" to="J2B" fromLane="1" toLane="1"/>
    <connection from="A2J" to="J2C" fromLane="1" toLane="1"/>
    <connection from="A2J" to="J2D" fromLane="2" toLane="2"/>
    <connection from="A2J" to="J2F" fromLane="2" toLane="2"/>
    <connection from="B2J" to="J2C" fromLane="1" toLane="1"/>
    <connection from="B2J" to="J2D" fromLane="1" toLane="1"/>
    <connection from="B2J" to="J2A" fromLane="2" toLane="2"/>
    <connection from="B2J" to="J2F" fromLane="2" toLane="2"/>
    <connection from="C2J" to="J2D" fromLane="1" toLane="1"/>
    <connection from="C2J" to="J2F" fromLane="1" toLane="1"/>
    <connection from="C2J" to="J2A" fromLane="2" toLane="2"/>
    <connection from="C2J" to="J2B" fromLane="2" toLane="2"/>
    <connection from="D2J" to="J2A" fromLane="1" toLane="1"/>
    <connection from="D2J" to="J2F" fromLane="1" toLane="1"/>
    <connection from="D2J" to="J2B" fromLane="2" toLane="2"/>
    <connection from="D2J" to="J2C" fromLane="2" toLane="2"/>
    <connection from="F2J" to="J2A" fromLane="1" toLane="1"/>
    <connection from="F2J" to="J2B" fromLane="1" toLane="1"/>
    <connection from="F2J" to="J2C" fromLane="2" toLane="2"/>
    <connection from="F2J" to="J2D" fromLane="2" toLane="2"/>
    <crossing node="J" edges="A2J J2A" width="4.0"/>
    <crossing node="J" edges="B2J J2B" width="4.0"/>
    <crossing node="J" edges="C2J J2C" width="4.0"/>
    <crossing node="J" edges="D2J J2D" width="4.0"/>
    <crossing node="J" edges="F2J J2F" width="4.0"/>
</connections>
