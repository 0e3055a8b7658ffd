<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T05:41:00.885371+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/scenarios/intersection/intersection.nod.xml"/>
        <edge-files value="/work/main/scenarios/intersection/intersection.edg.xml"/>
        <connection-files value="/work/main/scenarios/intersection/intersection.con.xml"/>
        <tllogic-files value="/work/main/scenarios/intersection/intersection.tll.xml"/>
        <type-files value="/work/main/scenarios/intersection/intersection.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/scenarios/intersection/intersection.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-120.00,-120.00,120.00,120.00" origBoundary="-120.00,-120.00,120.00,120.00" projParameter="!"/>

    <type id="urban3" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-8.00,13.60 -8.35,11.15 -9.40,9.40 -9.60,9.28"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="-8.00,13.60 -8.00,-13.60"/>
        <lane id=":C_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="-4.80,13.60 -4.80,-13.60"/>
        <lane id=":C_1_2" index="2" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="-1.60,13.60 -1.60,-13.60"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian" speed="10.36" length="5.01" width="3.20" shape="-1.60,13.60 -0.89,8.64"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-9.60,9.28 -11.15,8.35 -13.60,8.00"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" disallow="pedestrian" speed="10.36" length="19.50" width="3.20" shape="-0.89,8.64 -0.65,6.95 2.20,2.20 6.95,-0.65 13.60,-1.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="13.60,8.00 11.15,8.35 9.40,9.40 9.28,9.60"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="13.60,8.00 -13.60,8.00"/>
        <lane id=":C_6_1" index="1" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="13.60,4.80 -13.60,4.80"/>
        <lane id=":C_6_2" index="2" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="13.60,1.60 -13.60,1.60"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian" speed="10.36" length="5.01" width="3.20" shape="13.60,1.60 8.64,0.89"/>
    </edge>
    <edge id=":C_22" function="internal">
        <lane id=":C_22_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="9.28,9.60 8.35,11.15 8.00,13.60"/>
    </edge>
    <edge id=":C_23" function="internal">
        <lane id=":C_23_0" index="0" disallow="pedestrian" speed="10.36" length="19.50" width="3.20" shape="8.64,0.89 6.95,0.65 2.20,-2.20 -0.65,-6.95 -1.60,-13.60"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="8.00,-13.60 8.35,-11.15 9.40,-9.40 9.60,-9.28"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="8.00,-13.60 8.00,13.60"/>
        <lane id=":C_11_1" index="1" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="4.80,-13.60 4.80,13.60"/>
        <lane id=":C_11_2" index="2" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="1.60,-13.60 1.60,13.60"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" disallow="pedestrian" speed="10.36" length="5.01" width="3.20" shape="1.60,-13.60 0.89,-8.64"/>
    </edge>
    <edge id=":C_24" function="internal">
        <lane id=":C_24_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="9.60,-9.28 11.15,-8.35 13.60,-8.00"/>
    </edge>
    <edge id=":C_25" function="internal">
        <lane id=":C_25_0" index="0" disallow="pedestrian" speed="10.36" length="19.50" width="3.20" shape="0.89,-8.64 0.65,-6.95 -2.20,-2.20 -6.95,0.65 -13.60,1.60"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-13.60,-8.00 -11.15,-8.35 -9.40,-9.40 -9.28,-9.60"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="-13.60,-8.00 13.60,-8.00"/>
        <lane id=":C_16_1" index="1" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="-13.60,-4.80 13.60,-4.80"/>
        <lane id=":C_16_2" index="2" disallow="pedestrian" speed="13.89" length="27.20" width="3.20" shape="-13.60,-1.60 13.60,-1.60"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" disallow="pedestrian" speed="10.36" length="5.01" width="3.20" shape="-13.60,-1.60 -8.64,-0.89"/>
    </edge>
    <edge id=":C_26" function="internal">
        <lane id=":C_26_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-9.28,-9.60 -8.35,-11.15 -8.00,-13.60"/>
    </edge>
    <edge id=":C_27" function="internal">
        <lane id=":C_27_0" index="0" disallow="pedestrian" speed="10.36" length="19.50" width="3.20" shape="-8.64,-0.89 -6.95,-0.65 -2.20,2.20 0.65,6.95 1.60,13.60"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="C2N N2C">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="9.60,11.60 -9.60,11.60" outlineShape="9.70,13.60 -9.60,13.60 -13.60,9.60 -13.60,11.60 -11.60,13.60 -9.60,13.60 -13.60,9.60 13.60,9.60 12.38,9.71 11.38,10.04 10.60,10.60 10.04,11.38 9.71,12.38"/>
    </edge>
    <edge id=":C_c1" function="crossing" crossingEdges="C2E E2C">
        <lane id=":C_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="11.60,-9.60 11.60,9.60" outlineShape="13.60,-9.70 13.60,9.60 9.60,13.60 11.60,13.60 13.60,11.60 13.60,9.60 9.60,13.60 9.60,-13.60 9.71,-12.38 10.04,-11.38 10.60,-10.60 11.38,-10.04 12.38,-9.71"/>
    </edge>
    <edge id=":C_c2" function="crossing" crossingEdges="C2S S2C">
        <lane id=":C_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="-9.60,-11.60 9.60,-11.60" outlineShape="-9.70,-13.60 9.60,-13.60 13.60,-9.60 13.60,-11.60 11.60,-13.60 9.60,-13.60 13.60,-9.60 -13.60,-9.60 -12.38,-9.71 -11.38,-10.04 -10.60,-10.60 -10.04,-11.38 -9.71,-12.38"/>
    </edge>
    <edge id=":C_c3" function="crossing" crossingEdges="C2W W2C">
        <lane id=":C_c3_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="-11.60,9.60 -11.60,-9.60" outlineShape="-13.60,9.70 -13.60,-9.60 -9.60,-13.60 -11.60,-13.60 -13.60,-11.60 -13.60,-9.60 -9.60,-13.60 -9.60,13.60 -9.71,12.38 -10.04,11.38 -10.60,10.60 -11.38,10.04 -12.38,9.71"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-13.60,9.60 -13.60,11.60 -11.60,13.60 -9.60,13.60 -9.71,12.38 -10.04,11.38 -10.60,10.60 -11.38,10.04 -12.38,9.71"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="9.60,13.60 11.60,13.60 13.60,11.60 13.60,9.60 12.38,9.71 11.38,10.04 10.60,10.60 10.04,11.38 9.71,12.38"/>
    </edge>
    <edge id=":C_w2" function="walkingarea">
        <lane id=":C_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="13.60,-9.60 13.60,-11.60 11.60,-13.60 9.60,-13.60 9.71,-12.38 10.04,-11.38 10.60,-10.60 11.38,-10.04 12.38,-9.71"/>
    </edge>
    <edge id=":C_w3" function="walkingarea">
        <lane id=":C_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-9.60,-13.60 -11.60,-13.60 -13.60,-11.60 -13.60,-9.60 -12.38,-9.71 -11.38,-10.04 -10.60,-10.60 -10.04,-11.38 -9.71,-12.38"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="21.20" width="2.00" shape="120.00,9.60 120.00,11.60 120.00,-11.60 120.00,-9.60"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="21.20" width="2.00" shape="-9.60,120.00 -11.60,120.00 11.60,120.00 9.60,120.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="21.20" width="2.00" shape="9.60,-120.00 11.60,-120.00 -11.60,-120.00 -9.60,-120.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="21.20" width="2.00" shape="-120.00,-9.60 -120.00,-11.60 -120.00,11.60 -120.00,9.60"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="2" type="urban3">
        <lane id="C2E_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="13.60,-10.60 120.00,-10.60"/>
        <lane id="C2E_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="13.60,-8.00 120.00,-8.00"/>
        <lane id="C2E_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="13.60,-4.80 120.00,-4.80"/>
        <lane id="C2E_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="13.60,-1.60 120.00,-1.60"/>
    </edge>
    <edge id="C2N" from="C" to="N" priority="2" type="urban3">
        <lane id="C2N_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="10.60,13.60 10.60,120.00"/>
        <lane id="C2N_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="8.00,13.60 8.00,120.00"/>
        <lane id="C2N_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="4.80,13.60 4.80,120.00"/>
        <lane id="C2N_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="1.60,13.60 1.60,120.00"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="2" type="urban3">
        <lane id="C2S_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="-10.60,-13.60 -10.60,-120.00"/>
        <lane id="C2S_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-8.00,-13.60 -8.00,-120.00"/>
        <lane id="C2S_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-4.80,-13.60 -4.80,-120.00"/>
        <lane id="C2S_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-1.60,-13.60 -1.60,-120.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="2" type="urban3">
        <lane id="C2W_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="-13.60,10.60 -120.00,10.60"/>
        <lane id="C2W_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-13.60,8.00 -120.00,8.00"/>
        <lane id="C2W_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-13.60,4.80 -120.00,4.80"/>
        <lane id="C2W_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-13.60,1.60 -120.00,1.60"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="2" type="urban3">
        <lane id="E2C_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="120.00,10.60 13.60,10.60"/>
        <lane id="E2C_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="120.00,8.00 13.60,8.00"/>
        <lane id="E2C_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="120.00,4.80 13.60,4.80"/>
        <lane id="E2C_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="120.00,1.60 13.60,1.60"/>
    </edge>
    <edge id="N2C" from="N" to="C" priority="2" type="urban3">
        <lane id="N2C_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="-10.60,120.00 -10.60,13.60"/>
        <lane id="N2C_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-8.00,120.00 -8.00,13.60"/>
        <lane id="N2C_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-4.80,120.00 -4.80,13.60"/>
        <lane id="N2C_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-1.60,120.00 -1.60,13.60"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="2" type="urban3">
        <lane id="S2C_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="10.60,-120.00 10.60,-13.60"/>
        <lane id="S2C_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="8.00,-120.00 8.00,-13.60"/>
        <lane id="S2C_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="4.80,-120.00 4.80,-13.60"/>
        <lane id="S2C_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="1.60,-120.00 1.60,-13.60"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="2" type="urban3">
        <lane id="W2C_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="-120.00,-10.60 -13.60,-10.60"/>
        <lane id="W2C_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-120.00,-8.00 -13.60,-8.00"/>
        <lane id="W2C_2" index="2" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-120.00,-4.80 -13.60,-4.80"/>
        <lane id="W2C_3" index="3" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-120.00,-1.60 -13.60,-1.60"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="31" state="gGGGggrrrrgGGGggrrrrrGrG" name="NS green, NS pedestrians walk"/>
        <phase duration="5"  state="gGGGggrrrrgGGGggrrrrrrrr" name="NS green, pedestrian clearance"/>
        <phase duration="3"  state="gyyyygrrrrgyyyygrrrrrrrr" name="NS yellow"/>
        <phase duration="2"  state="grrrrgrrrrgrrrrgrrrrrrrr" name="all red"/>
        <phase duration="31" state="grrrrgGGGggrrrrgGGGgGrGr" name="EW green, EW pedestrians walk"/>
        <phase duration="5"  state="grrrrgGGGggrrrrgGGGgrrrr" name="EW green, pedestrian clearance"/>
        <phase duration="3"  state="grrrrgyyyygrrrrgyyyyrrrr" name="EW yellow"/>
        <phase duration="2"  state="grrrrgrrrrgrrrrgrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="N2C_0 N2C_1 N2C_2 N2C_3 E2C_0 E2C_1 E2C_2 E2C_3 S2C_0 S2C_1 S2C_2 S2C_3 W2C_0 W2C_1 W2C_2 W2C_3 :C_w1_0 :C_w2_0 :C_w3_0 :C_w0_0" intLanes=":C_20_0 :C_1_0 :C_1_1 :C_1_2 :C_21_0 :C_22_0 :C_6_0 :C_6_1 :C_6_2 :C_23_0 :C_24_0 :C_11_0 :C_11_1 :C_11_2 :C_25_0 :C_26_0 :C_16_0 :C_16_1 :C_16_2 :C_27_0 :C_c0_0 :C_c1_0 :C_c2_0 :C_c3_0" shape="-11.60,13.60 11.60,13.60 11.82,12.49 12.10,12.10 12.49,11.82 12.99,11.66 13.60,11.60 13.60,-11.60 12.49,-11.82 12.10,-12.10 11.82,-12.49 11.66,-12.99 11.60,-13.60 -11.60,-13.60 -11.82,-12.49 -12.10,-12.10 -12.49,-11.82 -12.99,-11.66 -13.60,-11.60 -13.60,11.60 -12.49,11.82 -12.10,12.10 -11.82,12.49 -11.66,12.99">
        <request index="0"  response="100100000000000111000000" foes="100100000000000111000000" cont="1"/>
        <request index="1"  response="010110000000000000000000" foes="010111111100001111000000" cont="0"/>
        <request index="2"  response="010110000000000000000000" foes="010111111100001111000000" cont="0"/>
        <request index="3"  response="010110000000001000000000" foes="010111111100001111000000" cont="0"/>
        <request index="4"  response="001110000011101000000000" foes="001111110011101111000000" cont="1"/>
        <request index="5"  response="001100000011100000000000" foes="001100000011100000000000" cont="1"/>
        <request index="6"  response="101000000111100000011111" foes="101010000111100000011111" cont="0"/>
        <request index="7"  response="101000000111100000011111" foes="101010000111100000011111" cont="0"/>
        <request index="8"  response="101000000111100000011111" foes="101010000111100000011111" cont="0"/>
        <request index="9"  response="011001110111100000011110" foes="011001110111100000011110" cont="1"/>
        <request index="10" response="011001110000000000000000" foes="011001110000000000000000" cont="1"/>
        <request index="11" response="010100000000001000000000" foes="010111110000001111110000" cont="0"/>
        <request index="12" response="010100000000001000000000" foes="010111110000001111110000" cont="0"/>
        <request index="13" response="010110000000001000000000" foes="010111110000001111110000" cont="0"/>
        <request index="14" response="110010000000001000001110" foes="110011110000001111001110" cont="1"/>
        <request index="15" response="110000000000000000001110" foes="110000000000000000001110" cont="1"/>
        <request index="16" response="101000000111110000011110" foes="101000000111111000011110" cont="0"/>
        <request index="17" response="101000000111110000011110" foes="101000000111111000011110" cont="0"/>
        <request index="18" response="101000000111110000011110" foes="101000000111111000011110" cont="0"/>
        <request index="19" response="100100000111100111011110" foes="100100000111100111011110" cont="1"/>
        <request index="20" response="000000000000000000000000" foes="000010000011100000111111" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000001110000011111110000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000001111111000001110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000011111100000111000001" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="120.00" y="0.00" incLanes="C2E_0 C2E_1 C2E_2 C2E_3" intLanes="" shape="120.00,0.00 120.00,-11.60 120.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="120.00" incLanes="C2N_0 C2N_1 C2N_2 C2N_3" intLanes="" shape="0.00,120.00 11.60,120.00 0.00,120.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-120.00" incLanes="C2S_0 C2S_1 C2S_2 C2S_3" intLanes="" shape="0.00,-120.00 -11.60,-120.00 0.00,-120.00"/>
    <junction id="W" type="dead_end" x="-120.00" y="0.00" incLanes="C2W_0 C2W_1 C2W_2 C2W_3" intLanes="" shape="-120.00,0.00 -120.00,11.60 -120.00,0.00"/>

    <junction id=":C_20_0" type="internal" x="-9.60" y="9.28" incLanes=":C_0_0" intLanes=":C_6_0 :C_6_1 :C_6_2 :C_14_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_21_0" type="internal" x="-0.89" y="8.64" incLanes=":C_4_0 S2C_1 S2C_2 S2C_3" intLanes=":C_6_0 :C_6_1 :C_6_2 :C_9_0 :C_10_0 :C_11_0 :C_11_1 :C_11_2 :C_16_0 :C_16_1 :C_16_2 :C_19_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_22_0" type="internal" x="9.28" y="9.60" incLanes=":C_5_0" intLanes=":C_11_0 :C_11_1 :C_11_2 :C_19_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_23_0" type="internal" x="8.64" y="0.89" incLanes=":C_9_0 W2C_1 W2C_2 W2C_3" intLanes=":C_1_0 :C_1_1 :C_1_2 :C_4_0 :C_11_0 :C_11_1 :C_11_2 :C_14_0 :C_15_0 :C_16_0 :C_16_1 :C_16_2 :C_c1_0 :C_c2_0"/>
    <junction id=":C_24_0" type="internal" x="9.60" y="-9.28" incLanes=":C_10_0" intLanes=":C_4_0 :C_16_0 :C_16_1 :C_16_2 :C_c1_0 :C_c2_0"/>
    <junction id=":C_25_0" type="internal" x="0.89" y="-8.64" incLanes=":C_14_0 N2C_1 N2C_2 N2C_3" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_1_2 :C_6_0 :C_6_1 :C_6_2 :C_9_0 :C_16_0 :C_16_1 :C_16_2 :C_19_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_26_0" type="internal" x="-9.28" y="-9.60" incLanes=":C_15_0" intLanes=":C_1_0 :C_1_1 :C_1_2 :C_9_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_27_0" type="internal" x="-8.64" y="-0.89" incLanes=":C_19_0 E2C_1 E2C_2 E2C_3" intLanes=":C_1_0 :C_1_1 :C_1_2 :C_4_0 :C_5_0 :C_6_0 :C_6_1 :C_6_2 :C_11_0 :C_11_1 :C_11_2 :C_14_0 :C_c0_0 :C_c3_0"/>

    <connection from="E2C" to="C2N" fromLane="1" toLane="1" via=":C_5_0" tl="C" linkIndex="5" dir="r" state="o"/>
    <connection from="E2C" to="C2W" fromLane="1" toLane="1" via=":C_6_0" tl="C" linkIndex="6" dir="s" state="o"/>
    <connection from="E2C" to="C2W" fromLane="2" toLane="2" via=":C_6_1" tl="C" linkIndex="7" dir="s" state="o"/>
    <connection from="E2C" to="C2W" fromLane="3" toLane="3" via=":C_6_2" tl="C" linkIndex="8" dir="s" state="o"/>
    <connection from="E2C" to="C2S" fromLane="3" toLane="3" via=":C_9_0" tl="C" linkIndex="9" dir="l" state="o"/>
    <connection from="N2C" to="C2W" fromLane="1" toLane="1" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="N2C" to="C2S" fromLane="1" toLane="1" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="N2C" to="C2S" fromLane="2" toLane="2" via=":C_1_1" tl="C" linkIndex="2" dir="s" state="o"/>
    <connection from="N2C" to="C2S" fromLane="3" toLane="3" via=":C_1_2" tl="C" linkIndex="3" dir="s" state="o"/>
    <connection from="N2C" to="C2E" fromLane="3" toLane="3" via=":C_4_0" tl="C" linkIndex="4" dir="l" state="o"/>
    <connection from="S2C" to="C2E" fromLane="1" toLane="1" via=":C_10_0" tl="C" linkIndex="10" dir="r" state="o"/>
    <connection from="S2C" to="C2N" fromLane="1" toLane="1" via=":C_11_0" tl="C" linkIndex="11" dir="s" state="o"/>
    <connection from="S2C" to="C2N" fromLane="2" toLane="2" via=":C_11_1" tl="C" linkIndex="12" dir="s" state="o"/>
    <connection from="S2C" to="C2N" fromLane="3" toLane="3" via=":C_11_2" tl="C" linkIndex="13" dir="s" state="o"/>
    <connection from="S2C" to="C2W" fromLane="3" toLane="3" via=":C_14_0" tl="C" linkIndex="14" dir="l" state="o"/>
    <connection from="W2C" to="C2S" fromLane="1" toLane="1" via=":C_15_0" tl="C" linkIndex="15" dir="r" state="o"/>
    <connection from="W2C" to="C2E" fromLane="1" toLane="1" via=":C_16_0" tl="C" linkIndex="16" dir="s" state="o"/>
    <connection from="W2C" to="C2E" fromLane="2" toLane="2" via=":C_16_1" tl="C" linkIndex="17" dir="s" state="o"/>
    <connection from="W2C" to="C2E" fromLane="3" toLane="3" via=":C_16_2" tl="C" linkIndex="18" dir="s" state="o"/>
    <connection from="W2C" to="C2N" fromLane="3" toLane="3" via=":C_19_0" tl="C" linkIndex="19" dir="l" state="o"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="1" via=":C_20_0" dir="r" state="m"/>
    <connection from=":C_20" to="C2W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_1" to="C2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C_4" to="C2E" fromLane="0" toLane="3" via=":C_21_0" dir="l" state="m"/>
    <connection from=":C_21" to="C2E" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C_5" to="C2N" fromLane="0" toLane="1" via=":C_22_0" dir="r" state="m"/>
    <connection from=":C_22" to="C2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_6" to="C2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_6" to="C2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_6" to="C2W" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C_9" to="C2S" fromLane="0" toLane="3" via=":C_23_0" dir="l" state="m"/>
    <connection from=":C_23" to="C2S" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C_10" to="C2E" fromLane="0" toLane="1" via=":C_24_0" dir="r" state="m"/>
    <connection from=":C_24" to="C2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_11" to="C2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_11" to="C2N" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_11" to="C2N" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C_14" to="C2W" fromLane="0" toLane="3" via=":C_25_0" dir="l" state="m"/>
    <connection from=":C_25" to="C2W" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":C_15" to="C2S" fromLane="0" toLane="1" via=":C_26_0" dir="r" state="m"/>
    <connection from=":C_26" to="C2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_16" to="C2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_16" to="C2E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_16" to="C2E" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":C_19" to="C2N" fromLane="0" toLane="3" via=":C_27_0" dir="l" state="m"/>
    <connection from=":C_27" to="C2N" fromLane="0" toLane="3" dir="l" state="m"/>

    <connection from=":C_c0" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c1" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c2" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c3" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c3" fromLane="0" toLane="0" tl="C" linkIndex="23" dir="s" state="M"/>
    <connection from=":C_w0" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2C" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="20" dir="s" state="M"/>
    <connection from=":C_w1" to="C2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2C" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w2" to=":C_c1" fromLane="0" toLane="0" tl="C" linkIndex="21" dir="s" state="M"/>
    <connection from=":C_w2" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2C" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w3" to=":C_c2" fromLane="0" toLane="0" tl="C" linkIndex="22" dir="s" state="M"/>
    <connection from=":C_w3" to="C2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2C" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="E2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
