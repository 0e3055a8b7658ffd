<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 97 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="7" state="rrrrrrrrGrrrrrrrrGrrrr" name="E+W lefts"/>
        <phase duration="5" state="rrrrrrrrGrrrrrrrrGrrrr" name="E+W lefts, pedestrian clearance"/>
        <phase duration="3" state="rrrrrrrryrrrrrrrryrrrr" name="E+W lefts yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="35" state="rrrrrgGGrrrrrrgGGrGrGr" name="E+W green"/>
        <phase duration="5" state="rrrrrgGGrrrrrrgGGrrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="rrrrryyyrrrrrryyyrrrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="gGGGgrrrrgGGGgrrrrrGrG" name="N+S green"/>
        <phase duration="5" state="gGGGgrrrrgGGGgrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3" state="yyyyyrrrryyyyyrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
