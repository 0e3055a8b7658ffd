<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 85 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="5" state="rrrGrrrrrrrGrrrrrrrr" name="E+W lefts"/>
        <phase duration="5" state="rrrGrrrrrrrGrrrrrrrr" name="E+W lefts, pedestrian clearance"/>
        <phase duration="3" state="rrryrrrrrrryrrrrrrrr" name="E+W lefts yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="gGGrrrrrgGGrrrrrrGrG" name="E+W green"/>
        <phase duration="5" state="gGGrrrrrgGGrrrrrrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="yyyrrrrryyyrrrrrrrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="rrrrgGGgrrrrgGGgGrGr" name="N+S green"/>
        <phase duration="5" state="rrrrgGGgrrrrgGGgrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3" state="rrrryyyyrrrryyyyrrrr" name="N+S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
