<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<nodes>
    <node id="J" x="5240.00" y="-3170.00" type="traffic_light" tl="J"/>
    <node id="E" x="5389.43" y="-3156.93" type="dead_end"/>
    <node id="N" x="5226.93" y="-3020.57" type="dead_end"/>
    <node id="W" x="5090.57" y="-3183.07" type="dead_end"/>
    <node id="S" x="5253.07" y="-3319.43" type="dead_end"/>
</nodes>
