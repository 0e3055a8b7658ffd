<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<types>
    <type id="E_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="E_out" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="N_in" numLanes="1" speed="8.33" width="3.2" sidewalkWidth="2.0" priority="1"/>
    <type id="N_out" numLanes="1" speed="8.33" width="3.2" sidewalkWidth="2.0" priority="1"/>
    <type id="W_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="W_out" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="S_in" numLanes="1" speed="8.33" width="3.2" sidewalkWidth="2.0" priority="1"/>
    <type id="S_out" numLanes="1" speed="8.33" width="3.2" sidewalkWidth="2.0" priority="1"/>
</types>
