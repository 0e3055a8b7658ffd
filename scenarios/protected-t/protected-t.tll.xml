<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 90 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="5" state="rrrrrGrrr" name="E+W lefts"/>
        <phase duration="5" state="rrrrrGrrr" name="E+W lefts, pedestrian clearance"/>
        <phase duration="3" state="rrrrryrrr" name="E+W lefts yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
        <phase duration="25" state="rrgGGrGrr" name="E+W green"/>
        <phase duration="5" state="rrgGGrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="rryyyrrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
        <phase duration="5" state="rGrrrrrrr" name="N lefts"/>
        <phase duration="5" state="rGrrrrrrr" name="N lefts, pedestrian clearance"/>
        <phase duration="3" state="ryrrrrrrr" name="N lefts yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
        <phase duration="15" state="grrrrrrGG" name="N green"/>
        <phase duration="5" state="grrrrrrrr" name="N green, pedestrian clearance"/>
        <phase duration="3" state="yrrrrrrrr" name="N green yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
