<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<types>
    <type id="NE_in" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="NE_out" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="SW_in" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="SW_out" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="3"/>
    <type id="W_in" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="1"/>
    <type id="W_out" numLanes="1" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="1"/>
</types>
