<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:19.427102+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="arterial.nod.xml"/>
        <edge-files value="arterial.edg.xml"/>
        <connection-files value="arterial.con.xml"/>
        <tllogic-files value="arterial.tll.xml"/>
        <type-files value="arterial.typ.xml"/>
    </input>

    <output>
        <output-file value="arterial.net.xml"/>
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

    <type id="E_in" priority="2" numLanes="4" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="3" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_in" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_in" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="2" numLanes="4" speed="16.67" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="2" numLanes="3" speed="16.67" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.40" width="2.00" shape="150.00,12.80 150.00,14.80 150.00,-11.60 150.00,-9.60"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="-8.00,16.80 -8.35,12.95 -9.40,10.20 -9.60,10.01"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.73" width="3.20" shape="-8.00,16.80 -7.50,6.54 -6.40,-0.70 -5.30,-7.60 -4.80,-16.80"/>
        <lane id=":J_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.73" width="3.20" shape="-4.80,16.80 -4.30,6.54 -3.20,-0.70 -2.10,-7.60 -1.60,-16.80"/>
        <lane id=":J_1_2" index="2" disallow="pedestrian" speed="13.89" length="33.73" width="3.20" shape="-1.60,16.80 -1.60,-16.80"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="10.88" length="6.03" width="3.20" shape="-1.60,16.80 -0.89,10.82"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="-9.60,10.01 -11.15,8.55 -13.60,8.00"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="10.88" length="21.12" width="3.20" shape="-0.89,10.82 -0.65,8.75 2.20,3.00 6.95,-0.45 13.60,-1.60"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="13.60,11.20 9.75,11.55 7.00,12.60 6.81,12.80"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="16.67" length="27.20" width="3.20" shape="13.60,8.00 -13.60,8.00"/>
        <lane id=":J_6_1" index="1" disallow="pedestrian" speed="16.67" length="27.20" width="3.20" shape="13.60,4.80 -13.60,4.80"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="10.88" length="23.12" width="3.20" shape="13.60,1.60 6.95,0.45 2.20,-3.00 -0.65,-8.75 -1.13,-12.80"/>
    </edge>
    <edge id=":J_20" function="internal">
        <lane id=":J_20_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="6.81,12.80 5.35,14.35 4.80,16.80"/>
    </edge>
    <edge id=":J_21" function="internal">
        <lane id=":J_21_0" index="0" disallow="pedestrian" speed="10.88" length="4.03" width="3.20" shape="-1.13,-12.80 -1.60,-16.80"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="8.00,-16.80 8.35,-12.95 9.40,-10.20 9.60,-10.01"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="13.89" length="33.73" width="3.20" shape="8.00,-16.80 7.50,-6.54 6.40,0.70 5.30,7.60 4.80,16.80"/>
        <lane id=":J_10_1" index="1" disallow="pedestrian" speed="13.89" length="33.73" width="3.20" shape="4.80,-16.80 4.30,-6.54 3.20,0.70 2.10,7.60 1.60,16.80"/>
        <lane id=":J_10_2" index="2" disallow="pedestrian" speed="13.89" length="33.73" width="3.20" shape="1.60,-16.80 1.60,16.80"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="10.88" length="6.03" width="3.20" shape="1.60,-16.80 0.89,-10.82"/>
    </edge>
    <edge id=":J_22" function="internal">
        <lane id=":J_22_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="9.60,-10.01 11.15,-8.55 13.60,-8.00"/>
    </edge>
    <edge id=":J_23" function="internal">
        <lane id=":J_23_0" index="0" disallow="pedestrian" speed="10.88" length="21.12" width="3.20" shape="0.89,-10.82 0.65,-8.75 -2.20,-3.00 -6.95,0.45 -13.60,1.60"/>
    </edge>
    <edge id=":J_14" function="internal">
        <lane id=":J_14_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="-13.60,-11.20 -9.75,-11.55 -7.00,-12.60 -6.81,-12.80"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="16.67" length="27.20" width="3.20" shape="-13.60,-8.00 13.60,-8.00"/>
        <lane id=":J_15_1" index="1" disallow="pedestrian" speed="16.67" length="27.20" width="3.20" shape="-13.60,-4.80 13.60,-4.80"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="10.88" length="23.12" width="3.20" shape="-13.60,-1.60 -6.95,-0.45 -2.20,3.00 0.65,8.75 1.13,12.80"/>
    </edge>
    <edge id=":J_24" function="internal">
        <lane id=":J_24_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="-6.81,-12.80 -5.35,-14.35 -4.80,-16.80"/>
    </edge>
    <edge id=":J_25" function="internal">
        <lane id=":J_25_0" index="0" disallow="pedestrian" speed="10.88" length="4.03" width="3.20" shape="1.13,12.80 1.60,16.80"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="6.40,14.80 -9.60,14.80" outlineShape="6.50,16.80 -9.70,16.80 -9.71,14.60 -10.04,12.80 -9.60,12.80 6.40,12.80 8.72,13.60 8.20,13.80 7.20,14.58 6.60,15.58"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2E E2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="11.60,-9.60 11.60,12.80" outlineShape="13.60,-9.70 13.60,12.90 13.60,12.80 11.40,12.91 9.60,13.24 9.60,12.80 9.60,-9.60 10.40,-11.92 10.60,-11.40 11.38,-10.40 12.38,-9.80"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="-6.40,-14.80 9.60,-14.80" outlineShape="-6.50,-16.80 9.70,-16.80 9.71,-14.60 10.04,-12.80 9.60,-12.80 -6.40,-12.80 -8.72,-13.60 -8.20,-13.80 -7.20,-14.58 -6.60,-15.58"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="J2W W2J">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="22.40" width="4.00" shape="-11.60,9.60 -11.60,-12.80" outlineShape="-13.60,9.70 -13.60,-12.90 -13.60,-12.80 -11.40,-12.91 -9.60,-13.24 -9.60,-12.80 -9.60,9.60 -10.40,11.92 -10.60,11.40 -11.38,10.40 -12.38,9.80"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="-13.60,9.60 -13.60,11.60 -11.60,16.80 -9.60,16.80 -9.71,14.60 -10.04,12.80 -10.60,11.40 -11.38,10.40 -12.38,9.80"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="6.40,16.80 8.40,16.80 13.60,14.80 13.60,12.80 11.40,12.91 9.60,13.24 8.20,13.80 7.20,14.58 6.60,15.58"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="13.60,-9.60 13.60,-11.60 11.60,-16.80 9.60,-16.80 9.71,-14.60 10.04,-12.80 10.60,-11.40 11.38,-10.40 12.38,-9.80"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="-6.40,-16.80 -8.40,-16.80 -13.60,-14.80 -13.60,-12.80 -11.40,-12.91 -9.60,-13.24 -8.20,-13.80 -7.20,-14.58 -6.60,-15.58"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="-9.60,150.00 -11.60,150.00 8.40,150.00 6.40,150.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="9.60,-150.00 11.60,-150.00 -8.40,-150.00 -6.40,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.40" width="2.00" shape="-150.00,-12.80 -150.00,-14.80 -150.00,11.60 -150.00,9.60"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="16.67" length="136.40" width="2.00" shape="150.00,13.80 13.60,13.80"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="150.00,11.20 13.60,11.20"/>
        <lane id="E2J_2" index="2" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="150.00,8.00 13.60,8.00"/>
        <lane id="E2J_3" index="3" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="150.00,4.80 13.60,4.80"/>
        <lane id="E2J_4" index="4" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="150.00,1.60 13.60,1.60"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="16.67" length="136.40" width="2.00" shape="13.60,-10.60 150.00,-10.60"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="13.60,-8.00 150.00,-8.00"/>
        <lane id="J2E_2" index="2" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="13.60,-4.80 150.00,-4.80"/>
        <lane id="J2E_3" index="3" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="13.60,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="2" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="13.89" length="133.20" width="2.00" shape="7.40,16.80 7.40,150.00"/>
        <lane id="J2N_1" index="1" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="4.80,16.80 4.80,150.00"/>
        <lane id="J2N_2" index="2" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="1.60,16.80 1.60,150.00"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="13.89" length="133.20" width="2.00" shape="-7.40,-16.80 -7.40,-150.00"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="-4.80,-16.80 -4.80,-150.00"/>
        <lane id="J2S_2" index="2" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="-1.60,-16.80 -1.60,-150.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="16.67" length="136.40" width="2.00" shape="-13.60,10.60 -150.00,10.60"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="-13.60,8.00 -150.00,8.00"/>
        <lane id="J2W_2" index="2" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="-13.60,4.80 -150.00,4.80"/>
        <lane id="J2W_3" index="3" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="-13.60,1.60 -150.00,1.60"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="2" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="13.89" length="133.20" width="2.00" shape="-10.60,150.00 -10.60,16.80"/>
        <lane id="N2J_1" index="1" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="-8.00,150.00 -8.00,16.80"/>
        <lane id="N2J_2" index="2" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="-4.80,150.00 -4.80,16.80"/>
        <lane id="N2J_3" index="3" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="-1.60,150.00 -1.60,16.80"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="13.89" length="133.20" width="2.00" shape="10.60,-150.00 10.60,-16.80"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="8.00,-150.00 8.00,-16.80"/>
        <lane id="S2J_2" index="2" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="4.80,-150.00 4.80,-16.80"/>
        <lane id="S2J_3" index="3" disallow="pedestrian" speed="13.89" length="133.20" width="3.20" shape="1.60,-150.00 1.60,-16.80"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="16.67" length="136.40" width="2.00" shape="-150.00,-13.80 -13.60,-13.80"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="-150.00,-11.20 -13.60,-11.20"/>
        <lane id="W2J_2" index="2" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="-150.00,-8.00 -13.60,-8.00"/>
        <lane id="W2J_3" index="3" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="-150.00,-4.80 -13.60,-4.80"/>
        <lane id="W2J_4" index="4" disallow="pedestrian" speed="16.67" length="136.40" width="3.20" shape="-150.00,-1.60 -13.60,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="7"  state="rrrrrrrrGrrrrrrrrGrrrr" name="E+W lefts"/>
        <phase duration="5"  state="rrrrrrrrGrrrrrrrrGrrrr" name="E+W lefts, pedestrian clearance"/>
        <phase duration="3"  state="rrrrrrrryrrrrrrrryrrrr" name="E+W lefts yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="35" state="rrrrrgGGrrrrrrgGGrGrGr" name="E+W green"/>
        <phase duration="5"  state="rrrrrgGGrrrrrrgGGrrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="rrrrryyyrrrrrryyyrrrrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="gGGGgrrrrgGGGgrrrrrGrG" name="N+S green"/>
        <phase duration="5"  state="gGGGgrrrrgGGGgrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="J2E_0 J2E_1 J2E_2 J2E_3" intLanes="" shape="150.00,0.00 150.00,-11.60 150.00,0.00"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="N2J_0 N2J_1 N2J_2 N2J_3 E2J_0 E2J_1 E2J_2 E2J_3 E2J_4 S2J_0 S2J_1 S2J_2 S2J_3 W2J_0 W2J_1 W2J_2 W2J_3 W2J_4 :J_w1_0 :J_w2_0 :J_w3_0 :J_w0_0" intLanes=":J_18_0 :J_1_0 :J_1_1 :J_1_2 :J_19_0 :J_20_0 :J_6_0 :J_6_1 :J_21_0 :J_22_0 :J_10_0 :J_10_1 :J_10_2 :J_23_0 :J_24_0 :J_15_0 :J_15_1 :J_25_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0" shape="-11.60,16.80 8.40,16.80 8.98,15.69 9.70,15.30 10.71,15.02 12.01,14.86 13.60,14.80 13.60,-11.60 12.49,-12.18 12.10,-12.90 11.82,-13.91 11.66,-15.21 11.60,-16.80 -8.40,-16.80 -8.98,-15.69 -9.70,-15.30 -10.71,-15.02 -12.01,-14.86 -13.60,-14.80 -13.60,11.60 -12.49,12.18 -12.10,12.90 -11.82,13.91 -11.66,15.21">
        <request index="0"  response="1001000000000011000000" foes="1001000000000011000000" cont="1"/>
        <request index="1"  response="0101111100000111000000" foes="0101111110000111000000" cont="0"/>
        <request index="2"  response="0101111100000111001000" foes="0101111110000111001000" cont="0"/>
        <request index="3"  response="0101111100000111000000" foes="0101111110000111000100" cont="0"/>
        <request index="4"  response="0011100001110111000000" foes="0011100001110111000000" cont="1"/>
        <request index="5"  response="0011000000000000000000" foes="0011000001110000000000" cont="1"/>
        <request index="6"  response="1010100000000000010001" foes="1010100001110000011111" cont="0"/>
        <request index="7"  response="1010100000000000010000" foes="1010100001110000011111" cont="0"/>
        <request index="8"  response="0110011010000000010000" foes="0110011011110000011110" cont="1"/>
        <request index="9"  response="0110011000000000000000" foes="0110011000000000000000" cont="1"/>
        <request index="10" response="0101111000000111100000" foes="0101111000000111110000" cont="0"/>
        <request index="11" response="0101111001000111100000" foes="0101111001000111110000" cont="0"/>
        <request index="12" response="0101111000000111100000" foes="0101111000100111110000" cont="0"/>
        <request index="13" response="1100111000000100001110" foes="1100111000000100001110" cont="1"/>
        <request index="14" response="1100000000000000000000" foes="1100000000000000001110" cont="1"/>
        <request index="15" response="1010000010001100000000" foes="1010000011111100001110" cont="0"/>
        <request index="16" response="1010000010000100000000" foes="1010000011111100001110" cont="0"/>
        <request index="17" response="1001000010000011010000" foes="1001000011110011011110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100001110000111111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011000001111110000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000111111100001110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111110000011000001" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="J2N_0 J2N_1 J2N_2" intLanes="" shape="0.00,150.00 8.40,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="J2S_0 J2S_1 J2S_2" intLanes="" shape="0.00,-150.00 -8.40,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J2W_0 J2W_1 J2W_2 J2W_3" intLanes="" shape="-150.00,0.00 -150.00,11.60 -150.00,0.00"/>

    <junction id=":J_18_0" type="internal" x="-9.60" y="10.01" incLanes=":J_0_0" intLanes=":J_6_0 :J_6_1 :J_13_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_19_0" type="internal" x="-0.89" y="10.82" incLanes=":J_4_0 S2J_1 S2J_2 S2J_3" intLanes=":J_6_0 :J_6_1 :J_8_0 :J_9_0 :J_10_0 :J_10_1 :J_10_2 :J_15_0 :J_15_1 :J_17_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_20_0" type="internal" x="6.81" y="12.80" incLanes=":J_5_0" intLanes=":J_10_0 :J_10_1 :J_10_2 :J_17_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_21_0" type="internal" x="-1.13" y="-12.80" incLanes=":J_8_0" intLanes=":J_1_0 :J_1_1 :J_1_2 :J_4_0 :J_10_0 :J_10_1 :J_10_2 :J_13_0 :J_14_0 :J_15_0 :J_15_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_22_0" type="internal" x="9.60" y="-10.01" incLanes=":J_9_0" intLanes=":J_4_0 :J_15_0 :J_15_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_23_0" type="internal" x="0.89" y="-10.82" incLanes=":J_13_0 N2J_1 N2J_2 N2J_3" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_1_2 :J_6_0 :J_6_1 :J_8_0 :J_15_0 :J_15_1 :J_17_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_24_0" type="internal" x="-6.81" y="-12.80" incLanes=":J_14_0" intLanes=":J_1_0 :J_1_1 :J_1_2 :J_8_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_25_0" type="internal" x="1.13" y="12.80" incLanes=":J_17_0" intLanes=":J_1_0 :J_1_1 :J_1_2 :J_4_0 :J_5_0 :J_6_0 :J_6_1 :J_10_0 :J_10_1 :J_10_2 :J_13_0 :J_c0_0 :J_c3_0"/>

    <connection from="E2J" to="J2N" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="r" state="o"/>
    <connection from="E2J" to="J2W" fromLane="2" toLane="1" via=":J_6_0" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="E2J" to="J2W" fromLane="3" toLane="2" via=":J_6_1" tl="J" linkIndex="7" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="4" toLane="2" via=":J_8_0" tl="J" linkIndex="8" dir="l" state="o"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="N2J" to="J2S" fromLane="2" toLane="2" via=":J_1_1" tl="J" linkIndex="2" dir="s" state="o"/>
    <connection from="N2J" to="J2S" fromLane="3" toLane="2" via=":J_1_2" tl="J" linkIndex="3" dir="s" state="o"/>
    <connection from="N2J" to="J2E" fromLane="3" toLane="3" via=":J_4_0" tl="J" linkIndex="4" dir="l" state="o"/>
    <connection from="S2J" to="J2E" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="r" state="o"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_10_0" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="S2J" to="J2N" fromLane="2" toLane="2" via=":J_10_1" tl="J" linkIndex="11" dir="s" state="o"/>
    <connection from="S2J" to="J2N" fromLane="3" toLane="2" via=":J_10_2" tl="J" linkIndex="12" dir="s" state="o"/>
    <connection from="S2J" to="J2W" fromLane="3" toLane="3" via=":J_13_0" tl="J" linkIndex="13" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_14_0" tl="J" linkIndex="14" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="2" toLane="1" via=":J_15_0" tl="J" linkIndex="15" dir="s" state="o"/>
    <connection from="W2J" to="J2E" fromLane="3" toLane="2" via=":J_15_1" tl="J" linkIndex="16" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="4" toLane="2" via=":J_17_0" tl="J" linkIndex="17" dir="l" state="o"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" via=":J_18_0" dir="r" state="m"/>
    <connection from=":J_18" to="J2W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J_4" to="J2E" fromLane="0" toLane="3" via=":J_19_0" dir="l" state="m"/>
    <connection from=":J_19" to="J2E" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J_5" to="J2N" fromLane="0" toLane="1" via=":J_20_0" dir="r" state="m"/>
    <connection from=":J_20" to="J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_6" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_6" to="J2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_8" to="J2S" fromLane="0" toLane="2" via=":J_21_0" dir="l" state="m"/>
    <connection from=":J_21" to="J2S" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_9" to="J2E" fromLane="0" toLane="1" via=":J_22_0" dir="r" state="m"/>
    <connection from=":J_22" to="J2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_10" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_10" to="J2N" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_10" to="J2N" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":J_13" to="J2W" fromLane="0" toLane="3" via=":J_23_0" dir="l" state="m"/>
    <connection from=":J_23" to="J2W" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":J_14" to="J2S" fromLane="0" toLane="1" via=":J_24_0" dir="r" state="m"/>
    <connection from=":J_24" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_15" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_15" to="J2E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_17" to="J2N" fromLane="0" toLane="2" via=":J_25_0" dir="l" state="m"/>
    <connection from=":J_25" to="J2N" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c3" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c3" fromLane="0" toLane="0" tl="J" linkIndex="21" dir="s" state="M"/>
    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="18" dir="s" state="M"/>
    <connection from=":J_w1" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="19" dir="s" state="M"/>
    <connection from=":J_w2" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="20" dir="s" state="M"/>
    <connection from=":J_w3" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
