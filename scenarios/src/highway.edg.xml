<!-- Plain-XML source of highway.net.xml: the motorway 3 lanes each way at 110 km/h (no pedestrians
     or bikes), one-lane ramps at 60 km/h, local roads one lane each way at 50 km/h with sidewalks. -->
<edges>
    <edge id="e0" from="W" to="eD1" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="e1" from="eD1" to="eM1" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="e2" from="eM1" to="eD2" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="e3" from="eD2" to="eM2" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="e4" from="eM2" to="E" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="w0" from="E" to="wD2" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="w1" from="wD2" to="wM2" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="w2" from="wM2" to="wD1" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="w3" from="wD1" to="wM1" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <edge id="w4" from="wM1" to="W" numLanes="3" speed="30.56" disallow="pedestrian bicycle"/>
    <!-- ramps: exit eastbound at D1/D2 to the south roads, enter again at M1/M2; westbound likewise north -->
    <edge id="xe1" from="eD1" to="s1" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <edge id="ie1" from="s1b" to="eM1" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <edge id="xe2" from="eD2" to="s2" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <edge id="ie2" from="s2b" to="eM2" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <edge id="xw2" from="wD2" to="n2" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <edge id="iw2" from="n2b" to="wM2" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <edge id="xw1" from="wD1" to="n1" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <edge id="iw1" from="n1b" to="wM1" numLanes="1" speed="16.67" disallow="pedestrian bicycle"/>
    <!-- local roads, both ways, sidewalks: w - ramp end - ramp end - e -->
    <edge id="s1a" from="s1w" to="s1" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s1a-" from="s1" to="s1w" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s1m" from="s1" to="s1b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s1m-" from="s1b" to="s1" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s1z" from="s1b" to="s1e" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s1z-" from="s1e" to="s1b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n1a" from="n1w" to="n1b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n1a-" from="n1b" to="n1w" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n1m" from="n1b" to="n1" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n1m-" from="n1" to="n1b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n1z" from="n1" to="n1e" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n1z-" from="n1e" to="n1" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s2a" from="s2w" to="s2" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s2a-" from="s2" to="s2w" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s2m" from="s2" to="s2b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s2m-" from="s2b" to="s2" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s2z" from="s2b" to="s2e" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="s2z-" from="s2e" to="s2b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n2a" from="n2w" to="n2b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n2a-" from="n2b" to="n2w" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n2m" from="n2b" to="n2" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n2m-" from="n2" to="n2b" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n2z" from="n2" to="n2e" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
    <edge id="n2z-" from="n2e" to="n2" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
</edges>
