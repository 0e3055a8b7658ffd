<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 86 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="3" state="rrrrrGrrrrrrrrrGrrrrrrrr" name="E+W green: bicycles lead"/>
        <phase duration="30" state="rrrrrGgGGgrrrrrGgGGgGrGr" name="E+W green"/>
        <phase duration="5" state="rrrrrGgGGgrrrrrGgGGgrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="rrrrryyyyyrrrrryyyyyrrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="3" state="GrrrrrrrrrGrrrrrrrrrrrrr" name="N+S green: bicycles lead"/>
        <phase duration="30" state="GgGGgrrrrrGgGGgrrrrrrGrG" name="N+S green"/>
        <phase duration="5" state="GgGGgrrrrrGgGGgrrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3" state="yyyyyrrrrryyyyyrrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
