<?xml version='1.0' encoding='UTF-8'?>
<additional>
  <busStop id="750053@e25_0" lane="e25_0" startPos="0.00" endPos="20.00" name="Smithfield Shopping Centre- N228" parkingLength="150"/>
  <busStop id="750054@-e28_0" lane="-e28_0" startPos="285.64" endPos="305.64" name="Mt Milman Dr N67" parkingLength="150"/>
  <busStop id="750065@e109_0" lane="e109_0" startPos="30.12" endPos="50.12" name="Bamboo St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750066@e109_0" lane="e109_0" startPos="30.12" endPos="50.12" name="Oleander St N40" parkingLength="150"/>
  <busStop id="750067@e110_0" lane="e110_0" startPos="314.96" endPos="334.96" name="Oleander St N42" parkingLength="150"/>
  <busStop id="750068@e110_0" lane="e110_0" startPos="663.28" endPos="683.28" name="Oleander St N230" parkingLength="150"/>
  <busStop id="750069@e110_0" lane="e110_0" startPos="1414.70" endPos="1434.70" name="Holloways Beach N38" parkingLength="150"/>
  <busStop id="750070@e359_0" lane="e359_0" startPos="204.44" endPos="224.44" name="Machans Beach (Prior St) N231" parkingLength="150"/>
  <busStop id="750071@e113_0" lane="e113_0" startPos="587.76" endPos="607.76" name="Machans Beach State School N43" parkingLength="150"/>
  <busStop id="750072@-e40_0" lane="-e40_0" startPos="487.68" endPos="507.68" name="Machans Beach Access Rd  - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750103@e42_0" lane="e42_0" startPos="87.71" endPos="107.71" name="Sheridan St C204 (Mother of Good Counsel)" parkingLength="150"/>
  <busStop id="750104@e42_0" lane="e42_0" startPos="329.13" endPos="349.13" name="Sheridan St C212" parkingLength="150"/>
  <busStop id="750105@e43_0" lane="e43_0" startPos="82.90" endPos="102.90" name="Sheridan St - C2 (Tobruk Pool)" parkingLength="150"/>
  <busStop id="750106@e43_0" lane="e43_0" startPos="438.21" endPos="458.21" name="Sheridan St C3" parkingLength="150"/>
  <busStop id="750107@e43_0" lane="e43_0" startPos="752.56" endPos="772.56" name="Sheridan St C93" parkingLength="150"/>
  <busStop id="750108@e43_0" lane="e43_0" startPos="991.03" endPos="1011.03" name="Sheridan St C222" parkingLength="150"/>
  <busStop id="750109@e43_0" lane="e43_0" startPos="1295.16" endPos="1315.16" name="Sheridan St C225" parkingLength="150"/>
  <busStop id="750110@e43_0" lane="e43_0" startPos="1490.03" endPos="1510.03" name="Sheridan St C4" parkingLength="150"/>
  <busStop id="750111@e43_0" lane="e43_0" startPos="1850.07" endPos="1870.07" name="Sheridan St - Hail and Ride Location (CSHS)" parkingLength="150"/>
  <busStop id="750115@e58_0" lane="e58_0" startPos="29.18" endPos="49.18" name="Cairns Private Hospital C13" parkingLength="150"/>
  <busStop id="750118@e52_0" lane="e52_0" startPos="12.24" endPos="32.24" name="Abbott St C17" parkingLength="150"/>
  <busStop id="750119@e52_0" lane="e52_0" startPos="330.48" endPos="350.48" name="Abbott St C244" parkingLength="150"/>
  <busStop id="750120@e52_0" lane="e52_0" startPos="487.34" endPos="507.34" name="Abbott St C246" parkingLength="150"/>
  <busStop id="750449@e56_0" lane="e56_0" startPos="48.93" endPos="68.93" name="The Pier Cairns - Terminus Stop E" parkingLength="150"/>
  <busStop id="750402@-e249_0" lane="-e249_0" startPos="0.00" endPos="20.00" name="Farmer St (Edmonton) - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750309@-e249_0" lane="-e249_0" startPos="362.62" endPos="382.62" name="Farmer St S40" parkingLength="150"/>
  <busStop id="750310@-e246_0" lane="-e246_0" startPos="0.00" endPos="20.00" name="Farmer St S221" parkingLength="150"/>
  <busStop id="750311@-e246_0" lane="-e246_0" startPos="852.35" endPos="872.35" name="Farmer St S44" parkingLength="150"/>
  <busStop id="750323@-e240_0" lane="-e240_0" startPos="164.14" endPos="184.14" name="Barrier Reef Caravilla" parkingLength="150"/>
  <busStop id="750305@-e240_0" lane="-e240_0" startPos="656.05" endPos="676.05" name="Cattle St S14" parkingLength="150"/>
  <busStop id="750306@-e238_0" lane="-e238_0" startPos="489.29" endPos="509.29" name="Mt Peter Rd S13" parkingLength="150"/>
  <busStop id="750307@-e238_0" lane="-e238_0" startPos="856.55" endPos="876.55" name="Mt Peter Rd S12" parkingLength="150"/>
  <busStop id="750308@-e238_0" lane="-e238_0" startPos="1323.88" endPos="1343.88" name="Graham St S10 (John Walker Park)" parkingLength="150"/>
  <busStop id="750299@-e238_0" lane="-e238_0" startPos="2195.90" endPos="2215.90" name="Mill Rd S9" parkingLength="150"/>
  <busStop id="750324@-e232_0" lane="-e232_0" startPos="18.63" endPos="38.63" name="Ravizza Dr S41 (Edmonton Centre)" parkingLength="150"/>
  <busStop id="750405@-e232_0" lane="-e232_0" startPos="805.95" endPos="825.95" name="Ravizza Dr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750325@-e232_0" lane="-e232_0" startPos="1418.48" endPos="1438.48" name="Bicentennial Rd S8" parkingLength="150"/>
  <busStop id="750326@-e232_0" lane="-e232_0" startPos="1981.77" endPos="2001.77" name="Bicentennial Rd S214" parkingLength="150"/>
  <busStop id="750327@-e232_0" lane="-e232_0" startPos="2378.85" endPos="2398.85" name="Robert Rd S7" parkingLength="150"/>
  <busStop id="750328@-e232_0" lane="-e232_0" startPos="2712.95" endPos="2732.95" name="Robert Rd S212" parkingLength="150"/>
  <busStop id="750329@-e230_0" lane="-e230_0" startPos="597.68" endPos="617.68" name="Idalia Rd S37" parkingLength="150"/>
  <busStop id="750408@-e230_0" lane="-e230_0" startPos="925.29" endPos="945.29" name="Nimroud Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750409@-e230_0" lane="-e230_0" startPos="1410.11" endPos="1430.11" name="Trafalgar Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750280@-e227_0" lane="-e227_0" startPos="0.00" endPos="20.00" name="Mt Sheridan Plaza - S225" parkingLength="150"/>
  <busStop id="750330@-e219_0" lane="-e219_0" startPos="565.07" endPos="585.07" name="Charlotte Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750331@-e219_0" lane="-e219_0" startPos="923.13" endPos="943.13" name="Bruce Hwy C59" parkingLength="150"/>
  <busStop id="750332@e256_0" lane="e256_0" startPos="78.42" endPos="98.42" name="Mulgrave Rd C60" parkingLength="150"/>
  <busStop id="750237@-e188_0" lane="-e188_0" startPos="0.00" endPos="20.00" name="Stockland Earlville" parkingLength="150"/>
  <busStop id="750238@e325_0" lane="e325_0" startPos="54.77" endPos="74.77" name="Mulgrave Rd C265" parkingLength="150"/>
  <busStop id="750239@e213_0" lane="e213_0" startPos="249.83" endPos="269.83" name="Mulgrave Rd C61" parkingLength="150"/>
  <busStop id="750240@e213_0" lane="e213_0" startPos="477.77" endPos="497.77" name="Mulgrave Rd (Balaclava State Sch) C62" parkingLength="150"/>
  <busStop id="750241@e213_0" lane="e213_0" startPos="1480.40" endPos="1500.40" name="Mulgrave Rd (DFO Westcourt) C63" parkingLength="150"/>
  <busStop id="750242@e346_0" lane="e346_0" startPos="421.73" endPos="441.73" name="Mulgrave Rd f/side Creedy St" parkingLength="150"/>
  <busStop id="750243@e354_0" lane="e354_0" startPos="119.97" endPos="139.97" name="Mulgrave Rd C64" parkingLength="150"/>
  <busStop id="750244@e354_0" lane="e354_0" startPos="796.50" endPos="816.50" name="Mulgrave Rd (Parramatta Pk State Sch) C94" parkingLength="150"/>
  <busStop id="750245@-e210_0" lane="-e210_0" startPos="244.37" endPos="264.37" name="Cairns Central Shopping Centre C253" parkingLength="150"/>
  <busStop id="750226@-e55_0" lane="-e55_0" startPos="193.42" endPos="213.42" name="Spence St N" parkingLength="150"/>
  <busStop id="750337@e0_0" lane="e0_0" startPos="0.00" endPos="20.00" name="Warren St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750000@e0_0" lane="e0_0" startPos="448.64" endPos="468.64" name="Cedar Rd (Palm Cove) - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750001@e0_0" lane="e0_0" startPos="1162.99" endPos="1182.99" name="Williams Esplanade N201" parkingLength="150"/>
  <busStop id="750002@e0_0" lane="e0_0" startPos="2123.91" endPos="2143.91" name="Talpa Close - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750003@e0_0" lane="e0_0" startPos="2588.09" endPos="2608.09" name="Veivers Road N203" parkingLength="150"/>
  <busStop id="750004@e0_0" lane="e0_0" startPos="3826.61" endPos="3846.61" name="Captain Cook Hwy N3 (Cairns Tropical Zoo)" parkingLength="150"/>
  <busStop id="750005@e0_0" lane="e0_0" startPos="4738.08" endPos="4758.08" name="Elford Street - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750006@e0_0" lane="e0_0" startPos="4949.01" endPos="4969.01" name="Endeavour Road N206" parkingLength="150"/>
  <busStop id="750007@e0_0" lane="e0_0" startPos="5360.97" endPos="5380.97" name="Endeavour Rd N208" parkingLength="150"/>
  <busStop id="750008@e0_0" lane="e0_0" startPos="5892.68" endPos="5912.68" name="Arlington Esplanade - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750009@e0_0" lane="e0_0" startPos="6270.34" endPos="6290.34" name="Arlington Esplanade N5 (Clifton Beach)" parkingLength="150"/>
  <busStop id="750010@e0_0" lane="e0_0" startPos="6546.86" endPos="6566.86" name="Clifton Road N6" parkingLength="150"/>
  <busStop id="750011@e0_0" lane="e0_0" startPos="6882.24" endPos="6902.24" name="Clifton Beach N210" parkingLength="150"/>
  <busStop id="750012@e0_0" lane="e0_0" startPos="7364.23" endPos="7384.23" name="Captain Cook Hwy N7" parkingLength="150"/>
  <busStop id="750015@e3_0" lane="e3_0" startPos="293.04" endPos="313.04" name="Arawa St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750041@e8_0" lane="e8_0" startPos="789.15" endPos="809.15" name="Captain Cook Hwy N17" parkingLength="150"/>
  <busStop id="750042@e8_0" lane="e8_0" startPos="1982.10" endPos="2002.10" name="Captain Cook Hwy N22" parkingLength="150"/>
  <busStop id="750047@-e16_0" lane="-e16_0" startPos="0.00" endPos="20.00" name="James Cook University - N242" parkingLength="150"/>
  <busStop id="750052@e14_0" lane="e14_0" startPos="470.98" endPos="490.98" name="Captain Cook Hwy N227" parkingLength="150"/>
  <busStop id="750053@e24_0" lane="e24_0" startPos="0.00" endPos="7.00" name="Smithfield Shopping Centre- N228" parkingLength="150"/>
  <busStop id="750112@e44_0" lane="e44_0" startPos="25.43" endPos="45.43" name="Upward St - Hail and Ride Location (CSHS)" parkingLength="150"/>
  <busStop id="750013@e85_0" lane="e85_0" startPos="0.00" endPos="20.00" name="Kewarra Beach (Cottesloe Dr) N8" parkingLength="150"/>
  <busStop id="750361@e85_0" lane="e85_0" startPos="784.73" endPos="804.73" name="Gannet St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750360@e85_0" lane="e85_0" startPos="1255.64" endPos="1275.64" name="Manly Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750359@e85_0" lane="e85_0" startPos="1945.47" endPos="1965.47" name="Albatross St N10" parkingLength="150"/>
  <busStop id="750014@-e4_0" lane="-e4_0" startPos="73.05" endPos="93.05" name="Poolwood Rd N63" parkingLength="150"/>
  <busStop id="750016@e6_0" lane="e6_0" startPos="352.12" endPos="372.12" name="Trinity Beach Rd N220" parkingLength="150"/>
  <busStop id="750017@e6_0" lane="e6_0" startPos="1157.99" endPos="1177.99" name="Trinity Beach Rd N11" parkingLength="150"/>
  <busStop id="750357@e327_0" lane="e327_0" startPos="116.61" endPos="136.61" name="Keem St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750018@-e91_0" lane="-e91_0" startPos="0.00" endPos="20.00" name="Trinity Beach N12" parkingLength="150"/>
  <busStop id="750020@-e93_0" lane="-e93_0" startPos="66.41" endPos="86.41" name="Anderson St N13" parkingLength="150"/>
  <busStop id="750355@-e93_0" lane="-e93_0" startPos="392.60" endPos="412.60" name="Moresby St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750354@-e93_0" lane="-e93_0" startPos="645.92" endPos="665.92" name="Saidor Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750353@-e93_0" lane="-e93_0" startPos="917.13" endPos="937.13" name="Rabaul St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750021@-e93_0" lane="-e93_0" startPos="1145.91" endPos="1165.91" name="Trinity Beach State School N15" parkingLength="150"/>
  <busStop id="750351@-e93_0" lane="-e93_0" startPos="2168.21" endPos="2188.21" name="Manus St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750348@-e93_0" lane="-e93_0" startPos="3966.06" endPos="3986.06" name="Debbie St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750347@-e93_0" lane="-e93_0" startPos="4461.76" endPos="4481.76" name="Reed Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750045@e95_0" lane="e95_0" startPos="415.49" endPos="435.49" name="Cheviot St N26 (Smithfield State High Sch)" parkingLength="150"/>
  <busStop id="750046@-e12_0" lane="-e12_0" startPos="104.22" endPos="124.22" name="McGregor Road N24" parkingLength="150"/>
  <busStop id="750186@e162_0" lane="e162_0" startPos="0.00" endPos="20.00" name="Raintrees Shopping Centre - C287" parkingLength="150"/>
  <busStop id="750187@e164_0" lane="e164_0" startPos="98.10" endPos="118.10" name="Raintrees Shopping Centre (Alfred St) C76" parkingLength="150"/>
  <busStop id="750188@e342_0" lane="e342_0" startPos="132.22" endPos="152.22" name="Cairns Villa &amp; Leisure Park - Hail and Ride" parkingLength="150"/>
  <busStop id="750189@e336_0" lane="e336_0" startPos="83.64" endPos="103.64" name="Anderson St C232" parkingLength="150"/>
  <busStop id="750377@e169_0" lane="e169_0" startPos="447.12" endPos="467.12" name="Piccones Shopping Village" parkingLength="150"/>
  <busStop id="750166@e169_0" lane="e169_0" startPos="1039.80" endPos="1059.80" name="Jensen St C70" parkingLength="150"/>
  <busStop id="750167@e169_0" lane="e169_0" startPos="1326.63" endPos="1346.63" name="Jensen St - C71" parkingLength="150"/>
  <busStop id="750168@-e64_0" lane="-e64_0" startPos="46.24" endPos="66.24" name="Jensen / Redwood - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750169@-e64_0" lane="-e64_0" startPos="304.09" endPos="324.09" name="Jensen St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750170@-e64_0" lane="-e64_0" startPos="709.10" endPos="729.10" name="Richardson St C41" parkingLength="150"/>
  <busStop id="750171@-e64_0" lane="-e64_0" startPos="1289.80" endPos="1309.80" name="Richardson St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750145@-e64_0" lane="-e64_0" startPos="1765.20" endPos="1785.20" name="Greenslopes St C213" parkingLength="150"/>
  <busStop id="750146@-e64_0" lane="-e64_0" startPos="2144.04" endPos="2164.04" name="Mayers St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750147@-e64_0" lane="-e64_0" startPos="2742.18" endPos="2762.18" name="Cairns Botanic Gardens (Greenslopes)" parkingLength="150"/>
  <busStop id="750113@e361_0" lane="e361_0" startPos="187.91" endPos="207.91" name="Cairns Base Hospital C12" parkingLength="150"/>
  <busStop id="750432@e107_0" lane="e107_0" startPos="0.00" endPos="20.00" name="Sunbus Depot" parkingLength="150"/>
  <busStop id="750055@e104_0" lane="e104_0" startPos="935.10" endPos="955.10" name="Varley St N225" parkingLength="150"/>
  <busStop id="750056@e104_0" lane="e104_0" startPos="1565.24" endPos="1585.24" name="Yorkeys Knob N33" parkingLength="150"/>
  <busStop id="750057@e105_0" lane="e105_0" startPos="239.42" endPos="259.42" name="Varley St N221" parkingLength="150"/>
  <busStop id="750058@e105_0" lane="e105_0" startPos="512.85" endPos="532.85" name="Varley St N35" parkingLength="150"/>
  <busStop id="750059@e106_0" lane="e106_0" startPos="218.86" endPos="238.86" name="Sims Esp N36" parkingLength="150"/>
  <busStop id="750060@e106_0" lane="e106_0" startPos="529.25" endPos="549.25" name="Sims Esp N37" parkingLength="150"/>
  <busStop id="750061@e106_0" lane="e106_0" startPos="1056.33" endPos="1076.33" name="Wattle St N222" parkingLength="150"/>
  <busStop id="750062@-e104_0" lane="-e104_0" startPos="55.86" endPos="75.86" name="Varley St N34" parkingLength="150"/>
  <busStop id="750063@-e104_0" lane="-e104_0" startPos="369.75" endPos="389.75" name="Varley St N223" parkingLength="150"/>
  <busStop id="750064@-e104_0" lane="-e104_0" startPos="654.29" endPos="674.29" name="Varley St N224" parkingLength="150"/>
  <busStop id="750368@-e132_0" lane="-e132_0" startPos="0.00" endPos="20.00" name="Redlynch Shopping Centre" parkingLength="150"/>
  <busStop id="750087@e136_0" lane="e136_0" startPos="36.63" endPos="56.63" name="Redlynch Railway Station N53" parkingLength="150"/>
  <busStop id="750154@e150_0" lane="e150_0" startPos="1446.49" endPos="1466.49" name="Loridan Dr C49 (Brinsmead)" parkingLength="150"/>
  <busStop id="750155@e150_0" lane="e150_0" startPos="2600.37" endPos="2620.37" name="Loridan Dr C48" parkingLength="150"/>
  <busStop id="750156@e150_0" lane="e150_0" startPos="3171.38" endPos="3191.38" name="Loridan Dr C50" parkingLength="150"/>
  <busStop id="750157@e158_0" lane="e158_0" startPos="1736.58" endPos="1756.58" name="Cairns Western Arterial C89" parkingLength="150"/>
  <busStop id="750185@e335_0" lane="e335_0" startPos="284.10" endPos="304.10" name="Pease St C29 (Cairns Villa &amp; Leisure Park)" parkingLength="150"/>
  <busStop id="750186@e160_0" lane="e160_0" startPos="348.13" endPos="368.13" name="Raintrees Shopping Centre - C287" parkingLength="150"/>
  <busStop id="750190@e351_0" lane="e351_0" startPos="161.95" endPos="181.95" name="Anderson St C230" parkingLength="150"/>
  <busStop id="750191@e351_0" lane="e351_0" startPos="441.37" endPos="461.37" name="Anderson St C35" parkingLength="150"/>
  <busStop id="750192@e351_0" lane="e351_0" startPos="754.90" endPos="774.90" name="Anderson St C36" parkingLength="150"/>
  <busStop id="750193@e351_0" lane="e351_0" startPos="1129.90" endPos="1149.90" name="Anderson St C37 (Cemetery)" parkingLength="150"/>
  <busStop id="750194@-e170_0" lane="-e170_0" startPos="92.69" endPos="112.69" name="Martyn St app Thomas St" parkingLength="150"/>
  <busStop id="750195@-e170_0" lane="-e170_0" startPos="295.10" endPos="315.10" name="Martyn St C79" parkingLength="150"/>
  <busStop id="750196@-e170_0" lane="-e170_0" startPos="716.18" endPos="736.18" name="Martyn St C19" parkingLength="150"/>
  <busStop id="750197@e172_0" lane="e172_0" startPos="275.46" endPos="295.46" name="Martyn St C223" parkingLength="150"/>
  <busStop id="750198@-e61_0" lane="-e61_0" startPos="0.00" endPos="20.00" name="Upward St C243" parkingLength="150"/>
  <busStop id="750047@-e18_0" lane="-e18_0" startPos="0.00" endPos="9.03" name="James Cook University - N242" parkingLength="150"/>
  <busStop id="750048@e17_0" lane="e17_0" startPos="682.81" endPos="702.81" name="Lydia Street N65" parkingLength="150"/>
  <busStop id="750049@e17_0" lane="e17_0" startPos="1751.41" endPos="1771.41" name="Gavin St N28" parkingLength="150"/>
  <busStop id="750076@e151_0" lane="e151_0" startPos="444.60" endPos="464.60" name="Caravonica State School - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750365@e151_0" lane="e151_0" startPos="2009.05" endPos="2029.05" name="Illawarra St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750366@e153_0" lane="e153_0" startPos="207.64" endPos="227.64" name="Lake Placid Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750077@e155_0" lane="e155_0" startPos="6.43" endPos="26.43" name="Impey St N233 (Lake Placid)" parkingLength="150"/>
  <busStop id="750078@-e153_0" lane="-e153_0" startPos="681.36" endPos="701.36" name="Lake Placid Rd N64" parkingLength="150"/>
  <busStop id="750079@e154_0" lane="e154_0" startPos="1591.35" endPos="1611.35" name="Cairns Western Art N60" parkingLength="150"/>
  <busStop id="750367@-e135_0" lane="-e135_0" startPos="194.41" endPos="214.41" name="Redlynch Intake Road - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750368@e134_0" lane="e134_0" startPos="496.21" endPos="516.21" name="Redlynch Shopping Centre" parkingLength="150"/>
  <busStop id="750080@-e126_0" lane="-e126_0" startPos="447.65" endPos="467.65" name="Michaelangelo Dr N238" parkingLength="150"/>
  <busStop id="750081@-e126_0" lane="-e126_0" startPos="745.90" endPos="765.90" name="Michaelangelo Dr N239" parkingLength="150"/>
  <busStop id="750369@-e126_0" lane="-e126_0" startPos="1135.01" endPos="1155.01" name="Redlynch - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750209@e188_0" lane="e188_0" startPos="0.00" endPos="20.00" name="Stockland Earlville" parkingLength="150"/>
  <busStop id="750210@e191_0" lane="e191_0" startPos="123.72" endPos="143.72" name="Balaclava Rd C276" parkingLength="150"/>
  <busStop id="750211@-e193_0" lane="-e193_0" startPos="2005.66" endPos="2025.66" name="Lavender St C274" parkingLength="150"/>
  <busStop id="750212@-e193_0" lane="-e193_0" startPos="2407.81" endPos="2427.81" name="Irene St (Mooroobool) C91" parkingLength="150"/>
  <busStop id="750213@e324_0" lane="e324_0" startPos="155.35" endPos="175.35" name="McGregor St C69" parkingLength="150"/>
  <busStop id="750214@e324_0" lane="e324_0" startPos="479.11" endPos="499.11" name="Swallow St C67" parkingLength="150"/>
  <busStop id="750215@e324_0" lane="e324_0" startPos="980.30" endPos="1000.30" name="Swallow St C95" parkingLength="150"/>
  <busStop id="750216@e197_0" lane="e197_0" startPos="143.84" endPos="163.84" name="English St C257" parkingLength="150"/>
  <busStop id="750217@e197_0" lane="e197_0" startPos="546.04" endPos="566.04" name="Hoare St C77" parkingLength="150"/>
  <busStop id="750218@e197_0" lane="e197_0" startPos="1061.01" endPos="1081.01" name="Hoare St C225 (Trinity Bay SHS)" parkingLength="150"/>
  <busStop id="750219@e199_0" lane="e199_0" startPos="389.03" endPos="409.03" name="Newton St C80 (TAFE)" parkingLength="150"/>
  <busStop id="750220@e200_0" lane="e200_0" startPos="46.61" endPos="66.61" name="Aumuller St C258" parkingLength="150"/>
  <busStop id="750221@e202_0" lane="e202_0" startPos="126.76" endPos="146.76" name="DFO Westcourt - C291" parkingLength="150"/>
  <busStop id="750222@-e203_0" lane="-e203_0" startPos="202.74" endPos="222.74" name="Aumuller St C269" parkingLength="150"/>
  <busStop id="750223@e205_0" lane="e205_0" startPos="32.00" endPos="52.00" name="Aumuller St C270 (Portsmith)" parkingLength="150"/>
  <busStop id="750224@e205_0" lane="e205_0" startPos="179.85" endPos="199.85" name="Aumuller St C86" parkingLength="150"/>
  <busStop id="750225@e208_0" lane="e208_0" startPos="345.69" endPos="365.69" name="Cairns Central Shopping Centre (Spence)" parkingLength="150"/>
  <busStop id="750453@e215_0" lane="e215_0" startPos="0.00" endPos="20.00" name="The Pier Cairns - Terminus Stop C" parkingLength="150"/>
  <busStop id="750456@e55_0" lane="e55_0" startPos="22.46" endPos="42.46" name="Spence Street - Temporary Stop" parkingLength="150"/>
  <busStop id="750246@e210_0" lane="e210_0" startPos="375.91" endPos="395.91" name="Cairns Central Shopping Centre - C88" parkingLength="150"/>
  <busStop id="750247@e216_0" lane="e216_0" startPos="725.48" endPos="745.48" name="Mulgrave Rd (Parramatta Pk State Sch) C85" parkingLength="150"/>
  <busStop id="750248@e216_0" lane="e216_0" startPos="1002.40" endPos="1022.40" name="Mulgrave Rd C259" parkingLength="150"/>
  <busStop id="750249@e216_0" lane="e216_0" startPos="1379.30" endPos="1399.30" name="Mulgrave Rd C260" parkingLength="150"/>
  <busStop id="750251@e347_0" lane="e347_0" startPos="440.32" endPos="460.32" name="Mulgrave Rd C263" parkingLength="150"/>
  <busStop id="750252@e347_0" lane="e347_0" startPos="818.83" endPos="838.83" name="Dalton St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750253@e347_0" lane="e347_0" startPos="1157.88" endPos="1177.88" name="Mulgrave Rd (Balaclava State Sch) C263" parkingLength="150"/>
  <busStop id="750254@e347_0" lane="e347_0" startPos="1607.52" endPos="1627.52" name="Mulgrave Rd C264" parkingLength="150"/>
  <busStop id="750255@e214_0" lane="e214_0" startPos="139.84" endPos="159.84" name="Mulgrave Rd C266" parkingLength="150"/>
  <busStop id="750267@e219_0" lane="e219_0" startPos="5.78" endPos="25.78" name="Rigg St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750410@e219_0" lane="e219_0" startPos="597.57" endPos="617.57" name="Charlotte Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750279@e221_0" lane="e221_0" startPos="81.44" endPos="101.44" name="Forest Gardens Blvd S205" parkingLength="150"/>
  <busStop id="750291@e227_0" lane="e227_0" startPos="296.24" endPos="316.24" name="Barnard Dr S207" parkingLength="150"/>
  <busStop id="750294@e230_0" lane="e230_0" startPos="1376.73" endPos="1396.73" name="Idalia Rd S210" parkingLength="150"/>
  <busStop id="750304@e240_0" lane="e240_0" startPos="140.92" endPos="160.92" name="Cattle St S42" parkingLength="150"/>
  <busStop id="750404@e240_0" lane="e240_0" startPos="660.84" endPos="680.84" name="Service Rd f/side Bruce Hwy" parkingLength="150"/>
  <busStop id="750418@e264_0" lane="e264_0" startPos="667.23" endPos="687.23" name="Castlereagh St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750312@e264_0" lane="e264_0" startPos="1741.32" endPos="1761.32" name="Cairns Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750313@e264_0" lane="e264_0" startPos="2241.88" endPos="2261.88" name="Cairns Rd S22" parkingLength="150"/>
  <busStop id="750314@e267_0" lane="e267_0" startPos="4.36" endPos="24.36" name="Norman St S23 (Gordonvale)" parkingLength="150"/>
  <busStop id="750315@e270_0" lane="e270_0" startPos="462.60" endPos="482.60" name="Riverstone Rd S24" parkingLength="150"/>
  <busStop id="750416@e270_0" lane="e270_0" startPos="653.19" endPos="673.19" name="Griffin St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750415@e270_0" lane="e270_0" startPos="1195.33" endPos="1215.33" name="Riverstone Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750414@-e276_0" lane="-e276_0" startPos="166.68" endPos="186.68" name="Hooper Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750413@-e276_0" lane="-e276_0" startPos="1329.33" endPos="1349.33" name="Fisher Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750412@-e276_0" lane="-e276_0" startPos="2543.33" endPos="2563.33" name="Gordonvale (Pyramid Estate) - Hail and Ride" parkingLength="150"/>
  <busStop id="750452@e148_0" lane="e148_0" startPos="0.00" endPos="13.30" name="The Pier Cairns - Terminus Stop B" parkingLength="3214.17"/>
  <busStop id="750128@-e52_0" lane="-e52_0" startPos="62.23" endPos="82.23" name="Abbott St C247" parkingLength="150"/>
  <busStop id="750129@-e52_0" lane="-e52_0" startPos="265.94" endPos="285.94" name="Abbott St C245" parkingLength="150"/>
  <busStop id="750132@-e58_0" lane="-e58_0" startPos="39.33" endPos="59.33" name="Cairns Private Hospital - Hail and Ride" parkingLength="150"/>
  <busStop id="750133@-e44_0" lane="-e44_0" startPos="158.42" endPos="178.42" name="Upward St C15" parkingLength="150"/>
  <busStop id="750134@e60_0" lane="e60_0" startPos="14.88" endPos="34.88" name="Sheridan St C5" parkingLength="150"/>
  <busStop id="750135@e60_0" lane="e60_0" startPos="267.33" endPos="287.33" name="Sheridan St C239" parkingLength="150"/>
  <busStop id="750136@e60_0" lane="e60_0" startPos="523.29" endPos="543.29" name="Sheridan St C6" parkingLength="150"/>
  <busStop id="750137@e60_0" lane="e60_0" startPos="725.56" endPos="745.56" name="Sheridan St C224" parkingLength="150"/>
  <busStop id="750138@e60_0" lane="e60_0" startPos="999.85" endPos="1019.85" name="Sheridan St C223" parkingLength="150"/>
  <busStop id="750139@e60_0" lane="e60_0" startPos="1297.87" endPos="1317.87" name="Sheridan St C7" parkingLength="150"/>
  <busStop id="750140@e60_0" lane="e60_0" startPos="1583.58" endPos="1603.58" name="Sheridan St C216" parkingLength="150"/>
  <busStop id="750141@e60_0" lane="e60_0" startPos="1770.13" endPos="1790.13" name="Sheridan St C8 (Tobruk Pool)" parkingLength="150"/>
  <busStop id="750142@e63_0" lane="e63_0" startPos="57.84" endPos="77.84" name="Sheridan St Cairns Nth - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750143@e63_0" lane="e63_0" startPos="294.34" endPos="314.34" name="Mother of Good Counsel School - Hail and Ride" parkingLength="150"/>
  <busStop id="750148@e70_0" lane="e70_0" startPos="927.25" endPos="947.25" name="Palmerston St - Hail and Ride (Aeroglen)" parkingLength="150"/>
  <busStop id="750101@e146_0" lane="e146_0" startPos="129.60" endPos="149.60" name="Aeroglen Dr N47" parkingLength="150"/>
  <busStop id="750373@-e144_0" lane="-e144_0" startPos="1244.63" endPos="1264.63" name="Stratford Pde - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750372@-e144_0" lane="-e144_0" startPos="1806.64" endPos="1826.64" name="Kamerunga Rd C294 (Stratford)" parkingLength="150"/>
  <busStop id="750371@-e144_0" lane="-e144_0" startPos="2668.64" endPos="2688.64" name="Primo St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750149@-e141_0" lane="-e141_0" startPos="100.52" endPos="120.52" name="Old Smithfield Rd C200" parkingLength="150"/>
  <busStop id="750150@-e141_0" lane="-e141_0" startPos="285.19" endPos="305.19" name="Freshwater State School C201" parkingLength="150"/>
  <busStop id="750151@-e141_0" lane="-e141_0" startPos="681.44" endPos="701.44" name="Old Smithfield Rd C202" parkingLength="150"/>
  <busStop id="750152@-e141_0" lane="-e141_0" startPos="1272.73" endPos="1292.73" name="Freshwater Railway Station - Hail and Ride" parkingLength="150"/>
  <busStop id="750153@-e141_0" lane="-e141_0" startPos="1916.82" endPos="1936.82" name="Ryan Weare Park - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750370@-e136_0" lane="-e136_0" startPos="177.11" endPos="197.11" name="Redlynch Railway Station - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750448@-e294_0" lane="-e294_0" startPos="0.00" endPos="20.00" name="Edmonton (Wiseman / Natale) - Hail and Ride" parkingLength="150"/>
  <busStop id="750300@e293_0" lane="e293_0" startPos="385.21" endPos="405.21" name="Hambledon Dr S43 (Sugarworld Gardens)" parkingLength="150"/>
  <busStop id="750399@-e291_0" lane="-e291_0" startPos="477.76" endPos="497.76" name="Walker Rd S55 (Sugarworld)" parkingLength="150"/>
  <busStop id="750436@-e291_0" lane="-e291_0" startPos="791.48" endPos="811.48" name="Walker Rd S227 (Isabella State School)" parkingLength="150"/>
  <busStop id="750281@-e288_0" lane="-e288_0" startPos="580.02" endPos="600.02" name="Timberlea Dr S215" parkingLength="150"/>
  <busStop id="750282@-e288_0" lane="-e288_0" startPos="1342.43" endPos="1362.43" name="Timberlea Dr S45" parkingLength="150"/>
  <busStop id="750283@-e288_0" lane="-e288_0" startPos="2051.52" endPos="2071.52" name="Timberlea Dr S211" parkingLength="150"/>
  <busStop id="750284@-e288_0" lane="-e288_0" startPos="3110.33" endPos="3130.33" name="Robert Rd S213" parkingLength="150"/>
  <busStop id="750285@-e288_0" lane="-e288_0" startPos="4371.05" endPos="4391.05" name="Robert Rd S46" parkingLength="150"/>
  <busStop id="750286@-e288_0" lane="-e288_0" startPos="5288.62" endPos="5308.62" name="Hardy Rd S47 (Tom Murray Park)" parkingLength="150"/>
  <busStop id="750287@-e221_0" lane="-e221_0" startPos="231.30" endPos="251.30" name="Forest Gardens Blvd S204" parkingLength="150"/>
  <busStop id="750288@e222_0" lane="e222_0" startPos="308.04" endPos="328.04" name="Forest Gardens Blvd S39" parkingLength="150"/>
  <busStop id="750289@e222_0" lane="e222_0" startPos="713.51" endPos="733.51" name="Forest Gardens Blvd S202" parkingLength="150"/>
  <busStop id="750290@e222_0" lane="e222_0" startPos="1101.30" endPos="1121.30" name="Forest Gardens Blvd S48" parkingLength="150"/>
  <busStop id="750114@-e361_0" lane="-e361_0" startPos="195.33" endPos="215.33" name="Cairns Base Hospital C11" parkingLength="150"/>
  <busStop id="750386@e64_0" lane="e64_0" startPos="570.95" endPos="590.95" name="Greenslopes St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750385@e64_0" lane="e64_0" startPos="1159.56" endPos="1179.56" name="Mayers St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750384@e64_0" lane="e64_0" startPos="1548.05" endPos="1568.05" name="Crathern Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750163@e64_0" lane="e64_0" startPos="2016.29" endPos="2036.29" name="Richardson St C217" parkingLength="150"/>
  <busStop id="750383@e64_0" lane="e64_0" startPos="2599.63" endPos="2619.63" name="Polentz St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750382@e64_0" lane="e64_0" startPos="3013.89" endPos="3033.89" name="Jensen St C218" parkingLength="150"/>
  <busStop id="750381@e64_0" lane="e64_0" startPos="3275.33" endPos="3295.33" name="Jensen St C219" parkingLength="150"/>
  <busStop id="750380@-e169_0" lane="-e169_0" startPos="28.61" endPos="48.61" name="Brooks St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750379@-e169_0" lane="-e169_0" startPos="319.33" endPos="339.33" name="Oregon St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750378@-e169_0" lane="-e169_0" startPos="918.57" endPos="938.57" name="Piccones Shopping Village C232" parkingLength="150"/>
  <busStop id="750208@e352_0" lane="e352_0" startPos="75.70" endPos="95.70" name="Pease St C33" parkingLength="150"/>
  <busStop id="750412@e276_0" lane="e276_0" startPos="0.00" endPos="20.00" name="Gordonvale (Pyramid Estate) - Hail and Ride" parkingLength="150"/>
  <busStop id="750316@e276_0" lane="e276_0" startPos="1193.09" endPos="1213.09" name="Fisher Rd S52" parkingLength="150"/>
  <busStop id="750317@e276_0" lane="e276_0" startPos="2357.69" endPos="2377.69" name="Dempsey St S25" parkingLength="150"/>
  <busStop id="750318@-e270_0" lane="-e270_0" startPos="468.63" endPos="488.63" name="Riverstone Rd S50" parkingLength="150"/>
  <busStop id="750319@-e270_0" lane="-e270_0" startPos="1011.13" endPos="1031.13" name="Griffin St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750320@-e270_0" lane="-e270_0" startPos="1178.35" endPos="1198.35" name="Riverstone Rd S224" parkingLength="150"/>
  <busStop id="750417@-e264_0" lane="-e264_0" startPos="251.67" endPos="271.67" name="Cairns Rd S21" parkingLength="150"/>
  <busStop id="750321@-e264_0" lane="-e264_0" startPos="734.84" endPos="754.84" name="Cairns Rd S222 (Pyramid Retirement Ctr)" parkingLength="150"/>
  <busStop id="750322@-e264_0" lane="-e264_0" startPos="1818.60" endPos="1838.60" name="Bruce Hwy S51" parkingLength="150"/>
  <busStop id="750184@e178_0" lane="e178_0" startPos="514.86" endPos="534.86" name="Murray St C31" parkingLength="150"/>
  <busStop id="750333@e332_0" lane="e332_0" startPos="0.00" endPos="20.00" name="Reservoir Rd C241" parkingLength="150"/>
  <busStop id="750158@e180_0" lane="e180_0" startPos="321.53" endPos="341.53" name="Whitfield State School C221" parkingLength="150"/>
  <busStop id="750159@e180_0" lane="e180_0" startPos="622.60" endPos="642.60" name="Park St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750160@e180_0" lane="e180_0" startPos="1057.11" endPos="1077.11" name="McManus St C215" parkingLength="150"/>
  <busStop id="750161@e183_0" lane="e183_0" startPos="208.44" endPos="228.44" name="Woodward St C207" parkingLength="150"/>
  <busStop id="750162@e183_0" lane="e183_0" startPos="953.94" endPos="973.94" name="Edge Hill" parkingLength="150"/>
  <busStop id="750437@-e67_0" lane="-e67_0" startPos="671.44" endPos="691.44" name="Collins Ave C87 (Cairns Botanic Gardens)" parkingLength="150"/>
  <busStop id="750291@e229_0" lane="e229_0" startPos="0.00" endPos="20.00" name="Barnard Dr S207" parkingLength="150"/>
  <busStop id="750269@e296_0" lane="e296_0" startPos="220.61" endPos="240.61" name="Progress Rd S4 (White Rock State School)" parkingLength="150"/>
  <busStop id="750270@e296_0" lane="e296_0" startPos="1504.41" endPos="1524.41" name="Tiffany St S206" parkingLength="150"/>
  <busStop id="750426@e296_0" lane="e296_0" startPos="2083.01" endPos="2103.01" name="Frangipanni St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750271@e296_0" lane="e296_0" startPos="2814.27" endPos="2834.27" name="Progress Rd S3 (Trinity Anglican School)" parkingLength="150"/>
  <busStop id="750272@e301_0" lane="e301_0" startPos="45.62" endPos="65.62" name="Sheehy Rd S200" parkingLength="150"/>
  <busStop id="750273@e302_0" lane="e302_0" startPos="313.86" endPos="333.86" name="Kambara St S49" parkingLength="150"/>
  <busStop id="750274@e302_0" lane="e302_0" startPos="867.46" endPos="887.46" name="Kambara St S2" parkingLength="150"/>
  <busStop id="750275@e303_0" lane="e303_0" startPos="234.88" endPos="254.88" name="Skull Rd S1" parkingLength="150"/>
  <busStop id="750429@-e301_0" lane="-e301_0" startPos="49.47" endPos="69.47" name="Sheehy Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750199@-e172_0" lane="-e172_0" startPos="342.34" endPos="362.34" name="Martyn St C235" parkingLength="150"/>
  <busStop id="750201@e170_0" lane="e170_0" startPos="32.66" endPos="52.66" name="Martyn St C20" parkingLength="150"/>
  <busStop id="750202@e170_0" lane="e170_0" startPos="646.43" endPos="666.43" name="Martyn St C226" parkingLength="150"/>
  <busStop id="750203@e358_0" lane="e358_0" startPos="144.39" endPos="164.39" name="Anderson St C227 (Cemetery)" parkingLength="150"/>
  <busStop id="750204@e358_0" lane="e358_0" startPos="362.23" endPos="382.23" name="Anderson St C228" parkingLength="150"/>
  <busStop id="750205@e358_0" lane="e358_0" startPos="650.44" endPos="670.44" name="Anderson St C229" parkingLength="150"/>
  <busStop id="750206@e358_0" lane="e358_0" startPos="971.58" endPos="991.58" name="Anderson St C28" parkingLength="150"/>
  <busStop id="750207@e358_0" lane="e358_0" startPos="1245.28" endPos="1265.28" name="Anderson St C231" parkingLength="150"/>
  <busStop id="750334@e357_0" lane="e357_0" startPos="719.31" endPos="739.31" name="Cairns Western Arterial C236" parkingLength="150"/>
  <busStop id="750376@-e150_0" lane="-e150_0" startPos="42.93" endPos="62.93" name="Loridan Dr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750375@-e150_0" lane="-e150_0" startPos="623.14" endPos="643.14" name="Loridan Dr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750374@-e150_0" lane="-e150_0" startPos="1776.72" endPos="1796.72" name="Loridan Dr (Brinsmead) - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750335@-e154_0" lane="-e154_0" startPos="559.17" endPos="579.17" name="Cairns Western Art N58" parkingLength="150"/>
  <busStop id="750336@-e151_0" lane="-e151_0" startPos="313.89" endPos="333.89" name="Cairns Western Art N59" parkingLength="150"/>
  <busStop id="750075@e152_0" lane="e152_0" startPos="4.00" endPos="24.00" name="Skyrail Base Station / Tjapukai - N240/N241" parkingLength="150"/>
  <busStop id="750073@e122_0" lane="e122_0" startPos="136.03" endPos="156.03" name="Smithfield Shopping Centre - N229" parkingLength="150"/>
  <busStop id="750047@e18_0" lane="e18_0" startPos="0.00" endPos="9.03" name="James Cook University - N242" parkingLength="150"/>
  <busStop id="750450@e57_0" lane="e57_0" startPos="0.00" endPos="20.00" name="The Pier Cairns - Terminus Stop A" parkingLength="1015"/>
  <busStop id="750250@e353_0" lane="e353_0" startPos="118.13" endPos="138.13" name="Mulgrave Rd app Creedy St" parkingLength="150"/>
  <busStop id="750256@e257_0" lane="e257_0" startPos="349.96" endPos="369.96" name="Toogood Rd C277" parkingLength="150"/>
  <busStop id="750257@e257_0" lane="e257_0" startPos="1038.16" endPos="1058.16" name="Toogood Rd C54" parkingLength="150"/>
  <busStop id="750258@e257_0" lane="e257_0" startPos="1432.47" endPos="1452.47" name="Toogood Rd C279" parkingLength="150"/>
  <busStop id="750422@e257_0" lane="e257_0" startPos="2140.84" endPos="2160.84" name="Panorama St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750421@e257_0" lane="e257_0" startPos="2872.40" endPos="2892.40" name="Forno Park - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750259@e257_0" lane="e257_0" startPos="3239.30" endPos="3259.30" name="Anderson Rd C283" parkingLength="150"/>
  <busStop id="750420@e257_0" lane="e257_0" startPos="4795.17" endPos="4815.17" name="Tracey Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750419@e257_0" lane="e257_0" startPos="5466.26" endPos="5486.26" name="Anderson Rd C286 (Coconut Village)" parkingLength="150"/>
  <busStop id="750082@e126_0" lane="e126_0" startPos="0.00" endPos="20.00" name="Redlynch N66" parkingLength="150"/>
  <busStop id="750083@e126_0" lane="e126_0" startPos="360.57" endPos="380.57" name="Michaelangelo Dr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750084@e126_0" lane="e126_0" startPos="624.19" endPos="644.19" name="Michaelangelo Dr N237" parkingLength="150"/>
  <busStop id="750085@e132_0" lane="e132_0" startPos="58.46" endPos="78.46" name="Redlynch Shopping Centre" parkingLength="150"/>
  <busStop id="750086@e135_0" lane="e135_0" startPos="602.61" endPos="622.61" name="Redlynch Intake Rd N55" parkingLength="150"/>
  <busStop id="750088@e141_0" lane="e141_0" startPos="18.99" endPos="38.99" name="Ryan Weare Park - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750089@e141_0" lane="e141_0" startPos="569.43" endPos="589.43" name="Kamerunga Rd C203" parkingLength="150"/>
  <busStop id="750090@e141_0" lane="e141_0" startPos="928.68" endPos="948.68" name="Lavis Rd C51" parkingLength="150"/>
  <busStop id="750091@e141_0" lane="e141_0" startPos="1139.52" endPos="1159.52" name="Old Smithfield Rd C46" parkingLength="150"/>
  <busStop id="750092@e141_0" lane="e141_0" startPos="1650.42" endPos="1670.42" name="Freshwater State School - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750093@e141_0" lane="e141_0" startPos="1915.58" endPos="1935.58" name="Old Smithfield Rd C44" parkingLength="150"/>
  <busStop id="750094@e143_0" lane="e143_0" startPos="161.35" endPos="181.35" name="Kamerunga Rd C47" parkingLength="150"/>
  <busStop id="750095@e144_0" lane="e144_0" startPos="642.98" endPos="662.98" name="Kamerunga Rd C52" parkingLength="150"/>
  <busStop id="750096@e144_0" lane="e144_0" startPos="1130.68" endPos="1150.68" name="Kamerunga Rd N235" parkingLength="150"/>
  <busStop id="750098@e144_0" lane="e144_0" startPos="1710.65" endPos="1730.65" name="Kamerunga Rd N51" parkingLength="150"/>
  <busStop id="750099@e144_0" lane="e144_0" startPos="2011.41" endPos="2031.41" name="Stratford Pde N49" parkingLength="150"/>
  <busStop id="750100@e144_0" lane="e144_0" startPos="2614.11" endPos="2634.11" name="Aeroglen Dr N48" parkingLength="150"/>
  <busStop id="750102@-e70_0" lane="-e70_0" startPos="246.29" endPos="266.29" name="Aeroglen Dr N46 (Aeroglen)" parkingLength="150"/>
  <busStop id="750454@e307_0" lane="e307_0" startPos="0.00" endPos="16.89" name="The Pier Cairns - Terminus Stop D" parkingLength="150"/>
  <busStop id="750431@-e302_0" lane="-e302_0" startPos="4.83" endPos="24.83" name="Kambara St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750430@-e302_0" lane="-e302_0" startPos="559.71" endPos="579.71" name="Kambara / Sheehy - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750428@-e296_0" lane="-e296_0" startPos="216.99" endPos="236.99" name="Progress Rd (Trinity Anglican Sch) - Hail and Ride" parkingLength="150"/>
  <busStop id="750427@-e296_0" lane="-e296_0" startPos="972.27" endPos="992.27" name="Frangipanni St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750425@-e296_0" lane="-e296_0" startPos="1530.56" endPos="1550.56" name="Tiffany St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750424@-e296_0" lane="-e296_0" startPos="2807.34" endPos="2827.34" name="White Rock State School - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750260@e279_0" lane="e279_0" startPos="0.00" endPos="8.14" name="Anderson Rd C285 (Coconut Village)" parkingLength="150"/>
  <busStop id="750261@-e257_0" lane="-e257_0" startPos="640.64" endPos="660.64" name="Windarra St C282" parkingLength="150"/>
  <busStop id="750262@-e257_0" lane="-e257_0" startPos="2040.10" endPos="2060.10" name="Anderson Rd C284" parkingLength="150"/>
  <busStop id="750263@-e257_0" lane="-e257_0" startPos="2562.84" endPos="2582.84" name="Fairview St C281 (Forno Park)" parkingLength="150"/>
  <busStop id="750264@-e257_0" lane="-e257_0" startPos="3308.85" endPos="3328.85" name="Toogood St C97" parkingLength="150"/>
  <busStop id="750265@-e257_0" lane="-e257_0" startPos="3893.02" endPos="3913.02" name="Toogood Rd C53" parkingLength="150"/>
  <busStop id="750266@-e257_0" lane="-e257_0" startPos="4717.82" endPos="4737.82" name="Toogood Rd C278" parkingLength="150"/>
  <busStop id="750423@-e257_0" lane="-e257_0" startPos="5088.64" endPos="5108.64" name="Toogood Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750362@e28_0" lane="e28_0" startPos="382.15" endPos="402.15" name="Mount Milman Dr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750144@e67_0" lane="e67_0" startPos="782.96" endPos="802.96" name="Collins Ave C87 (Cairns Botanic Gardens)" parkingLength="150"/>
  <busStop id="750172@-e183_0" lane="-e183_0" startPos="5.73" endPos="25.73" name="Woodward St C39" parkingLength="150"/>
  <busStop id="750173@-e183_0" lane="-e183_0" startPos="100.01" endPos="120.01" name="Edge Hill" parkingLength="150"/>
  <busStop id="750174@-e183_0" lane="-e183_0" startPos="241.33" endPos="261.33" name="Woodward St C210" parkingLength="150"/>
  <busStop id="750175@-e183_0" lane="-e183_0" startPos="507.15" endPos="527.15" name="Woodward St C209" parkingLength="150"/>
  <busStop id="750176@-e183_0" lane="-e183_0" startPos="781.81" endPos="801.81" name="Woodward St C40" parkingLength="150"/>
  <busStop id="750177@-e183_0" lane="-e183_0" startPos="902.21" endPos="922.21" name="Woodward St C208" parkingLength="150"/>
  <busStop id="750180@-e180_0" lane="-e180_0" startPos="600.01" endPos="620.01" name="McManus St C84" parkingLength="150"/>
  <busStop id="750181@-e180_0" lane="-e180_0" startPos="1104.26" endPos="1124.26" name="McManus St C220" parkingLength="150"/>
  <busStop id="750182@-e180_0" lane="-e180_0" startPos="1565.65" endPos="1585.65" name="Whitfield State School C81" parkingLength="150"/>
  <busStop id="750183@-e178_0" lane="-e178_0" startPos="405.83" endPos="425.83" name="Murray St C32" parkingLength="150"/>
  <busStop id="750364@-e151_0" lane="-e151_0" startPos="1905.18" endPos="1925.18" name="Kamerunga Rd N232 (Caravonica State School)" parkingLength="150"/>
  <busStop id="750050@-e17_0" lane="-e17_0" startPos="158.98" endPos="178.98" name="Stanton Rd N27" parkingLength="150"/>
  <busStop id="750363@-e17_0" lane="-e17_0" startPos="1396.62" endPos="1416.62" name="Lydia St app Dennison St" parkingLength="150"/>
  <busStop id="750234@-e324_0" lane="-e324_0" startPos="1442.48" endPos="1462.48" name="McGregor St C68" parkingLength="150"/>
  <busStop id="750388@e193_0" lane="e193_0" startPos="58.06" endPos="78.06" name="Irene St (Mooroobool) - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750235@e193_0" lane="e193_0" startPos="956.29" endPos="976.29" name="Grevillea St C90" parkingLength="150"/>
  <busStop id="750236@e192_0" lane="e192_0" startPos="24.77" endPos="44.77" name="Balaclava Rd C275" parkingLength="150"/>
  <busStop id="750237@-e190_0" lane="-e190_0" startPos="115.84" endPos="135.84" name="Stockland Earlville" parkingLength="150"/>
  <busStop id="750043@e344_0" lane="e344_0" startPos="350.19" endPos="370.19" name="Captain Cook Hwy N25" parkingLength="150"/>
  <busStop id="750028@e82_0" lane="e82_0" startPos="812.43" endPos="832.43" name="Arawa St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750034@-e0_0" lane="-e0_0" startPos="1885.64" endPos="1905.64" name="Evergreen St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750035@-e0_0" lane="-e0_0" startPos="2358.15" endPos="2378.15" name="Clifton Beach N211" parkingLength="150"/>
  <busStop id="750345@-e0_0" lane="-e0_0" startPos="2639.39" endPos="2659.39" name="Clifton Rd  - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750344@-e0_0" lane="-e0_0" startPos="2929.29" endPos="2949.29" name="Arlington Esp N209 (Clifton Beach)" parkingLength="150"/>
  <busStop id="750343@-e0_0" lane="-e0_0" startPos="3303.16" endPos="3323.16" name="Arlington Esp - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750342@-e0_0" lane="-e0_0" startPos="3837.08" endPos="3857.08" name="Endeavour Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750036@-e0_0" lane="-e0_0" startPos="4220.06" endPos="4240.06" name="Endeavour Road N207" parkingLength="150"/>
  <busStop id="750037@-e0_0" lane="-e0_0" startPos="4464.44" endPos="4484.44" name="Endeavour Rd N4" parkingLength="150"/>
  <busStop id="750038@-e0_0" lane="-e0_0" startPos="5359.85" endPos="5379.85" name="Cairns Tropical Zoo" parkingLength="150"/>
  <busStop id="750339@-e0_0" lane="-e0_0" startPos="7061.66" endPos="7081.66" name="Veivers Rd N204" parkingLength="150"/>
  <busStop id="750039@-e0_0" lane="-e0_0" startPos="7976.86" endPos="7996.86" name="Williams Esplanade N202" parkingLength="150"/>
  <busStop id="750040@-e0_0" lane="-e0_0" startPos="8725.47" endPos="8745.47" name="Palm Cove N1" parkingLength="150"/>
  <busStop id="750338@-e0_0" lane="-e0_0" startPos="9227.83" endPos="9247.83" name="Warren St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750292@e230_0" lane="e230_0" startPos="581.11" endPos="601.11" name="Trafalgar Rd S208" parkingLength="150"/>
  <busStop id="750293@e230_0" lane="e230_0" startPos="1058.10" endPos="1078.10" name="Trafalgar Rd S209" parkingLength="150"/>
  <busStop id="750295@e232_0" lane="e232_0" startPos="236.22" endPos="256.22" name="Robert Rd S6 (Fretwell Park)" parkingLength="150"/>
  <busStop id="750407@e232_0" lane="e232_0" startPos="815.38" endPos="835.38" name="Bicentennial Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750406@e232_0" lane="e232_0" startPos="1377.35" endPos="1397.35" name="Resolution Dr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750296@e232_0" lane="e232_0" startPos="2000.31" endPos="2020.31" name="Ravizza Dr S216" parkingLength="150"/>
  <busStop id="750297@e232_0" lane="e232_0" startPos="2682.86" endPos="2702.86" name="Ravizza Dr S217 (Edmonton Centre)" parkingLength="150"/>
  <busStop id="750298@e238_0" lane="e238_0" startPos="380.88" endPos="400.88" name="Mill Rd S218" parkingLength="150"/>
  <busStop id="750301@e238_0" lane="e238_0" startPos="1205.44" endPos="1225.44" name="Graham St S219 (John Walker Park)" parkingLength="150"/>
  <busStop id="750302@e238_0" lane="e238_0" startPos="1666.41" endPos="1686.41" name="Graham St S11" parkingLength="150"/>
  <busStop id="750303@e238_0" lane="e238_0" startPos="2103.64" endPos="2123.64" name="Mt Peter Rd S220" parkingLength="150"/>
  <busStop id="750402@e248_0" lane="e248_0" startPos="520.04" endPos="540.04" name="Farmer St (Edmonton) - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750051@e12_0" lane="e12_0" startPos="168.66" endPos="188.66" name="McGregor Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750346@-e95_0" lane="-e95_0" startPos="756.53" endPos="776.53" name="Cheviot St - Hail and Ride (Smithfield SHS)" parkingLength="150"/>
  <busStop id="750044@e93_0" lane="e93_0" startPos="1037.90" endPos="1057.90" name="Reed Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750349@e93_0" lane="e93_0" startPos="1539.72" endPos="1559.72" name="Debbie St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750350@e93_0" lane="e93_0" startPos="3359.50" endPos="3379.50" name="Manus St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750352@e93_0" lane="e93_0" startPos="4352.78" endPos="4372.78" name="Trinity Beach State School - Hail and Ride" parkingLength="150"/>
  <busStop id="750024@e93_0" lane="e93_0" startPos="4586.20" endPos="4606.20" name="Moresby St N218" parkingLength="150"/>
  <busStop id="750025@e93_0" lane="e93_0" startPos="4867.44" endPos="4887.44" name="Moresby St N217" parkingLength="150"/>
  <busStop id="750026@e93_0" lane="e93_0" startPos="5104.30" endPos="5124.30" name="Moresby St N216" parkingLength="150"/>
  <busStop id="750356@e93_0" lane="e93_0" startPos="5456.96" endPos="5476.96" name="Anderson St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750019@e90_0" lane="e90_0" startPos="216.98" endPos="236.98" name="Trinity Beach Rd N215" parkingLength="150"/>
  <busStop id="750027@e328_0" lane="e328_0" startPos="457.01" endPos="477.01" name="Trinity Beach Rd N14" parkingLength="150"/>
  <busStop id="750022@e328_0" lane="e328_0" startPos="1256.99" endPos="1276.99" name="Madang St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750358@e4_0" lane="e4_0" startPos="737.59" endPos="757.59" name="Cabarita St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750029@-e85_0" lane="-e85_0" startPos="486.81" endPos="506.81" name="Poolwood Rd N214" parkingLength="150"/>
  <busStop id="750030@-e85_0" lane="-e85_0" startPos="1595.35" endPos="1615.35" name="Wagtail Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750031@-e85_0" lane="-e85_0" startPos="2298.05" endPos="2318.05" name="Manly Cl - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750032@-e85_0" lane="-e85_0" startPos="2774.52" endPos="2794.52" name="Gannet St N9" parkingLength="150"/>
  <busStop id="750033@e86_0" lane="e86_0" startPos="0.00" endPos="14.67" name="Kewarra Beach (Cottesloe Dr) - Terminus" parkingLength="150"/>
  <busStop id="750276@-e222_0" lane="-e222_0" startPos="102.66" endPos="122.66" name="Forest Gardens Blvd S201" parkingLength="150"/>
  <busStop id="750277@-e222_0" lane="-e222_0" startPos="482.40" endPos="502.40" name="Forest Gardens Blvd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750278@-e222_0" lane="-e222_0" startPos="897.59" endPos="917.59" name="Bambusa Tce - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750392@e288_0" lane="e288_0" startPos="1449.19" endPos="1469.19" name="Hardy Rd - Hail and Ride (Tom Murray Park)" parkingLength="150"/>
  <busStop id="750394@e288_0" lane="e288_0" startPos="3619.97" endPos="3639.97" name="Templar Cr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750395@e288_0" lane="e288_0" startPos="4680.61" endPos="4700.61" name="Dan Jones St - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750396@e288_0" lane="e288_0" startPos="5393.03" endPos="5413.03" name="Timberlea Dr - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750397@e288_0" lane="e288_0" startPos="6158.46" endPos="6178.46" name="Walker Rd - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750435@e291_0" lane="e291_0" startPos="123.58" endPos="143.58" name="Walker Rd S226 (Isabella State School)" parkingLength="150"/>
  <busStop id="750398@e291_0" lane="e291_0" startPos="391.14" endPos="411.14" name="Walker Rd S54 (Sugarworld)" parkingLength="150"/>
  <busStop id="750401@e295_0" lane="e295_0" startPos="0.00" endPos="9.62" name="Edmonton (Wiseman / Natale) - Hail and Ride" parkingLength="150"/>
  <busStop id="750440@-e208_0" lane="-e208_0" startPos="40.84" endPos="60.84" name="Spence Street S" parkingLength="150"/>
  <busStop id="750227@-e205_0" lane="-e205_0" startPos="906.33" endPos="926.33" name="Aumuller St C271 (Portsmith)" parkingLength="150"/>
  <busStop id="750228@e203_0" lane="e203_0" startPos="234.15" endPos="254.15" name="Aumuller St C268" parkingLength="150"/>
  <busStop id="750229@-e200_0" lane="-e200_0" startPos="254.56" endPos="274.56" name="Mann St C272" parkingLength="150"/>
  <busStop id="750230@-e200_0" lane="-e200_0" startPos="741.74" endPos="761.74" name="Aumuller St C267" parkingLength="150"/>
  <busStop id="750231@-e197_0" lane="-e197_0" startPos="532.80" endPos="552.80" name="Hoare St C254" parkingLength="150"/>
  <busStop id="750232@-e197_0" lane="-e197_0" startPos="923.25" endPos="943.25" name="English St C256" parkingLength="150"/>
  <busStop id="750233@e198_0" lane="e198_0" startPos="531.19" endPos="551.19" name="Lennon St C273" parkingLength="150"/>
  <busStop id="750455@-e102_0" lane="-e102_0" startPos="2036.53" endPos="2056.53" name="Sunbus Depot - Dunne Street" parkingLength="150"/>
  <busStop id="750075@-e152_0" lane="-e152_0" startPos="0.00" endPos="20.00" name="Skyrail Base Station / Tjapukai - N240/N241" parkingLength="150"/>
  <busStop id="750432@e103_0" lane="e103_0" startPos="0.00" endPos="2.84" name="Sunbus Depot" parkingLength="150"/>
  <busStop id="750403@-e247_0" lane="-e247_0" startPos="26.90" endPos="46.90" name="Farmer St (Edmonton) - Hail and Ride Location" parkingLength="150"/>
  <busStop id="750260@-e280_0" lane="-e280_0" startPos="250.48" endPos="270.48" name="Anderson Rd C285 (Coconut Village)" parkingLength="150"/>
</additional>
