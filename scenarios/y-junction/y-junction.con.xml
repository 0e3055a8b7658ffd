<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<connections>
    <connection from="NE2J" to="J2W" fromLane="1" toLane="1"/>
    <connection from="NE2J" to="J2SW" fromLane="1" toLane="1"/>
    <connection from="SW2J" to="J2NE" fromLane="1" toLane="1"/>
    <connection from="SW2J" to="J2W" fromLane="1" toLane="1"/>
    <connection from="W2J" to="J2SW" fromLane="1" toLane="1"/>
    <connection from="W2J" to="J2NE" fromLane="1" toLane="1"/>
</connections>
