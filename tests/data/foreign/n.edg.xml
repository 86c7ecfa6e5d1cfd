<edges>
  <edge id="AB" from="A" to="B" numLanes="1" speed="13.89"/>
  <edge id="BC" from="B" to="C" numLanes="1" speed="13.89"/>
  <edge id="CD" from="C" to="D" numLanes="1" speed="13.89"/>
  <edge id="DC" from="D" to="C" numLanes="1" speed="13.89"/>
  <edge id="CB" from="C" to="B" numLanes="1" speed="13.89"/>
  <edge id="BA" from="B" to="A" numLanes="1" speed="13.89"/>
</edges>
