<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:18.786267+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="skewed.nod.xml"/>
        <edge-files value="skewed.edg.xml"/>
        <connection-files value="skewed.con.xml"/>
        <tllogic-files value="skewed.tll.xml"/>
        <type-files value="skewed.typ.xml"/>
    </input>

    <output>
        <output-file value="skewed.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-150.00,-140.95,150.00,140.95" origBoundary="-150.00,-140.95,150.00,140.95" projParameter="!"/>

    <type id="E_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="150.00,6.40 150.00,8.40 150.00,-8.40 150.00,-6.40"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="10.56" length="14.65" width="3.20" shape="0.28,14.79 -1.98,10.42 -5.11,7.30 -9.12,5.42 -10.00,5.31"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.99" width="3.20" shape="0.28,14.79 -9.30,-11.51"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="9.09" length="19.56" width="3.20" shape="3.28,13.70 1.86,7.01 3.18,2.22 7.22,-0.64 10.00,-1.04"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian" speed="10.56" length="4.03" width="3.20" shape="-10.00,5.31 -14.00,4.80"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="9.09" length="4.04" width="3.20" shape="10.00,-1.04 14.00,-1.60"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="6.22" length="6.09" width="3.20" shape="14.00,4.80 11.02,5.22 9.25,6.48 9.01,7.36"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="13.89" length="27.99" width="3.20" shape="14.00,4.80 -14.00,4.80"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="12.51" length="22.52" width="3.20" shape="14.00,1.60 7.06,0.71 1.37,-1.95 -3.08,-6.39 -4.44,-9.02"/>
    </edge>
    <edge id=":J_14" function="internal">
        <lane id=":J_14_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" width="3.20" shape="9.01,7.36 8.68,8.57 9.30,11.51"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="12.51" length="4.03" width="3.20" shape="-4.44,-9.02 -6.29,-12.61"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="10.56" length="14.65" width="3.20" shape="-0.28,-14.79 1.98,-10.42 5.11,-7.30 9.12,-5.42 10.00,-5.31"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="13.89" length="27.99" width="3.20" shape="-0.28,-14.79 9.30,11.51"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="9.09" length="19.56" width="3.20" shape="-3.28,-13.70 -1.86,-7.01 -3.18,-2.22 -7.22,0.64 -10.00,1.04"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="10.56" length="4.03" width="3.20" shape="10.00,-5.31 14.00,-4.80"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="9.09" length="4.04" width="3.20" shape="-10.00,1.04 -14.00,1.60"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="6.22" length="6.09" width="3.20" shape="-14.00,-4.80 -11.02,-5.22 -9.25,-6.48 -9.01,-7.36"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="13.89" length="27.99" width="3.20" shape="-14.00,-4.80 14.00,-4.80"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="12.51" length="22.52" width="3.20" shape="-14.00,-1.60 -7.06,-0.71 -1.37,1.95 3.08,6.39 4.44,9.02"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="6.22" length="4.26" width="3.20" shape="-9.01,-7.36 -8.68,-8.57 -9.30,-11.51"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="12.51" length="4.03" width="3.20" shape="4.44,9.02 6.29,12.61"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="10.12,9.08 -1.91,13.46" outlineShape="10.89,10.93 -1.23,15.34 -2.49,12.61 -3.09,11.76 -2.60,11.58 9.43,7.20 11.48,6.91 10.77,7.54 10.42,8.43 10.43,9.57"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2E E2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="12.00,-6.40 12.00,6.40" outlineShape="14.00,-6.50 14.00,6.40 12.56,6.53 11.48,6.91 10.77,7.54 10.42,8.43 10.00,6.40 10.00,-6.40 10.00,-6.93 11.00,-6.65"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-10.12,-9.08 1.91,-13.46" outlineShape="-10.89,-10.93 1.23,-15.34 2.49,-12.61 3.09,-11.76 2.60,-11.58 -9.43,-7.20 -11.48,-6.91 -10.77,-7.54 -10.42,-8.43 -10.43,-9.57"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="J2W W2J">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-12.00,6.40 -12.00,-6.40" outlineShape="-14.00,6.50 -14.00,-6.40 -12.56,-6.53 -11.48,-6.91 -10.77,-7.54 -10.42,-8.43 -10.00,-6.40 -10.00,6.40 -10.00,6.93 -11.00,6.65"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.71" width="4.00" shape="-14.00,6.40 -14.00,8.40 -3.11,16.03 -1.23,15.34 -2.49,12.61 -4.09,10.37 -6.05,8.64 -8.35,7.39 -11.00,6.65"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="10.80,10.96 12.68,10.28 14.00,8.40 14.00,6.40 12.56,6.53 11.48,6.91 10.77,7.54 10.42,8.43 10.43,9.57"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.71" width="4.00" shape="14.00,-6.40 14.00,-8.40 3.11,-16.03 1.23,-15.34 2.49,-12.61 4.09,-10.37 6.05,-8.64 8.35,-7.39 11.00,-6.65"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="-10.80,-10.96 -12.68,-10.28 -14.00,-8.40 -14.00,-6.40 -12.56,-6.53 -11.48,-6.91 -10.77,-7.54 -10.42,-8.43 -10.43,-9.57"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="45.29,143.14 43.41,143.82 59.19,138.08 57.31,138.76"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-45.29,-143.14 -43.41,-143.82 -59.19,-138.08 -57.31,-138.76"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-150.00,-6.40 -150.00,-8.40 -150.00,8.40 -150.00,6.40"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="150.00,7.40 14.00,7.40"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="150.00,4.80 14.00,4.80"/>
        <lane id="E2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="150.00,1.60 14.00,1.60"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="14.00,-7.40 150.00,-7.40"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="14.00,-4.80 150.00,-4.80"/>
        <lane id="J2E_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="14.00,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="2" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="11.74,10.62 58.25,138.42"/>
        <lane id="J2N_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="9.30,11.51 55.81,139.31"/>
        <lane id="J2N_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="6.29,12.61 52.80,140.40"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="-11.74,-10.62 -58.25,-138.42"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-9.30,-11.51 -55.81,-139.31"/>
        <lane id="J2S_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-6.29,-12.61 -52.80,-140.40"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="-14.00,7.40 -150.00,7.40"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-14.00,4.80 -150.00,4.80"/>
        <lane id="J2W_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-14.00,1.60 -150.00,1.60"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="2" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="44.35,143.48 -2.17,15.68"/>
        <lane id="N2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="46.79,142.59 0.28,14.79"/>
        <lane id="N2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="49.80,141.50 3.28,13.70"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="-44.35,-143.48 2.17,-15.68"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-46.79,-142.59 -0.28,-14.79"/>
        <lane id="S2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-49.80,-141.50 -3.28,-13.70"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="-150.00,-7.40 -14.00,-7.40"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-150.00,-4.80 -14.00,-4.80"/>
        <lane id="W2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.00" width="3.20" shape="-150.00,-1.60 -14.00,-1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="5"  state="rrrrrGrrrrrGrrrr" name="E+W lefts"/>
        <phase duration="5"  state="rrrrrGrrrrrGrrrr" name="E+W lefts, pedestrian clearance"/>
        <phase duration="3"  state="rrrrryrrrrryrrrr" name="E+W lefts yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="rrrgGrrrrgGrGrGr" name="E+W green"/>
        <phase duration="5"  state="rrrgGrrrrgGrrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="rrryyrrrryyrrrrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="5"  state="rrGrrrrrGrrrrrrr" name="N+S lefts"/>
        <phase duration="5"  state="rrGrrrrrGrrrrrrr" name="N+S lefts, pedestrian clearance"/>
        <phase duration="3"  state="rryrrrrryrrrrrrr" name="N+S lefts yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="20" state="gGrrrrgGrrrrrGrG" name="N+S green"/>
        <phase duration="5"  state="gGrrrrgGrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3"  state="yyrrrryyrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="J2E_0 J2E_1 J2E_2" intLanes="" shape="150.00,0.00 150.00,-8.40 150.00,0.00"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="N2J_0 N2J_1 N2J_2 E2J_0 E2J_1 E2J_2 S2J_0 S2J_1 S2J_2 W2J_0 W2J_1 W2J_2 :J_w1_0 :J_w2_0 :J_w3_0 :J_w0_0" intLanes=":J_12_0 :J_1_0 :J_13_0 :J_14_0 :J_4_0 :J_15_0 :J_16_0 :J_7_0 :J_17_0 :J_18_0 :J_10_0 :J_19_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0" shape="-3.11,16.03 12.68,10.28 12.52,9.24 12.67,8.87 12.96,8.61 13.40,8.45 14.00,8.40 14.00,-8.40 11.44,-8.61 9.18,-9.25 7.22,-10.31 5.55,-11.79 4.18,-13.70 3.11,-16.03 -12.68,-10.28 -12.52,-9.24 -12.67,-8.87 -12.96,-8.61 -13.40,-8.45 -14.00,-8.40 -14.00,8.40 -11.44,8.61 -9.18,9.25 -7.22,10.31 -5.55,11.79 -4.18,13.70">
        <request index="0"  response="1001000000010000" foes="1001000000010000" cont="1"/>
        <request index="1"  response="0101111100010000" foes="0101111100010000" cont="0"/>
        <request index="2"  response="0011100010110000" foes="0011100010110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011000010000000" cont="1"/>
        <request index="4"  response="1010100000000101" foes="1010100010000111" cont="0"/>
        <request index="5"  response="0110010100000100" foes="0110010110000100" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000000" cont="1"/>
        <request index="7"  response="0101010000111100" foes="0101010000111100" cont="0"/>
        <request index="8"  response="1100110000100010" foes="1100110000100010" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000000010" cont="1"/>
        <request index="10" response="1010000101100000" foes="1010000111100010" cont="0"/>
        <request index="11" response="1001000100010100" foes="1001000100010110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="51.30" y="140.95" incLanes="J2N_0 J2N_1 J2N_2" intLanes="" shape="51.30,140.95 59.19,138.08 51.30,140.95"/>
    <junction id="S" type="dead_end" x="-51.30" y="-140.95" incLanes="J2S_0 J2S_1 J2S_2" intLanes="" shape="-51.30,-140.95 -59.19,-138.08 -51.30,-140.95"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="J2W_0 J2W_1 J2W_2" intLanes="" shape="-150.00,0.00 -150.00,8.40 -150.00,0.00"/>

    <junction id=":J_12_0" type="internal" x="-10.00" y="5.31" incLanes=":J_0_0" intLanes=":J_4_0 :J_8_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_13_0" type="internal" x="10.00" y="-1.04" incLanes=":J_2_0" intLanes=":J_4_0 :J_5_0 :J_6_0 :J_7_0 :J_10_0 :J_11_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_14_0" type="internal" x="9.01" y="7.36" incLanes=":J_3_0" intLanes=":J_7_0 :J_11_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_15_0" type="internal" x="-4.44" y="-9.02" incLanes=":J_5_0" intLanes=":J_1_0 :J_2_0 :J_7_0 :J_8_0 :J_9_0 :J_10_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_16_0" type="internal" x="10.00" y="-5.31" incLanes=":J_6_0" intLanes=":J_2_0 :J_10_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_17_0" type="internal" x="-10.00" y="1.04" incLanes=":J_8_0" intLanes=":J_0_0 :J_1_0 :J_4_0 :J_5_0 :J_10_0 :J_11_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_18_0" type="internal" x="-9.01" y="-7.36" incLanes=":J_9_0" intLanes=":J_1_0 :J_5_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_19_0" type="internal" x="4.44" y="9.02" incLanes=":J_11_0" intLanes=":J_1_0 :J_2_0 :J_3_0 :J_4_0 :J_7_0 :J_8_0 :J_c0_0 :J_c3_0"/>

    <connection from="E2J" to="J2N" fromLane="1" toLane="1" via=":J_3_0" tl="J" linkIndex="3" dir="r" state="o"/>
    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="2" toLane="2" via=":J_5_0" tl="J" linkIndex="5" dir="l" state="o"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="N2J" to="J2E" fromLane="2" toLane="2" via=":J_2_0" tl="J" linkIndex="2" dir="l" state="o"/>
    <connection from="S2J" to="J2E" fromLane="1" toLane="1" via=":J_6_0" tl="J" linkIndex="6" dir="r" state="o"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_7_0" tl="J" linkIndex="7" dir="s" state="o"/>
    <connection from="S2J" to="J2W" fromLane="2" toLane="2" via=":J_8_0" tl="J" linkIndex="8" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_10_0" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="2" toLane="2" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>

    <connection from=":J_0" to="J2W" fromLane="0" toLane="1" via=":J_12_0" dir="r" state="m"/>
    <connection from=":J_12" to="J2W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_2" to="J2E" fromLane="0" toLane="2" via=":J_13_0" dir="l" state="m"/>
    <connection from=":J_13" to="J2E" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_3" to="J2N" fromLane="0" toLane="1" via=":J_14_0" dir="r" state="m"/>
    <connection from=":J_14" to="J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_4" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_5" to="J2S" fromLane="0" toLane="2" via=":J_15_0" dir="l" state="m"/>
    <connection from=":J_15" to="J2S" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_6" to="J2E" fromLane="0" toLane="1" via=":J_16_0" dir="r" state="m"/>
    <connection from=":J_16" to="J2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_7" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_8" to="J2W" fromLane="0" toLane="2" via=":J_17_0" dir="l" state="m"/>
    <connection from=":J_17" to="J2W" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_9" to="J2S" fromLane="0" toLane="1" via=":J_18_0" dir="r" state="m"/>
    <connection from=":J_18" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_10" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_11" to="J2N" fromLane="0" toLane="2" via=":J_19_0" dir="l" state="m"/>
    <connection from=":J_19" to="J2N" fromLane="0" toLane="2" dir="l" state="m"/>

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
