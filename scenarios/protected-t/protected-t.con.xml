<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<connections>
    <connection from="E2J" to="J2N" fromLane="1" toLane="1"/>
    <connection from="E2J" to="J2W" fromLane="2" toLane="1"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1"/>
    <connection from="W2J" to="J2N" fromLane="2" toLane="1"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1"/>
    <connection from="N2J" to="J2E" fromLane="2" toLane="1"/>
    <crossing node="J" edges="E2J J2E" width="4.0"/>
    <crossing node="J" edges="W2J J2W" width="4.0"/>
    <crossing node="J" edges="N2J J2N" width="4.0"/>
</connections>
