<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<edges>
    <edge id="E2J" from="E" to="J" type="E_in"/>
    <edge id="J2E" from="J" to="E" type="E_out"/>
    <edge id="NW2J" from="NW" to="J" type="NW_in"/>
    <edge id="J2NW" from="J" to="NW" type="NW_out"/>
    <edge id="SW2J" from="SW" to="J" type="SW_in"/>
    <edge id="J2SW" from="J" to="SW" type="SW_out"/>
</edges>
