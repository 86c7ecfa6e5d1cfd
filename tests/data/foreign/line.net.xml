<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T12:24:21.106638+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="n.nod.xml"/>
        <edge-files value="n.edg.xml"/>
    </input>

    <output>
        <output-file value="line.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="false"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1800.00,0.00" origBoundary="0.00,0.00,1800.00,0.00" projParameter="!"/>

    <edge id=":A_0" function="internal">
        <lane id=":A_0_0" index="0" speed="3.65" length="4.67" shape="0.00,1.60 -1.20,0.80 -1.60,0.00 -1.20,-0.80 0.00,-1.60"/>
    </edge>
    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="13.89" length="0.10" shape="600.00,1.60 600.00,1.60"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="13.89" length="0.10" shape="600.00,-1.60 600.00,-1.60"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="13.89" length="0.10" shape="1200.00,1.60 1200.00,1.60"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="0.10" shape="1200.00,-1.60 1200.00,-1.60"/>
    </edge>
    <edge id=":D_0" function="internal">
        <lane id=":D_0_0" index="0" speed="3.65" length="4.67" shape="1800.00,-1.60 1801.20,-0.80 1801.60,0.00 1801.20,0.80 1800.00,1.60"/>
    </edge>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" speed="13.89" length="600.00" shape="0.00,-1.60 600.00,-1.60"/>
    </edge>
    <edge id="BA" from="B" to="A" priority="-1">
        <lane id="BA_0" index="0" speed="13.89" length="600.00" shape="600.00,1.60 0.00,1.60"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" speed="13.89" length="600.00" shape="600.00,-1.60 1200.00,-1.60"/>
    </edge>
    <edge id="CB" from="C" to="B" priority="-1">
        <lane id="CB_0" index="0" speed="13.89" length="600.00" shape="1200.00,1.60 600.00,1.60"/>
    </edge>
    <edge id="CD" from="C" to="D" priority="-1">
        <lane id="CD_0" index="0" speed="13.89" length="600.00" shape="1200.00,-1.60 1800.00,-1.60"/>
    </edge>
    <edge id="DC" from="D" to="C" priority="-1">
        <lane id="DC_0" index="0" speed="13.89" length="600.00" shape="1800.00,1.60 1200.00,1.60"/>
    </edge>

    <junction id="A" type="priority" x="0.00" y="0.00" incLanes="BA_0" intLanes=":A_0_0" shape="0.00,0.00 0.00,3.20 0.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="B" type="priority" x="600.00" y="0.00" incLanes="CB_0 AB_0" intLanes=":B_0_0 :B_1_0" shape="600.00,3.20 600.00,-3.20 600.00,3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C" type="priority" x="1200.00" y="0.00" incLanes="DC_0 BC_0" intLanes=":C_0_0 :C_1_0" shape="1200.00,3.20 1200.00,-3.20 1200.00,3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D" type="priority" x="1800.00" y="0.00" incLanes="CD_0" intLanes=":D_0_0" shape="1800.00,0.00 1800.00,-3.20 1800.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="AB" to="BC" fromLane="0" toLane="0" via=":B_1_0" dir="s" state="M"/>
    <connection from="BA" to="AB" fromLane="0" toLane="0" via=":A_0_0" dir="t" state="M"/>
    <connection from="BC" to="CD" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="M"/>
    <connection from="CB" to="BA" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>
    <connection from="CD" to="DC" fromLane="0" toLane="0" via=":D_0_0" dir="t" state="M"/>
    <connection from="DC" to="CB" fromLane="0" toLane="0" via=":C_0_0" dir="s" state="M"/>

    <connection from=":A_0" to="AB" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B_0" to="BA" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_1" to="BC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_0" to="CB" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="CD" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_0" to="DC" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
