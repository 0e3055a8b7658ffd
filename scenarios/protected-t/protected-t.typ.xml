<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<types>
    <type id="E_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="E_out" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="W_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="W_out" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="N_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="N_out" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
</types>
