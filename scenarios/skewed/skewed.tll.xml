<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 95 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="5" state="rrrrrGrrrrrGrrrr" name="E+W lefts"/>
        <phase duration="5" state="rrrrrGrrrrrGrrrr" name="E+W lefts, pedestrian clearance"/>
        <phase duration="3" state="rrrrryrrrrryrrrr" name="E+W lefts yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="rrrgGrrrrgGrGrGr" name="E+W green"/>
        <phase duration="5" state="rrrgGrrrrgGrrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="rrryyrrrryyrrrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="5" state="rrGrrrrrGrrrrrrr" name="N+S lefts"/>
        <phase duration="5" state="rrGrrrrrGrrrrrrr" name="N+S lefts, pedestrian clearance"/>
        <phase duration="3" state="rryrrrrryrrrrrrr" name="N+S lefts yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="20" state="gGrrrrgGrrrrrGrG" name="N+S green"/>
        <phase duration="5" state="gGrrrrgGrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3" state="yyrrrryyrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
