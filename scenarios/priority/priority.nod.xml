<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<nodes>
    <node id="J" x="0.00" y="0.00" type="priority"/>
    <node id="E" x="150.00" y="0.00" type="dead_end"/>
    <node id="N" x="0.00" y="150.00" type="dead_end"/>
    <node id="W" x="-150.00" y="0.00" type="dead_end"/>
    <node id="S" x="-0.00" y="-150.00" type="dead_end"/>
</nodes>
