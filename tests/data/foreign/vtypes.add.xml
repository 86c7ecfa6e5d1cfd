<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="bus" vClass="bus" length="12" accel="1.0" decel="1.0" guiShape="bus"/>
    <vType id="car" vClass="passenger" length="5"/>
</additional>
