<!-- Plain-XML source of highway.net.xml: a 4.5 km motorway, separate carriageways with a 6 m median, with
     an exit and an entry each way at two interchanges, joined by local roads under the motorway.
     Rebuild: see docs/scenario-format.md ("Hand-made networks"). -->
<nodes>
    <!-- the two carriageways (eastbound at y = -3, westbound at y = +3) meet at the ends W and E, dead
         ends where a vehicle turns back (so every edge reaches every other: random trips route) -->
    <node id="W" x="0" y="0"/>     <node id="eD1" x="1500" y="-3" type="priority"/>
    <node id="eM1" x="2100" y="-3" type="zipper"/> <node id="eD2" x="3000" y="-3" type="priority"/>
    <node id="eM2" x="3600" y="-3" type="zipper"/> 
    <node id="E" x="4500" y="0"/>   <node id="wD2" x="3600" y="3" type="priority"/>
    <node id="wM2" x="3000" y="3" type="zipper"/> <node id="wD1" x="2100" y="3" type="priority"/>
    <node id="wM1" x="1500" y="3" type="zipper"/> 
    <!-- ramp ends on the local roads, south (eastbound ramps) and north (westbound ramps) -->
    <node id="s1" x="1750" y="-110" type="traffic_light"/> <node id="s1b" x="1850" y="-110" type="traffic_light"/>
    <node id="n1" x="1850" y="110" type="traffic_light"/>  <node id="n1b" x="1750" y="110" type="traffic_light"/>
    <node id="s2" x="3250" y="-110" type="traffic_light"/> <node id="s2b" x="3350" y="-110" type="traffic_light"/>
    <node id="n2" x="3350" y="110" type="traffic_light"/>  <node id="n2b" x="3250" y="110" type="traffic_light"/>
    <!-- the local roads' far ends -->
    <node id="s1w" x="1400" y="-110"/> <node id="s1e" x="2200" y="-110"/>
    <node id="n1w" x="1400" y="110"/>  <node id="n1e" x="2200" y="110"/>
    <node id="s2w" x="2900" y="-110"/> <node id="s2e" x="3700" y="-110"/>
    <node id="n2w" x="2900" y="110"/>  <node id="n2e" x="3700" y="110"/>
</nodes>
