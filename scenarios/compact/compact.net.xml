<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:19.771124+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="compact.nod.xml"/>
        <edge-files value="compact.edg.xml"/>
        <connection-files value="compact.con.xml"/>
        <tllogic-files value="compact.tll.xml"/>
        <type-files value="compact.typ.xml"/>
    </input>

    <output>
        <output-file value="compact.net.xml"/>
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

    <type id="E_in" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>
    <type id="N_in" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>
    <type id="N_out" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>
    <type id="S_in" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>
    <type id="S_out" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>
    <type id="W_in" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>
    <type id="W_out" priority="2" numLanes="1" speed="8.33" width="3.00" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="2.00" shape="150.00,3.00 150.00,5.00 150.00,-5.00 150.00,-3.00"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="6.43" length="4.58" width="3.00" shape="-1.50,7.00 -1.84,4.59 -2.88,2.88 -3.00,2.80"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.00" width="3.00" shape="-1.50,7.00 -1.50,-7.00"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="7.86" length="3.76" width="3.00" shape="-1.50,7.00 -0.97,3.28"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" width="3.00" shape="-3.00,2.80 -4.59,1.84 -7.00,1.50"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="7.86" length="9.95" width="3.00" shape="-0.97,3.28 0.62,0.62 3.28,-0.97 7.00,-1.50"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="6.43" length="4.58" width="3.00" shape="7.00,1.50 4.59,1.84 2.88,2.88 2.80,3.00"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.00" width="3.00" shape="7.00,1.50 -7.00,1.50"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="7.86" length="3.76" width="3.00" shape="7.00,1.50 3.28,0.97"/>
    </edge>
    <edge id=":J_14" function="internal">
        <lane id=":J_14_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" width="3.00" shape="2.80,3.00 1.84,4.59 1.50,7.00"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="7.86" length="9.95" width="3.00" shape="3.28,0.97 0.62,-0.62 -0.97,-3.28 -1.50,-7.00"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="6.43" length="4.58" width="3.00" shape="1.50,-7.00 1.84,-4.59 2.88,-2.88 3.00,-2.80"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.00" width="3.00" shape="1.50,-7.00 1.50,7.00"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="7.86" length="3.76" width="3.00" shape="1.50,-7.00 0.97,-3.28"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" width="3.00" shape="3.00,-2.80 4.59,-1.84 7.00,-1.50"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="7.86" length="9.95" width="3.00" shape="0.97,-3.28 -0.62,-0.62 -3.28,0.97 -7.00,1.50"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="6.43" length="4.58" width="3.00" shape="-7.00,-1.50 -4.59,-1.84 -2.88,-2.88 -2.80,-3.00"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="8.33" length="14.00" width="3.00" shape="-7.00,-1.50 7.00,-1.50"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="7.86" length="3.76" width="3.00" shape="-7.00,-1.50 -3.28,-0.97"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" width="3.00" shape="-2.80,-3.00 -1.84,-4.59 -1.50,-7.00"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="7.86" length="9.95" width="3.00" shape="-3.28,-0.97 -0.62,0.62 0.97,3.28 1.50,7.00"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="3.00,5.00 -3.00,5.00" outlineShape="3.00,7.00 -3.00,7.00 -7.00,3.00 -7.00,5.00 -5.00,7.00 -3.00,7.00 -7.00,3.00 7.00,3.00 5.78,3.11 4.78,3.44 4.00,4.00 3.44,4.78 3.11,5.78"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2E E2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="5.00,-3.00 5.00,3.00" outlineShape="7.00,-3.00 7.00,3.00 3.00,7.00 5.00,7.00 7.00,5.00 7.00,3.00 3.00,7.00 3.00,-7.00 3.11,-5.78 3.44,-4.78 4.00,-4.00 4.78,-3.44 5.78,-3.11"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="-3.00,-5.00 3.00,-5.00" outlineShape="-3.00,-7.00 3.00,-7.00 7.00,-3.00 7.00,-5.00 5.00,-7.00 3.00,-7.00 7.00,-3.00 -7.00,-3.00 -5.78,-3.11 -4.78,-3.44 -4.00,-4.00 -3.44,-4.78 -3.11,-5.78"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="J2W W2J">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="-5.00,3.00 -5.00,-3.00" outlineShape="-7.00,3.00 -7.00,-3.00 -3.00,-7.00 -5.00,-7.00 -7.00,-5.00 -7.00,-3.00 -3.00,-7.00 -3.00,7.00 -3.11,5.78 -3.44,4.78 -4.00,4.00 -4.78,3.44 -5.78,3.11"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-7.00,3.00 -7.00,5.00 -5.00,7.00 -3.00,7.00 -3.11,5.78 -3.44,4.78 -4.00,4.00 -4.78,3.44 -5.78,3.11"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.00,7.00 5.00,7.00 7.00,5.00 7.00,3.00 5.78,3.11 4.78,3.44 4.00,4.00 3.44,4.78 3.11,5.78"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.00,-3.00 7.00,-5.00 5.00,-7.00 3.00,-7.00 3.11,-5.78 3.44,-4.78 4.00,-4.00 4.78,-3.44 5.78,-3.11"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-3.00,-7.00 -5.00,-7.00 -7.00,-5.00 -7.00,-3.00 -5.78,-3.11 -4.78,-3.44 -4.00,-4.00 -3.44,-4.78 -3.11,-5.78"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="2.00" shape="-3.00,150.00 -5.00,150.00 5.00,150.00 3.00,150.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="2.00" shape="3.00,-150.00 5.00,-150.00 -5.00,-150.00 -3.00,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="2.00" shape="-150.00,-3.00 -150.00,-5.00 -150.00,5.00 -150.00,3.00"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="150.00,4.00 7.00,4.00"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="150.00,1.50 7.00,1.50"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="7.00,-4.00 150.00,-4.00"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="7.00,-1.50 150.00,-1.50"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="2" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="4.00,7.00 4.00,150.00"/>
        <lane id="J2N_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="1.50,7.00 1.50,150.00"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="-4.00,-7.00 -4.00,-150.00"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="-1.50,-7.00 -1.50,-150.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="-7.00,4.00 -150.00,4.00"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="-7.00,1.50 -150.00,1.50"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="2" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="-4.00,150.00 -4.00,7.00"/>
        <lane id="N2J_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="-1.50,150.00 -1.50,7.00"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="4.00,-150.00 4.00,-7.00"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="1.50,-150.00 1.50,-7.00"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="8.33" length="143.00" width="2.00" shape="-150.00,-4.00 -7.00,-4.00"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="8.33" length="143.00" width="3.00" shape="-150.00,-1.50 -7.00,-1.50"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="4"  state="rrrrrrrrrrrrGrGr" name="E+W green: leading pedestrian interval"/>
        <phase duration="15" state="rrrgGgrrrgGgGrGr" name="E+W green"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="4"  state="rrrrrrrrrrrrrGrG" name="N+S green: leading pedestrian interval"/>
        <phase duration="15" state="gGgrrrgGgrrrrGrG" name="N+S green"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr" name="N+S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="J2E_0 J2E_1" intLanes="" shape="150.00,0.00 150.00,-5.00 150.00,0.00"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="N2J_0 N2J_1 E2J_0 E2J_1 S2J_0 S2J_1 W2J_0 W2J_1 :J_w1_0 :J_w2_0 :J_w3_0 :J_w0_0" intLanes=":J_12_0 :J_1_0 :J_13_0 :J_14_0 :J_4_0 :J_15_0 :J_16_0 :J_7_0 :J_17_0 :J_18_0 :J_10_0 :J_19_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0" shape="-5.00,7.00 5.00,7.00 5.22,5.89 5.50,5.50 5.89,5.22 6.39,5.06 7.00,5.00 7.00,-5.00 5.89,-5.22 5.50,-5.50 5.22,-5.89 5.06,-6.39 5.00,-7.00 -5.00,-7.00 -5.22,-5.89 -5.50,-5.50 -5.89,-5.22 -6.39,-5.06 -7.00,-5.00 -7.00,5.00 -5.89,5.22 -5.50,5.50 -5.22,5.89 -5.06,6.39">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="J2N_0 J2N_1" intLanes="" shape="0.00,150.00 5.00,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="J2S_0 J2S_1" intLanes="" shape="0.00,-150.00 -5.00,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J2W_0 J2W_1" intLanes="" shape="-150.00,0.00 -150.00,5.00 -150.00,0.00"/>

    <junction id=":J_12_0" type="internal" x="-3.00" y="2.80" incLanes=":J_0_0" intLanes=":J_4_0 :J_8_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_13_0" type="internal" x="-0.97" y="3.28" incLanes=":J_2_0 S2J_1" intLanes=":J_4_0 :J_5_0 :J_6_0 :J_7_0 :J_10_0 :J_11_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_14_0" type="internal" x="2.80" y="3.00" incLanes=":J_3_0" intLanes=":J_7_0 :J_11_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_15_0" type="internal" x="3.28" y="0.97" incLanes=":J_5_0 W2J_1" intLanes=":J_1_0 :J_2_0 :J_7_0 :J_8_0 :J_9_0 :J_10_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_16_0" type="internal" x="3.00" y="-2.80" incLanes=":J_6_0" intLanes=":J_2_0 :J_10_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_17_0" type="internal" x="0.97" y="-3.28" incLanes=":J_8_0 N2J_1" intLanes=":J_0_0 :J_1_0 :J_4_0 :J_5_0 :J_10_0 :J_11_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_18_0" type="internal" x="-2.80" y="-3.00" incLanes=":J_9_0" intLanes=":J_1_0 :J_5_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_19_0" type="internal" x="-3.28" y="-0.97" incLanes=":J_11_0 E2J_1" intLanes=":J_1_0 :J_2_0 :J_3_0 :J_4_0 :J_7_0 :J_8_0 :J_c0_0 :J_c3_0"/>

    <connection from="E2J" to="J2N" fromLane="1" toLane="1" via=":J_3_0" tl="J" linkIndex="3" dir="r" state="o"/>
    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="l" state="o"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="N2J" to="J2E" fromLane="1" toLane="1" via=":J_2_0" tl="J" linkIndex="2" dir="l" state="o"/>
    <connection from="S2J" to="J2E" fromLane="1" toLane="1" via=":J_6_0" tl="J" linkIndex="6" dir="r" state="o"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_7_0" tl="J" linkIndex="7" dir="s" state="o"/>
    <connection from="S2J" to="J2W" fromLane="1" toLane="1" via=":J_8_0" tl="J" linkIndex="8" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_10_0" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="1" toLane="1" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" via=":J_12_0" dir="r" state="m"/>
    <connection from=":J_12" to="J2W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_2" to="J2E" fromLane="0" toLane="1" via=":J_13_0" dir="l" state="m"/>
    <connection from=":J_13" to="J2E" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_3" to="J2N" fromLane="0" toLane="1" via=":J_14_0" dir="r" state="m"/>
    <connection from=":J_14" to="J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_4" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_5" to="J2S" fromLane="0" toLane="1" via=":J_15_0" dir="l" state="m"/>
    <connection from=":J_15" to="J2S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_6" to="J2E" fromLane="0" toLane="1" via=":J_16_0" dir="r" state="m"/>
    <connection from=":J_16" to="J2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_7" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_8" to="J2W" fromLane="0" toLane="1" via=":J_17_0" dir="l" state="m"/>
    <connection from=":J_17" to="J2W" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_9" to="J2S" fromLane="0" toLane="1" via=":J_18_0" dir="r" state="m"/>
    <connection from=":J_18" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_10" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_11" to="J2N" fromLane="0" toLane="1" via=":J_19_0" dir="l" state="m"/>
    <connection from=":J_19" to="J2N" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c3" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c3" fromLane="0" toLane="0" tl="J" linkIndex="15" dir="s" state="M"/>
    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="12" dir="s" state="M"/>
    <connection from=":J_w1" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="13" dir="s" state="M"/>
    <connection from=":J_w2" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="14" dir="s" state="M"/>
    <connection from=":J_w3" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
