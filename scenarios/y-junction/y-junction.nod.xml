<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<nodes>
    <node id="J" x="0.00" y="0.00" type="priority"/>
    <node id="NE" x="129.90" y="75.00" type="dead_end"/>
    <node id="SW" x="-129.90" y="-75.00" type="dead_end"/>
    <node id="W" x="-129.90" y="75.00" type="dead_end"/>
</nodes>
