<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 60 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrgGGrGr" name="E+W green"/>
        <phase duration="5" state="GGgrrgGGrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="yyyrryyyrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrr" name="all red"/>
        <phase duration="15" state="rrrggrrrGrG" name="S green"/>
        <phase duration="5" state="rrrggrrrrrr" name="S green, pedestrian clearance"/>
        <phase duration="3" state="rrryyrrrrrr" name="S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
