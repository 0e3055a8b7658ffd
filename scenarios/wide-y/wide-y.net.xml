<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:21.412252+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="wide-y.nod.xml"/>
        <edge-files value="wide-y.edg.xml"/>
        <connection-files value="wide-y.con.xml"/>
        <tllogic-files value="wide-y.tll.xml"/>
        <type-files value="wide-y.typ.xml"/>
    </input>

    <output>
        <output-file value="wide-y.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-86.04,-122.87,150.00,140.95" origBoundary="-86.04,-122.87,150.00,140.95" projParameter="!"/>

    <type id="E_in" priority="2" numLanes="2" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="2" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="NW_in" priority="2" numLanes="2" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="NW_out" priority="2" numLanes="2" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="SW_in" priority="2" numLanes="3" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="SW_out" priority="2" numLanes="2" speed="16.67" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="150.00,6.40 150.00,8.40 150.00,-8.40 150.00,-6.40"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="7.57" length="4.56" width="3.20" shape="9.78,4.80 6.89,5.04 5.31,5.53"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="11.44" length="16.04" width="3.20" shape="9.78,1.60 4.90,1.26 0.86,0.23 -2.33,-1.49 -4.68,-3.89"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.67" width="3.20" shape="5.31,5.53 4.62,5.74 2.99,6.93 1.99,8.58"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="8.37" length="3.88" width="3.20" shape="3.18,-9.40 4.80,-7.39 5.78,-6.53"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="11.26" length="11.53" width="3.20" shape="0.56,-7.56 1.42,-5.25 1.45,-1.97 0.63,2.27 0.19,3.67"/>
        <lane id=":J_3_1" index="1" disallow="pedestrian" speed="10.63" length="9.76" width="3.20" shape="-2.06,-5.73 -0.55,-2.84 0.12,0.32 -0.02,3.59"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="8.37" length="4.45" width="3.20" shape="5.78,-6.53 6.44,-5.95 8.10,-5.09 9.78,-4.80"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="11.26" length="4.00" width="3.20" shape="0.19,3.67 -1.02,7.48"/>
        <lane id=":J_9_1" index="1" disallow="pedestrian" speed="10.63" length="4.02" width="3.20" shape="-0.02,3.59 -0.03,3.76 -1.02,7.48"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="8.04" length="7.64" width="3.20" shape="-7.04,5.30 -6.43,3.11 -6.27,1.16 -6.56,-0.56 -7.30,-2.06"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="10.11" length="13.05" width="3.20" shape="-4.03,6.39 -2.07,2.89 0.88,0.40 4.83,-1.10 5.78,-1.20"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="10.11" length="4.02" width="3.20" shape="5.78,-1.20 9.78,-1.60"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2E E2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="7.78,-6.40 7.78,6.40" outlineShape="9.78,-6.50 9.78,6.40 8.13,6.48 6.73,6.70 5.78,7.01 5.78,-8.71 6.30,-8.14 7.19,-7.38 8.06,-6.84 8.93,-6.51"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2NW NW2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="4.17,7.25 -7.85,2.87" outlineShape="3.58,9.16 -8.63,4.71 -8.73,4.68 -8.54,4.75 -8.16,3.53 -7.93,2.40 -7.86,1.37 -7.93,0.71 7.97,6.50 6.73,6.70 5.56,7.08 4.63,7.61 3.94,8.29"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.01" width="4.00" shape="3.49,9.13 5.37,9.81 9.78,8.40 9.78,6.40 8.13,6.48 6.73,6.70 5.56,7.08 4.63,7.61 3.94,8.29"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.34" width="4.00" shape="9.78,-6.40 9.78,-8.40 6.13,-11.46 4.50,-10.32 5.40,-9.12 6.30,-8.14 7.19,-7.38 8.06,-6.84 8.93,-6.51"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.66" width="4.00" shape="-8.61,-1.14 -10.25,0.01 -10.42,4.06 -8.54,4.75 -8.16,3.53 -7.93,2.40 -7.86,1.37 -7.96,0.44 -8.20,-0.40"/>
    </edge>
    <edge id=":NW_w0" function="walkingarea">
        <lane id=":NW_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-57.31,138.76 -59.19,138.08 -43.41,143.82 -45.29,143.14"/>
    </edge>
    <edge id=":SW_w0" function="walkingarea">
        <lane id=":SW_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="-78.18,-128.38 -76.54,-129.52 -92.92,-118.05 -91.28,-119.20"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="16.67" length="140.22" width="2.00" shape="150.00,7.40 9.78,7.40"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="16.67" length="140.22" width="3.20" shape="150.00,4.80 9.78,4.80"/>
        <lane id="E2J_2" index="2" disallow="pedestrian" speed="16.67" length="140.22" width="3.20" shape="150.00,1.60 9.78,1.60"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="16.67" length="140.22" width="2.00" shape="9.78,-7.40 150.00,-7.40"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="16.67" length="140.22" width="3.20" shape="9.78,-4.80 150.00,-4.80"/>
        <lane id="J2E_2" index="2" disallow="pedestrian" speed="16.67" length="140.22" width="3.20" shape="9.78,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="J2NW" from="J" to="NW" priority="2" type="NW_out">
        <lane id="J2NW_0" index="0" allow="pedestrian" speed="16.67" length="142.61" width="2.00" shape="4.43,9.47 -44.35,143.48"/>
        <lane id="J2NW_1" index="1" disallow="pedestrian" speed="16.67" length="142.61" width="3.20" shape="1.99,8.58 -46.79,142.59"/>
        <lane id="J2NW_2" index="2" disallow="pedestrian" speed="16.67" length="142.61" width="3.20" shape="-1.02,7.48 -49.80,141.50"/>
    </edge>
    <edge id="J2SW" from="J" to="SW" priority="2" type="SW_out">
        <lane id="J2SW_0" index="0" allow="pedestrian" speed="16.67" length="144.13" width="2.00" shape="-9.43,-0.57 -92.10,-118.63"/>
        <lane id="J2SW_1" index="1" disallow="pedestrian" speed="16.67" length="144.13" width="3.20" shape="-7.30,-2.06 -89.97,-120.12"/>
        <lane id="J2SW_2" index="2" disallow="pedestrian" speed="16.67" length="144.13" width="3.20" shape="-4.68,-3.89 -87.35,-121.95"/>
    </edge>
    <edge id="NW2J" from="NW" to="J" priority="2" type="NW_in">
        <lane id="NW2J_0" index="0" allow="pedestrian" speed="16.67" length="142.61" width="2.00" shape="-58.25,138.42 -9.48,4.41"/>
        <lane id="NW2J_1" index="1" disallow="pedestrian" speed="16.67" length="142.61" width="3.20" shape="-55.81,139.31 -7.04,5.30"/>
        <lane id="NW2J_2" index="2" disallow="pedestrian" speed="16.67" length="142.61" width="3.20" shape="-52.80,140.40 -4.03,6.39"/>
    </edge>
    <edge id="SW2J" from="SW" to="J" priority="2" type="SW_in">
        <lane id="SW2J_0" index="0" allow="pedestrian" speed="16.67" length="144.13" width="2.00" shape="-77.36,-128.95 5.31,-10.89"/>
        <lane id="SW2J_1" index="1" disallow="pedestrian" speed="16.67" length="144.13" width="3.20" shape="-79.49,-127.46 3.18,-9.40"/>
        <lane id="SW2J_2" index="2" disallow="pedestrian" speed="16.67" length="144.13" width="3.20" shape="-82.11,-125.62 0.56,-7.56"/>
        <lane id="SW2J_3" index="3" disallow="pedestrian" speed="16.67" length="144.13" width="3.20" shape="-84.73,-123.79 -2.06,-5.73"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="12" state="GGrrrrrrr" name="E green"/>
        <phase duration="5"  state="GGrrrrrrr" name="E green, pedestrian clearance"/>
        <phase duration="3"  state="yyrrrrrrr" name="E green yellow"/>
        <phase duration="2"  state="rrrrrrrrr" name="all red"/>
        <phase duration="12" state="rrrrrGGrr" name="NW green"/>
        <phase duration="5"  state="rrrrrGGrr" name="NW green, pedestrian clearance"/>
        <phase duration="3"  state="rrrrryyrr" name="NW green yellow"/>
        <phase duration="2"  state="rrrrrrrrr" name="all red"/>
        <phase duration="12" state="rrGGGrrrr" name="SW green"/>
        <phase duration="5"  state="rrGGGrrrr" name="SW green, pedestrian clearance"/>
        <phase duration="3"  state="rryyyrrrr" name="SW green yellow"/>
        <phase duration="2"  state="rrrrrrrrr" name="all red"/>
        <phase duration="7"  state="rrrrrrrGG" name="pedestrians"/>
        <phase duration="5"  state="rrrrrrrrr" name="pedestrians, pedestrian clearance"/>
        <phase duration="3"  state="rrrrrrrrr" name="pedestrians yellow"/>
        <phase duration="2"  state="rrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="J2E_0 J2E_1 J2E_2" intLanes="" shape="150.00,0.00 150.00,-8.40 150.00,0.00"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="E2J_0 E2J_1 E2J_2 SW2J_0 SW2J_1 SW2J_2 SW2J_3 NW2J_0 NW2J_1 NW2J_2 :J_w1_0 :J_w0_0" intLanes=":J_7_0 :J_1_0 :J_8_0 :J_9_0 :J_9_1 :J_5_0 :J_10_0 :J_c0_0 :J_c1_0" shape="9.78,8.40 9.78,-8.40 8.71,-8.74 8.12,-9.17 7.49,-9.76 6.83,-10.53 6.13,-11.46 -10.25,0.01 -9.89,1.00 -9.86,1.64 -9.94,2.36 -10.13,3.17 -10.42,4.06 5.37,9.81 6.09,9.03 6.73,8.75 7.56,8.56 8.57,8.44">
        <request index="0" response="110000000" foes="110000000" cont="1"/>
        <request index="1" response="011011000" foes="011011000" cont="0"/>
        <request index="2" response="010000000" foes="010000000" cont="1"/>
        <request index="3" response="101010010" foes="101010010" cont="1"/>
        <request index="4" response="101000010" foes="101001010" cont="1"/>
        <request index="5" response="100000000" foes="100000000" cont="0"/>
        <request index="6" response="110011010" foes="110011010" cont="1"/>
        <request index="7" response="000000000" foes="001000111" cont="0"/>
        <request index="8" response="000000000" foes="001111001" cont="0"/>
    </junction>
    <junction id="NW" type="dead_end" x="-51.30" y="140.95" incLanes="J2NW_0 J2NW_1 J2NW_2" intLanes="" shape="-51.30,140.95 -43.41,143.82 -51.30,140.95"/>
    <junction id="SW" type="dead_end" x="-86.04" y="-122.87" incLanes="J2SW_0 J2SW_1 J2SW_2" intLanes="" shape="-86.04,-122.87 -92.92,-118.05 -86.04,-122.87"/>

    <junction id=":J_7_0" type="internal" x="5.31" y="5.53" incLanes=":J_0_0" intLanes=":J_3_0 :J_3_1 :J_c0_0 :J_c1_0"/>
    <junction id=":J_8_0" type="internal" x="5.78" y="-6.53" incLanes=":J_2_0" intLanes=":J_c0_0"/>
    <junction id=":J_9_0" type="internal" x="0.19" y="3.67" incLanes=":J_3_0" intLanes=":J_0_0 :J_1_0 :J_3_1 :J_6_0 :J_c1_0"/>
    <junction id=":J_9_1" type="internal" x="-0.02" y="3.59" incLanes=":J_3_1" intLanes=":J_0_0 :J_1_0 :J_3_0 :J_6_0 :J_c1_0"/>
    <junction id=":J_10_0" type="internal" x="5.78" y="-1.20" incLanes=":J_6_0" intLanes=":J_1_0 :J_3_0 :J_3_1 :J_c0_0 :J_c1_0"/>

    <connection from="E2J" to="J2NW" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="E2J" to="J2SW" fromLane="2" toLane="2" via=":J_1_0" tl="J" linkIndex="1" dir="l" state="o"/>
    <connection from="NW2J" to="J2SW" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="r" state="o"/>
    <connection from="NW2J" to="J2E" fromLane="2" toLane="2" via=":J_6_0" tl="J" linkIndex="6" dir="l" state="o"/>
    <connection from="SW2J" to="J2E" fromLane="1" toLane="1" via=":J_2_0" tl="J" linkIndex="2" dir="r" state="o"/>
    <connection from="SW2J" to="J2NW" fromLane="2" toLane="2" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="SW2J" to="J2NW" fromLane="3" toLane="2" via=":J_3_1" tl="J" linkIndex="4" dir="l" state="o"/>

    <connection from=":J_0" to="J2NW" fromLane="0" toLane="1" via=":J_7_0" dir="r" state="m"/>
    <connection from=":J_7" to="J2NW" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="J2SW" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J_2" to="J2E" fromLane="0" toLane="1" via=":J_8_0" dir="r" state="m"/>
    <connection from=":J_8" to="J2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_3" to="J2NW" fromLane="0" toLane="2" via=":J_9_0" dir="l" state="m"/>
    <connection from=":J_9" to="J2NW" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_3" to="J2NW" fromLane="1" toLane="2" via=":J_9_1" dir="l" state="m"/>
    <connection from=":J_9" to="J2NW" fromLane="1" toLane="2" dir="l" state="m"/>
    <connection from=":J_5" to="J2SW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_6" to="J2E" fromLane="0" toLane="2" via=":J_10_0" dir="l" state="m"/>
    <connection from=":J_10" to="J2E" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="8" dir="s" state="M"/>
    <connection from=":J_w0" to="J2NW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="7" dir="s" state="M"/>
    <connection from=":J_w1" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="SW2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to="J2SW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="NW2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":NW_w0" to="NW2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2NW" to=":NW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":SW_w0" to="SW2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2SW" to=":SW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
