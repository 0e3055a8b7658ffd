<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<edges>
    <edge id="E2J" from="E" to="J" type="E_in"/>
    <edge id="J2E" from="J" to="E" type="E_out"/>
    <edge id="N2J" from="N" to="J" type="N_in"/>
    <edge id="J2N" from="J" to="N" type="N_out"/>
    <edge id="W2J" from="W" to="J" type="W_in"/>
    <edge id="J2W" from="J" to="W" type="W_out"/>
    <edge id="S2J" from="S" to="J" type="S_in"/>
    <edge id="J2S" from="J" to="S" type="S_out"/>
</edges>
