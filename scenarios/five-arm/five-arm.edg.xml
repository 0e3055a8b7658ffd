<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<edges>
    <edge id="A2J" from="A" to="J" type="A_in"/>
    <edge id="J2A" from="J" to="A" type="A_out"/>
    <edge id="B2J" from="B" to="J" type="B_in"/>
    <edge id="J2B" from="J" to="B" type="B_out"/>
    <edge id="C2J" from="C" to="J" type="C_in"/>
    <edge id="J2C" from="J" to="C" type="C_out"/>
    <edge id="D2J" from="D" to="J" type="D_in"/>
    <edge id="J2D" from="J" to="D" type="D_out"/>
    <edge id="F2J" from="F" to="J" type="F_in"/>
    <edge id="J2F" from="J" to="F" type="F_out"/>
</edges>
