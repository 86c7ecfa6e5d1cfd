<?xml version="1.0" encoding="UTF-8"?>
<!-- Convention 3: what SUMO's tools/import/gtfs/gtfs2pt.py writes (gtfs2pt.py writeRoute / filter_trips):
     one route per stop sequence, named after its first trip, stops' until relative to the first stop's,
     vehicles <trip_id>.<day> with line (route_short_name, '#N' for another stop sequence) and gtfs params -->
<routes>
    <route id="t1" edges="AB BC CD">
        <stop busStop="s1" duration="20" until="0"/> <!-- West out -->
        <stop busStop="s2" duration="20" until="60"/> <!-- Middle out -->
        <stop busStop="s3" duration="20" until="150"/> <!-- East out -->
    </route>
    <route id="t2" edges="DC CB BA">
        <stop busStop="s4" duration="20" until="0"/> <!-- East in -->
        <stop busStop="s6" duration="20" until="150"/> <!-- West in -->
    </route>
    <vehicle id="t1.0" route="t1" type="bus" depart="20" line="5">
        <param key="gtfs.route_name" value="5"/>
        <param key="gtfs.trip_headsign" value="East"/>
    </vehicle>
    <vehicle id="t2.0" route="t2" type="bus" depart="400" line="5#1">
        <param key="gtfs.route_name" value="5"/>
        <param key="gtfs.trip_headsign" value="West"/>
    </vehicle>
    <vehicle id="t3.0" route="t1" type="bus" depart="800" line="5">
        <param key="gtfs.route_name" value="5"/>
        <param key="gtfs.trip_headsign" value="East"/>
    </vehicle>
</routes>
