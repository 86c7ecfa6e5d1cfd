<?xml version='1.0' encoding='UTF-8'?>
<additional>
  <busStop id="782593@17569143#3_0" lane="17569143#3_0" startPos="31.72" endPos="51.72" name="Bus Transfer Center" parkingLength="150"/>
  <busStop id="782585@372836575#1_0" lane="372836575#1_0" startPos="74.09" endPos="94.09" name="9th &amp; Wabash" parkingLength="150"/>
  <busStop id="782517@-51680550#0_0" lane="-51680550#0_0" startPos="14.12" endPos="34.12" name="11th &amp; Wabash" parkingLength="150"/>
  <busStop id="782528@51680541#5_0" lane="51680541#5_0" startPos="17.46" endPos="37.46" name="S 15th St &amp; Wabash Ave" parkingLength="150"/>
  <busStop id="782636@17566082#0_0" lane="17566082#0_0" startPos="0.00" endPos="20.00" name="Spectrum *ON REQUEST*" parkingLength="150"/>
  <busStop id="782556@51680541#26_0" lane="51680541#26_0" startPos="63.63" endPos="83.63" name="25th &amp; Wabash" parkingLength="150"/>
  <busStop id="782591@51680541#32_0" lane="51680541#32_0" startPos="61.86" endPos="81.86" name="Brown &amp; Wabash" parkingLength="150"/>
  <busStop id="782653@51680541#49_0" lane="51680541#49_0" startPos="152.48" endPos="172.48" name="Woodridge Motel *ON REQUEST*" parkingLength="150"/>
  <busStop id="782652@51680541#50_0" lane="51680541#50_0" startPos="373.39" endPos="393.39" name="Woodridge Circle Drive *ON REQUEST*" parkingLength="150"/>
  <busStop id="782648@17571016_0" lane="17571016_0" startPos="0.00" endPos="20.00" name="Village Quarter Apts." parkingLength="150"/>
  <busStop id="782597@178673560#1_0" lane="178673560#1_0" startPos="53.30" endPos="73.30" name="East Walmart" parkingLength="150"/>
  <busStop id="795982@98794781#6_0" lane="98794781#6_0" startPos="37.29" endPos="57.29" name="Meijer" parkingLength="150"/>
  <busStop id="782605@98794781#7_0" lane="98794781#7_0" startPos="114.77" endPos="134.77" name="Harrison College *ON REQUEST*" parkingLength="150"/>
  <busStop id="782594@98794781#7_0" lane="98794781#7_0" startPos="1092.15" endPos="1112.15" name="C.A.R.S. *ON REQUEST*" parkingLength="150"/>
  <busStop id="2382844@-17570987#3_0" lane="-17570987#3_0" startPos="299.57" endPos="319.57" name="Liberty Village *ON REQUEST*" parkingLength="150"/>
  <busStop id="782611@-51680541#27_0" lane="-51680541#27_0" startPos="43.73" endPos="63.73" name="Kroger East" parkingLength="150"/>
  <busStop id="782541@-17567199#15_0" lane="-17567199#15_0" startPos="0.00" endPos="20.00" name="21st &amp; Locust" parkingLength="150"/>
  <busStop id="782563@372836558#0_0" lane="372836558#0_0" startPos="132.57" endPos="152.57" name="6th &amp; Cherry" parkingLength="150"/>
  <busStop id="782537@-17569259#2_0" lane="-17569259#2_0" startPos="184.85" endPos="204.85" name="University Apartments/1st &amp; Farrington" parkingLength="150"/>
  <busStop id="782558@17567389#4_0" lane="17567389#4_0" startPos="0.00" endPos="20.00" name="2nd &amp; Chestnut" parkingLength="150"/>
  <busStop id="782618@93626728_0" lane="93626728_0" startPos="83.21" endPos="103.21" name="Linclon Quad 6th &amp; Spruce" parkingLength="150"/>
  <busStop id="782619@133640551#2_0" lane="133640551#2_0" startPos="0.00" endPos="20.00" name="Linclon Quad 6th &amp; Tippecanoe" parkingLength="150"/>
  <busStop id="782608@17566122#1_0" lane="17566122#1_0" startPos="81.40" endPos="101.40" name="Honey Creek Mall" parkingLength="150"/>
  <busStop id="782649@103178785_0" lane="103178785_0" startPos="201.76" endPos="221.76" name="Walmart South" parkingLength="150"/>
  <busStop id="782630@-17568782_0" lane="-17568782_0" startPos="171.63" endPos="191.63" name="Regional Hospital" parkingLength="150"/>
  <busStop id="783780@-17569074#4_0" lane="-17569074#4_0" startPos="117.91" endPos="137.91" name="Towne South Plaza *ON REQUEST*" parkingLength="150"/>
  <busStop id="782625@17566111#28_0" lane="17566111#28_0" startPos="130.86" endPos="150.86" name="Old Navy *ON REQUEST*" parkingLength="150"/>
  <busStop id="782589@17566111#28_0" lane="17566111#28_0" startPos="132.42" endPos="152.42" name="Books-A-Million *ON REQUEST*" parkingLength="150"/>
  <busStop id="782623@17566111#28_0" lane="17566111#28_0" startPos="132.42" endPos="152.42" name="Office Max *ON REQUEST*" parkingLength="150"/>
  <busStop id="782606@17566111#28_0" lane="17566111#28_0" startPos="144.32" endPos="164.32" name="Holiday Inn *ON REQUEST*" parkingLength="150"/>
  <busStop id="783781@17567308#1_0" lane="17567308#1_0" startPos="39.15" endPos="59.15" name="Westminster Village *ON REQUEST*" parkingLength="150"/>
</additional>
