<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py; see scenario.toml. -->
<types>
    <type id="E_in" numLanes="2" speed="16.67" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="E_out" numLanes="2" speed="16.67" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="NW_in" numLanes="2" speed="16.67" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="NW_out" numLanes="2" speed="16.67" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="SW_in" numLanes="3" speed="16.67" width="3.2" sidewalkWidth="2.0" priority="2"/>
    <type id="SW_out" numLanes="2" speed="16.67" width="3.2" sidewalkWidth="2.0" priority="2"/>
</types>
