<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:19.988176+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="offset.nod.xml"/>
        <edge-files value="offset.edg.xml"/>
        <connection-files value="offset.con.xml"/>
        <tllogic-files value="offset.tll.xml"/>
        <type-files value="offset.typ.xml"/>
    </input>

    <output>
        <output-file value="offset.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-149.79,-150.00,149.91,149.91" origBoundary="-149.79,-150.00,149.91,149.91" projParameter="!"/>

    <type id="E_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="149.69,11.63 149.62,13.62 150.31,-6.36 150.24,-4.36"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="6.49" length="9.09" width="3.20" shape="-4.32,13.91 -4.76,11.45 -5.88,9.74 -7.68,8.77 -10.17,8.54"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.17" width="3.20" shape="-4.32,13.91 -4.80,-13.31"/>
        <lane id=":J_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.17" width="3.20" shape="-1.12,13.80 -1.60,-13.31"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="9.67" length="6.76" width="3.20" shape="-1.12,13.80 -0.56,7.06"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="9.67" length="15.58" width="3.20" shape="-0.56,7.06 1.65,2.32 5.53,-0.44 11.06,-1.22"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="7.10" length="7.48" width="3.20" shape="10.83,5.18 8.29,5.63 6.52,7.18 5.61,9.56"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.50" width="3.20" shape="10.83,5.18 4.56,5.47 0.33,6.51 -3.90,7.73 -10.17,8.54"/>
        <lane id=":J_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.50" width="3.20" shape="10.94,1.98 4.59,2.27 0.30,3.31 -3.99,4.53 -10.34,5.35"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="10.04" length="8.94" width="3.20" shape="10.94,1.98 5.46,0.86 2.78,-1.13"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="7.10" length="4.04" width="3.20" shape="5.61,9.56 5.51,9.82 5.28,13.57"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="10.04" length="13.40" width="3.20" shape="2.78,-1.13 1.54,-2.06 -0.82,-6.79 -1.60,-13.31"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="6.82" length="9.75" width="3.20" shape="4.80,-13.31 5.20,-10.90 6.42,-9.15 8.44,-8.05 11.28,-7.61"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="13.89" length="26.95" width="3.20" shape="4.80,-13.31 5.28,13.57"/>
        <lane id=":J_9_1" index="1" disallow="pedestrian" speed="13.89" length="26.95" width="3.20" shape="1.60,-13.31 2.08,13.68"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="10.05" length="5.33" width="3.20" shape="1.60,-13.31 0.99,-8.02"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="10.05" length="16.76" width="3.20" shape="0.99,-8.02 0.84,-6.79 -1.43,-2.03 -5.21,0.95 -10.51,2.15"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian" speed="7.60" length="8.16" width="3.20" shape="-10.84,-4.24 -8.20,-4.92 -6.31,-6.67 -5.24,-9.31"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="13.89" length="22.32" width="3.20" shape="-10.84,-4.24 -4.24,-5.07 0.22,-6.29 4.68,-7.33 11.28,-7.61"/>
        <lane id=":J_13_1" index="1" disallow="pedestrian" speed="13.89" length="22.32" width="3.20" shape="-10.67,-1.04 -4.16,-1.87 0.24,-3.09 4.65,-4.13 11.17,-4.41"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="9.82" length="8.74" width="3.20" shape="-10.67,-1.04 -5.30,-0.36 -2.55,1.51"/>
    </edge>
    <edge id=":J_20" function="internal">
        <lane id=":J_20_0" index="0" disallow="pedestrian" speed="7.60" length="4.03" width="3.20" shape="-5.24,-9.31 -5.18,-9.46 -4.80,-13.31"/>
    </edge>
    <edge id=":J_21" function="internal">
        <lane id=":J_21_0" index="0" disallow="pedestrian" speed="9.82" length="13.47" width="3.20" shape="-2.55,1.51 -1.38,2.32 1.08,7.00 2.08,13.68"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="6.81,11.52 -5.99,11.96" outlineShape="6.88,13.52 -6.02,13.97 -6.07,12.74 -6.44,11.75 -7.03,10.99 -7.83,10.47 -8.15,10.38 -6.06,9.97 6.74,9.52 7.29,9.50 7.20,9.71 6.92,11.42"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-6.40,-11.31 6.40,-11.31" outlineShape="-6.50,-13.31 6.50,-13.31 6.54,-12.11 6.95,-11.11 7.63,-10.32 8.59,-9.74 9.83,-9.37 10.37,-9.31 -6.89,-9.31 -6.53,-11.10"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="-10.09,10.14 -9.98,12.14 -7.92,14.03 -5.92,13.96 -6.07,12.74 -6.44,11.75 -7.03,10.99 -7.83,10.47 -8.85,10.19"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.68" width="4.00" shape="6.88,13.52 8.87,13.45 10.71,8.78 10.78,6.78 9.52,6.93 8.50,7.46 7.73,8.39 7.20,9.71 6.92,11.42"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.12" width="4.00" shape="11.34,-9.21 11.41,-11.21 8.40,-13.31 6.40,-13.31 6.54,-12.11 6.95,-11.11 7.63,-10.32 8.59,-9.74 9.83,-9.37"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.35" width="4.00" shape="-6.40,-13.31 -8.40,-13.31 -11.03,-7.83 -10.92,-5.84 -9.54,-6.11 -8.41,-6.77 -7.53,-7.82 -6.90,-9.27 -6.53,-11.10"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-1.17,150.13 -3.16,150.20 13.62,149.62 11.63,149.69"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="6.40,-150.00 8.40,-150.00 -8.40,-150.00 -6.40,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="-150.12,1.46 -150.23,-0.54 -149.18,19.43 -149.29,17.44"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="13.89" length="138.99" width="2.00" shape="149.65,12.63 10.74,7.78"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="149.74,10.03 10.83,5.18"/>
        <lane id="E2J_2" index="2" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="149.85,6.83 10.94,1.98"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="13.89" length="138.99" width="2.00" shape="11.37,-10.21 150.28,-5.36"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="11.28,-7.61 150.19,-2.77"/>
        <lane id="J2E_2" index="2" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="11.17,-4.41 150.08,0.43"/>
        <lane id="J2E_3" index="3" disallow="pedestrian" speed="13.89" length="138.99" width="3.20" shape="11.06,-1.22 149.97,3.63"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="2" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="13.89" length="136.25" width="2.00" shape="7.87,13.48 12.63,149.65"/>
        <lane id="J2N_1" index="1" disallow="pedestrian" speed="13.89" length="136.25" width="3.20" shape="5.28,13.57 10.03,149.74"/>
        <lane id="J2N_2" index="2" disallow="pedestrian" speed="13.89" length="136.25" width="3.20" shape="2.08,13.68 6.83,149.85"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="13.89" length="136.69" width="2.00" shape="-7.40,-13.31 -7.40,-150.00"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="13.89" length="136.69" width="3.20" shape="-4.80,-13.31 -4.80,-150.00"/>
        <lane id="J2S_2" index="2" disallow="pedestrian" speed="13.89" length="136.69" width="3.20" shape="-1.60,-13.31 -1.60,-150.00"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="13.89" length="139.39" width="2.00" shape="-10.03,11.14 -149.24,18.44"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="13.89" length="139.39" width="3.20" shape="-10.17,8.54 -149.37,15.84"/>
        <lane id="J2W_2" index="2" disallow="pedestrian" speed="13.89" length="139.39" width="3.20" shape="-10.34,5.35 -149.54,12.64"/>
        <lane id="J2W_3" index="3" disallow="pedestrian" speed="13.89" length="139.39" width="3.20" shape="-10.51,2.15 -149.71,9.45"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="2" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="13.89" length="136.25" width="2.00" shape="-2.17,150.17 -6.92,14.00"/>
        <lane id="N2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.25" width="3.20" shape="0.43,150.08 -4.32,13.91"/>
        <lane id="N2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.25" width="3.20" shape="3.63,149.97 -1.12,13.80"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="13.89" length="136.69" width="2.00" shape="7.40,-150.00 7.40,-13.31"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.69" width="3.20" shape="4.80,-150.00 4.80,-13.31"/>
        <lane id="S2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.69" width="3.20" shape="1.60,-150.00 1.60,-13.31"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="13.89" length="139.39" width="2.00" shape="-150.18,0.46 -10.98,-6.83"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="13.89" length="139.39" width="3.20" shape="-150.04,3.06 -10.84,-4.24"/>
        <lane id="W2J_2" index="2" disallow="pedestrian" speed="13.89" length="139.39" width="3.20" shape="-149.87,6.25 -10.67,-1.04"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="gGGgrrrrgGGgrrrrrr" name="N+S green"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrr" name="N+S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="rrrrgGGgrrrrgGGgGG" name="E+W green"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="149.91" y="5.23" incLanes="J2E_0 J2E_1 J2E_2 J2E_3" intLanes="" shape="149.91,5.23 150.31,-6.36 149.91,5.23"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="N2J_0 N2J_1 N2J_2 E2J_0 E2J_1 E2J_2 S2J_0 S2J_1 S2J_2 W2J_0 W2J_1 W2J_2 :J_w1_0 :J_w3_0" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_16_0 :J_17_0 :J_5_0 :J_5_1 :J_18_0 :J_8_0 :J_9_0 :J_9_1 :J_19_0 :J_20_0 :J_13_0 :J_13_1 :J_21_0 :J_c0_0 :J_c1_0" shape="-7.92,14.03 8.87,13.45 9.00,10.82 9.25,9.91 9.62,9.27 10.10,8.89 10.71,8.78 11.41,-11.21 9.74,-11.49 9.15,-11.79 8.73,-12.19 8.48,-12.70 8.40,-13.31 -8.40,-13.31 -8.69,-10.33 -9.06,-9.27 -9.57,-8.50 -10.23,-8.02 -11.03,-7.83 -9.98,12.14 -8.87,12.30 -8.47,12.56 -8.18,12.93 -7.99,13.43">
        <request index="0"  response="010000000000000000" foes="010000000001100000" cont="0"/>
        <request index="1"  response="111001000000000000" foes="111111100011100000" cont="0"/>
        <request index="2"  response="111000000010000000" foes="111111100011100000" cont="0"/>
        <request index="3"  response="011000011010000000" foes="011000011011100000" cont="1"/>
        <request index="4"  response="010000011000000000" foes="010000011000000000" cont="1"/>
        <request index="5"  response="000000011000001111" foes="001000011000001111" cont="0"/>
        <request index="6"  response="000000011000001111" foes="001000011000001111" cont="0"/>
        <request index="7"  response="100110111000001110" foes="100110111000001110" cont="1"/>
        <request index="8"  response="100000000000000000" foes="100110000000000000" cont="0"/>
        <request index="9"  response="110000000010010000" foes="111110000011111000" cont="0"/>
        <request index="10" response="111000000010000000" foes="111110000011111000" cont="0"/>
        <request index="11" response="101000000010000110" foes="101110000010000110" cont="1"/>
        <request index="12" response="100000000000000110" foes="100000000000000110" cont="1"/>
        <request index="13" response="000000111100000110" foes="000000111110000110" cont="0"/>
        <request index="14" response="000000111100000110" foes="000000111110000110" cont="0"/>
        <request index="15" response="010000111001101110" foes="010000111001101110" cont="1"/>
        <request index="16" response="000000000000000000" foes="001000011000011111" cont="0"/>
        <request index="17" response="000000000000000000" foes="000001111110000110" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="5.23" y="149.91" incLanes="J2N_0 J2N_1 J2N_2" intLanes="" shape="5.23,149.91 13.62,149.62 5.23,149.91"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="J2S_0 J2S_1 J2S_2" intLanes="" shape="0.00,-150.00 -8.40,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-149.79" y="7.85" incLanes="J2W_0 J2W_1 J2W_2 J2W_3" intLanes="" shape="-149.79,7.85 -149.18,19.43 -149.79,7.85"/>

    <junction id=":J_16_0" type="internal" x="-0.56" y="7.06" incLanes=":J_3_0 S2J_1 S2J_2" intLanes=":J_5_0 :J_5_1 :J_7_0 :J_8_0 :J_9_0 :J_9_1 :J_13_0 :J_13_1 :J_15_0 :J_c0_0"/>
    <junction id=":J_17_0" type="internal" x="5.61" y="9.56" incLanes=":J_4_0" intLanes=":J_9_0 :J_9_1 :J_15_0 :J_c0_0"/>
    <junction id=":J_18_0" type="internal" x="2.78" y="-1.13" incLanes=":J_7_0 W2J_1 W2J_2" intLanes=":J_1_0 :J_1_1 :J_3_0 :J_9_0 :J_9_1 :J_11_0 :J_12_0 :J_13_0 :J_13_1 :J_c1_0"/>
    <junction id=":J_19_0" type="internal" x="0.99" y="-8.02" incLanes=":J_11_0 N2J_1 N2J_2" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_5_0 :J_5_1 :J_7_0 :J_13_0 :J_13_1 :J_15_0 :J_c1_0"/>
    <junction id=":J_20_0" type="internal" x="-5.24" y="-9.31" incLanes=":J_12_0" intLanes=":J_1_0 :J_1_1 :J_7_0 :J_c1_0"/>
    <junction id=":J_21_0" type="internal" x="-2.55" y="1.51" incLanes=":J_15_0 E2J_1 E2J_2" intLanes=":J_1_0 :J_1_1 :J_3_0 :J_4_0 :J_5_0 :J_5_1 :J_9_0 :J_9_1 :J_11_0 :J_c0_0"/>

    <connection from="E2J" to="J2N" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="r" state="o"/>
    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="s" state="o"/>
    <connection from="E2J" to="J2W" fromLane="2" toLane="2" via=":J_5_1" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="2" toLane="2" via=":J_7_0" tl="J" linkIndex="7" dir="l" state="o"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="N2J" to="J2S" fromLane="2" toLane="2" via=":J_1_1" tl="J" linkIndex="2" dir="s" state="o"/>
    <connection from="N2J" to="J2E" fromLane="2" toLane="3" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="S2J" to="J2E" fromLane="1" toLane="1" via=":J_8_0" tl="J" linkIndex="8" dir="r" state="o"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="s" state="o"/>
    <connection from="S2J" to="J2N" fromLane="2" toLane="2" via=":J_9_1" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="S2J" to="J2W" fromLane="2" toLane="3" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_12_0" tl="J" linkIndex="12" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_13_0" tl="J" linkIndex="13" dir="s" state="o"/>
    <connection from="W2J" to="J2E" fromLane="2" toLane="2" via=":J_13_1" tl="J" linkIndex="14" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="2" toLane="2" via=":J_15_0" tl="J" linkIndex="15" dir="l" state="o"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_1" to="J2S" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_3" to="J2E" fromLane="0" toLane="3" via=":J_16_0" dir="l" state="m"/>
    <connection from=":J_16" to="J2E" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":J_4" to="J2N" fromLane="0" toLane="1" via=":J_17_0" dir="r" state="m"/>
    <connection from=":J_17" to="J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_5" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_5" to="J2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_7" to="J2S" fromLane="0" toLane="2" via=":J_18_0" dir="l" state="m"/>
    <connection from=":J_18" to="J2S" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_8" to="J2E" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J_9" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_9" to="J2N" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_11" to="J2W" fromLane="0" toLane="3" via=":J_19_0" dir="l" state="m"/>
    <connection from=":J_19" to="J2W" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":J_12" to="J2S" fromLane="0" toLane="1" via=":J_20_0" dir="r" state="m"/>
    <connection from=":J_20" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_13" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_13" to="J2E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_15" to="J2N" fromLane="0" toLane="2" via=":J_21_0" dir="l" state="m"/>
    <connection from=":J_21" to="J2N" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="16" dir="s" state="M"/>
    <connection from=":J_w1" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="17" dir="s" state="M"/>
    <connection from=":J_w3" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
