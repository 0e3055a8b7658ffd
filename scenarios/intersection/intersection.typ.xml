<?xml version="1.0" encoding="UTF-8"?>
<!-- One road type for every arm: three 3.2 m vehicle lanes and a 2 m sidewalk (lane 0),
     urban speed limit 50 km/h. -->
<types>
    <type id="urban3" numLanes="3" speed="13.89" width="3.2" sidewalkWidth="2.0" priority="2"/>
</types>
