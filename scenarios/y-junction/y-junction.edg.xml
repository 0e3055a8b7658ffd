<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<edges>
    <edge id="NE2J" from="NE" to="J" type="NE_in"/>
    <edge id="J2NE" from="J" to="NE" type="NE_out"/>
    <edge id="SW2J" from="SW" to="J" type="SW_in"/>
    <edge id="J2SW" from="J" to="SW" type="SW_out"/>
    <edge id="W2J" from="W" to="J" type="W_in"/>
    <edge id="J2W" from="J" to="W" type="W_out"/>
</edges>
