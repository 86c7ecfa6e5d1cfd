<?xml version='1.0' encoding='UTF-8'?>
<additional>
  <busStop id="T1@-e0_0" lane="-e0_0" startPos="0.00" endPos="20.00" name="Terminal 1" parkingLength="150"/>
  <busStop id="S01@-e0_0" lane="-e0_0" startPos="476.79" endPos="496.79" name="Stop 1" parkingLength="150"/>
  <busStop id="S02@-e0_0" lane="-e0_0" startPos="976.80" endPos="996.80" name="Stop 2" parkingLength="150"/>
  <busStop id="S03@-e0_0" lane="-e0_0" startPos="1476.80" endPos="1496.80" name="Stop 3" parkingLength="150"/>
  <busStop id="S04@-e0_0" lane="-e0_0" startPos="1977.64" endPos="1997.64" name="Stop 4" parkingLength="150"/>
  <busStop id="S05@-e0_0" lane="-e0_0" startPos="2477.64" endPos="2497.64" name="Stop 5" parkingLength="150"/>
  <busStop id="S06@-e0_0" lane="-e0_0" startPos="2977.65" endPos="2997.65" name="Stop 6" parkingLength="150"/>
  <busStop id="S07@-e0_0" lane="-e0_0" startPos="3477.65" endPos="3497.65" name="Stop 7" parkingLength="150"/>
  <busStop id="S08@-e0_0" lane="-e0_0" startPos="3976.79" endPos="3996.79" name="Stop 8" parkingLength="150"/>
  <busStop id="S09@-e0_0" lane="-e0_0" startPos="4476.79" endPos="4496.79" name="Stop 9" parkingLength="150"/>
  <busStop id="S10@-e0_0" lane="-e0_0" startPos="4976.79" endPos="4996.79" name="Stop 10" parkingLength="150"/>
  <busStop id="T2@-e0_0" lane="-e0_0" startPos="5476.79" endPos="5496.79" name="Terminal 2" parkingLength="150"/>
  <busStop id="T2@e0_0" lane="e0_0" startPos="0.00" endPos="20.00" name="Terminal 2" parkingLength="150"/>
  <busStop id="S10@e0_0" lane="e0_0" startPos="480.00" endPos="500.00" name="Stop 10" parkingLength="150"/>
  <busStop id="S09@e0_0" lane="e0_0" startPos="980.00" endPos="1000.00" name="Stop 9" parkingLength="150"/>
  <busStop id="S08@e0_0" lane="e0_0" startPos="1480.00" endPos="1500.00" name="Stop 8" parkingLength="150"/>
  <busStop id="S07@e0_0" lane="e0_0" startPos="1980.85" endPos="2000.85" name="Stop 7" parkingLength="150"/>
  <busStop id="S06@e0_0" lane="e0_0" startPos="2480.85" endPos="2500.85" name="Stop 6" parkingLength="150"/>
  <busStop id="S05@e0_0" lane="e0_0" startPos="2980.86" endPos="3000.86" name="Stop 5" parkingLength="150"/>
  <busStop id="S04@e0_0" lane="e0_0" startPos="3480.86" endPos="3500.86" name="Stop 4" parkingLength="150"/>
  <busStop id="S03@e0_0" lane="e0_0" startPos="3979.99" endPos="3999.99" name="Stop 3" parkingLength="150"/>
  <busStop id="S02@e0_0" lane="e0_0" startPos="4479.99" endPos="4499.99" name="Stop 2" parkingLength="150"/>
  <busStop id="S01@e0_0" lane="e0_0" startPos="4980.00" endPos="5000.00" name="Stop 1" parkingLength="150"/>
  <busStop id="T1@e0_0" lane="e0_0" startPos="5476.79" endPos="5496.79" name="Terminal 1" parkingLength="150"/>
</additional>
