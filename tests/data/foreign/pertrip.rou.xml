<?xml version="1.0" encoding="UTF-8"?>
<!-- Convention 1 (Bologna's): one vehicle per trip, stops with durations, no timetable, no line attribute -->
<routes>
    <vehicle id="bus_1_0" depart="0" departPos="0" type="bus"><route edges="AB BC CD"/>
        <stop busStop="s1" duration="20"/>
        <stop busStop="s2" duration="20"/>
        <stop busStop="s3" duration="20"/>
    </vehicle>
    <vehicle id="car_0" depart="10" type="car"><route edges="AB BC"/></vehicle>
    <vehicle id="bus_2_0" depart="100" departPos="0" type="bus"><route edges="AB BC">
            <stop busStop="s1" duration="20" until="150"/> <!-- in an embedded route: not offset by the depart -->
        </route>
        <stop busStop="s2" duration="20"/>
    </vehicle>
    <vehicle id="bus_1_1" depart="400" departPos="0" type="bus"><route edges="DC CB BA"/>
        <stop busStop="s4" duration="20"/>
        <stop busStop="s5" duration="20"/>
        <stop busStop="s6" duration="20"/>
    </vehicle>
    <vehicle id="bus_1_2" depart="800" departPos="0" type="bus"><route edges="AB BC CD"/>
        <stop busStop="s1" duration="20"/>
        <stop busStop="s2" duration="20"/>
        <stop busStop="s3" duration="20"/>
    </vehicle>
</routes>
