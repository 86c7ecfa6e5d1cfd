<?xml version="1.0" encoding="UTF-8"?>
<!-- Convention 2 (MoST's): bus flows on named routes whose stops have until relative to the depart; a flow
     with its own route, whose stops (in the route or the flow) are offset by N x period -->
<routes>
    <route id="out" edges="AB BC CD">
        <stop busStop="s1" duration="20" until="30"/>
        <stop busStop="s3" duration="20" until="200"/>
    </route>
    <route id="in" edges="DC CB BA">
        <stop busStop="s4" duration="20" until="30"/>
        <stop busStop="s6" duration="20" until="200"/>
    </route>
    <flow id="bus_L1:out" type="bus" route="out" begin="0" end="1300" period="600" line="L1:out"/>
    <flow id="bus_L1:in" type="bus" route="in" begin="300" end="1500" period="600" line="L1:in"/>
    <flow id="bus_L2" type="bus" begin="50" end="400" number="3" line="L2">
        <route edges="DC CB">
            <stop busStop="s4" duration="10" until="100"/>
        </route>
        <stop busStop="s5" duration="10"/>
    </flow>
    <flow id="cars" type="car" begin="0" end="600" vehsPerHour="60"><route edges="AB BC CD"/></flow>
</routes>
