<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 83 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="12" state="GGrrrrrrr" name="E green"/>
        <phase duration="5" state="GGrrrrrrr" name="E green, pedestrian clearance"/>
        <phase duration="3" state="yyrrrrrrr" name="E green yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
        <phase duration="12" state="rrrrrGGrr" name="NW green"/>
        <phase duration="5" state="rrrrrGGrr" name="NW green, pedestrian clearance"/>
        <phase duration="3" state="rrrrryyrr" name="NW green yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
        <phase duration="12" state="rrGGGrrrr" name="SW green"/>
        <phase duration="5" state="rrGGGrrrr" name="SW green, pedestrian clearance"/>
        <phase duration="3" state="rryyyrrrr" name="SW green yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
        <phase duration="7" state="rrrrrrrGG" name="pedestrians"/>
        <phase duration="5" state="rrrrrrrrr" name="pedestrians, pedestrian clearance"/>
        <phase duration="3" state="rrrrrrrrr" name="pedestrians yellow"/>
        <phase duration="2" state="rrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
