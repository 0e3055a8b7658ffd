<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<connections>
    <connection from="E2J" to="J2NW" fromLane="1" toLane="1"/>
    <connection from="E2J" to="J2SW" fromLane="2" toLane="2"/>
    <connection from="NW2J" to="J2SW" fromLane="1" toLane="1"/>
    <connection from="NW2J" to="J2E" fromLane="2" toLane="2"/>
    <connection from="SW2J" to="J2E" fromLane="1" toLane="1"/>
    <connection from="SW2J" to="J2NW" fromLane="2" toLane="2"/>
    <connection from="SW2J" to="J2NW" fromLane="3" toLane="2"/>
    <crossing node="J" edges="E2J J2E" width="4.0"/>
    <crossing node="J" edges="NW2J J2NW" width="4.0"/>
</connections>
