<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:18.284777+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="t-junction.nod.xml"/>
        <edge-files value="t-junction.edg.xml"/>
        <connection-files value="t-junction.con.xml"/>
        <tllogic-files value="t-junction.tll.xml"/>
        <type-files value="t-junction.typ.xml"/>
    </input>

    <output>
        <output-file value="t-junction.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,150.00,0.00" origBoundary="-150.00,-150.00,150.00,0.00" projParameter="!"/>

    <type id="E_in" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_in" priority="2" numLanes="1" speed="11.11" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_out" priority="2" numLanes="1" speed="11.11" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="2" numLanes="2" speed="11.11" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="150.00,6.40 150.00,8.40 150.00,-8.40 150.00,-6.40"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" width="3.20" shape="7.20,4.80 -7.20,4.80"/>
        <lane id=":J_0_1" index="1" disallow="pedestrian" speed="11.11" length="14.40" width="3.20" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="7.20,1.60 3.56,0.89"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="3.56,0.89 3.35,0.85 0.60,-1.40 -1.05,-5.15 -1.60,-10.40"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1.60,-10.40 1.95,-7.95 3.00,-6.20 3.20,-6.08"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="8.67" length="12.74" width="3.20" shape="1.60,-10.40 1.05,-5.15 -0.60,-1.40 -3.20,0.73"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="3.20,-6.08 4.75,-5.15 7.20,-4.80"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="8.67" length="4.12" width="3.20" shape="-3.20,0.73 -3.35,0.85 -7.20,1.60"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-7.20,-4.80 -4.75,-5.15 -3.00,-6.20 -2.88,-6.40"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="11.11" length="14.40" width="3.20" shape="-7.20,-4.80 7.20,-4.80"/>
        <lane id=":J_6_1" index="1" disallow="pedestrian" speed="11.11" length="14.40" width="3.20" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-2.88,-6.40 -1.95,-7.95 -1.60,-10.40"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2E E2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="5.20,-6.40 5.20,6.40" outlineShape="7.20,-6.50 7.20,6.50 3.20,6.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.98,-6.51"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-8.40 3.20,-8.40" outlineShape="-3.20,-10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.31,-6.73 3.20,-6.40 -3.20,-6.40 -5.31,-6.73 -4.98,-6.84 -4.20,-7.40 -3.64,-8.18 -3.31,-9.18"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2W W2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-5.20,6.40 -5.20,-6.40" outlineShape="-7.20,6.50 -7.20,-6.50 -3.20,-10.40 -5.20,-10.40 -7.20,-8.40 -7.20,-6.40 -3.20,-10.40 -3.20,6.40"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="-3.20,6.40 -7.20,6.40 -7.20,8.40 7.20,8.40 7.20,6.40 3.20,6.40"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,-6.40 7.20,-8.40 5.20,-10.40 3.20,-10.40 3.31,-9.18 3.64,-8.18 4.20,-7.40 4.98,-6.84 5.98,-6.51"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-3.20,-10.40 -5.20,-10.40 -7.20,-8.40 -7.20,-6.40 -5.98,-6.51 -4.98,-6.84 -4.20,-7.40 -3.64,-8.18 -3.31,-9.18"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3.20,-150.00 5.20,-150.00 -5.20,-150.00 -3.20,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-150.00,-6.40 -150.00,-8.40 -150.00,8.40 -150.00,6.40"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="11.11" length="142.80" width="2.00" shape="150.00,7.40 7.20,7.40"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="150.00,4.80 7.20,4.80"/>
        <lane id="E2J_2" index="2" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="150.00,1.60 7.20,1.60"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="11.11" length="142.80" width="2.00" shape="7.20,-7.40 150.00,-7.40"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="7.20,-4.80 150.00,-4.80"/>
        <lane id="J2E_2" index="2" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="7.20,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="11.11" length="139.60" width="2.00" shape="-4.20,-10.40 -4.20,-150.00"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="11.11" length="139.60" width="3.20" shape="-1.60,-10.40 -1.60,-150.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="11.11" length="142.80" width="2.00" shape="-7.20,7.40 -150.00,7.40"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="-7.20,4.80 -150.00,4.80"/>
        <lane id="J2W_2" index="2" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="-7.20,1.60 -150.00,1.60"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="11.11" length="139.60" width="2.00" shape="4.20,-150.00 4.20,-10.40"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="11.11" length="139.60" width="3.20" shape="1.60,-150.00 1.60,-10.40"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="11.11" length="142.80" width="2.00" shape="-150.00,-7.40 -7.20,-7.40"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="-150.00,-4.80 -7.20,-4.80"/>
        <lane id="W2J_2" index="2" disallow="pedestrian" speed="11.11" length="142.80" width="3.20" shape="-150.00,-1.60 -7.20,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrgGGrGr" name="E+W green"/>
        <phase duration="5"  state="GGgrrgGGrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="yyyrryyyrrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrr" name="all red"/>
        <phase duration="15" state="rrrggrrrGrG" name="S green"/>
        <phase duration="5"  state="rrrggrrrrrr" name="S green, pedestrian clearance"/>
        <phase duration="3"  state="rrryyrrrrrr" name="S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="J2E_0 J2E_1 J2E_2" intLanes="" shape="150.00,0.00 150.00,-8.40 150.00,0.00"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="E2J_0 E2J_1 E2J_2 S2J_0 S2J_1 W2J_0 W2J_1 W2J_2 :J_w1_0 :J_w2_0 :J_w0_0" intLanes=":J_0_0 :J_0_1 :J_8_0 :J_9_0 :J_10_0 :J_11_0 :J_6_0 :J_6_1 :J_c0_0 :J_c1_0 :J_c2_0" shape="7.20,8.40 7.20,-8.40 6.09,-8.62 5.70,-8.90 5.42,-9.29 5.26,-9.79 5.20,-10.40 -5.20,-10.40 -5.42,-9.29 -5.70,-8.90 -6.09,-8.62 -6.59,-8.46 -7.20,-8.40 -7.20,8.40">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111110000" foes="01111110000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="J2S_0 J2S_1" intLanes="" shape="0.00,-150.00 -5.20,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J2W_0 J2W_1 J2W_2" intLanes="" shape="-150.00,0.00 -150.00,8.40 -150.00,0.00"/>

    <junction id=":J_8_0" type="internal" x="3.56" y="0.89" incLanes=":J_2_0 W2J_1 W2J_2" intLanes=":J_4_0 :J_5_0 :J_6_0 :J_6_1 :J_c0_0 :J_c1_0"/>
    <junction id=":J_9_0" type="internal" x="3.20" y="-6.08" incLanes=":J_3_0" intLanes=":J_6_0 :J_6_1 :J_c0_0 :J_c1_0"/>
    <junction id=":J_10_0" type="internal" x="-3.20" y="0.73" incLanes=":J_4_0" intLanes=":J_0_0 :J_0_1 :J_2_0 :J_6_0 :J_6_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_11_0" type="internal" x="-2.88" y="-6.40" incLanes=":J_5_0" intLanes=":J_2_0 :J_c1_0 :J_c2_0"/>

    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="s" state="o"/>
    <connection from="E2J" to="J2W" fromLane="2" toLane="2" via=":J_0_1" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="2" toLane="1" via=":J_2_0" tl="J" linkIndex="2" dir="l" state="o"/>
    <connection from="S2J" to="J2E" fromLane="1" toLane="1" via=":J_3_0" tl="J" linkIndex="3" dir="r" state="o"/>
    <connection from="S2J" to="J2W" fromLane="1" toLane="2" via=":J_4_0" tl="J" linkIndex="4" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_6_0" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="W2J" to="J2E" fromLane="2" toLane="2" via=":J_6_1" tl="J" linkIndex="7" dir="s" state="o"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_0" to="J2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_2" to="J2S" fromLane="0" toLane="1" via=":J_8_0" dir="l" state="m"/>
    <connection from=":J_8" to="J2S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_3" to="J2E" fromLane="0" toLane="1" via=":J_9_0" dir="r" state="m"/>
    <connection from=":J_9" to="J2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_4" to="J2W" fromLane="0" toLane="2" via=":J_10_0" dir="l" state="m"/>
    <connection from=":J_10" to="J2W" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_5" to="J2S" fromLane="0" toLane="1" via=":J_11_0" dir="r" state="m"/>
    <connection from=":J_11" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_6" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_6" to="J2E" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="10" dir="s" state="M"/>
    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="8" dir="s" state="M"/>
    <connection from=":J_w1" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="9" dir="s" state="M"/>
    <connection from=":J_w2" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
