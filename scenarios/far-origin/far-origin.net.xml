<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:21.049125+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="far-origin.nod.xml"/>
        <edge-files value="far-origin.edg.xml"/>
        <connection-files value="far-origin.con.xml"/>
        <tllogic-files value="far-origin.tll.xml"/>
        <type-files value="far-origin.typ.xml"/>
    </input>

    <output>
        <output-file value="far-origin.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="5090.57,-3319.43,5389.43,-3020.57" origBoundary="5090.57,-3319.43,5389.43,-3020.57" projParameter="!"/>

    <type id="E_in" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="E_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_in" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="N_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_in" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="S_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_in" priority="2" numLanes="3" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="W_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="5388.59,-3147.37 5388.42,-3145.37 5390.16,-3165.30 5389.99,-3163.31"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="5252.85,-3160.85 5248.99,-3160.83 5246.15,-3160.03 5245.95,-3159.84"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5252.85,-3160.85 5244.82,-3162.05 5239.44,-3163.62 5234.06,-3165.20 5226.03,-3166.40"/>
        <lane id=":J_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5253.13,-3164.03 5245.10,-3165.24 5239.72,-3166.81 5234.34,-3168.39 5226.31,-3169.59"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="10.36" length="20.47" width="3.20" shape="5253.41,-3167.22 5246.87,-3168.75 5242.38,-3172.00 5239.96,-3176.98 5239.81,-3179.65"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="5245.95,-3159.84 5244.36,-3158.43 5243.60,-3156.03"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="10.36" length="4.04" width="3.20" shape="5239.81,-3179.65 5239.59,-3183.69"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="5249.15,-3182.85 5249.17,-3178.99 5249.97,-3176.15 5250.16,-3175.95"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5249.15,-3182.85 5247.95,-3174.82 5246.38,-3169.44 5244.80,-3164.06 5243.60,-3156.03"/>
        <lane id=":J_5_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5245.97,-3183.13 5244.76,-3175.10 5243.19,-3169.72 5241.61,-3164.34 5240.41,-3156.31"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="10.36" length="6.91" width="3.20" shape="5242.78,-3183.41 5241.25,-3176.87 5241.14,-3176.71"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="5250.16,-3175.95 5251.57,-3174.36 5253.97,-3173.60"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="10.36" length="17.60" width="3.20" shape="5241.14,-3176.71 5238.00,-3172.38 5233.02,-3169.96 5226.31,-3169.59"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="5227.15,-3179.15 5231.01,-3179.17 5233.85,-3179.97 5234.05,-3180.16"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5227.15,-3179.15 5235.18,-3177.95 5240.56,-3176.38 5245.94,-3174.80 5253.97,-3173.60"/>
        <lane id=":J_9_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5226.87,-3175.97 5234.90,-3174.76 5240.28,-3173.19 5245.66,-3171.61 5253.69,-3170.41"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="10.36" length="20.47" width="3.20" shape="5226.59,-3172.78 5233.13,-3171.25 5237.62,-3168.00 5240.04,-3163.02 5240.19,-3160.35"/>
    </edge>
    <edge id=":J_20" function="internal">
        <lane id=":J_20_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="5234.05,-3180.16 5235.64,-3181.57 5236.40,-3183.97"/>
    </edge>
    <edge id=":J_21" function="internal">
        <lane id=":J_21_0" index="0" disallow="pedestrian" speed="10.36" length="4.04" width="3.20" shape="5240.19,-3160.35 5240.41,-3156.31"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="5230.85,-3157.15 5230.83,-3161.01 5230.03,-3163.85 5229.84,-3164.05"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5230.85,-3157.15 5232.05,-3165.18 5233.62,-3170.56 5235.20,-3175.94 5236.40,-3183.97"/>
        <lane id=":J_13_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" width="3.20" shape="5234.03,-3156.87 5235.24,-3164.90 5236.81,-3170.28 5238.39,-3175.66 5239.59,-3183.69"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="10.36" length="6.91" width="3.20" shape="5237.22,-3156.59 5238.75,-3163.13 5238.86,-3163.29"/>
    </edge>
    <edge id=":J_22" function="internal">
        <lane id=":J_22_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="5229.84,-3164.05 5228.43,-3165.64 5226.03,-3166.40"/>
    </edge>
    <edge id=":J_23" function="internal">
        <lane id=":J_23_0" index="0" disallow="pedestrian" speed="10.36" length="17.60" width="3.20" shape="5238.86,-3163.29 5242.00,-3167.62 5246.98,-3170.04 5253.69,-3170.41"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2E E2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="5252.11,-3175.36 5250.72,-3159.43" outlineShape="5254.11,-3175.19 5252.71,-3159.25 5250.51,-3159.33 5248.69,-3159.16 5248.73,-3159.60 5250.12,-3175.54 5251.12,-3177.78 5251.27,-3177.25 5251.96,-3176.18 5252.91,-3175.50"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2S S2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="5234.64,-3182.11 5250.57,-3180.72" outlineShape="5234.81,-3184.11 5250.75,-3182.71 5250.85,-3182.70 5250.75,-3182.71 5250.67,-3180.51 5250.84,-3178.69 5250.40,-3178.73 5234.46,-3180.12 5232.22,-3181.12 5232.75,-3181.27 5233.82,-3181.96 5234.50,-3182.91"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2W W2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="5227.89,-3164.64 5229.28,-3180.57" outlineShape="5225.89,-3164.81 5227.29,-3180.75 5229.49,-3180.67 5231.31,-3180.84 5231.27,-3180.40 5229.88,-3164.46 5228.88,-3162.22 5228.73,-3162.75 5228.04,-3163.82 5227.09,-3164.50"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="J2N N2J">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="5245.36,-3157.89 5229.43,-3159.28" outlineShape="5245.19,-3155.89 5229.25,-3157.29 5229.15,-3157.30 5229.25,-3157.29 5229.33,-3159.49 5229.16,-3161.31 5229.60,-3161.27 5245.54,-3159.88 5247.78,-3158.88 5247.25,-3158.73 5246.18,-3158.04 5245.50,-3157.09"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="5245.19,-3155.89 5247.18,-3155.72 5252.54,-3157.26 5252.71,-3159.25 5250.51,-3159.33 5248.69,-3159.16 5247.25,-3158.73 5246.18,-3158.04 5245.50,-3157.09"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="5254.11,-3175.19 5254.28,-3177.18 5252.74,-3182.54 5250.75,-3182.71 5250.67,-3180.51 5250.84,-3178.69 5251.27,-3177.25 5251.96,-3176.18 5252.91,-3175.50"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="5234.81,-3184.11 5232.82,-3184.28 5227.46,-3182.74 5227.29,-3180.75 5229.49,-3180.67 5231.31,-3180.84 5232.75,-3181.27 5233.82,-3181.96 5234.50,-3182.91"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="5225.89,-3164.81 5225.72,-3162.82 5227.26,-3157.46 5229.25,-3157.29 5229.33,-3159.49 5229.16,-3161.31 5228.73,-3162.75 5228.04,-3163.82 5227.09,-3164.50"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="5217.37,-3021.41 5215.37,-3021.58 5235.30,-3019.84 5233.31,-3020.01"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="5262.63,-3318.59 5264.63,-3318.42 5244.70,-3320.16 5246.69,-3319.99"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="5091.41,-3192.63 5091.58,-3194.63 5089.84,-3174.70 5090.01,-3176.69"/>
    </edge>

    <edge id="E2J" from="E" to="J" priority="2" type="E_in">
        <lane id="E2J_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5388.51,-3146.37 5252.62,-3158.26"/>
        <lane id="E2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5388.73,-3148.96 5252.85,-3160.85"/>
        <lane id="E2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5389.01,-3152.15 5253.13,-3164.03"/>
        <lane id="E2J_3" index="3" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5389.29,-3155.34 5253.41,-3167.22"/>
    </edge>
    <edge id="J2E" from="J" to="E" priority="2" type="E_out">
        <lane id="J2E_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5254.19,-3176.19 5390.07,-3164.30"/>
        <lane id="J2E_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5253.97,-3173.60 5389.85,-3161.71"/>
        <lane id="J2E_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5253.69,-3170.41 5389.57,-3158.52"/>
    </edge>
    <edge id="J2N" from="J" to="N" priority="2" type="N_out">
        <lane id="J2N_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5246.19,-3155.81 5234.30,-3019.93"/>
        <lane id="J2N_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5243.60,-3156.03 5231.71,-3020.15"/>
        <lane id="J2N_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5240.41,-3156.31 5228.52,-3020.43"/>
    </edge>
    <edge id="J2S" from="J" to="S" priority="2" type="S_out">
        <lane id="J2S_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5233.81,-3184.19 5245.70,-3320.07"/>
        <lane id="J2S_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5236.40,-3183.97 5248.29,-3319.85"/>
        <lane id="J2S_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5239.59,-3183.69 5251.48,-3319.57"/>
    </edge>
    <edge id="J2W" from="J" to="W" priority="2" type="W_out">
        <lane id="J2W_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5225.81,-3163.81 5089.93,-3175.70"/>
        <lane id="J2W_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5226.03,-3166.40 5090.15,-3178.29"/>
        <lane id="J2W_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5226.31,-3169.59 5090.43,-3181.48"/>
    </edge>
    <edge id="N2J" from="N" to="J" priority="2" type="N_in">
        <lane id="N2J_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5216.37,-3021.49 5228.26,-3157.38"/>
        <lane id="N2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5218.96,-3021.27 5230.85,-3157.15"/>
        <lane id="N2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5222.15,-3020.99 5234.03,-3156.87"/>
        <lane id="N2J_3" index="3" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5225.34,-3020.71 5237.22,-3156.59"/>
    </edge>
    <edge id="S2J" from="S" to="J" priority="2" type="S_in">
        <lane id="S2J_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5263.63,-3318.51 5251.74,-3182.62"/>
        <lane id="S2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5261.04,-3318.73 5249.15,-3182.85"/>
        <lane id="S2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5257.85,-3319.01 5245.97,-3183.13"/>
        <lane id="S2J_3" index="3" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5254.66,-3319.29 5242.78,-3183.41"/>
    </edge>
    <edge id="W2J" from="W" to="J" priority="2" type="W_in">
        <lane id="W2J_0" index="0" allow="pedestrian" speed="13.89" length="136.40" width="2.00" shape="5091.49,-3193.63 5227.38,-3181.74"/>
        <lane id="W2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5091.27,-3191.04 5227.15,-3179.15"/>
        <lane id="W2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5090.99,-3187.85 5226.87,-3175.97"/>
        <lane id="W2J_3" index="3" disallow="pedestrian" speed="13.89" length="136.40" width="3.20" shape="5090.71,-3184.66 5226.59,-3172.78"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="5"  state="rrrGrrrrrrrGrrrrrrrr" name="E+W lefts"/>
        <phase duration="5"  state="rrrGrrrrrrrGrrrrrrrr" name="E+W lefts, pedestrian clearance"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr" name="E+W lefts yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="gGGrrrrrgGGrrrrrrGrG" name="E+W green"/>
        <phase duration="5"  state="gGGrrrrrgGGrrrrrrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3"  state="yyyrrrrryyyrrrrrrrrr" name="E+W green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="rrrrgGGgrrrrgGGgGrGr" name="N+S green"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr" name="N+S green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="5389.43" y="-3156.93" incLanes="J2E_0 J2E_1 J2E_2" intLanes="" shape="5389.43,-3156.93 5390.16,-3165.30 5389.43,-3156.93"/>
    <junction id="J" type="traffic_light" x="5240.00" y="-3170.00" incLanes="E2J_0 E2J_1 E2J_2 E2J_3 S2J_0 S2J_1 S2J_2 S2J_3 W2J_0 W2J_1 W2J_2 W2J_3 N2J_0 N2J_1 N2J_2 N2J_3 :J_w1_0 :J_w2_0 :J_w3_0 :J_w0_0" intLanes=":J_16_0 :J_1_0 :J_1_1 :J_17_0 :J_18_0 :J_5_0 :J_5_1 :J_19_0 :J_20_0 :J_9_0 :J_9_1 :J_21_0 :J_22_0 :J_13_0 :J_13_1 :J_23_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0" shape="5252.54,-3157.26 5254.28,-3177.18 5253.22,-3177.86 5252.90,-3178.61 5252.71,-3179.64 5252.66,-3180.95 5252.74,-3182.54 5232.82,-3184.28 5232.14,-3183.22 5231.39,-3182.90 5230.36,-3182.71 5229.05,-3182.66 5227.46,-3182.74 5225.72,-3162.82 5226.78,-3162.14 5227.10,-3161.39 5227.29,-3160.36 5227.34,-3159.05 5227.26,-3157.46 5247.18,-3155.72 5247.86,-3156.78 5248.61,-3157.10 5249.64,-3157.29 5250.95,-3157.34">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001100000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000100010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010011000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010001000" foes="01011110000011111000" cont="0"/>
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
    <junction id="N" type="dead_end" x="5226.93" y="-3020.57" incLanes="J2N_0 J2N_1 J2N_2" intLanes="" shape="5226.93,-3020.57 5235.30,-3019.84 5226.93,-3020.57"/>
    <junction id="S" type="dead_end" x="5253.07" y="-3319.43" incLanes="J2S_0 J2S_1 J2S_2" intLanes="" shape="5253.07,-3319.43 5244.70,-3320.16 5253.07,-3319.43"/>
    <junction id="W" type="dead_end" x="5090.57" y="-3183.07" incLanes="J2W_0 J2W_1 J2W_2" intLanes="" shape="5090.57,-3183.07 5089.84,-3174.70 5090.57,-3183.07"/>

    <junction id=":J_16_0" type="internal" x="5245.95" y="-3159.84" incLanes=":J_0_0" intLanes=":J_5_0 :J_5_1 :J_11_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_17_0" type="internal" x="5239.81" y="-3179.65" incLanes=":J_3_0" intLanes=":J_5_0 :J_5_1 :J_7_0 :J_8_0 :J_9_0 :J_9_1 :J_13_0 :J_13_1 :J_15_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_18_0" type="internal" x="5250.16" y="-3175.95" incLanes=":J_4_0" intLanes=":J_9_0 :J_9_1 :J_15_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_19_0" type="internal" x="5241.14" y="-3176.71" incLanes=":J_7_0 N2J_1 N2J_2" intLanes=":J_1_0 :J_1_1 :J_3_0 :J_9_0 :J_9_1 :J_11_0 :J_12_0 :J_13_0 :J_13_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_20_0" type="internal" x="5234.05" y="-3180.16" incLanes=":J_8_0" intLanes=":J_3_0 :J_13_0 :J_13_1 :J_c1_0 :J_c2_0"/>
    <junction id=":J_21_0" type="internal" x="5240.19" y="-3160.35" incLanes=":J_11_0" intLanes=":J_0_0 :J_1_0 :J_1_1 :J_5_0 :J_5_1 :J_7_0 :J_13_0 :J_13_1 :J_15_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_22_0" type="internal" x="5229.84" y="-3164.05" incLanes=":J_12_0" intLanes=":J_1_0 :J_1_1 :J_7_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_23_0" type="internal" x="5238.86" y="-3163.29" incLanes=":J_15_0 S2J_1 S2J_2" intLanes=":J_1_0 :J_1_1 :J_3_0 :J_4_0 :J_5_0 :J_5_1 :J_9_0 :J_9_1 :J_11_0 :J_c0_0 :J_c3_0"/>

    <connection from="E2J" to="J2N" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="E2J" to="J2W" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="E2J" to="J2W" fromLane="2" toLane="2" via=":J_1_1" tl="J" linkIndex="2" dir="s" state="o"/>
    <connection from="E2J" to="J2S" fromLane="3" toLane="2" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="N2J" to="J2W" fromLane="1" toLane="1" via=":J_12_0" tl="J" linkIndex="12" dir="r" state="o"/>
    <connection from="N2J" to="J2S" fromLane="1" toLane="1" via=":J_13_0" tl="J" linkIndex="13" dir="s" state="o"/>
    <connection from="N2J" to="J2S" fromLane="2" toLane="2" via=":J_13_1" tl="J" linkIndex="14" dir="s" state="o"/>
    <connection from="N2J" to="J2E" fromLane="3" toLane="2" via=":J_15_0" tl="J" linkIndex="15" dir="l" state="o"/>
    <connection from="S2J" to="J2E" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="r" state="o"/>
    <connection from="S2J" to="J2N" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="s" state="o"/>
    <connection from="S2J" to="J2N" fromLane="2" toLane="2" via=":J_5_1" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="S2J" to="J2W" fromLane="3" toLane="2" via=":J_7_0" tl="J" linkIndex="7" dir="l" state="o"/>
    <connection from="W2J" to="J2S" fromLane="1" toLane="1" via=":J_8_0" tl="J" linkIndex="8" dir="r" state="o"/>
    <connection from="W2J" to="J2E" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="s" state="o"/>
    <connection from="W2J" to="J2E" fromLane="2" toLane="2" via=":J_9_1" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="W2J" to="J2N" fromLane="3" toLane="2" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>

    <connection from=":J_0" to="J2N" fromLane="0" toLane="1" via=":J_16_0" dir="r" state="m"/>
    <connection from=":J_16" to="J2N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="J2W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_1" to="J2W" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_3" to="J2S" fromLane="0" toLane="2" via=":J_17_0" dir="l" state="m"/>
    <connection from=":J_17" to="J2S" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_4" to="J2E" fromLane="0" toLane="1" via=":J_18_0" dir="r" state="m"/>
    <connection from=":J_18" to="J2E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_5" to="J2N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_5" to="J2N" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_7" to="J2W" fromLane="0" toLane="2" via=":J_19_0" dir="l" state="m"/>
    <connection from=":J_19" to="J2W" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_8" to="J2S" fromLane="0" toLane="1" via=":J_20_0" dir="r" state="m"/>
    <connection from=":J_20" to="J2S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_9" to="J2E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_9" to="J2E" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_11" to="J2N" fromLane="0" toLane="2" via=":J_21_0" dir="l" state="m"/>
    <connection from=":J_21" to="J2N" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_12" to="J2W" fromLane="0" toLane="1" via=":J_22_0" dir="r" state="m"/>
    <connection from=":J_22" to="J2W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_13" to="J2S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_13" to="J2S" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_15" to="J2E" fromLane="0" toLane="2" via=":J_23_0" dir="l" state="m"/>
    <connection from=":J_23" to="J2E" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":E_w0" to="E2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c3" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c3" fromLane="0" toLane="0" tl="J" linkIndex="19" dir="s" state="M"/>
    <connection from=":J_w0" to="J2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="16" dir="s" state="M"/>
    <connection from=":J_w1" to="J2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="17" dir="s" state="M"/>
    <connection from=":J_w2" to="J2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="18" dir="s" state="M"/>
    <connection from=":J_w3" to="J2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
