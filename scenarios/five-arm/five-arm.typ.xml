<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<types>
    <type id="A_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="A_out" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="B_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="B_out" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="C_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="C_out" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="D_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="D_out" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="F_in" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="F_out" numLanes="2" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
</types>
