<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:20.248662+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="bike-lanes.nod.xml"/>
        <edge-files value="bike-lanes.edg.xml"/>
        <connection-files value="bike-lanes.con.xml"/>
        <tllogic-files value="bike-lanes.tll.xml"/>
        <type-files value="bike-lanes.typ.xml"/>
    </input>

    <output>
        <output-file value="bike-lanes.net.xml"/>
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

    <type id="E_in" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="E_out" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="N_in" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="N_out" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="S_in" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="S_out" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="W_in" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>
    <type id="W_out" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00" bikeLaneWidth="1.50"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.80" width="2.00" shape="150.00,7.90 150.00,9.90 150.00,-9.90 150.00,-7.90"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" allow="bicycle" speed="11.11" length="22.80" width="1.50" shape="-7.15,11.40 -7.15,-11.40"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" width="3.20" shape="-4.80,11.40 -5.21,8.51 -6.45,6.45 -6.71,6.29"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="-4.80,11.40 -4.80,-11.40"/>
        <lane id=":J_2_1" index="1" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="-1.60,11.40 -1.60,-11.40"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="5.01" width="3.20" shape="-1.60,11.40 -0.89,6.44"/>
    </edge>
    <edge id=":J_20" function="internal">
        <lane id=":J_20_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" width="3.20" shape="-6.71,6.29 -8.51,5.21 -11.40,4.80"/>
    </edge>
    <edge id=":J_21" function="internal">
        <lane id=":J_21_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="15.95" width="3.20" shape="-0.89,6.44 -0.79,5.71 1.65,1.65 5.71,-0.79 11.40,-1.60"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" allow="bicycle" speed="11.11" length="22.80" width="1.50" shape="11.40,7.15 -11.40,7.15"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" width="3.20" shape="11.40,4.80 8.51,5.21 6.45,6.45 6.29,6.71"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="11.40,4.80 -11.40,4.80"/>
        <lane id=":J_7_1" index="1" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="11.40,1.60 -11.40,1.60"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="5.01" width="3.20" shape="11.40,1.60 6.44,0.89"/>
    </edge>
    <edge id=":J_22" function="internal">
        <lane id=":J_22_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" width="3.20" shape="6.29,6.71 5.21,8.51 4.80,11.40"/>
    </edge>
    <edge id=":J_23" function="internal">
        <lane id=":J_23_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="15.95" width="3.20" shape="6.44,0.89 5.71,0.79 1.65,-1.65 -0.79,-5.71 -1.60,-11.40"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" allow="bicycle" speed="11.11" length="22.80" width="1.50" shape="7.15,-11.40 7.15,11.40"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" width="3.20" shape="4.80,-11.40 5.21,-8.51 6.45,-6.45 6.71,-6.29"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="4.80,-11.40 4.80,11.40"/>
        <lane id=":J_12_1" index="1" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="1.60,-11.40 1.60,11.40"/>
    </edge>
    <edge id=":J_14" function="internal">
        <lane id=":J_14_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="5.01" width="3.20" shape="1.60,-11.40 0.89,-6.44"/>
    </edge>
    <edge id=":J_24" function="internal">
        <lane id=":J_24_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" width="3.20" shape="6.71,-6.29 8.51,-5.21 11.40,-4.80"/>
    </edge>
    <edge id=":J_25" function="internal">
        <lane id=":J_25_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="15.95" width="3.20" shape="0.89,-6.44 0.79,-5.71 -1.65,-1.65 -5.71,0.79 -11.40,1.60"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" allow="bicycle" speed="11.11" length="22.80" width="1.50" shape="-11.40,-7.15 11.40,-7.15"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.63" width="3.20" shape="-11.40,-4.80 -8.51,-5.21 -6.45,-6.45 -6.29,-6.71"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="-11.40,-4.80 11.40,-4.80"/>
        <lane id=":J_17_1" index="1" disallow="pedestrian bicycle" speed="11.11" length="22.80" width="3.20" shape="-11.40,-1.60 11.40,-1.60"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="5.01" width="3.20" shape="-11.40,-1.60 -6.44,-0.89"/>
    </edge>
    <edge id=":J_26" function="internal">
        <lane id=":J_26_0" index="0" disallow="pedestrian bicycle" speed="7.01" length="5.01" width="3.20" shape="-6.29,-6.71 -5.21,-8.51 -4.80,-11.40"/>
    </edge>
    <edge id=":J_27" function="internal">
        <lane id=":J_27_0" index="0" disallow="pedestrian bicycle" speed="9.62" length="15.95" width="3.20" shape="-6.44,-0.89 -5.71,-0.79 -1.65,1.65 0.79,5.71 1.60,11.40"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="7.90,9.40 -7.90,9.40" outlineShape="8.00,11.40 -8.00,11.40 -8.00,10.33 -8.29,9.46 -8.78,8.78 -9.46,8.29 -10.12,8.07 -7.90,7.40 7.90,7.40 10.12,8.07 9.46,8.29 8.78,8.78 8.29,9.46 8.00,10.33"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2E E2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="9.40,-7.90 9.40,7.90" outlineShape="11.40,-8.00 11.40,8.00 10.33,8.00 9.46,8.29 8.78,8.78 8.29,9.46 8.07,10.12 7.40,7.90 7.40,-7.90 8.07,-10.12 8.29,-9.46 8.78,-8.78 9.46,-8.29 10.33,-8.00"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="-7.90,-9.40 7.90,-9.40" outlineShape="-8.00,-11.40 8.00,-11.40 8.00,-10.33 8.29,-9.46 8.78,-8.78 9.46,-8.29 10.12,-8.07 7.90,-7.40 -7.90,-7.40 -10.12,-8.07 -9.46,-8.29 -8.78,-8.78 -8.29,-9.46 -8.00,-10.33"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="J2W W2J">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="-9.40,7.90 -9.40,-7.90" outlineShape="-11.40,8.00 -11.40,-8.00 -10.33,-8.00 -9.46,-8.29 -8.78,-8.78 -8.29,-9.46 -8.07,-10.12 -7.40,-7.90 -7.40,7.90 -8.07,10.12 -8.29,9.46 -8.78,8.78 -9.46,8.29 -10.33,8.00"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="-11.40,7.90 -11.40,9.90 -9.90,11.40 -7.90,11.40 -8.00,10.33 -8.29,9.46 -8.78,8.78 -9.46,8.29 -10.33,8.00"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="7.90,11.40 9.90,11.40 11.40,9.90 11.40,7.90 10.33,8.00 9.46,8.29 8.78,8.78 8.29,9.46 8.00,10.33"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="11.40,-7.90 11.40,-9.90 9.90,-11.40 7.90,-11.40 8.00,-10.33 8.29,-9.46 8.78,-8.78 9.46,-8.29 10.33,-8.00"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="-7.90,-11.40 -9.90,-11.40 -11.40,-9.90 -11.40,-7.90 -10.33,-8.00 -9.46,-8.29 -8.78,-8.78 -8.29,-9.46 -8.00,-10.33"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.80" width="2.00" shape="-7.90,150.00 -9.90,150.00 9.90,150.00 7.90,150.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.80" width="2.00" shape="7.90,-150.00 9.90,-150.00 -9.90,-150.00 -7.90,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.80" width="2.00" shape="-150.00,-7.90 -150.00,-9.90 -150.00,9.90 -150.00,7.90"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="150.00,8.90 11.40,8.90"/>
        <lane id="E2J_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="150.00,7.15 11.40,7.15"/>
        <lane id="E2J_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="150.00,4.80 11.40,4.80"/>
        <lane id="E2J_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="150.00,1.60 11.40,1.60"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="11.40,-8.90 150.00,-8.90"/>
        <lane id="J2E_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="11.40,-7.15 150.00,-7.15"/>
        <lane id="J2E_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="11.40,-4.80 150.00,-4.80"/>
        <lane id="J2E_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="11.40,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="2" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="8.90,11.40 8.90,150.00"/>
        <lane id="J2N_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="7.15,11.40 7.15,150.00"/>
        <lane id="J2N_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="4.80,11.40 4.80,150.00"/>
        <lane id="J2N_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="1.60,11.40 1.60,150.00"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="-8.90,-11.40 -8.90,-150.00"/>
        <lane id="J2S_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="-7.15,-11.40 -7.15,-150.00"/>
        <lane id="J2S_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-4.80,-11.40 -4.80,-150.00"/>
        <lane id="J2S_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-1.60,-11.40 -1.60,-150.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="-11.40,8.90 -150.00,8.90"/>
        <lane id="J2W_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="-11.40,7.15 -150.00,7.15"/>
        <lane id="J2W_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-11.40,4.80 -150.00,4.80"/>
        <lane id="J2W_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-11.40,1.60 -150.00,1.60"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="2" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="-8.90,150.00 -8.90,11.40"/>
        <lane id="N2J_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="-7.15,150.00 -7.15,11.40"/>
        <lane id="N2J_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-4.80,150.00 -4.80,11.40"/>
        <lane id="N2J_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-1.60,150.00 -1.60,11.40"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="8.90,-150.00 8.90,-11.40"/>
        <lane id="S2J_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="7.15,-150.00 7.15,-11.40"/>
        <lane id="S2J_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="4.80,-150.00 4.80,-11.40"/>
        <lane id="S2J_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="1.60,-150.00 1.60,-11.40"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="11.11" length="138.60" width="2.00" shape="-150.00,-8.90 -11.40,-8.90"/>
        <lane id="W2J_1" index="1" allow="bicycle" speed="11.11" length="138.60" width="1.50" shape="-150.00,-7.15 -11.40,-7.15"/>
        <lane id="W2J_2" index="2" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-150.00,-4.80 -11.40,-4.80"/>
        <lane id="W2J_3" index="3" disallow="pedestrian bicycle" speed="11.11" length="138.60" width="3.20" shape="-150.00,-1.60 -11.40,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="3"  state="rrrrrGrrrrrrrrrGrrrrrrrr" name="E+W green: bicycles lead"/>
        <phase duration="30" state="rrrrrGgGGgrrrrrGgGGgGrGr" name="E+W green"/>
        <phase duration="5"  state="rrrrrGgGGgrrrrrGgGGgrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyyrrrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="3"  state="GrrrrrrrrrGrrrrrrrrrrrrr" name="N+S green: bicycles lead"/>
        <phase duration="30" state="GgGGgrrrrrGgGGgrrrrrrGrG" name="N+S green"/>
        <phase duration="5"  state="GgGGgrrrrrGgGGgrrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="J2E_0 J2E_1 J2E_2 J2E_3" intLanes="" shape="150.00,0.00 150.00,-9.90 150.00,0.00"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="N2J_0 N2J_1 N2J_2 N2J_3 E2J_0 E2J_1 E2J_2 E2J_3 S2J_0 S2J_1 S2J_2 S2J_3 W2J_0 W2J_1 W2J_2 W2J_3 :J_w1_0 :J_w2_0 :J_w3_0 :J_w0_0" intLanes=":J_0_0 :J_20_0 :J_2_0 :J_2_1 :J_21_0 :J_5_0 :J_22_0 :J_7_0 :J_7_1 :J_23_0 :J_10_0 :J_24_0 :J_12_0 :J_12_1 :J_25_0 :J_15_0 :J_26_0 :J_17_0 :J_17_1 :J_27_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0" shape="-9.90,11.40 9.90,11.40 10.07,10.57 10.28,10.28 10.57,10.07 10.94,9.94 11.40,9.90 11.40,-9.90 10.57,-10.07 10.28,-10.28 10.07,-10.57 9.94,-10.94 9.90,-11.40 -9.90,-11.40 -10.07,-10.57 -10.28,-10.28 -10.57,-10.07 -10.94,-9.94 -11.40,-9.90 -11.40,9.90 -10.57,10.07 -10.28,10.28 -10.07,10.57 -9.94,10.94">
        <request index="0"  response="010110010000000000000000" foes="010111111100000110100010" cont="0"/>
        <request index="1"  response="100100000000000000000001" foes="100100000000000110100001" cont="1"/>
        <request index="2"  response="010110010000000000000000" foes="010111111100001110100000" cont="0"/>
        <request index="3"  response="010110000000001000000000" foes="010111111100001110100000" cont="0"/>
        <request index="4"  response="001110000011011000000000" foes="001111100011011110100000" cont="1"/>
        <request index="5"  response="101000000011010000011111" foes="101010000011010001011111" cont="0"/>
        <request index="6"  response="001100000011010000100000" foes="001100000011010000100000" cont="1"/>
        <request index="7"  response="101000000111010000011111" foes="101010000111010000011111" cont="0"/>
        <request index="8"  response="101000000111010000011111" foes="101010000111010000011111" cont="0"/>
        <request index="9"  response="011001101111010000011100" foes="011001101111010000011100" cont="1"/>
        <request index="10" response="010100000000001001000000" foes="010101101000101111110000" cont="0"/>
        <request index="11" response="011000000000010000000000" foes="011001101000010000000000" cont="1"/>
        <request index="12" response="010100000000001001000000" foes="010111101000001111110000" cont="0"/>
        <request index="13" response="010110000000001000000000" foes="010111101000001111110000" cont="0"/>
        <request index="14" response="110010000000001000001101" foes="110011101000001110001101" cont="1"/>
        <request index="15" response="101000000111110000001101" foes="101000010111111000001101" cont="0"/>
        <request index="16" response="110000001000000000001101" foes="110000001000000000001101" cont="1"/>
        <request index="17" response="101000000111110000011101" foes="101000000111111000011101" cont="0"/>
        <request index="18" response="101000000111110000011101" foes="101000000111111000011101" cont="0"/>
        <request index="19" response="100100000111000110111101" foes="100100000111000110111101" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000010000011010001011111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000001101000101111110000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000010111111000001101" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111100000110100010" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="J2N_0 J2N_1 J2N_2 J2N_3" intLanes="" shape="0.00,150.00 9.90,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="J2S_0 J2S_1 J2S_2 J2S_3" intLanes="" shape="0.00,-150.00 -9.90,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J2W_0 J2W_1 J2W_2 J2W_3" intLanes="" shape="-150.00,0.00 -150.00,9.90 -150.00,0.00"/>

    <junction id=":J_20_0" type="internal" x="-6.71" y="6.29" incLanes=":J_1_0 N2J_1" intLanes=":J_0_0 :J_5_0 :J_7_0 :J_7_1 :J_14_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_21_0" type="internal" x="-0.89" y="6.44" incLanes=":J_4_0 S2J_1 S2J_2 S2J_3" intLanes=":J_5_0 :J_7_0 :J_7_1 :J_9_0 :J_10_0 :J_11_0 :J_12_0 :J_12_1 :J_15_0 :J_17_0 :J_17_1 :J_19_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_22_0" type="internal" x="6.29" y="6.71" incLanes=":J_6_0 E2J_1" intLanes=":J_5_0 :J_10_0 :J_12_0 :J_12_1 :J_19_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_23_0" type="internal" x="6.44" y="0.89" incLanes=":J_9_0 W2J_1 W2J_2 W2J_3" intLanes=":J_0_0 :J_2_0 :J_2_1 :J_4_0 :J_10_0 :J_12_0 :J_12_1 :J_14_0 :J_15_0 :J_16_0 :J_17_0 :J_17_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_24_0" type="internal" x="6.71" y="-6.29" incLanes=":J_11_0 S2J_1" intLanes=":J_4_0 :J_10_0 :J_15_0 :J_17_0 :J_17_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_25_0" type="internal" x="0.89" y="-6.44" incLanes=":J_14_0 N2J_1 N2J_2 N2J_3" intLanes=":J_0_0 :J_1_0 :J_2_0 :J_2_1 :J_5_0 :J_7_0 :J_7_1 :J_9_0 :J_15_0 :J_17_0 :J_17_1 :J_19_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_26_0" type="internal" x="-6.29" y="-6.71" incLanes=":J_16_0 W2J_1" intLanes=":J_0_0 :J_2_0 :J_2_1 :J_9_0 :J_15_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_27_0" type="internal" x="-6.44" y="-0.89" incLanes=":J_19_0 E2J_1 E2J_2 E2J_3" intLanes=":J_0_0 :J_2_0 :J_2_1 :J_4_0 :J_5_0 :J_6_0 :J_7_0 :J_7_1 :J_10_0 :J_12_0 :J_12_1 :J_14_0 :J_c0_0 :J_c3_0"/>

    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="s" state="o"/>
    <connection from="E2J" to="J2N" fromLane="2" toLane="2" via=":J_6_0" tl="J" linkIndex="6" dir="r" state="o"/>
    <connection from="E2J" to="J2W" fromLane="2" toLane="2" via=":J_7_0" tl="J" linkIndex="7" dir="s" state="o"/>
    <connection from="E2J" to="J2W" fromLane="3" toLane="3" via=":J_7_1" tl="J" linkIndex="8" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="3" toLane="3" via=":J_9_0" tl="J" linkIndex="9" dir="l" state="o"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="s" state="o"/>
    <connection from="N2J" to="J2W" fromLane="2" toLane="2" via=":J_1_0" tl="J" linkIndex="1" dir="r" state="o"/>
    <connection from="N2J" to="J2S" fromLane="2" toLane="2" via=":J_2_0" tl="J" linkIndex="2" dir="s" state="o"/>
    <connection from="N2J" to="J2S" fromLane="3" toLane="3" via=":J_2_1" tl="J" linkIndex="3" dir="s" state="o"/>
    <connection from="N2J" to="J2E" fromLane="3" toLane="3" via=":J_4_0" tl="J" linkIndex="4" dir="l" state="o"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_10_0" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="S2J" to="J2E" fromLane="2" toLane="2" via=":J_11_0" tl="J" linkIndex="11" dir="r" state="o"/>
    <connection from="S2J" to="J2N" fromLane="2" toLane="2" via=":J_12_0" tl="J" linkIndex="12" dir="s" state="o"/>
    <connection from="S2J" to="J2N" fromLane="3" toLane="3" via=":J_12_1" tl="J" linkIndex="13" dir="s" state="o"/>
    <connection from="S2J" to="J2W" fromLane="3" toLane="3" via=":J_14_0" tl="J" linkIndex="14" dir="l" state="o"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_15_0" tl="J" linkIndex="15" dir="s" state="o"/>
    <connection from="W2J" to="J2S" fromLane="2" toLane="2" via=":J_16_0" tl="J" linkIndex="16" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="2" toLane="2" via=":J_17_0" tl="J" linkIndex="17" dir="s" state="o"/>
    <connection from="W2J" to="J2E" fromLane="3" toLane="3" via=":J_17_1" tl="J" linkIndex="18" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="3" toLane="3" via=":J_19_0" tl="J" linkIndex="19" dir="l" state="o"/>

    <connection from=":J_0" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_1" to="J2W" fromLane="0" toLane="2" via=":J_20_0" dir="r" state="m"/>
    <connection from=":J_20" to="J2W" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":J_2" to="J2S" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_2" to="J2S" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J_4" to="J2E" fromLane="0" toLane="3" via=":J_21_0" dir="l" state="m"/>
    <connection from=":J_21" to="J2E" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J_5" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_6" to="J2N" fromLane="0" toLane="2" via=":J_22_0" dir="r" state="m"/>
    <connection from=":J_22" to="J2N" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":J_7" to="J2W" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_7" to="J2W" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J_9" to="J2S" fromLane="0" toLane="3" via=":J_23_0" dir="l" state="m"/>
    <connection from=":J_23" to="J2S" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J_10" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_11" to="J2E" fromLane="0" toLane="2" via=":J_24_0" dir="r" state="m"/>
    <connection from=":J_24" to="J2E" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":J_12" to="J2N" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_12" to="J2N" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J_14" to="J2W" fromLane="0" toLane="3" via=":J_25_0" dir="l" state="m"/>
    <connection from=":J_25" to="J2W" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J_15" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_16" to="J2S" fromLane="0" toLane="2" via=":J_26_0" dir="r" state="m"/>
    <connection from=":J_26" to="J2S" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":J_17" to="J2E" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_17" to="J2E" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":J_19" to="J2N" fromLane="0" toLane="3" via=":J_27_0" dir="l" state="m"/>
    <connection from=":J_27" to="J2N" fromLane="0" toLane="3" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c3" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c3" fromLane="0" toLane="0" tl="J" linkIndex="23" dir="s" state="M"/>
    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="20" dir="s" state="M"/>
    <connection from=":J_w1" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="21" dir="s" state="M"/>
    <connection from=":J_w2" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="22" dir="s" state="M"/>
    <connection from=":J_w3" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
