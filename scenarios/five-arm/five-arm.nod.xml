<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<nodes>
    <node id="J" x="0.00" y="0.00" type="traffic_light" tl="J"/>
    <node id="A" x="147.72" y="26.05" type="dead_end"/>
    <node id="B" x="20.88" y="148.54" type="dead_end"/>
    <node id="C" x="-134.82" y="65.76" type="dead_end"/>
    <node id="D" x="-104.20" y="-107.90" type="dead_end"/>
    <node id="F" x="70.42" y="-132.44" type="dead_end"/>
</nodes>
