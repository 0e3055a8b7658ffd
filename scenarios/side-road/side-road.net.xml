<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:20.503121+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="side-road.nod.xml"/>
        <edge-files value="side-road.edg.xml"/>
        <connection-files value="side-road.con.xml"/>
        <tllogic-files value="side-road.tll.xml"/>
        <type-files value="side-road.typ.xml"/>
    </input>

    <output>
        <output-file value="side-road.net.xml"/>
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

    <type id="E_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="side" priority="1" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>

    <edge id=":D_w0" function="walkingarea">
        <lane id=":D_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="2.00" shape="29.00,150.00 27.00,150.00 37.00,150.00 35.00,150.00"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="150.00,6.40 150.00,8.40 150.00,-8.40 150.00,-6.40"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-4.80,10.40 -5.15,7.95 -6.20,6.20 -6.40,6.08"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="-4.80,10.40 -4.80,-10.40"/>
        <lane id=":J_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="-1.60,10.40 -1.60,-10.40"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="-1.60,10.40 -0.89,5.44"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-6.40,6.08 -7.95,5.15 -10.40,4.80"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="-0.89,5.44 -0.85,5.15 1.40,1.40 5.15,-0.85 10.40,-1.60"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="10.40,4.80 7.95,5.15 6.20,6.20 6.08,6.40"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="10.40,4.80 -10.40,4.80"/>
        <lane id=":J_5_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="10.40,1.60 -10.40,1.60"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="10.40,1.60 5.44,0.89"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="6.08,6.40 5.15,7.95 4.80,10.40"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="5.44,0.89 5.15,0.85 1.40,-1.40 -0.85,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="4.80,-10.40 5.15,-7.95 6.20,-6.20 6.40,-6.08"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="4.80,-10.40 4.80,10.40"/>
        <lane id=":J_9_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="1.60,-10.40 1.60,10.40"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="1.60,-10.40 0.89,-5.44"/>
    </edge>
    <edge id=":J_20" function="internal">
        <lane id=":J_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="6.40,-6.08 7.95,-5.15 10.40,-4.80"/>
    </edge>
    <edge id=":J_21" function="internal">
        <lane id=":J_21_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="0.89,-5.44 0.85,-5.15 -1.40,-1.40 -5.15,0.85 -10.40,1.60"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-10.40,-4.80 -7.95,-5.15 -6.20,-6.20 -6.08,-6.40"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="-10.40,-4.80 10.40,-4.80"/>
        <lane id=":J_13_1" index="1" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="-10.40,-1.60 10.40,-1.60"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="9.26" length="5.01" width="3.20" shape="-10.40,-1.60 -5.44,-0.89"/>
    </edge>
    <edge id=":J_22" function="internal">
        <lane id=":J_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-6.08,-6.40 -5.15,-7.95 -4.80,-10.40"/>
    </edge>
    <edge id=":J_23" function="internal">
        <lane id=":J_23_0" index="0" disallow="pedestrian" speed="9.26" length="14.34" width="3.20" shape="-5.44,-0.89 -5.15,-0.85 -1.40,1.40 0.85,5.15 1.60,10.40"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.40,8.40 -6.40,8.40" outlineShape="6.50,10.40 -6.50,10.40 -6.51,9.18 -6.84,8.18 -7.40,7.40 -8.18,6.84 -8.51,6.73 -6.40,6.40 6.40,6.40 8.51,6.73 8.18,6.84 7.40,7.40 6.84,8.18 6.51,9.18"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2K K2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="8.40,-6.40 8.40,6.40" outlineShape="10.40,-6.50 10.40,6.50 9.18,6.51 8.18,6.84 7.40,7.40 6.84,8.18 6.73,8.51 6.40,6.40 6.40,-6.40 6.73,-8.51 6.84,-8.18 7.40,-7.40 8.18,-6.84 9.18,-6.51"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,-8.40 6.40,-8.40" outlineShape="-6.50,-10.40 6.50,-10.40 6.51,-9.18 6.84,-8.18 7.40,-7.40 8.18,-6.84 8.51,-6.73 6.40,-6.40 -6.40,-6.40 -8.51,-6.73 -8.18,-6.84 -7.40,-7.40 -6.84,-8.18 -6.51,-9.18"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="J2W W2J">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-8.40,6.40 -8.40,-6.40" outlineShape="-10.40,6.50 -10.40,-6.50 -9.18,-6.51 -8.18,-6.84 -7.40,-7.40 -6.84,-8.18 -6.73,-8.51 -6.40,-6.40 -6.40,6.40 -6.73,8.51 -6.84,8.18 -7.40,7.40 -8.18,6.84 -9.18,6.51"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-10.40,6.40 -10.40,8.40 -8.40,10.40 -6.40,10.40 -6.51,9.18 -6.84,8.18 -7.40,7.40 -8.18,6.84 -9.18,6.51"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="6.40,10.40 8.40,10.40 10.40,8.40 10.40,6.40 9.18,6.51 8.18,6.84 7.40,7.40 6.84,8.18 6.51,9.18"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="10.40,-6.40 10.40,-8.40 8.40,-10.40 6.40,-10.40 6.51,-9.18 6.84,-8.18 7.40,-7.40 8.18,-6.84 9.18,-6.51"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-6.40,-10.40 -8.40,-10.40 -10.40,-8.40 -10.40,-6.40 -9.18,-6.51 -8.18,-6.84 -7.40,-7.40 -6.84,-8.18 -6.51,-9.18"/>
    </edge>
    <edge id=":K_0" function="internal">
        <lane id=":K_0_0" index="0" disallow="pedestrian" speed="6.46" length="8.95" width="3.20" shape="30.50,10.40 30.16,7.95 29.12,6.20 27.41,5.15 25.00,4.80"/>
    </edge>
    <edge id=":K_1" function="internal">
        <lane id=":K_1_0" index="0" disallow="pedestrian" speed="8.60" length="16.63" width="3.20" shape="30.50,10.40 31.03,5.15 32.62,1.40 35.28,-0.85 39.00,-1.60"/>
    </edge>
    <edge id=":K_2" function="internal">
        <lane id=":K_2_0" index="0" disallow="pedestrian" speed="6.48" length="8.95" width="3.00" shape="39.00,4.80 36.59,5.15 34.88,6.20 33.84,7.95 33.50,10.40"/>
    </edge>
    <edge id=":K_3" function="internal">
        <lane id=":K_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.20" shape="39.00,4.80 25.00,4.80"/>
        <lane id=":K_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.20" shape="39.00,1.60 25.00,1.60"/>
    </edge>
    <edge id=":K_5" function="internal">
        <lane id=":K_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.20" shape="25.00,-4.80 39.00,-4.80"/>
        <lane id=":K_5_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.20" shape="25.00,-1.60 39.00,-1.60"/>
    </edge>
    <edge id=":K_7" function="internal">
        <lane id=":K_7_0" index="0" disallow="pedestrian" speed="8.62" length="3.58" width="3.00" shape="25.00,-1.60 28.51,-0.89"/>
    </edge>
    <edge id=":K_8" function="internal">
        <lane id=":K_8_0" index="0" disallow="pedestrian" speed="8.62" length="13.04" width="3.00" shape="28.51,-0.89 28.72,-0.85 31.38,1.40 32.97,5.15 33.50,10.40"/>
    </edge>
    <edge id=":K_w0" function="walkingarea">
        <lane id=":K_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="25.00,6.40 25.00,8.40 27.00,10.40 29.00,10.40 28.89,9.18 28.56,8.18 28.00,7.40 27.22,6.84 26.22,6.51"/>
    </edge>
    <edge id=":K_w1" function="walkingarea">
        <lane id=":K_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="35.00,10.40 37.00,10.40 39.00,8.40 39.00,6.40 37.78,6.51 36.78,6.84 36.00,7.40 35.44,8.18 35.11,9.18"/>
    </edge>
    <edge id=":K_w2" function="walkingarea">
        <lane id=":K_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="2.00" shape="39.00,-6.40 39.00,-8.40 25.00,-8.40 25.00,-6.40"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-6.40,150.00 -8.40,150.00 8.40,150.00 6.40,150.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="6.40,-150.00 8.40,-150.00 -8.40,-150.00 -6.40,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-150.00,-6.40 -150.00,-8.40 -150.00,8.40 -150.00,6.40"/>
    </edge>

    <edge id="D2K" from="D" to="K" priority="1" type="side">
        <lane id="D2K_0" index="0" allow="pedestrian" speed="8.33" length="139.60" width="2.00" shape="28.00,150.00 28.00,10.40"/>
        <lane id="D2K_1" index="1" disallow="pedestrian" speed="8.33" length="139.60" width="3.00" shape="30.50,150.00 30.50,10.40"/>
    </edge>
    <edge id="E2K" from="E" to="K" priority="2" type="E_in">
        <lane id="E2K_0" index="0" allow="pedestrian" speed="13.89" length="111.00" width="2.00" shape="150.00,7.40 39.00,7.40"/>
        <lane id="E2K_1" index="1" disallow="pedestrian" speed="13.89" length="111.00" width="3.20" shape="150.00,4.80 39.00,4.80"/>
        <lane id="E2K_2" index="2" disallow="pedestrian" speed="13.89" length="111.00" width="3.20" shape="150.00,1.60 39.00,1.60"/>
    </edge>
    <edge id="J2K" from="J" to="K" priority="2" type="E_out">
        <lane id="J2K_0" index="0" allow="pedestrian" speed="13.89" length="14.60" width="2.00" shape="10.40,-7.40 25.00,-7.40"/>
        <lane id="J2K_1" index="1" disallow="pedestrian" speed="13.89" length="14.60" width="3.20" shape="10.40,-4.80 25.00,-4.80"/>
        <lane id="J2K_2" index="2" disallow="pedestrian" speed="13.89" length="14.60" width="3.20" shape="10.40,-1.60 25.00,-1.60"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="2" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="7.40,10.40 7.40,150.00"/>
        <lane id="J2N_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="4.80,10.40 4.80,150.00"/>
        <lane id="J2N_2" index="2" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="1.60,10.40 1.60,150.00"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="-7.40,-10.40 -7.40,-150.00"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-4.80,-10.40 -4.80,-150.00"/>
        <lane id="J2S_2" index="2" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-1.60,-10.40 -1.60,-150.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="-10.40,7.40 -150.00,7.40"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-10.40,4.80 -150.00,4.80"/>
        <lane id="J2W_2" index="2" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-10.40,1.60 -150.00,1.60"/>
    </edge>
    <edge id="K2D" from="K" to="D" priority="1" type="side">
        <lane id="K2D_0" index="0" allow="pedestrian" speed="8.33" length="139.60" width="2.00" shape="36.00,10.40 36.00,150.00"/>
        <lane id="K2D_1" index="1" disallow="pedestrian" speed="8.33" length="139.60" width="3.00" shape="33.50,10.40 33.50,150.00"/>
    </edge>
    <edge id="K2E" from="K" to="E" priority="2" type="E_out">
        <lane id="K2E_0" index="0" allow="pedestrian" speed="13.89" length="111.00" width="2.00" shape="39.00,-7.40 150.00,-7.40"/>
        <lane id="K2E_1" index="1" disallow="pedestrian" speed="13.89" length="111.00" width="3.20" shape="39.00,-4.80 150.00,-4.80"/>
        <lane id="K2E_2" index="2" disallow="pedestrian" speed="13.89" length="111.00" width="3.20" shape="39.00,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="K2J" from="K" to="J" priority="2" type="E_in">
        <lane id="K2J_0" index="0" allow="pedestrian" speed="13.89" length="14.60" width="2.00" shape="25.00,7.40 10.40,7.40"/>
        <lane id="K2J_1" index="1" disallow="pedestrian" speed="13.89" length="14.60" width="3.20" shape="25.00,4.80 10.40,4.80"/>
        <lane id="K2J_2" index="2" disallow="pedestrian" speed="13.89" length="14.60" width="3.20" shape="25.00,1.60 10.40,1.60"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="2" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="-7.40,150.00 -7.40,10.40"/>
        <lane id="N2J_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-4.80,150.00 -4.80,10.40"/>
        <lane id="N2J_2" index="2" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-1.60,150.00 -1.60,10.40"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="7.40,-150.00 7.40,-10.40"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="4.80,-150.00 4.80,-10.40"/>
        <lane id="S2J_2" index="2" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="1.60,-150.00 1.60,-10.40"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="-150.00,-7.40 -10.40,-7.40"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-150.00,-4.80 -10.40,-4.80"/>
        <lane id="W2J_2" index="2" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="-150.00,-1.60 -10.40,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrrgGGgrrrrgGGgGrGr" name="E+W green"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="23" state="gGGgrrrrgGGgrrrrrGrG" name="N+S green"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="D" type="dead_end" x="32.00" y="150.00" incLanes="K2D_0 K2D_1" intLanes="" shape="32.00,150.00 37.00,150.00 32.00,150.00"/>
    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="K2E_0 K2E_1 K2E_2" intLanes="" shape="150.00,0.00 150.00,-8.40 150.00,0.00"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="N2J_0 N2J_1 N2J_2 K2J_0 K2J_1 K2J_2 S2J_0 S2J_1 S2J_2 W2J_0 W2J_1 W2J_2 :J_w1_0 :J_w2_0 :J_w3_0 :J_w0_0" intLanes=":J_16_0 :J_1_0 :J_1_1 :J_17_0 :J_18_0 :J_5_0 :J_5_1 :J_19_0 :J_20_0 :J_9_0 :J_9_1 :J_21_0 :J_22_0 :J_13_0 :J_13_1 :J_23_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0" shape="-8.40,10.40 8.40,10.40 8.62,9.29 8.90,8.90 9.29,8.62 9.79,8.46 10.40,8.40 10.40,-8.40 9.29,-8.62 8.90,-8.90 8.62,-9.29 8.46,-9.79 8.40,-10.40 -8.40,-10.40 -8.62,-9.29 -8.90,-8.90 -9.29,-8.62 -9.79,-8.46 -10.40,-8.40 -10.40,8.40 -9.29,8.62 -8.90,8.90 -8.62,9.29 -8.46,9.79">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="K" type="priority" x="32.00" y="0.00" incLanes="D2K_0 D2K_1 E2K_0 E2K_1 E2K_2 J2K_0 J2K_1 J2K_2" intLanes=":K_0_0 :K_1_0 :K_2_0 :K_3_0 :K_3_1 :K_5_0 :K_5_1 :K_8_0" shape="27.00,10.40 37.00,10.40 37.22,9.29 37.50,8.90 37.89,8.62 38.39,8.46 39.00,8.40 39.00,-8.40 25.00,-8.40 25.00,8.40 26.11,8.62 26.50,8.90 26.78,9.29 26.94,9.79">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="10000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011100" foes="00011110" cont="1"/>
    </junction>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="J2N_0 J2N_1 J2N_2" intLanes="" shape="0.00,150.00 8.40,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="J2S_0 J2S_1 J2S_2" intLanes="" shape="0.00,-150.00 -8.40,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J2W_0 J2W_1 J2W_2" intLanes="" shape="-150.00,0.00 -150.00,8.40 -150.00,0.00"/>

    <junction id=":J_16_0" type="internal" x="-6.40" y="6.08" incLanes=":J_0_0" intLanes=":J_5_0 :J_5_1 :J_11_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_17_0" type="internal" x="-0.89" y="5.44" incLanes=":J_3_0 S2J_1 S2J_2" intLanes=":J_5_0 :J_5_1 :J_7_0 :J_8_0 :J_9_0 :J_9_1 :J_13_0 :J_13_1 :J_15_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_18_0" type="internal" x="6.08" y="6.40" incLanes=":J_4_0" intLanes=":J_9_0 :J_9_1 :J_15_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_19_0" type="internal" x="5.44" y="0.89" incLanes=":J_7_0 W2J_1 W2J_2" intLanes=":J_1_0 :J_1_1 :J_3_0 :J_9_0 :J_9_1 :J_11_0 :J_12_0 :J_13_0 :J_13_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_20_0" type="internal" x="6.40" y="-6.08" incLanes=":J_8_0" intLanes=":J_3_0 :J_13_0 :J_13_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_21_0" type="internal" x="0.89" y="-5.44" incLanes=":J_11_0 N2J_1 N2J_2" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_5_0 :J_5_1 :J_7_0 :J_13_0 :J_13_1 :J_15_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_22_0" type="internal" x="-6.08" y="-6.40" incLanes=":J_12_0" intLanes=":J_1_0 :J_1_1 :J_7_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_23_0" type="internal" x="-5.44" y="-0.89" incLanes=":J_15_0 K2J_1 K2J_2" intLanes=":J_1_0 :J_1_1 :J_3_0 :J_4_0 :J_5_0 :J_5_1 :J_9_0 :J_9_1 :J_11_0 :J_c0_0 :J_c3_0"/>
    <junction id=":K_8_0" type="internal" x="28.51" y="-0.89" incLanes=":K_7_0 E2K_1 E2K_2" intLanes=":K_1_0 :K_2_0 :K_3_0 :K_3_1"/>

    <connection from="D2K" to="K2J" fromLane="1" toLane="1" via=":K_0_0" dir="r" state="m"/>
    <connection from="D2K" to="K2E" fromLane="1" toLane="2" via=":K_1_0" dir="l" state="m"/>
    <connection from="E2K" to="K2D" fromLane="1" toLane="1" via=":K_2_0" dir="r" state="M"/>
    <connection from="E2K" to="K2J" fromLane="1" toLane="1" via=":K_3_0" dir="s" state="M"/>
    <connection from="E2K" to="K2J" fromLane="2" toLane="2" via=":K_3_1" dir="s" state="M"/>
    <connection from="J2K" to="K2E" fromLane="1" toLane="1" via=":K_5_0" dir="s" state="M"/>
    <connection from="J2K" to="K2E" fromLane="2" toLane="2" via=":K_5_1" dir="s" state="M"/>
    <connection from="J2K" to="K2D" fromLane="2" toLane="1" via=":K_7_0" dir="l" state="m"/>
    <connection from="K2J" to="J2N" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="r" state="o"/>
    <connection from="K2J" to="J2W" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="s" state="o"/>
    <connection from="K2J" to="J2W" fromLane="2" toLane="2" via=":J_5_1" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="K2J" to="J2S" fromLane="2" toLane="2" via=":J_7_0" tl="J" linkIndex="7" dir="l" state="o"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="N2J" to="J2S" fromLane="2" toLane="2" via=":J_1_1" tl="J" linkIndex="2" dir="s" state="o"/>
    <connection from="N2J" to="J2K" fromLane="2" toLane="2" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="S2J" to="J2K" fromLane="1" toLane="1" via=":J_8_0" tl="J" linkIndex="8" dir="r" state="o"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="s" state="o"/>
    <connection from="S2J" to="J2N" fromLane="2" toLane="2" via=":J_9_1" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="S2J" to="J2W" fromLane="2" toLane="2" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_12_0" tl="J" linkIndex="12" dir="r" state="o"/>
    <connection from="W2J" to="J2K" fromLane="1" toLane="1" via=":J_13_0" tl="J" linkIndex="13" dir="s" state="o"/>
    <connection from="W2J" to="J2K" fromLane="2" toLane="2" via=":J_13_1" tl="J" linkIndex="14" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="2" toLane="2" via=":J_15_0" tl="J" linkIndex="15" dir="l" state="o"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" via=":J_16_0" dir="r" state="m"/>
    <connection from=":J_16" to="J2W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_3" to="J2K" fromLane="0" toLane="2" via=":J_17_0" dir="l" state="m"/>
    <connection from=":J_17" to="J2K" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_4" to="J2N" fromLane="0" toLane="1" via=":J_18_0" dir="r" state="m"/>
    <connection from=":J_18" to="J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_5" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_5" to="J2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_7" to="J2S" fromLane="0" toLane="2" via=":J_19_0" dir="l" state="m"/>
    <connection from=":J_19" to="J2S" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_8" to="J2K" fromLane="0" toLane="1" via=":J_20_0" dir="r" state="m"/>
    <connection from=":J_20" to="J2K" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_9" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_9" to="J2N" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_11" to="J2W" fromLane="0" toLane="2" via=":J_21_0" dir="l" state="m"/>
    <connection from=":J_21" to="J2W" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_12" to="J2S" fromLane="0" toLane="1" via=":J_22_0" dir="r" state="m"/>
    <connection from=":J_22" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_13" to="J2K" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_13" to="J2K" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_15" to="J2N" fromLane="0" toLane="2" via=":J_23_0" dir="l" state="m"/>
    <connection from=":J_23" to="J2N" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":K_0" to="K2J" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":K_1" to="K2E" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":K_2" to="K2D" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":K_3" to="K2J" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":K_3" to="K2J" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":K_5" to="K2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":K_5" to="K2E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":K_7" to="K2D" fromLane="0" toLane="1" via=":K_8_0" dir="l" state="m"/>
    <connection from=":K_8" to="K2D" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":D_w0" to="D2K" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="K2D" to=":D_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="E2K" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="K2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c3" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c3" fromLane="0" toLane="0" tl="J" linkIndex="19" dir="s" state="M"/>
    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="16" dir="s" state="M"/>
    <connection from=":J_w1" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="K2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="17" dir="s" state="M"/>
    <connection from=":J_w2" to="J2K" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="18" dir="s" state="M"/>
    <connection from=":J_w3" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_w0" to="K2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2K" to=":K_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_w1" to="K2D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2K" to=":K_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":K_w2" to="K2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2K" to=":K_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
