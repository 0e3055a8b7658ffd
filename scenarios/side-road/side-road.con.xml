<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<connections>
    <connection from="K2J" to="J2N" fromLane="1" toLane="1"/>
    <connection from="K2J" to="J2W" fromLane="1" toLane="1"/>
    <connection from="K2J" to="J2W" fromLane="2" toLane="2"/>
    <connection from="K2J" to="J2S" fromLane="2" toLane="2"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1"/>
    <connection from="N2J" to="J2S" fromLane="2" toLane="2"/>
    <connection from="N2J" to="J2K" fromLane="2" toLane="2"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1"/>
    <connection from="W2J" to="J2K" fromLane="1" toLane="1"/>
    <connection from="W2J" to="J2K" fromLane="2" toLane="2"/>
    <connection from="W2J" to="J2N" fromLane="2" toLane="2"/>
    <connection from="S2J" to="J2K" fromLane="1" toLane="1"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1"/>
    <connection from="S2J" to="J2N" fromLane="2" toLane="2"/>
    <connection from="S2J" to="J2W" fromLane="2" toLane="2"/>
    <crossing node="J" edges="K2J J2K" width="4.0"/>
    <crossing node="J" edges="N2J J2N" width="4.0"/>
    <crossing node="J" edges="W2J J2W" width="4.0"/>
    <crossing node="J" edges="S2J J2S" width="4.0"/>
</connections>
