<?xml version='1.0' encoding='UTF-8'?>
<additional>
  <busStop id="782593@17569143#3_0" lane="17569143#3_0" startPos="31.72" endPos="51.72" name="Bus Transfer Center" parkingLength="207.143"/>
  <busStop id="782566@17565652#3_0" lane="17565652#3_0" startPos="76.61" endPos="96.61" name="6th &amp; Swan" parkingLength="150"/>
  <busStop id="782564@-17569259#6_0" lane="-17569259#6_0" startPos="0.00" endPos="20.00" name="6th &amp; Farrington" parkingLength="150"/>
  <busStop id="782587@-17569259#5_0" lane="-17569259#5_0" startPos="75.36" endPos="95.36" name="Anthony Square *ON REQUEST*" parkingLength="150"/>
  <busStop id="782596@-17569259#2_0" lane="-17569259#2_0" startPos="56.37" endPos="76.37" name="Dreiser Square" parkingLength="150"/>
  <busStop id="782537@-17569259#2_0" lane="-17569259#2_0" startPos="184.85" endPos="204.85" name="University Apartments/1st &amp; Farrington" parkingLength="150"/>
  <busStop id="782540@93621896#4_0" lane="93621896#4_0" startPos="75.88" endPos="95.88" name="1st &amp; Turner (South)" parkingLength="150"/>
  <busStop id="782608@17566122#1_0" lane="17566122#1_0" startPos="81.40" endPos="101.40" name="Honey Creek Mall" parkingLength="150"/>
  <busStop id="782604@-17567820#2_0" lane="-17567820#2_0" startPos="196.40" endPos="216.40" name="Happiness Bag *ON REQUEST*" parkingLength="150"/>
  <busStop id="782613@-358391745#0_0" lane="-358391745#0_0" startPos="63.92" endPos="83.92" name="Kroger South" parkingLength="150"/>
  <busStop id="782633@103181010#11_0" lane="103181010#11_0" startPos="198.03" endPos="218.03" name="Sam's Club *ON REQUEST*" parkingLength="150"/>
  <busStop id="782643@-17569074#4_0" lane="-17569074#4_0" startPos="117.91" endPos="137.91" name="Towne South Plaza" parkingLength="150"/>
  <busStop id="782621@17567404#5_0" lane="17567404#5_0" startPos="51.44" endPos="71.44" name="Margaret Shelter" parkingLength="150"/>
  <busStop id="782627@-17569128#1_0" lane="-17569128#1_0" startPos="124.14" endPos="144.14" name="Park Place Apartments *ON REQUEST*" parkingLength="150"/>
  <busStop id="782539@-93621896#6_0" lane="-93621896#6_0" startPos="122.67" endPos="142.67" name="1st &amp; Turner (North)" parkingLength="150"/>
  <busStop id="782629@-17570147#1_0" lane="-17570147#1_0" startPos="0.00" endPos="20.00" name="Preston &amp; Jefferson St *ON REQUEST*" parkingLength="150"/>
  <busStop id="782601@17569995#4_0" lane="17569995#4_0" startPos="30.82" endPos="50.82" name="Goodwill (5th &amp; Voorhees) *ON REQUEST*" parkingLength="150"/>
  <busStop id="782535@93621903#7_0" lane="93621903#7_0" startPos="198.86" endPos="218.86" name="1st &amp; Cruft (North)" parkingLength="150"/>
  <busStop id="782536@17569259#2_0" lane="17569259#2_0" startPos="0.00" endPos="20.00" name="University Apartments/1st &amp; Farrington" parkingLength="150"/>
  <busStop id="782634@17568378#1_0" lane="17568378#1_0" startPos="45.90" endPos="65.90" name="Social Security Office *ON REQUEST*" parkingLength="150"/>
  <busStop id="782603@17568303#0_0" lane="17568303#0_0" startPos="0.00" endPos="20.00" name="Hamilton Center (1st St.) *ON REQUEST*" parkingLength="150"/>
  <busStop id="782532@96942488#27_0" lane="96942488#27_0" startPos="167.74" endPos="187.74" name="19th &amp; Locust" parkingLength="150"/>
  <busStop id="782553@187422438#33_0" lane="187422438#33_0" startPos="0.00" endPos="20.00" name="25th &amp; Maple (Out)" parkingLength="150"/>
  <busStop id="782599@93595822_0" lane="93595822_0" startPos="73.86" endPos="93.86" name="Fruitridge Indust. Park *ON REQUEST*" parkingLength="150"/>
  <busStop id="782638@93595846#2_0" lane="93595846#2_0" startPos="129.76" endPos="149.76" name="Steelton Road *ON REQUEST*" parkingLength="150"/>
  <busStop id="782635@93595844#3_0" lane="93595844#3_0" startPos="81.98" endPos="101.98" name="Sony" parkingLength="150"/>
  <busStop id="782632@-17567751_0" lane="-17567751_0" startPos="140.77" endPos="160.77" name="Royal Oaks *ON REQUEST*" parkingLength="150"/>
  <busStop id="782552@-187422438#33_0" lane="-187422438#33_0" startPos="62.36" endPos="82.36" name="25th &amp; Maple (In)" parkingLength="150"/>
  <busStop id="782581@17567637#2_0" lane="17567637#2_0" startPos="104.13" endPos="124.13" name="9th &amp; Buckeye" parkingLength="150"/>
  <busStop id="782600@-17567013#0_0" lane="-17567013#0_0" startPos="214.91" endPos="234.91" name="Garfield Towers" parkingLength="150"/>
  <busStop id="782644@-17570872#7_0" lane="-17570872#7_0" startPos="122.30" endPos="142.30" name="Union Hospital" parkingLength="150"/>
  <busStop id="782559@17569178#4_0" lane="17569178#4_0" startPos="0.00" endPos="20.00" name="4th &amp; Maiden Lane" parkingLength="150"/>
  <busStop id="782562@-17568412#3_0" lane="-17568412#3_0" startPos="77.69" endPos="97.69" name="6th &amp; 3rd Ave." parkingLength="150"/>
  <busStop id="782569@-372836563#3_0" lane="-372836563#3_0" startPos="73.48" endPos="93.48" name="7th &amp; Chestnut" parkingLength="150"/>
  <busStop id="782516@96942488#15_0" lane="96942488#15_0" startPos="68.89" endPos="88.89" name="11th &amp; Locust" parkingLength="150"/>
  <busStop id="782521@-100134716#33_0" lane="-100134716#33_0" startPos="66.14" endPos="86.14" name="13th &amp; 1st Ave." parkingLength="150"/>
  <busStop id="782526@-100134716#20_0" lane="-100134716#20_0" startPos="76.98" endPos="96.98" name="13th &amp; Plum" parkingLength="150"/>
  <busStop id="782522@-100134716#15_0" lane="-100134716#15_0" startPos="78.88" endPos="98.88" name="13th &amp; Buckeye" parkingLength="150"/>
  <busStop id="782518@-100134716#9_0" lane="-100134716#9_0" startPos="56.87" endPos="76.87" name="12 Points" parkingLength="150"/>
  <busStop id="782616@96942489#26_0" lane="96942489#26_0" startPos="0.00" endPos="20.00" name="Lang Apartments" parkingLength="150"/>
  <busStop id="782612@-100134707#12_0" lane="-100134707#12_0" startPos="0.00" endPos="20.00" name="Kroger North" parkingLength="150"/>
  <busStop id="782555@17569945#5_0" lane="17569945#5_0" startPos="27.52" endPos="47.52" name="25th &amp; Orleans" parkingLength="150"/>
  <busStop id="782640@-100133020#3_0" lane="-100133020#3_0" startPos="65.51" endPos="85.51" name="Terre Town *ON REQUEST*" parkingLength="150"/>
  <busStop id="782614@-100134184#17_0" lane="-100134184#17_0" startPos="19.10" endPos="39.10" name="Lafayette &amp; Boston" parkingLength="150"/>
  <busStop id="782628@-100134707#8_0" lane="-100134707#8_0" startPos="36.34" endPos="56.34" name="Plaza North Shopping Center" parkingLength="150"/>
  <busStop id="782622@-17566618#2_0" lane="-17566618#2_0" startPos="72.16" endPos="92.16" name="Meadows Manor North *ON REQUEST*" parkingLength="150"/>
  <busStop id="782651@-17567817#2_0" lane="-17567817#2_0" startPos="96.81" endPos="116.81" name="Woodlawn *ON REQUEST*" parkingLength="150"/>
  <busStop id="782644@17570872#7_0" lane="17570872#7_0" startPos="0.00" endPos="20.00" name="Union Hospital" parkingLength="150"/>
  <busStop id="782568@133640520#7_0" lane="133640520#7_0" startPos="165.67" endPos="185.67" name="6th Ave. &amp; 8th St." parkingLength="150"/>
  <busStop id="782576@372836569#32_0" lane="372836569#32_0" startPos="0.00" endPos="20.00" name="7th &amp; Spang (South)" parkingLength="150"/>
  <busStop id="782574@372836569#35_0" lane="372836569#35_0" startPos="175.61" endPos="195.61" name="7th &amp; Margaret (South)" parkingLength="150"/>
  <busStop id="782625@17566111#28_0" lane="17566111#28_0" startPos="130.87" endPos="150.87" name="Old Navy *ON REQUEST*" parkingLength="150"/>
  <busStop id="782589@17566111#28_0" lane="17566111#28_0" startPos="132.43" endPos="152.43" name="Books-A-Million *ON REQUEST*" parkingLength="150"/>
  <busStop id="782623@17566111#28_0" lane="17566111#28_0" startPos="132.43" endPos="152.43" name="Office Max *ON REQUEST*" parkingLength="150"/>
  <busStop id="782606@17566111#29_0" lane="17566111#29_0" startPos="0.00" endPos="20.00" name="Holiday Inn *ON REQUEST*" parkingLength="150"/>
  <busStop id="782607@17566122#0_0" lane="17566122#0_0" startPos="0.00" endPos="20.00" name="Honey Creek Dr. &amp; 3rd Pl." parkingLength="150"/>
  <busStop id="782586@17568305#0_0" lane="17568305#0_0" startPos="13.92" endPos="33.92" name="Aldi's *ON REQUEST*" parkingLength="150"/>
  <busStop id="782610@209303870#1_0" lane="209303870#1_0" startPos="141.52" endPos="161.52" name="Kmart" parkingLength="150"/>
  <busStop id="782598@17570336#9_0" lane="17570336#9_0" startPos="0.00" endPos="20.00" name="Ellis Plaza *ON REQUEST*" parkingLength="150"/>
  <busStop id="782649@103178785_0" lane="103178785_0" startPos="201.76" endPos="221.76" name="Walmart South" parkingLength="150"/>
  <busStop id="782642@103181010#1_0" lane="103181010#1_0" startPos="170.60" endPos="190.60" name="Thomas Plaza *ON REQUEST*" parkingLength="150"/>
  <busStop id="782578@-100192440#6_0" lane="-100192440#6_0" startPos="0.00" endPos="20.00" name="7th &amp; Windsor" parkingLength="150"/>
  <busStop id="782637@17565725#12_0" lane="17565725#12_0" startPos="63.90" endPos="83.90" name="Springhill Village *ON REQUEST*" parkingLength="150"/>
  <busStop id="782630@-17568782_0" lane="-17568782_0" startPos="171.63" endPos="191.63" name="Regional Hospital" parkingLength="150"/>
  <busStop id="782650@17567308#1_0" lane="17567308#1_0" startPos="39.15" endPos="59.15" name="Westminster Village" parkingLength="150"/>
  <busStop id="782573@-372836569#36_0" lane="-372836569#36_0" startPos="39.05" endPos="59.05" name="7th &amp; Margaret (North)" parkingLength="150"/>
  <busStop id="782575@-372836569#16_0" lane="-372836569#16_0" startPos="80.61" endPos="100.61" name="7th &amp; Putnam (North)" parkingLength="150"/>
  <busStop id="782570@-372836569#10_0" lane="-372836569#10_0" startPos="82.68" endPos="102.68" name="7th &amp; College (North)" parkingLength="150"/>
  <busStop id="782577@-372836569#1_0" lane="-372836569#1_0" startPos="126.56" endPos="146.56" name="7th &amp; Walnut (North)" parkingLength="150"/>
  <busStop id="782592@-17565556#0_0" lane="-17565556#0_0" startPos="33.39" endPos="53.39" name="Brownstone Apts. *ON REQUEST*" parkingLength="150"/>
  <busStop id="782588@-95601029#36_0" lane="-95601029#36_0" startPos="51.97" endPos="71.97" name="Baesler's Market" parkingLength="150"/>
  <busStop id="782641@-17567846#1_0" lane="-17567846#1_0" startPos="163.71" endPos="183.71" name="The Meadows" parkingLength="150"/>
  <busStop id="782595@17566892#0_0" lane="17566892#0_0" startPos="209.17" endPos="229.17" name="Deming Park (Summer Months) *ON REQUEST*" parkingLength="150"/>
  <busStop id="782590@-96942484#42_0" lane="-96942484#42_0" startPos="0.00" endPos="20.00" name="Brown &amp; College" parkingLength="150"/>
  <busStop id="782546@-96942484#35_0" lane="-96942484#35_0" startPos="18.19" endPos="38.19" name="25th &amp; College" parkingLength="150"/>
  <busStop id="782554@-17569978#37_0" lane="-17569978#37_0" startPos="0.00" endPos="20.00" name="25th &amp; Margaret" parkingLength="150"/>
  <busStop id="782602@-17569115#33_0" lane="-17569115#33_0" startPos="59.60" endPos="79.60" name="Greenwood Manor" parkingLength="150"/>
  <busStop id="782531@-17569115#24_0" lane="-17569115#24_0" startPos="0.00" endPos="20.00" name="19th &amp; Hulman" parkingLength="150"/>
  <busStop id="782530@-17569115#15_0" lane="-17569115#15_0" startPos="65.16" endPos="85.16" name="19th &amp; Crawford" parkingLength="150"/>
  <busStop id="782524@17569559#13_0" lane="17569559#13_0" startPos="0.00" endPos="20.00" name="13th &amp; Cruft" parkingLength="150"/>
  <busStop id="782519@17565552#9_0" lane="17565552#9_0" startPos="324.35" endPos="344.35" name="12th &amp; Lockport" parkingLength="150"/>
  <busStop id="782582@165546133#6_0" lane="165546133#6_0" startPos="81.11" endPos="101.11" name="9th &amp; College" parkingLength="150"/>
  <busStop id="782584@165546133#13_0" lane="165546133#13_0" startPos="25.12" endPos="45.12" name="9th &amp; Poplar" parkingLength="150"/>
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
  <busStop id="795982@98794781#6_0" lane="98794781#6_0" startPos="37.30" endPos="57.30" name="Meijer" parkingLength="150"/>
  <busStop id="782605@98794781#7_0" lane="98794781#7_0" startPos="114.77" endPos="134.77" name="Harrison College *ON REQUEST*" parkingLength="150"/>
  <busStop id="782594@98794781#7_0" lane="98794781#7_0" startPos="1092.15" endPos="1112.15" name="C.A.R.S. *ON REQUEST*" parkingLength="150"/>
  <busStop id="2382844@-17570987#3_0" lane="-17570987#3_0" startPos="299.57" endPos="319.57" name="Liberty Village *ON REQUEST*" parkingLength="150"/>
  <busStop id="782611@-51680541#27_0" lane="-51680541#27_0" startPos="43.73" endPos="63.73" name="Kroger East" parkingLength="150"/>
  <busStop id="782541@-17567199#15_0" lane="-17567199#15_0" startPos="0.00" endPos="20.00" name="21st &amp; Locust" parkingLength="150"/>
  <busStop id="782563@372836558#0_0" lane="372836558#0_0" startPos="132.57" endPos="152.57" name="6th &amp; Cherry" parkingLength="150"/>
  <busStop id="782558@17567389#4_0" lane="17567389#4_0" startPos="0.00" endPos="20.00" name="2nd &amp; Chestnut" parkingLength="150"/>
  <busStop id="782618@93626728_0" lane="93626728_0" startPos="83.21" endPos="103.21" name="Linclon Quad 6th &amp; Spruce" parkingLength="150"/>
  <busStop id="782619@133640551#2_0" lane="133640551#2_0" startPos="0.00" endPos="20.00" name="Linclon Quad 6th &amp; Tippecanoe" parkingLength="150"/>
  <busStop id="782538@17567404#0_0" lane="17567404#0_0" startPos="0.00" endPos="20.00" name="1st &amp; Margaret" parkingLength="150"/>
  <busStop id="782608@-17566122#1_0" lane="-17566122#1_0" startPos="321.60" endPos="341.60" name="Honey Creek Mall" parkingLength="150"/>
  <busStop id="783778@209303870#1_0" lane="209303870#1_0" startPos="141.52" endPos="161.52" name="Kmart *ON REQUEST*" parkingLength="150"/>
  <busStop id="783779@-209303870#1_0" lane="-209303870#1_0" startPos="277.08" endPos="297.08" name="Lowe's *ON REQUEST*" parkingLength="150"/>
  <busStop id="782567@17569995#6_0" lane="17569995#6_0" startPos="18.06" endPos="38.06" name="6th &amp; Voorhees" parkingLength="150"/>
  <busStop id="783780@-17569074#4_0" lane="-17569074#4_0" startPos="117.91" endPos="137.91" name="Towne South Plaza *ON REQUEST*" parkingLength="150"/>
  <busStop id="782606@17566111#28_0" lane="17566111#28_0" startPos="144.33" endPos="164.33" name="Holiday Inn *ON REQUEST*" parkingLength="150"/>
  <busStop id="783781@17567308#1_0" lane="17567308#1_0" startPos="39.15" endPos="59.15" name="Westminster Village *ON REQUEST*" parkingLength="150"/>
  <busStop id="783776@51680541#32_0" lane="51680541#32_0" startPos="61.86" endPos="81.86" name="Brown &amp; Wabash *ON REQUEST*" parkingLength="150"/>
  <busStop id="782531@-71811572#22_0" lane="-71811572#22_0" startPos="65.58" endPos="85.58" name="19th &amp; Hulman" parkingLength="150"/>
  <busStop id="783775@-17569115#33_0" lane="-17569115#33_0" startPos="59.60" endPos="79.60" name="Greenwood Manor *ON REQUEST*" parkingLength="150"/>
  <busStop id="782525@-100134716#34_0" lane="-100134716#34_0" startPos="61.92" endPos="81.92" name="13th &amp; Locust" parkingLength="150"/>
  <busStop id="783777@100134184#22_0" lane="100134184#22_0" startPos="461.41" endPos="481.41" name="Lafayette &amp; Haythorne *ON REQUEST*" parkingLength="150"/>
  <busStop id="782580@133640520#7_0" lane="133640520#7_0" startPos="0.00" endPos="20.00" name="8th St. &amp; 8th Ave." parkingLength="150"/>
</additional>
