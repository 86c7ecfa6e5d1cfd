<?xml version="1.0" encoding="UTF-8"?>
<!-- busStops on line.net.xml, the way gtfs2pt.py writes them (name, friendlyPos, lines) -->
<additional>
    <busStop id="s1" lane="AB_0" startPos="100" endPos="120" friendlyPos="true" name="West out" lines="1 5"/>
    <busStop id="s2" lane="BC_0" startPos="280" endPos="300" friendlyPos="true" name="Middle out" lines="1 5"/>
    <busStop id="s3" lane="CD_0" startPos="480" endPos="500" friendlyPos="true" name="East out" lines="1 5"/>
    <busStop id="s4" lane="DC_0" startPos="20" endPos="40" friendlyPos="true" name="East in" lines="1 5"/>
    <busStop id="s5" lane="CB_0" startPos="280" endPos="300" friendlyPos="true" name="Middle in" lines="1 5"/>
    <busStop id="s6" lane="BA_0" startPos="480" endPos="500" friendlyPos="true" name="West in" lines="1 5"/>
</additional>
