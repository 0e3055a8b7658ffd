<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:20.613357+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="priority.nod.xml"/>
        <edge-files value="priority.edg.xml"/>
        <connection-files value="priority.con.xml"/>
        <type-files value="priority.typ.xml"/>
    </input>

    <output>
        <output-file value="priority.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,150.00,150.00" origBoundary="-150.00,-150.00,150.00,150.00" projParameter="!"/>

    <type id="E_in" priority="3" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="3" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_in" priority="1" numLanes="1" speed="8.33" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_out" priority="1" numLanes="1" speed="8.33" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_in" priority="1" numLanes="1" speed="8.33" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_out" priority="1" numLanes="1" speed="8.33" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="3" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="3" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="150.00,6.40 150.00,8.40 150.00,-8.40 150.00,-6.40"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="-1.60,10.40 -1.95,7.95 -3.00,6.20 -4.75,5.15 -7.20,4.80"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="8.33" length="20.80" width="3.20" shape="-1.60,10.40 -1.60,-10.40"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="-1.60,10.40 -1.05,5.15 0.60,1.40 3.35,-0.85 7.20,-1.60"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="7.20,4.80 4.75,5.15 3.00,6.20 2.88,6.40"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="7.20,4.80 -7.20,4.80"/>
        <lane id=":J_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="7.20,1.60 3.56,0.89"/>
    </edge>
    <edge id=":J_14" function="internal">
        <lane id=":J_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="2.88,6.40 1.95,7.95 1.60,10.40"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="3.56,0.89 3.35,0.85 0.60,-1.40 -1.05,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="1.60,-10.40 1.95,-7.95 3.00,-6.20 4.75,-5.15 7.20,-4.80"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="8.33" length="20.80" width="3.20" shape="1.60,-10.40 1.60,10.40"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="1.60,-10.40 1.05,-5.15 -0.60,-1.40 -3.35,0.85 -7.20,1.60"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-7.20,-4.80 -4.75,-5.15 -3.00,-6.20 -2.88,-6.40"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-7.20,-4.80 7.20,-4.80"/>
        <lane id=":J_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="-7.20,-1.60 -3.56,-0.89"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-2.88,-6.40 -1.95,-7.95 -1.60,-10.40"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="-3.56,-0.89 -3.35,-0.85 -0.60,1.40 1.05,5.15 1.60,10.40"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,8.40 -3.20,8.40" outlineShape="3.20,10.40 -3.20,10.40 -3.31,9.18 -3.64,8.18 -4.20,7.40 -4.98,6.84 -5.31,6.73 -3.20,6.40 3.20,6.40 5.31,6.73 4.98,6.84 4.20,7.40 3.64,8.18 3.31,9.18"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-8.40 3.20,-8.40" outlineShape="-3.20,-10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.31,-6.73 3.20,-6.40 -3.20,-6.40 -5.31,-6.73 -4.98,-6.84 -4.20,-7.40 -3.64,-8.18 -3.31,-9.18"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="-7.20,6.40 -7.20,8.40 -5.20,10.40 -3.20,10.40 -3.31,9.18 -3.64,8.18 -4.20,7.40 -4.98,6.84 -5.98,6.51"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="3.20,10.40 5.20,10.40 7.20,8.40 7.20,6.40 5.98,6.51 4.98,6.84 4.20,7.40 3.64,8.18 3.31,9.18"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="7.20,-6.40 7.20,-8.40 5.20,-10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.98,-6.51"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="-3.20,-10.40 -5.20,-10.40 -7.20,-8.40 -7.20,-6.40 -5.98,-6.51 -4.98,-6.84 -4.20,-7.40 -3.64,-8.18 -3.31,-9.18"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-3.20,150.00 -5.20,150.00 5.20,150.00 3.20,150.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3.20,-150.00 5.20,-150.00 -5.20,-150.00 -3.20,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-150.00,-6.40 -150.00,-8.40 -150.00,8.40 -150.00,6.40"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="3" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="13.89" length="142.80" width="2.00" shape="150.00,7.40 7.20,7.40"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="150.00,4.80 7.20,4.80"/>
        <lane id="E2J_2" index="2" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="150.00,1.60 7.20,1.60"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="3" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="13.89" length="142.80" width="2.00" shape="7.20,-7.40 150.00,-7.40"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="7.20,-4.80 150.00,-4.80"/>
        <lane id="J2E_2" index="2" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="7.20,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="1" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="8.33" length="139.60" width="2.00" shape="4.20,10.40 4.20,150.00"/>
        <lane id="J2N_1" index="1" disallow="pedestrian" speed="8.33" length="139.60" width="3.20" shape="1.60,10.40 1.60,150.00"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="1" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="8.33" length="139.60" width="2.00" shape="-4.20,-10.40 -4.20,-150.00"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="8.33" length="139.60" width="3.20" shape="-1.60,-10.40 -1.60,-150.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="3" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="13.89" length="142.80" width="2.00" shape="-7.20,7.40 -150.00,7.40"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="-7.20,4.80 -150.00,4.80"/>
        <lane id="J2W_2" index="2" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="-7.20,1.60 -150.00,1.60"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="1" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="8.33" length="139.60" width="2.00" shape="-4.20,150.00 -4.20,10.40"/>
        <lane id="N2J_1" index="1" disallow="pedestrian" speed="8.33" length="139.60" width="3.20" shape="-1.60,150.00 -1.60,10.40"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="1" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="8.33" length="139.60" width="2.00" shape="4.20,-150.00 4.20,-10.40"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="8.33" length="139.60" width="3.20" shape="1.60,-150.00 1.60,-10.40"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="3" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="13.89" length="142.80" width="2.00" shape="-150.00,-7.40 -7.20,-7.40"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="-150.00,-4.80 -7.20,-4.80"/>
        <lane id="W2J_2" index="2" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="-150.00,-1.60 -7.20,-1.60"/>
    </edge>

    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="J2E_0 J2E_1 J2E_2" intLanes="" shape="150.00,0.00 150.00,-8.40 150.00,0.00"/>
    <junction id="J" type="priority" x="0.00" y="0.00" incLanes="N2J_0 N2J_1 E2J_0 E2J_1 E2J_2 S2J_0 S2J_1 W2J_0 W2J_1 W2J_2 :J_w1_0 :J_w3_0" intLanes=":J_0_0 :J_1_0 :J_2_0 :J_14_0 :J_4_0 :J_4_1 :J_15_0 :J_7_0 :J_8_0 :J_9_0 :J_16_0 :J_11_0 :J_11_1 :J_17_0 :J_c0_0 :J_c1_0" shape="-5.20,10.40 5.20,10.40 5.42,9.29 5.70,8.90 6.09,8.62 6.59,8.46 7.20,8.40 7.20,-8.40 6.09,-8.62 5.70,-8.90 5.42,-9.29 5.26,-9.79 5.20,-10.40 -5.20,-10.40 -5.42,-9.29 -5.70,-8.90 -6.09,-8.62 -6.59,-8.46 -7.20,-8.40 -7.20,8.40 -6.09,8.62 -5.70,8.90 -5.42,9.29 -5.26,9.79">
        <request index="0"  response="0000000000110000" foes="0100000000110000" cont="0"/>
        <request index="1"  response="0011110001110000" foes="1111111001110000" cont="0"/>
        <request index="2"  response="0011100101110000" foes="0111100101110000" cont="0"/>
        <request index="3"  response="0100000000000000" foes="0110000100000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0010001100000111" cont="0"/>
        <request index="5"  response="0000000000000000" foes="0010001100000111" cont="0"/>
        <request index="6"  response="1001110000000000" foes="1001111100000110" cont="1"/>
        <request index="7"  response="0001100000000000" foes="1001100000000000" cont="0"/>
        <request index="8"  response="0011100001111000" foes="1111100001111100" cont="0"/>
        <request index="9"  response="0011100001110010" foes="1011100001110010" cont="0"/>
        <request index="10" response="1000000000000000" foes="1000000001000010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000001111000110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000001111000110" cont="0"/>
        <request index="13" response="0100000000111000" foes="0100001100111110" cont="1"/>
        <request index="14" response="0000000100000111" foes="0010000100001111" cont="0"/>
        <request index="15" response="0000001110000010" foes="0000011111000010" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="J2N_0 J2N_1" intLanes="" shape="0.00,150.00 5.20,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="J2S_0 J2S_1" intLanes="" shape="0.00,-150.00 -5.20,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J2W_0 J2W_1 J2W_2" intLanes="" shape="-150.00,0.00 -150.00,8.40 -150.00,0.00"/>

    <junction id=":J_14_0" type="internal" x="2.88" y="6.40" incLanes=":J_3_0" intLanes=":J_8_0 :J_13_0 :J_c0_0"/>
    <junction id=":J_15_0" type="internal" x="3.56" y="0.89" incLanes=":J_6_0 W2J_1 W2J_2" intLanes=":J_1_0 :J_2_0 :J_8_0 :J_9_0 :J_10_0 :J_11_0 :J_11_1 :J_c1_0"/>
    <junction id=":J_16_0" type="internal" x="-2.88" y="-6.40" incLanes=":J_10_0" intLanes=":J_1_0 :J_6_0 :J_c1_0"/>
    <junction id=":J_17_0" type="internal" x="-3.56" y="-0.89" incLanes=":J_13_0 E2J_1 E2J_2" intLanes=":J_1_0 :J_2_0 :J_3_0 :J_4_0 :J_4_1 :J_8_0 :J_9_0 :J_c0_0"/>

    <connection from="E2J" to="J2N" fromLane="1" toLane="1" via=":J_3_0" dir="r" state="m"/>
    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_4_0" dir="s" state="M"/>
    <connection from="E2J" to="J2W" fromLane="2" toLane="2" via=":J_4_1" dir="s" state="M"/>
    <connection from="E2J" to="J2S" fromLane="2" toLane="1" via=":J_6_0" dir="l" state="m"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" dir="r" state="m"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_1_0" dir="s" state="m"/>
    <connection from="N2J" to="J2E" fromLane="1" toLane="2" via=":J_2_0" dir="l" state="m"/>
    <connection from="S2J" to="J2E" fromLane="1" toLane="1" via=":J_7_0" dir="r" state="m"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_8_0" dir="s" state="m"/>
    <connection from="S2J" to="J2W" fromLane="1" toLane="2" via=":J_9_0" dir="l" state="m"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_10_0" dir="r" state="m"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_11_0" dir="s" state="M"/>
    <connection from="W2J" to="J2E" fromLane="2" toLane="2" via=":J_11_1" dir="s" state="M"/>
    <connection from="W2J" to="J2N" fromLane="2" toLane="1" via=":J_13_0" dir="l" state="m"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_2" to="J2E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_3" to="J2N" fromLane="0" toLane="1" via=":J_14_0" dir="r" state="m"/>
    <connection from=":J_14" to="J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_4" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_4" to="J2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_6" to="J2S" fromLane="0" toLane="1" via=":J_15_0" dir="l" state="m"/>
    <connection from=":J_15" to="J2S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_7" to="J2E" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_8" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_9" to="J2W" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_10" to="J2S" fromLane="0" toLane="1" via=":J_16_0" dir="r" state="m"/>
    <connection from=":J_16" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_11" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_11" to="J2E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_13" to="J2N" fromLane="0" toLane="1" via=":J_17_0" dir="l" state="m"/>
    <connection from=":J_17" to="J2N" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J_w1" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J_w3" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
