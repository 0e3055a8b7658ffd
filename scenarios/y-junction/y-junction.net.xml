<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:18.411102+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="y-junction.nod.xml"/>
        <edge-files value="y-junction.edg.xml"/>
        <connection-files value="y-junction.con.xml"/>
        <type-files value="y-junction.typ.xml"/>
    </input>

    <output>
        <output-file value="y-junction.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <walkingareas value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-129.90,-75.00,129.90,75.00" origBoundary="-129.90,-75.00,129.90,75.00" projParameter="!"/>

    <type id="NE_in" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="NE_out" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="SW_in" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="SW_out" priority="3" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="1" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="1" numLanes="1" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="9.79" length="13.07" width="3.20" shape="3.53,3.89 1.44,3.31 -1.30,3.62 -4.69,4.81 -8.73,6.89"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" width="3.20" shape="3.53,3.89 -10.33,-4.12"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="13.89" length="16.01" width="3.20" shape="-8.73,-6.89 5.13,1.12"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="7.80" length="5.36" width="3.20" shape="-8.73,-6.89 -4.48,-3.62"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="7.80" length="13.44" width="3.20" shape="-4.48,-3.62 -4.26,-3.44 -2.77,0.00 -4.26,3.44 -8.73,6.89"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" width="3.20" shape="-10.33,4.12 -7.66,2.06 -6.77,-0.00 -7.66,-2.06 -10.33,-4.12"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="10.92" length="16.39" width="3.20" shape="-10.33,4.12 -5.49,1.69 -1.30,0.38 2.24,0.19 5.13,1.12"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.12" width="2.00" shape="-7.93,8.27 -6.93,10.01 1.73,7.00 2.73,5.27 1.68,4.92 0.33,4.90 -1.30,5.23 -3.22,5.91 -5.43,6.92"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.01" width="2.00" shape="5.93,-0.27 6.93,-2.00 -6.93,-10.01 -7.93,-8.27"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="2.00" shape="-11.13,-2.73 -12.13,-1.00 -12.13,1.00 -11.13,2.73 -9.82,1.82 -9.03,0.91 -8.77,0.00 -9.03,-0.91 -9.82,-1.82"/>
    </edge>
    <edge id=":NE_w0" function="walkingarea">
        <lane id=":NE_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="128.30,77.77 127.30,79.50 132.50,70.50 131.50,72.23"/>
    </edge>
    <edge id=":SW_w0" function="walkingarea">
        <lane id=":SW_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-128.30,-77.77 -127.30,-79.50 -132.50,-70.50 -131.50,-72.23"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-131.50,72.23 -132.50,70.50 -127.30,79.50 -128.30,77.77"/>
    </edge>

    <edge id="J2NE" from="J" to="NE" priority="3" type="NE_out">
        <lane id="J2NE_0" index="0" allow="pedestrian" speed="13.89" length="144.99" width="2.00" shape="6.43,-1.14 132.00,71.36"/>
        <lane id="J2NE_1" index="1" disallow="pedestrian" speed="13.89" length="144.99" width="3.20" shape="5.13,1.12 130.70,73.61"/>
    </edge>
    <edge id="J2SW" from="J" to="SW" priority="3" type="SW_out">
        <lane id="J2SW_0" index="0" allow="pedestrian" speed="13.89" length="138.99" width="2.00" shape="-11.63,-1.87 -132.00,-71.36"/>
        <lane id="J2SW_1" index="1" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="-10.33,-4.12 -130.70,-73.61"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="1" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="13.89" length="138.99" width="2.00" shape="-7.43,9.14 -127.80,78.64"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="-8.73,6.89 -129.10,76.39"/>
    </edge>
    <edge id="NE2J" from="NE" to="J" priority="3" type="NE_in">
        <lane id="NE2J_0" index="0" allow="pedestrian" speed="13.89" length="144.99" width="2.00" shape="127.80,78.64 2.23,6.14"/>
        <lane id="NE2J_1" index="1" disallow="pedestrian" speed="13.89" length="144.99" width="3.20" shape="129.10,76.39 3.53,3.89"/>
    </edge>
    <edge id="SW2J" from="SW" to="J" priority="3" type="SW_in">
        <lane id="SW2J_0" index="0" allow="pedestrian" speed="13.89" length="138.99" width="2.00" shape="-127.80,-78.64 -7.43,-9.14"/>
        <lane id="SW2J_1" index="1" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="-129.10,-76.39 -8.73,-6.89"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="1" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="13.89" length="138.99" width="2.00" shape="-132.00,71.36 -11.63,1.87"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="-130.70,73.61 -10.33,4.12"/>
    </edge>

    <junction id="J" type="priority" x="0.00" y="0.00" incLanes="NE2J_0 NE2J_1 SW2J_0 SW2J_1 W2J_0 W2J_1" intLanes=":J_0_0 :J_1_0 :J_2_0 :J_6_0 :J_4_0 :J_5_0" shape="1.73,7.00 6.93,-2.00 -6.93,-10.01 -12.13,-1.00 -11.36,-0.33 -11.27,-0.00 -11.36,0.33 -11.65,0.67 -12.13,1.00 -6.93,10.01 -4.77,8.81 -2.89,7.89 -1.30,7.26 -0.00,6.89 1.01,6.81">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="NE" type="dead_end" x="129.90" y="75.00" incLanes="J2NE_0 J2NE_1" intLanes="" shape="129.90,75.00 132.50,70.50 129.90,75.00"/>
    <junction id="SW" type="dead_end" x="-129.90" y="-75.00" incLanes="J2SW_0 J2SW_1" intLanes="" shape="-129.90,-75.00 -132.50,-70.50 -129.90,-75.00"/>
    <junction id="W" type="dead_end" x="-129.90" y="75.00" incLanes="J2W_0 J2W_1" intLanes="" shape="-129.90,75.00 -127.30,79.50 -129.90,75.00"/>

    <junction id=":J_6_0" type="internal" x="-4.48" y="-3.62" incLanes=":J_3_0 NE2J_1" intLanes=":J_0_0 :J_1_0 :J_5_0"/>

    <connection from="NE2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" dir="r" state="M"/>
    <connection from="NE2J" to="J2SW" fromLane="1" toLane="1" via=":J_1_0" dir="s" state="M"/>
    <connection from="SW2J" to="J2NE" fromLane="1" toLane="1" via=":J_2_0" dir="s" state="M"/>
    <connection from="SW2J" to="J2W" fromLane="1" toLane="1" via=":J_3_0" dir="l" state="m"/>
    <connection from="W2J" to="J2SW" fromLane="1" toLane="1" via=":J_4_0" dir="r" state="m"/>
    <connection from="W2J" to="J2NE" fromLane="1" toLane="1" via=":J_5_0" dir="l" state="m"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_1" to="J2SW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_2" to="J2NE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_3" to="J2W" fromLane="0" toLane="1" via=":J_6_0" dir="l" state="m"/>
    <connection from=":J_6" to="J2W" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J_4" to="J2SW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_5" to="J2NE" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="NE2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to="J2NE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="SW2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to="J2SW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":NE_w0" to="NE2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2NE" to=":NE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":SW_w0" to="SW2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2SW" to=":SW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
