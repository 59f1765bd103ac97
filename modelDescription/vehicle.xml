<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="vehicle" guid="{d24a42bf-8129-5514-bc9c-e34cf3f0795e}" description="CRH2-type train of up to 16 cars (27 DOF each: body, 2 bogies, 4 wheelsets) with linear suspensions, displacement-compatible wheel-rail interaction, German track irregularity, crosswind with buffeting and the safety indices of seed 001" version="0.1.0" generationTool="railcosim fmi2-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="vehicle" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and informative traces of the model"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logCalls" description="Calls of FMI functions"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="13.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="n_cars" valueReference="1" description="Number of cars (1 … 16)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="16" min="1" max="16"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="irregularity_seed" valueReference="2" description="Seed of the random track irregularity" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="wind_seed" valueReference="3" description="Seed of the fluctuating wind field (the bridge&apos;s wind_seed: same seed, same wind)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="wind_frequencies" valueReference="4" description="Frequency lines of the wind field (a power of two); the field repeats after wind_frequencies/wind_f_max seconds; the bridge&apos;s wind_frequencies" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1024" min="2" max="16384"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="formation" valueReference="10" description="Car-type letters head first, one per car (types defined in vehicle_data: M motor, T trailer)" causality="parameter" variability="fixed" initial="exact">
      <String start="MTMTTMTMMTMTTMTM"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="vehicle_data" valueReference="11" description="Vehicle data file (TOML, see resources/crh2.toml); empty = the bundled CRH2 data" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="irregularity" valueReference="12" description="Track irregularity: german_low, german_high or none" causality="parameter" variability="fixed" initial="exact">
      <String start="german_low"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="contact" valueReference="13" description="Wheel-rail model: displacement (displacement compatibility: the wheelsets follow the rail) or hertz (all 27 DOF free, Hertzian vertical contact with lift-off, linear Kalker creep and lateral contact stiffness)" causality="parameter" variability="fixed" initial="exact">
      <String start="displacement"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="track_acceleration" valueReference="14" description="Track acceleration under the wheelsets (their inertia, displacement contact): input (the bridge&apos;s material accelerations wheelset[k].track.ay/az/ax) or difference (backward difference of vy/vz/wx between communication points, for bridges that give no accelerations)" causality="parameter" variability="fixed" initial="exact">
      <String start="difference"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="wind_barrier" valueReference="15" description="Wind barrier on the bridge (selects the aerodynamic coefficients with or without barrier)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="buffeting" valueReference="16" description="Add buffeting (seed eq. 6) from the shared fluctuating wind field to the steady wind (when wind_speed &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="stop_on_lift_off" valueReference="17" description="A wheel lift-off (hertz) or wheel unloading to P &lt;= 0 (displacement) fails fmi2DoStep with its time and wheel, instead of a logged warning and going on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="speed" valueReference="20" description="Constant train speed V (default 200 km/h, at most 200 m/s); passed on as train.speed" causality="parameter" variability="fixed" initial="exact">
      <Real start="55.55555555555556" unit="m/s" min="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="x0" valueReference="21" description="Position of the leading wheelset at t = 0 (x = 0 at the first abutment&apos;s bearing line)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="wind_speed" valueReference="22" description="Mean crosswind U perpendicular to the track, blowing towards +y (at most 100 m/s); 0 = no wind" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m/s" min="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="irregularity_lambda_min" valueReference="23" description="Shortest wavelength of the track irregularity" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.0" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="irregularity_lambda_max" valueReference="24" description="Longest wavelength of the track irregularity (at most the 1638.4 m period of the profile)" causality="parameter" variability="fixed" initial="exact">
      <Real start="120.0" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="dt_max" valueReference="25" description="Largest internal Newmark step; each communication step is split into equal steps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001" unit="s" min="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="wind_height" valueReference="26" description="Height Z above ground in the wind spectra (f = nZ/U); the bridge&apos;s wind_height: same values, same wind" causality="parameter" variability="fixed" initial="exact">
      <Real start="25.0" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="roughness_length" valueReference="27" description="Terrain roughness length z0 (u* = 0.4 U/ln(Z/z0)); the bridge&apos;s roughness_length" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="coherence_c" valueReference="28" description="Davenport coherence decay coefficient C; the bridge&apos;s coherence_c" causality="parameter" variability="fixed" initial="exact">
      <Real start="16.0" unit="1" min="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="wind_f_max" valueReference="29" description="Highest frequency of the fluctuating wind; the bridge&apos;s wind_f_max" causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" unit="Hz" min="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="wind_dx" valueReference="30" description="Spacing of the wind field&apos;s stations along x; the bridge&apos;s wind_dx" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.0" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wind_x_start" valueReference="31" description="x of the first wind station (the start of the station chain shared with the bridge)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1000.0" unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="wheelset[1].track.dy" valueReference="1001" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="wheelset[2].track.dy" valueReference="1002" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="wheelset[3].track.dy" valueReference="1003" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="wheelset[4].track.dy" valueReference="1004" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="wheelset[5].track.dy" valueReference="1005" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="wheelset[6].track.dy" valueReference="1006" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="wheelset[7].track.dy" valueReference="1007" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="wheelset[8].track.dy" valueReference="1008" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="wheelset[9].track.dy" valueReference="1009" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="wheelset[10].track.dy" valueReference="1010" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="wheelset[11].track.dy" valueReference="1011" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="wheelset[12].track.dy" valueReference="1012" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="wheelset[13].track.dy" valueReference="1013" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="wheelset[14].track.dy" valueReference="1014" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="wheelset[15].track.dy" valueReference="1015" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="wheelset[16].track.dy" valueReference="1016" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="wheelset[17].track.dy" valueReference="1017" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="wheelset[18].track.dy" valueReference="1018" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="wheelset[19].track.dy" valueReference="1019" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wheelset[20].track.dy" valueReference="1020" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="wheelset[21].track.dy" valueReference="1021" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wheelset[22].track.dy" valueReference="1022" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wheelset[23].track.dy" valueReference="1023" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="wheelset[24].track.dy" valueReference="1024" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="wheelset[25].track.dy" valueReference="1025" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="wheelset[26].track.dy" valueReference="1026" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="wheelset[27].track.dy" valueReference="1027" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wheelset[28].track.dy" valueReference="1028" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="wheelset[29].track.dy" valueReference="1029" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wheelset[30].track.dy" valueReference="1030" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wheelset[31].track.dy" valueReference="1031" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wheelset[32].track.dy" valueReference="1032" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wheelset[33].track.dy" valueReference="1033" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="wheelset[34].track.dy" valueReference="1034" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="wheelset[35].track.dy" valueReference="1035" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="wheelset[36].track.dy" valueReference="1036" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="wheelset[37].track.dy" valueReference="1037" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="wheelset[38].track.dy" valueReference="1038" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="wheelset[39].track.dy" valueReference="1039" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="wheelset[40].track.dy" valueReference="1040" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="wheelset[41].track.dy" valueReference="1041" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="wheelset[42].track.dy" valueReference="1042" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="wheelset[43].track.dy" valueReference="1043" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="wheelset[44].track.dy" valueReference="1044" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="wheelset[45].track.dy" valueReference="1045" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="wheelset[46].track.dy" valueReference="1046" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="wheelset[47].track.dy" valueReference="1047" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="wheelset[48].track.dy" valueReference="1048" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="wheelset[49].track.dy" valueReference="1049" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="wheelset[50].track.dy" valueReference="1050" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="wheelset[51].track.dy" valueReference="1051" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="wheelset[52].track.dy" valueReference="1052" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="wheelset[53].track.dy" valueReference="1053" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="wheelset[54].track.dy" valueReference="1054" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="wheelset[55].track.dy" valueReference="1055" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="wheelset[56].track.dy" valueReference="1056" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="wheelset[57].track.dy" valueReference="1057" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="wheelset[58].track.dy" valueReference="1058" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="wheelset[59].track.dy" valueReference="1059" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheelset[60].track.dy" valueReference="1060" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheelset[61].track.dy" valueReference="1061" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="wheelset[62].track.dy" valueReference="1062" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wheelset[63].track.dy" valueReference="1063" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wheelset[64].track.dy" valueReference="1064" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wheelset[1].track.dz" valueReference="1101" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="wheelset[2].track.dz" valueReference="1102" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="wheelset[3].track.dz" valueReference="1103" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="wheelset[4].track.dz" valueReference="1104" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="wheelset[5].track.dz" valueReference="1105" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="wheelset[6].track.dz" valueReference="1106" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wheelset[7].track.dz" valueReference="1107" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="wheelset[8].track.dz" valueReference="1108" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="wheelset[9].track.dz" valueReference="1109" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="wheelset[10].track.dz" valueReference="1110" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="wheelset[11].track.dz" valueReference="1111" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="wheelset[12].track.dz" valueReference="1112" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="wheelset[13].track.dz" valueReference="1113" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="wheelset[14].track.dz" valueReference="1114" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="wheelset[15].track.dz" valueReference="1115" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="wheelset[16].track.dz" valueReference="1116" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="wheelset[17].track.dz" valueReference="1117" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="wheelset[18].track.dz" valueReference="1118" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="wheelset[19].track.dz" valueReference="1119" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="wheelset[20].track.dz" valueReference="1120" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="wheelset[21].track.dz" valueReference="1121" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="wheelset[22].track.dz" valueReference="1122" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="wheelset[23].track.dz" valueReference="1123" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="wheelset[24].track.dz" valueReference="1124" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="wheelset[25].track.dz" valueReference="1125" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="wheelset[26].track.dz" valueReference="1126" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="wheelset[27].track.dz" valueReference="1127" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="wheelset[28].track.dz" valueReference="1128" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="wheelset[29].track.dz" valueReference="1129" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="wheelset[30].track.dz" valueReference="1130" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="wheelset[31].track.dz" valueReference="1131" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="wheelset[32].track.dz" valueReference="1132" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="wheelset[33].track.dz" valueReference="1133" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="wheelset[34].track.dz" valueReference="1134" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="wheelset[35].track.dz" valueReference="1135" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="wheelset[36].track.dz" valueReference="1136" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="wheelset[37].track.dz" valueReference="1137" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="wheelset[38].track.dz" valueReference="1138" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="wheelset[39].track.dz" valueReference="1139" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="wheelset[40].track.dz" valueReference="1140" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="wheelset[41].track.dz" valueReference="1141" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="wheelset[42].track.dz" valueReference="1142" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="wheelset[43].track.dz" valueReference="1143" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="wheelset[44].track.dz" valueReference="1144" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="wheelset[45].track.dz" valueReference="1145" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="wheelset[46].track.dz" valueReference="1146" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="wheelset[47].track.dz" valueReference="1147" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="wheelset[48].track.dz" valueReference="1148" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="wheelset[49].track.dz" valueReference="1149" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="wheelset[50].track.dz" valueReference="1150" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="wheelset[51].track.dz" valueReference="1151" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="wheelset[52].track.dz" valueReference="1152" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="wheelset[53].track.dz" valueReference="1153" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="wheelset[54].track.dz" valueReference="1154" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="wheelset[55].track.dz" valueReference="1155" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="wheelset[56].track.dz" valueReference="1156" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="wheelset[57].track.dz" valueReference="1157" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="wheelset[58].track.dz" valueReference="1158" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="wheelset[59].track.dz" valueReference="1159" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="wheelset[60].track.dz" valueReference="1160" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="wheelset[61].track.dz" valueReference="1161" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="wheelset[62].track.dz" valueReference="1162" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="wheelset[63].track.dz" valueReference="1163" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="wheelset[64].track.dz" valueReference="1164" description="Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="wheelset[1].track.rx" valueReference="1201" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="wheelset[2].track.rx" valueReference="1202" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="wheelset[3].track.rx" valueReference="1203" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="wheelset[4].track.rx" valueReference="1204" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="wheelset[5].track.rx" valueReference="1205" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="wheelset[6].track.rx" valueReference="1206" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="wheelset[7].track.rx" valueReference="1207" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="wheelset[8].track.rx" valueReference="1208" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="wheelset[9].track.rx" valueReference="1209" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="wheelset[10].track.rx" valueReference="1210" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="wheelset[11].track.rx" valueReference="1211" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="wheelset[12].track.rx" valueReference="1212" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="wheelset[13].track.rx" valueReference="1213" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="wheelset[14].track.rx" valueReference="1214" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="wheelset[15].track.rx" valueReference="1215" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="wheelset[16].track.rx" valueReference="1216" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="wheelset[17].track.rx" valueReference="1217" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="wheelset[18].track.rx" valueReference="1218" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="wheelset[19].track.rx" valueReference="1219" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="wheelset[20].track.rx" valueReference="1220" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="wheelset[21].track.rx" valueReference="1221" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="wheelset[22].track.rx" valueReference="1222" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="wheelset[23].track.rx" valueReference="1223" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="wheelset[24].track.rx" valueReference="1224" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="wheelset[25].track.rx" valueReference="1225" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="wheelset[26].track.rx" valueReference="1226" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="wheelset[27].track.rx" valueReference="1227" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="wheelset[28].track.rx" valueReference="1228" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="wheelset[29].track.rx" valueReference="1229" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="wheelset[30].track.rx" valueReference="1230" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="wheelset[31].track.rx" valueReference="1231" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="wheelset[32].track.rx" valueReference="1232" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="wheelset[33].track.rx" valueReference="1233" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="wheelset[34].track.rx" valueReference="1234" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="wheelset[35].track.rx" valueReference="1235" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="wheelset[36].track.rx" valueReference="1236" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="wheelset[37].track.rx" valueReference="1237" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="wheelset[38].track.rx" valueReference="1238" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="wheelset[39].track.rx" valueReference="1239" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="wheelset[40].track.rx" valueReference="1240" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="wheelset[41].track.rx" valueReference="1241" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="wheelset[42].track.rx" valueReference="1242" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="wheelset[43].track.rx" valueReference="1243" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="wheelset[44].track.rx" valueReference="1244" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="wheelset[45].track.rx" valueReference="1245" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="wheelset[46].track.rx" valueReference="1246" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="wheelset[47].track.rx" valueReference="1247" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="wheelset[48].track.rx" valueReference="1248" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="wheelset[49].track.rx" valueReference="1249" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="wheelset[50].track.rx" valueReference="1250" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="wheelset[51].track.rx" valueReference="1251" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="wheelset[52].track.rx" valueReference="1252" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="wheelset[53].track.rx" valueReference="1253" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="wheelset[54].track.rx" valueReference="1254" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="wheelset[55].track.rx" valueReference="1255" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="wheelset[56].track.rx" valueReference="1256" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="wheelset[57].track.rx" valueReference="1257" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="wheelset[58].track.rx" valueReference="1258" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="wheelset[59].track.rx" valueReference="1259" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="wheelset[60].track.rx" valueReference="1260" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="wheelset[61].track.rx" valueReference="1261" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="wheelset[62].track.rx" valueReference="1262" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="wheelset[63].track.rx" valueReference="1263" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="wheelset[64].track.rx" valueReference="1264" description="Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="wheelset[1].track.vy" valueReference="1301" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="wheelset[2].track.vy" valueReference="1302" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="wheelset[3].track.vy" valueReference="1303" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="wheelset[4].track.vy" valueReference="1304" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="wheelset[5].track.vy" valueReference="1305" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="wheelset[6].track.vy" valueReference="1306" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="wheelset[7].track.vy" valueReference="1307" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="wheelset[8].track.vy" valueReference="1308" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="wheelset[9].track.vy" valueReference="1309" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="wheelset[10].track.vy" valueReference="1310" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="wheelset[11].track.vy" valueReference="1311" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="wheelset[12].track.vy" valueReference="1312" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="wheelset[13].track.vy" valueReference="1313" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="wheelset[14].track.vy" valueReference="1314" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="wheelset[15].track.vy" valueReference="1315" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="wheelset[16].track.vy" valueReference="1316" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="wheelset[17].track.vy" valueReference="1317" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="wheelset[18].track.vy" valueReference="1318" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="wheelset[19].track.vy" valueReference="1319" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="wheelset[20].track.vy" valueReference="1320" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="wheelset[21].track.vy" valueReference="1321" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="wheelset[22].track.vy" valueReference="1322" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="wheelset[23].track.vy" valueReference="1323" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="wheelset[24].track.vy" valueReference="1324" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="wheelset[25].track.vy" valueReference="1325" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="wheelset[26].track.vy" valueReference="1326" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="wheelset[27].track.vy" valueReference="1327" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="wheelset[28].track.vy" valueReference="1328" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="wheelset[29].track.vy" valueReference="1329" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="wheelset[30].track.vy" valueReference="1330" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="wheelset[31].track.vy" valueReference="1331" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="wheelset[32].track.vy" valueReference="1332" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="wheelset[33].track.vy" valueReference="1333" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="wheelset[34].track.vy" valueReference="1334" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="wheelset[35].track.vy" valueReference="1335" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="wheelset[36].track.vy" valueReference="1336" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="wheelset[37].track.vy" valueReference="1337" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="wheelset[38].track.vy" valueReference="1338" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="wheelset[39].track.vy" valueReference="1339" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="wheelset[40].track.vy" valueReference="1340" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="wheelset[41].track.vy" valueReference="1341" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="wheelset[42].track.vy" valueReference="1342" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="wheelset[43].track.vy" valueReference="1343" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="wheelset[44].track.vy" valueReference="1344" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="wheelset[45].track.vy" valueReference="1345" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="wheelset[46].track.vy" valueReference="1346" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="wheelset[47].track.vy" valueReference="1347" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="wheelset[48].track.vy" valueReference="1348" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="wheelset[49].track.vy" valueReference="1349" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="wheelset[50].track.vy" valueReference="1350" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="wheelset[51].track.vy" valueReference="1351" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="wheelset[52].track.vy" valueReference="1352" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="wheelset[53].track.vy" valueReference="1353" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="wheelset[54].track.vy" valueReference="1354" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="wheelset[55].track.vy" valueReference="1355" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="wheelset[56].track.vy" valueReference="1356" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="wheelset[57].track.vy" valueReference="1357" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="wheelset[58].track.vy" valueReference="1358" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="wheelset[59].track.vy" valueReference="1359" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="wheelset[60].track.vy" valueReference="1360" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="wheelset[61].track.vy" valueReference="1361" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="wheelset[62].track.vy" valueReference="1362" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="wheelset[63].track.vy" valueReference="1363" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="wheelset[64].track.vy" valueReference="1364" description="Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="wheelset[1].track.vz" valueReference="1401" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="wheelset[2].track.vz" valueReference="1402" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="wheelset[3].track.vz" valueReference="1403" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="wheelset[4].track.vz" valueReference="1404" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="wheelset[5].track.vz" valueReference="1405" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="wheelset[6].track.vz" valueReference="1406" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="wheelset[7].track.vz" valueReference="1407" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="wheelset[8].track.vz" valueReference="1408" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="wheelset[9].track.vz" valueReference="1409" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="wheelset[10].track.vz" valueReference="1410" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="wheelset[11].track.vz" valueReference="1411" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="wheelset[12].track.vz" valueReference="1412" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="wheelset[13].track.vz" valueReference="1413" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="wheelset[14].track.vz" valueReference="1414" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="wheelset[15].track.vz" valueReference="1415" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="wheelset[16].track.vz" valueReference="1416" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="wheelset[17].track.vz" valueReference="1417" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="wheelset[18].track.vz" valueReference="1418" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="wheelset[19].track.vz" valueReference="1419" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="wheelset[20].track.vz" valueReference="1420" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="wheelset[21].track.vz" valueReference="1421" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="wheelset[22].track.vz" valueReference="1422" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="wheelset[23].track.vz" valueReference="1423" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="wheelset[24].track.vz" valueReference="1424" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="wheelset[25].track.vz" valueReference="1425" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="wheelset[26].track.vz" valueReference="1426" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="wheelset[27].track.vz" valueReference="1427" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="wheelset[28].track.vz" valueReference="1428" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="wheelset[29].track.vz" valueReference="1429" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="wheelset[30].track.vz" valueReference="1430" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="wheelset[31].track.vz" valueReference="1431" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="wheelset[32].track.vz" valueReference="1432" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="wheelset[33].track.vz" valueReference="1433" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="wheelset[34].track.vz" valueReference="1434" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="wheelset[35].track.vz" valueReference="1435" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="wheelset[36].track.vz" valueReference="1436" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="wheelset[37].track.vz" valueReference="1437" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="wheelset[38].track.vz" valueReference="1438" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="wheelset[39].track.vz" valueReference="1439" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="wheelset[40].track.vz" valueReference="1440" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="wheelset[41].track.vz" valueReference="1441" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="wheelset[42].track.vz" valueReference="1442" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="wheelset[43].track.vz" valueReference="1443" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="wheelset[44].track.vz" valueReference="1444" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="wheelset[45].track.vz" valueReference="1445" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="wheelset[46].track.vz" valueReference="1446" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="wheelset[47].track.vz" valueReference="1447" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="wheelset[48].track.vz" valueReference="1448" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="wheelset[49].track.vz" valueReference="1449" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="wheelset[50].track.vz" valueReference="1450" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="wheelset[51].track.vz" valueReference="1451" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="wheelset[52].track.vz" valueReference="1452" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="wheelset[53].track.vz" valueReference="1453" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="wheelset[54].track.vz" valueReference="1454" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="wheelset[55].track.vz" valueReference="1455" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="wheelset[56].track.vz" valueReference="1456" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="wheelset[57].track.vz" valueReference="1457" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="wheelset[58].track.vz" valueReference="1458" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="wheelset[59].track.vz" valueReference="1459" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="wheelset[60].track.vz" valueReference="1460" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="wheelset[61].track.vz" valueReference="1461" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="wheelset[62].track.vz" valueReference="1462" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="wheelset[63].track.vz" valueReference="1463" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="wheelset[64].track.vz" valueReference="1464" description="Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="wheelset[1].track.wx" valueReference="1501" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="wheelset[2].track.wx" valueReference="1502" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="wheelset[3].track.wx" valueReference="1503" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="wheelset[4].track.wx" valueReference="1504" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="wheelset[5].track.wx" valueReference="1505" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="wheelset[6].track.wx" valueReference="1506" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="wheelset[7].track.wx" valueReference="1507" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="wheelset[8].track.wx" valueReference="1508" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="wheelset[9].track.wx" valueReference="1509" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="wheelset[10].track.wx" valueReference="1510" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="wheelset[11].track.wx" valueReference="1511" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="wheelset[12].track.wx" valueReference="1512" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="wheelset[13].track.wx" valueReference="1513" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="wheelset[14].track.wx" valueReference="1514" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="wheelset[15].track.wx" valueReference="1515" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="wheelset[16].track.wx" valueReference="1516" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="wheelset[17].track.wx" valueReference="1517" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="wheelset[18].track.wx" valueReference="1518" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="wheelset[19].track.wx" valueReference="1519" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="wheelset[20].track.wx" valueReference="1520" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="wheelset[21].track.wx" valueReference="1521" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="wheelset[22].track.wx" valueReference="1522" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="wheelset[23].track.wx" valueReference="1523" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="wheelset[24].track.wx" valueReference="1524" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="wheelset[25].track.wx" valueReference="1525" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="wheelset[26].track.wx" valueReference="1526" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="wheelset[27].track.wx" valueReference="1527" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="wheelset[28].track.wx" valueReference="1528" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="wheelset[29].track.wx" valueReference="1529" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="wheelset[30].track.wx" valueReference="1530" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="wheelset[31].track.wx" valueReference="1531" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="wheelset[32].track.wx" valueReference="1532" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="wheelset[33].track.wx" valueReference="1533" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="wheelset[34].track.wx" valueReference="1534" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="wheelset[35].track.wx" valueReference="1535" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="wheelset[36].track.wx" valueReference="1536" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="wheelset[37].track.wx" valueReference="1537" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="wheelset[38].track.wx" valueReference="1538" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="wheelset[39].track.wx" valueReference="1539" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="wheelset[40].track.wx" valueReference="1540" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="wheelset[41].track.wx" valueReference="1541" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="wheelset[42].track.wx" valueReference="1542" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="wheelset[43].track.wx" valueReference="1543" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="wheelset[44].track.wx" valueReference="1544" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="wheelset[45].track.wx" valueReference="1545" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="wheelset[46].track.wx" valueReference="1546" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="wheelset[47].track.wx" valueReference="1547" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="wheelset[48].track.wx" valueReference="1548" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="wheelset[49].track.wx" valueReference="1549" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="wheelset[50].track.wx" valueReference="1550" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="wheelset[51].track.wx" valueReference="1551" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="wheelset[52].track.wx" valueReference="1552" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="wheelset[53].track.wx" valueReference="1553" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="wheelset[54].track.wx" valueReference="1554" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="wheelset[55].track.wx" valueReference="1555" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="wheelset[56].track.wx" valueReference="1556" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="wheelset[57].track.wx" valueReference="1557" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="wheelset[58].track.wx" valueReference="1558" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="wheelset[59].track.wx" valueReference="1559" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="wheelset[60].track.wx" valueReference="1560" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="wheelset[61].track.wx" valueReference="1561" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="wheelset[62].track.wx" valueReference="1562" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="wheelset[63].track.wx" valueReference="1563" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="wheelset[64].track.wx" valueReference="1564" description="Rate of rx (bridge load[k].wx)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="wheelset[1].track.sy" valueReference="1601" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="wheelset[2].track.sy" valueReference="1602" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="wheelset[3].track.sy" valueReference="1603" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="wheelset[4].track.sy" valueReference="1604" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="wheelset[5].track.sy" valueReference="1605" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="wheelset[6].track.sy" valueReference="1606" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="wheelset[7].track.sy" valueReference="1607" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="wheelset[8].track.sy" valueReference="1608" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="wheelset[9].track.sy" valueReference="1609" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="wheelset[10].track.sy" valueReference="1610" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="wheelset[11].track.sy" valueReference="1611" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="wheelset[12].track.sy" valueReference="1612" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="wheelset[13].track.sy" valueReference="1613" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="wheelset[14].track.sy" valueReference="1614" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="wheelset[15].track.sy" valueReference="1615" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="wheelset[16].track.sy" valueReference="1616" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="wheelset[17].track.sy" valueReference="1617" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="wheelset[18].track.sy" valueReference="1618" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="wheelset[19].track.sy" valueReference="1619" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="wheelset[20].track.sy" valueReference="1620" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="wheelset[21].track.sy" valueReference="1621" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="wheelset[22].track.sy" valueReference="1622" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="wheelset[23].track.sy" valueReference="1623" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="wheelset[24].track.sy" valueReference="1624" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="wheelset[25].track.sy" valueReference="1625" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="wheelset[26].track.sy" valueReference="1626" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="wheelset[27].track.sy" valueReference="1627" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="wheelset[28].track.sy" valueReference="1628" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="wheelset[29].track.sy" valueReference="1629" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="wheelset[30].track.sy" valueReference="1630" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="wheelset[31].track.sy" valueReference="1631" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="wheelset[32].track.sy" valueReference="1632" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="wheelset[33].track.sy" valueReference="1633" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="wheelset[34].track.sy" valueReference="1634" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="wheelset[35].track.sy" valueReference="1635" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="wheelset[36].track.sy" valueReference="1636" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="wheelset[37].track.sy" valueReference="1637" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="wheelset[38].track.sy" valueReference="1638" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="wheelset[39].track.sy" valueReference="1639" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="wheelset[40].track.sy" valueReference="1640" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="wheelset[41].track.sy" valueReference="1641" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="wheelset[42].track.sy" valueReference="1642" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="wheelset[43].track.sy" valueReference="1643" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="wheelset[44].track.sy" valueReference="1644" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="wheelset[45].track.sy" valueReference="1645" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="wheelset[46].track.sy" valueReference="1646" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="wheelset[47].track.sy" valueReference="1647" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="wheelset[48].track.sy" valueReference="1648" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="wheelset[49].track.sy" valueReference="1649" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="wheelset[50].track.sy" valueReference="1650" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="wheelset[51].track.sy" valueReference="1651" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="wheelset[52].track.sy" valueReference="1652" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="wheelset[53].track.sy" valueReference="1653" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="wheelset[54].track.sy" valueReference="1654" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="wheelset[55].track.sy" valueReference="1655" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="wheelset[56].track.sy" valueReference="1656" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="wheelset[57].track.sy" valueReference="1657" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="wheelset[58].track.sy" valueReference="1658" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="wheelset[59].track.sy" valueReference="1659" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="wheelset[60].track.sy" valueReference="1660" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="wheelset[61].track.sy" valueReference="1661" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="wheelset[62].track.sy" valueReference="1662" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="wheelset[63].track.sy" valueReference="1663" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="wheelset[64].track.sy" valueReference="1664" description="Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="wheelset[1].track.sz" valueReference="1701" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="wheelset[2].track.sz" valueReference="1702" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="wheelset[3].track.sz" valueReference="1703" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="wheelset[4].track.sz" valueReference="1704" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="wheelset[5].track.sz" valueReference="1705" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="wheelset[6].track.sz" valueReference="1706" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="wheelset[7].track.sz" valueReference="1707" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="wheelset[8].track.sz" valueReference="1708" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="wheelset[9].track.sz" valueReference="1709" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="wheelset[10].track.sz" valueReference="1710" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="wheelset[11].track.sz" valueReference="1711" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="wheelset[12].track.sz" valueReference="1712" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="wheelset[13].track.sz" valueReference="1713" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="wheelset[14].track.sz" valueReference="1714" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="wheelset[15].track.sz" valueReference="1715" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="wheelset[16].track.sz" valueReference="1716" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="wheelset[17].track.sz" valueReference="1717" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="wheelset[18].track.sz" valueReference="1718" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="wheelset[19].track.sz" valueReference="1719" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="wheelset[20].track.sz" valueReference="1720" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="wheelset[21].track.sz" valueReference="1721" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="wheelset[22].track.sz" valueReference="1722" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="wheelset[23].track.sz" valueReference="1723" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="wheelset[24].track.sz" valueReference="1724" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="wheelset[25].track.sz" valueReference="1725" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="wheelset[26].track.sz" valueReference="1726" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="wheelset[27].track.sz" valueReference="1727" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="wheelset[28].track.sz" valueReference="1728" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="wheelset[29].track.sz" valueReference="1729" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="wheelset[30].track.sz" valueReference="1730" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="wheelset[31].track.sz" valueReference="1731" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="wheelset[32].track.sz" valueReference="1732" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="wheelset[33].track.sz" valueReference="1733" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="wheelset[34].track.sz" valueReference="1734" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="wheelset[35].track.sz" valueReference="1735" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="wheelset[36].track.sz" valueReference="1736" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="wheelset[37].track.sz" valueReference="1737" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="wheelset[38].track.sz" valueReference="1738" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="wheelset[39].track.sz" valueReference="1739" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="wheelset[40].track.sz" valueReference="1740" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="wheelset[41].track.sz" valueReference="1741" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="wheelset[42].track.sz" valueReference="1742" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="wheelset[43].track.sz" valueReference="1743" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="wheelset[44].track.sz" valueReference="1744" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="wheelset[45].track.sz" valueReference="1745" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="wheelset[46].track.sz" valueReference="1746" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="wheelset[47].track.sz" valueReference="1747" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="wheelset[48].track.sz" valueReference="1748" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="wheelset[49].track.sz" valueReference="1749" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="wheelset[50].track.sz" valueReference="1750" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="wheelset[51].track.sz" valueReference="1751" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="wheelset[52].track.sz" valueReference="1752" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="wheelset[53].track.sz" valueReference="1753" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="wheelset[54].track.sz" valueReference="1754" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="wheelset[55].track.sz" valueReference="1755" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="wheelset[56].track.sz" valueReference="1756" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="wheelset[57].track.sz" valueReference="1757" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="wheelset[58].track.sz" valueReference="1758" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="wheelset[59].track.sz" valueReference="1759" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="wheelset[60].track.sz" valueReference="1760" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="wheelset[61].track.sz" valueReference="1761" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="wheelset[62].track.sz" valueReference="1762" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="wheelset[63].track.sz" valueReference="1763" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="wheelset[64].track.sz" valueReference="1764" description="Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)" causality="input" variability="continuous">
      <Real start="0.0" unit="1"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="wheelset[1].track.ay" valueReference="4001" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="wheelset[2].track.ay" valueReference="4002" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="wheelset[3].track.ay" valueReference="4003" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="wheelset[4].track.ay" valueReference="4004" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="wheelset[5].track.ay" valueReference="4005" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="wheelset[6].track.ay" valueReference="4006" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="wheelset[7].track.ay" valueReference="4007" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="wheelset[8].track.ay" valueReference="4008" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="wheelset[9].track.ay" valueReference="4009" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="wheelset[10].track.ay" valueReference="4010" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="wheelset[11].track.ay" valueReference="4011" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="wheelset[12].track.ay" valueReference="4012" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="wheelset[13].track.ay" valueReference="4013" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="wheelset[14].track.ay" valueReference="4014" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="wheelset[15].track.ay" valueReference="4015" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="wheelset[16].track.ay" valueReference="4016" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="wheelset[17].track.ay" valueReference="4017" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="wheelset[18].track.ay" valueReference="4018" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="wheelset[19].track.ay" valueReference="4019" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="wheelset[20].track.ay" valueReference="4020" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="wheelset[21].track.ay" valueReference="4021" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="wheelset[22].track.ay" valueReference="4022" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="wheelset[23].track.ay" valueReference="4023" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="wheelset[24].track.ay" valueReference="4024" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="wheelset[25].track.ay" valueReference="4025" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="wheelset[26].track.ay" valueReference="4026" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="wheelset[27].track.ay" valueReference="4027" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="wheelset[28].track.ay" valueReference="4028" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="wheelset[29].track.ay" valueReference="4029" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="wheelset[30].track.ay" valueReference="4030" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="wheelset[31].track.ay" valueReference="4031" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="wheelset[32].track.ay" valueReference="4032" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="wheelset[33].track.ay" valueReference="4033" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="wheelset[34].track.ay" valueReference="4034" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="wheelset[35].track.ay" valueReference="4035" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="wheelset[36].track.ay" valueReference="4036" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="wheelset[37].track.ay" valueReference="4037" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="wheelset[38].track.ay" valueReference="4038" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="wheelset[39].track.ay" valueReference="4039" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="wheelset[40].track.ay" valueReference="4040" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="wheelset[41].track.ay" valueReference="4041" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="wheelset[42].track.ay" valueReference="4042" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="wheelset[43].track.ay" valueReference="4043" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="wheelset[44].track.ay" valueReference="4044" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="wheelset[45].track.ay" valueReference="4045" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="wheelset[46].track.ay" valueReference="4046" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="wheelset[47].track.ay" valueReference="4047" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="wheelset[48].track.ay" valueReference="4048" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="wheelset[49].track.ay" valueReference="4049" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="wheelset[50].track.ay" valueReference="4050" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="wheelset[51].track.ay" valueReference="4051" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="wheelset[52].track.ay" valueReference="4052" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="wheelset[53].track.ay" valueReference="4053" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="wheelset[54].track.ay" valueReference="4054" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="wheelset[55].track.ay" valueReference="4055" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="wheelset[56].track.ay" valueReference="4056" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="wheelset[57].track.ay" valueReference="4057" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="wheelset[58].track.ay" valueReference="4058" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="wheelset[59].track.ay" valueReference="4059" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="wheelset[60].track.ay" valueReference="4060" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="wheelset[61].track.ay" valueReference="4061" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="wheelset[62].track.ay" valueReference="4062" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="wheelset[63].track.ay" valueReference="4063" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="wheelset[64].track.ay" valueReference="4064" description="Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="wheelset[1].track.az" valueReference="4101" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="wheelset[2].track.az" valueReference="4102" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="wheelset[3].track.az" valueReference="4103" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="wheelset[4].track.az" valueReference="4104" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="wheelset[5].track.az" valueReference="4105" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="wheelset[6].track.az" valueReference="4106" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="wheelset[7].track.az" valueReference="4107" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="wheelset[8].track.az" valueReference="4108" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="wheelset[9].track.az" valueReference="4109" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="wheelset[10].track.az" valueReference="4110" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="wheelset[11].track.az" valueReference="4111" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="wheelset[12].track.az" valueReference="4112" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="wheelset[13].track.az" valueReference="4113" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="wheelset[14].track.az" valueReference="4114" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="wheelset[15].track.az" valueReference="4115" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="wheelset[16].track.az" valueReference="4116" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="wheelset[17].track.az" valueReference="4117" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="wheelset[18].track.az" valueReference="4118" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="wheelset[19].track.az" valueReference="4119" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="wheelset[20].track.az" valueReference="4120" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="wheelset[21].track.az" valueReference="4121" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="wheelset[22].track.az" valueReference="4122" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="wheelset[23].track.az" valueReference="4123" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="wheelset[24].track.az" valueReference="4124" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="wheelset[25].track.az" valueReference="4125" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="wheelset[26].track.az" valueReference="4126" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="wheelset[27].track.az" valueReference="4127" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="wheelset[28].track.az" valueReference="4128" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="wheelset[29].track.az" valueReference="4129" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="wheelset[30].track.az" valueReference="4130" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="wheelset[31].track.az" valueReference="4131" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="wheelset[32].track.az" valueReference="4132" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="wheelset[33].track.az" valueReference="4133" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="wheelset[34].track.az" valueReference="4134" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="wheelset[35].track.az" valueReference="4135" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="wheelset[36].track.az" valueReference="4136" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="wheelset[37].track.az" valueReference="4137" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="wheelset[38].track.az" valueReference="4138" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="wheelset[39].track.az" valueReference="4139" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="wheelset[40].track.az" valueReference="4140" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="wheelset[41].track.az" valueReference="4141" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="wheelset[42].track.az" valueReference="4142" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="wheelset[43].track.az" valueReference="4143" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="wheelset[44].track.az" valueReference="4144" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="wheelset[45].track.az" valueReference="4145" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="wheelset[46].track.az" valueReference="4146" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="wheelset[47].track.az" valueReference="4147" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="wheelset[48].track.az" valueReference="4148" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="wheelset[49].track.az" valueReference="4149" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="wheelset[50].track.az" valueReference="4150" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="wheelset[51].track.az" valueReference="4151" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="wheelset[52].track.az" valueReference="4152" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="wheelset[53].track.az" valueReference="4153" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="wheelset[54].track.az" valueReference="4154" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="wheelset[55].track.az" valueReference="4155" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="wheelset[56].track.az" valueReference="4156" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="wheelset[57].track.az" valueReference="4157" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="wheelset[58].track.az" valueReference="4158" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="wheelset[59].track.az" valueReference="4159" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="wheelset[60].track.az" valueReference="4160" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="wheelset[61].track.az" valueReference="4161" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="wheelset[62].track.az" valueReference="4162" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="wheelset[63].track.az" valueReference="4163" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="wheelset[64].track.az" valueReference="4164" description="Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="wheelset[1].track.ax" valueReference="4201" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="wheelset[2].track.ax" valueReference="4202" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="wheelset[3].track.ax" valueReference="4203" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="wheelset[4].track.ax" valueReference="4204" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="wheelset[5].track.ax" valueReference="4205" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="wheelset[6].track.ax" valueReference="4206" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="wheelset[7].track.ax" valueReference="4207" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="wheelset[8].track.ax" valueReference="4208" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="wheelset[9].track.ax" valueReference="4209" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="wheelset[10].track.ax" valueReference="4210" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="wheelset[11].track.ax" valueReference="4211" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="wheelset[12].track.ax" valueReference="4212" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="wheelset[13].track.ax" valueReference="4213" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="wheelset[14].track.ax" valueReference="4214" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="wheelset[15].track.ax" valueReference="4215" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="wheelset[16].track.ax" valueReference="4216" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="wheelset[17].track.ax" valueReference="4217" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="wheelset[18].track.ax" valueReference="4218" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="wheelset[19].track.ax" valueReference="4219" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="wheelset[20].track.ax" valueReference="4220" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="wheelset[21].track.ax" valueReference="4221" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="wheelset[22].track.ax" valueReference="4222" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="wheelset[23].track.ax" valueReference="4223" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="wheelset[24].track.ax" valueReference="4224" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="wheelset[25].track.ax" valueReference="4225" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="wheelset[26].track.ax" valueReference="4226" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="wheelset[27].track.ax" valueReference="4227" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="wheelset[28].track.ax" valueReference="4228" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="wheelset[29].track.ax" valueReference="4229" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="wheelset[30].track.ax" valueReference="4230" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="wheelset[31].track.ax" valueReference="4231" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="wheelset[32].track.ax" valueReference="4232" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="wheelset[33].track.ax" valueReference="4233" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="wheelset[34].track.ax" valueReference="4234" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="wheelset[35].track.ax" valueReference="4235" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="wheelset[36].track.ax" valueReference="4236" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="wheelset[37].track.ax" valueReference="4237" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="wheelset[38].track.ax" valueReference="4238" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="wheelset[39].track.ax" valueReference="4239" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="wheelset[40].track.ax" valueReference="4240" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="wheelset[41].track.ax" valueReference="4241" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="wheelset[42].track.ax" valueReference="4242" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="wheelset[43].track.ax" valueReference="4243" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="wheelset[44].track.ax" valueReference="4244" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="wheelset[45].track.ax" valueReference="4245" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="wheelset[46].track.ax" valueReference="4246" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="wheelset[47].track.ax" valueReference="4247" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="wheelset[48].track.ax" valueReference="4248" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="wheelset[49].track.ax" valueReference="4249" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="wheelset[50].track.ax" valueReference="4250" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="wheelset[51].track.ax" valueReference="4251" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="wheelset[52].track.ax" valueReference="4252" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="wheelset[53].track.ax" valueReference="4253" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="wheelset[54].track.ax" valueReference="4254" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="wheelset[55].track.ax" valueReference="4255" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="wheelset[56].track.ax" valueReference="4256" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="wheelset[57].track.ax" valueReference="4257" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="wheelset[58].track.ax" valueReference="4258" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="wheelset[59].track.ax" valueReference="4259" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="wheelset[60].track.ax" valueReference="4260" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="wheelset[61].track.ax" valueReference="4261" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="wheelset[62].track.ax" valueReference="4262" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="wheelset[63].track.ax" valueReference="4263" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="wheelset[64].track.ax" valueReference="4264" description="Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="gangway[1].Fy" valueReference="1801" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="gangway[2].Fy" valueReference="1802" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="gangway[3].Fy" valueReference="1803" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="gangway[4].Fy" valueReference="1804" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="gangway[5].Fy" valueReference="1805" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="gangway[6].Fy" valueReference="1806" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="gangway[7].Fy" valueReference="1807" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="gangway[8].Fy" valueReference="1808" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="gangway[9].Fy" valueReference="1809" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="gangway[10].Fy" valueReference="1810" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="gangway[11].Fy" valueReference="1811" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="gangway[12].Fy" valueReference="1812" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="gangway[13].Fy" valueReference="1813" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="gangway[14].Fy" valueReference="1814" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="gangway[15].Fy" valueReference="1815" description="Lateral force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="gangway[1].Fz" valueReference="1901" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="gangway[2].Fz" valueReference="1902" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="gangway[3].Fz" valueReference="1903" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="gangway[4].Fz" valueReference="1904" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="gangway[5].Fz" valueReference="1905" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="gangway[6].Fz" valueReference="1906" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="gangway[7].Fz" valueReference="1907" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="gangway[8].Fz" valueReference="1908" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="gangway[9].Fz" valueReference="1909" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="gangway[10].Fz" valueReference="1910" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="gangway[11].Fz" valueReference="1911" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="gangway[12].Fz" valueReference="1912" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="gangway[13].Fz" valueReference="1913" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="gangway[14].Fz" valueReference="1914" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="gangway[15].Fz" valueReference="1915" description="Vertical force the windshield exerts on car j+1&apos;s front end (car j&apos;s rear end gets the opposite)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="wheelset[1].x" valueReference="2001" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="wheelset[2].x" valueReference="2002" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="wheelset[3].x" valueReference="2003" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="wheelset[4].x" valueReference="2004" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="wheelset[5].x" valueReference="2005" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="wheelset[6].x" valueReference="2006" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="wheelset[7].x" valueReference="2007" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="wheelset[8].x" valueReference="2008" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="wheelset[9].x" valueReference="2009" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="wheelset[10].x" valueReference="2010" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="wheelset[11].x" valueReference="2011" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="wheelset[12].x" valueReference="2012" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="wheelset[13].x" valueReference="2013" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="wheelset[14].x" valueReference="2014" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="wheelset[15].x" valueReference="2015" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="wheelset[16].x" valueReference="2016" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="wheelset[17].x" valueReference="2017" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="wheelset[18].x" valueReference="2018" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="wheelset[19].x" valueReference="2019" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="wheelset[20].x" valueReference="2020" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="wheelset[21].x" valueReference="2021" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="wheelset[22].x" valueReference="2022" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="wheelset[23].x" valueReference="2023" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="wheelset[24].x" valueReference="2024" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="wheelset[25].x" valueReference="2025" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="wheelset[26].x" valueReference="2026" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="wheelset[27].x" valueReference="2027" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="wheelset[28].x" valueReference="2028" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="wheelset[29].x" valueReference="2029" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="wheelset[30].x" valueReference="2030" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="wheelset[31].x" valueReference="2031" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="wheelset[32].x" valueReference="2032" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="wheelset[33].x" valueReference="2033" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="wheelset[34].x" valueReference="2034" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="wheelset[35].x" valueReference="2035" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="wheelset[36].x" valueReference="2036" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="wheelset[37].x" valueReference="2037" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="wheelset[38].x" valueReference="2038" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="wheelset[39].x" valueReference="2039" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="wheelset[40].x" valueReference="2040" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="wheelset[41].x" valueReference="2041" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="wheelset[42].x" valueReference="2042" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="wheelset[43].x" valueReference="2043" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="wheelset[44].x" valueReference="2044" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="wheelset[45].x" valueReference="2045" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="wheelset[46].x" valueReference="2046" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="wheelset[47].x" valueReference="2047" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="wheelset[48].x" valueReference="2048" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="wheelset[49].x" valueReference="2049" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="wheelset[50].x" valueReference="2050" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="wheelset[51].x" valueReference="2051" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="wheelset[52].x" valueReference="2052" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="wheelset[53].x" valueReference="2053" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="wheelset[54].x" valueReference="2054" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="wheelset[55].x" valueReference="2055" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="wheelset[56].x" valueReference="2056" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="wheelset[57].x" valueReference="2057" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="wheelset[58].x" valueReference="2058" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="wheelset[59].x" valueReference="2059" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="wheelset[60].x" valueReference="2060" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="wheelset[61].x" valueReference="2061" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="wheelset[62].x" valueReference="2062" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="wheelset[63].x" valueReference="2063" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="wheelset[64].x" valueReference="2064" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="wheelset[1].Fy" valueReference="2101" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="wheelset[2].Fy" valueReference="2102" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="wheelset[3].Fy" valueReference="2103" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="wheelset[4].Fy" valueReference="2104" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="wheelset[5].Fy" valueReference="2105" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="wheelset[6].Fy" valueReference="2106" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="wheelset[7].Fy" valueReference="2107" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="wheelset[8].Fy" valueReference="2108" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="wheelset[9].Fy" valueReference="2109" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="wheelset[10].Fy" valueReference="2110" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="wheelset[11].Fy" valueReference="2111" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="wheelset[12].Fy" valueReference="2112" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="wheelset[13].Fy" valueReference="2113" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="wheelset[14].Fy" valueReference="2114" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="wheelset[15].Fy" valueReference="2115" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="wheelset[16].Fy" valueReference="2116" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="wheelset[17].Fy" valueReference="2117" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="wheelset[18].Fy" valueReference="2118" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="wheelset[19].Fy" valueReference="2119" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="wheelset[20].Fy" valueReference="2120" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="wheelset[21].Fy" valueReference="2121" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="wheelset[22].Fy" valueReference="2122" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="wheelset[23].Fy" valueReference="2123" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="wheelset[24].Fy" valueReference="2124" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="wheelset[25].Fy" valueReference="2125" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="wheelset[26].Fy" valueReference="2126" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="wheelset[27].Fy" valueReference="2127" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="wheelset[28].Fy" valueReference="2128" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="wheelset[29].Fy" valueReference="2129" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="wheelset[30].Fy" valueReference="2130" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="wheelset[31].Fy" valueReference="2131" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="wheelset[32].Fy" valueReference="2132" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="wheelset[33].Fy" valueReference="2133" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="wheelset[34].Fy" valueReference="2134" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="wheelset[35].Fy" valueReference="2135" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="wheelset[36].Fy" valueReference="2136" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="wheelset[37].Fy" valueReference="2137" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="wheelset[38].Fy" valueReference="2138" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="wheelset[39].Fy" valueReference="2139" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="wheelset[40].Fy" valueReference="2140" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="wheelset[41].Fy" valueReference="2141" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="wheelset[42].Fy" valueReference="2142" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="wheelset[43].Fy" valueReference="2143" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="wheelset[44].Fy" valueReference="2144" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="wheelset[45].Fy" valueReference="2145" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="wheelset[46].Fy" valueReference="2146" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="wheelset[47].Fy" valueReference="2147" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="wheelset[48].Fy" valueReference="2148" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="wheelset[49].Fy" valueReference="2149" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="wheelset[50].Fy" valueReference="2150" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="wheelset[51].Fy" valueReference="2151" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="wheelset[52].Fy" valueReference="2152" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="wheelset[53].Fy" valueReference="2153" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="wheelset[54].Fy" valueReference="2154" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="wheelset[55].Fy" valueReference="2155" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="wheelset[56].Fy" valueReference="2156" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="wheelset[57].Fy" valueReference="2157" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="wheelset[58].Fy" valueReference="2158" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="wheelset[59].Fy" valueReference="2159" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="wheelset[60].Fy" valueReference="2160" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="wheelset[61].Fy" valueReference="2161" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="wheelset[62].Fy" valueReference="2162" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="wheelset[63].Fy" valueReference="2163" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="wheelset[64].Fy" valueReference="2164" description="Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="wheelset[1].Fz" valueReference="2201" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="wheelset[2].Fz" valueReference="2202" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="wheelset[3].Fz" valueReference="2203" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="wheelset[4].Fz" valueReference="2204" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="wheelset[5].Fz" valueReference="2205" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="wheelset[6].Fz" valueReference="2206" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="wheelset[7].Fz" valueReference="2207" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="wheelset[8].Fz" valueReference="2208" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="wheelset[9].Fz" valueReference="2209" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="wheelset[10].Fz" valueReference="2210" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="wheelset[11].Fz" valueReference="2211" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="wheelset[12].Fz" valueReference="2212" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="wheelset[13].Fz" valueReference="2213" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="wheelset[14].Fz" valueReference="2214" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="wheelset[15].Fz" valueReference="2215" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="wheelset[16].Fz" valueReference="2216" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="wheelset[17].Fz" valueReference="2217" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="wheelset[18].Fz" valueReference="2218" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="wheelset[19].Fz" valueReference="2219" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="wheelset[20].Fz" valueReference="2220" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="wheelset[21].Fz" valueReference="2221" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="wheelset[22].Fz" valueReference="2222" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="wheelset[23].Fz" valueReference="2223" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="wheelset[24].Fz" valueReference="2224" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="wheelset[25].Fz" valueReference="2225" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="wheelset[26].Fz" valueReference="2226" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="wheelset[27].Fz" valueReference="2227" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="wheelset[28].Fz" valueReference="2228" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="wheelset[29].Fz" valueReference="2229" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="wheelset[30].Fz" valueReference="2230" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="wheelset[31].Fz" valueReference="2231" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="wheelset[32].Fz" valueReference="2232" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="wheelset[33].Fz" valueReference="2233" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="wheelset[34].Fz" valueReference="2234" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="wheelset[35].Fz" valueReference="2235" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="wheelset[36].Fz" valueReference="2236" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="wheelset[37].Fz" valueReference="2237" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="wheelset[38].Fz" valueReference="2238" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="wheelset[39].Fz" valueReference="2239" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="wheelset[40].Fz" valueReference="2240" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="wheelset[41].Fz" valueReference="2241" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="wheelset[42].Fz" valueReference="2242" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="wheelset[43].Fz" valueReference="2243" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="wheelset[44].Fz" valueReference="2244" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="wheelset[45].Fz" valueReference="2245" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="wheelset[46].Fz" valueReference="2246" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="wheelset[47].Fz" valueReference="2247" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="wheelset[48].Fz" valueReference="2248" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="wheelset[49].Fz" valueReference="2249" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="wheelset[50].Fz" valueReference="2250" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="wheelset[51].Fz" valueReference="2251" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="wheelset[52].Fz" valueReference="2252" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="wheelset[53].Fz" valueReference="2253" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="wheelset[54].Fz" valueReference="2254" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="wheelset[55].Fz" valueReference="2255" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="wheelset[56].Fz" valueReference="2256" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="wheelset[57].Fz" valueReference="2257" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="wheelset[58].Fz" valueReference="2258" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="wheelset[59].Fz" valueReference="2259" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="wheelset[60].Fz" valueReference="2260" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="wheelset[61].Fz" valueReference="2261" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="wheelset[62].Fz" valueReference="2262" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="wheelset[63].Fz" valueReference="2263" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="wheelset[64].Fz" valueReference="2264" description="Vertical force wheelset k exerts on the track (&lt; 0 at rest: its share of the train&apos;s weight)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="wheelset[1].Mx" valueReference="2301" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="wheelset[2].Mx" valueReference="2302" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="wheelset[3].Mx" valueReference="2303" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="wheelset[4].Mx" valueReference="2304" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="wheelset[5].Mx" valueReference="2305" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="wheelset[6].Mx" valueReference="2306" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="wheelset[7].Mx" valueReference="2307" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="wheelset[8].Mx" valueReference="2308" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="wheelset[9].Mx" valueReference="2309" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="wheelset[10].Mx" valueReference="2310" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="wheelset[11].Mx" valueReference="2311" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="wheelset[12].Mx" valueReference="2312" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="wheelset[13].Mx" valueReference="2313" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="wheelset[14].Mx" valueReference="2314" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="wheelset[15].Mx" valueReference="2315" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="wheelset[16].Mx" valueReference="2316" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="wheelset[17].Mx" valueReference="2317" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="wheelset[18].Mx" valueReference="2318" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="wheelset[19].Mx" valueReference="2319" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="wheelset[20].Mx" valueReference="2320" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="wheelset[21].Mx" valueReference="2321" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="wheelset[22].Mx" valueReference="2322" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="wheelset[23].Mx" valueReference="2323" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="wheelset[24].Mx" valueReference="2324" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="wheelset[25].Mx" valueReference="2325" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="wheelset[26].Mx" valueReference="2326" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="wheelset[27].Mx" valueReference="2327" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="wheelset[28].Mx" valueReference="2328" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="wheelset[29].Mx" valueReference="2329" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="wheelset[30].Mx" valueReference="2330" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="wheelset[31].Mx" valueReference="2331" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="wheelset[32].Mx" valueReference="2332" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="wheelset[33].Mx" valueReference="2333" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="wheelset[34].Mx" valueReference="2334" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="wheelset[35].Mx" valueReference="2335" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="wheelset[36].Mx" valueReference="2336" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="wheelset[37].Mx" valueReference="2337" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="wheelset[38].Mx" valueReference="2338" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="wheelset[39].Mx" valueReference="2339" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="wheelset[40].Mx" valueReference="2340" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="wheelset[41].Mx" valueReference="2341" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="wheelset[42].Mx" valueReference="2342" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="wheelset[43].Mx" valueReference="2343" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="wheelset[44].Mx" valueReference="2344" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="wheelset[45].Mx" valueReference="2345" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="wheelset[46].Mx" valueReference="2346" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="wheelset[47].Mx" valueReference="2347" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="wheelset[48].Mx" valueReference="2348" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="wheelset[49].Mx" valueReference="2349" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="wheelset[50].Mx" valueReference="2350" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="wheelset[51].Mx" valueReference="2351" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="wheelset[52].Mx" valueReference="2352" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="wheelset[53].Mx" valueReference="2353" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="wheelset[54].Mx" valueReference="2354" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="wheelset[55].Mx" valueReference="2355" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="wheelset[56].Mx" valueReference="2356" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="wheelset[57].Mx" valueReference="2357" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="wheelset[58].Mx" valueReference="2358" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="wheelset[59].Mx" valueReference="2359" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="wheelset[60].Mx" valueReference="2360" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="wheelset[61].Mx" valueReference="2361" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="wheelset[62].Mx" valueReference="2362" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="wheelset[63].Mx" valueReference="2363" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="wheelset[64].Mx" valueReference="2364" description="Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="wheelset[1].Q_left" valueReference="2401" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="wheelset[2].Q_left" valueReference="2402" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="wheelset[3].Q_left" valueReference="2403" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="wheelset[4].Q_left" valueReference="2404" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="wheelset[5].Q_left" valueReference="2405" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="wheelset[6].Q_left" valueReference="2406" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="wheelset[7].Q_left" valueReference="2407" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="wheelset[8].Q_left" valueReference="2408" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="wheelset[9].Q_left" valueReference="2409" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="wheelset[10].Q_left" valueReference="2410" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="wheelset[11].Q_left" valueReference="2411" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="wheelset[12].Q_left" valueReference="2412" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="wheelset[13].Q_left" valueReference="2413" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="wheelset[14].Q_left" valueReference="2414" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="wheelset[15].Q_left" valueReference="2415" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="wheelset[16].Q_left" valueReference="2416" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="wheelset[17].Q_left" valueReference="2417" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="wheelset[18].Q_left" valueReference="2418" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="wheelset[19].Q_left" valueReference="2419" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="wheelset[20].Q_left" valueReference="2420" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="wheelset[21].Q_left" valueReference="2421" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="wheelset[22].Q_left" valueReference="2422" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="wheelset[23].Q_left" valueReference="2423" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="wheelset[24].Q_left" valueReference="2424" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="wheelset[25].Q_left" valueReference="2425" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="wheelset[26].Q_left" valueReference="2426" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="wheelset[27].Q_left" valueReference="2427" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="wheelset[28].Q_left" valueReference="2428" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="wheelset[29].Q_left" valueReference="2429" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="wheelset[30].Q_left" valueReference="2430" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="wheelset[31].Q_left" valueReference="2431" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="wheelset[32].Q_left" valueReference="2432" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="wheelset[33].Q_left" valueReference="2433" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="wheelset[34].Q_left" valueReference="2434" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="wheelset[35].Q_left" valueReference="2435" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="wheelset[36].Q_left" valueReference="2436" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="wheelset[37].Q_left" valueReference="2437" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="wheelset[38].Q_left" valueReference="2438" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="wheelset[39].Q_left" valueReference="2439" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="wheelset[40].Q_left" valueReference="2440" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="wheelset[41].Q_left" valueReference="2441" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="wheelset[42].Q_left" valueReference="2442" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="wheelset[43].Q_left" valueReference="2443" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="wheelset[44].Q_left" valueReference="2444" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="wheelset[45].Q_left" valueReference="2445" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="wheelset[46].Q_left" valueReference="2446" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="wheelset[47].Q_left" valueReference="2447" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="wheelset[48].Q_left" valueReference="2448" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="wheelset[49].Q_left" valueReference="2449" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="wheelset[50].Q_left" valueReference="2450" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="wheelset[51].Q_left" valueReference="2451" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="wheelset[52].Q_left" valueReference="2452" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="wheelset[53].Q_left" valueReference="2453" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="wheelset[54].Q_left" valueReference="2454" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="wheelset[55].Q_left" valueReference="2455" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="wheelset[56].Q_left" valueReference="2456" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="wheelset[57].Q_left" valueReference="2457" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="wheelset[58].Q_left" valueReference="2458" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="wheelset[59].Q_left" valueReference="2459" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="wheelset[60].Q_left" valueReference="2460" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="wheelset[61].Q_left" valueReference="2461" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="wheelset[62].Q_left" valueReference="2462" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="wheelset[63].Q_left" valueReference="2463" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="wheelset[64].Q_left" valueReference="2464" description="Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="wheelset[1].Q_right" valueReference="2501" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="wheelset[2].Q_right" valueReference="2502" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="wheelset[3].Q_right" valueReference="2503" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="wheelset[4].Q_right" valueReference="2504" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="wheelset[5].Q_right" valueReference="2505" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="wheelset[6].Q_right" valueReference="2506" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="wheelset[7].Q_right" valueReference="2507" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="wheelset[8].Q_right" valueReference="2508" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="wheelset[9].Q_right" valueReference="2509" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="wheelset[10].Q_right" valueReference="2510" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="wheelset[11].Q_right" valueReference="2511" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="wheelset[12].Q_right" valueReference="2512" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="wheelset[13].Q_right" valueReference="2513" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="wheelset[14].Q_right" valueReference="2514" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="wheelset[15].Q_right" valueReference="2515" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="wheelset[16].Q_right" valueReference="2516" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="wheelset[17].Q_right" valueReference="2517" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="wheelset[18].Q_right" valueReference="2518" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="wheelset[19].Q_right" valueReference="2519" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="wheelset[20].Q_right" valueReference="2520" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="wheelset[21].Q_right" valueReference="2521" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1100 -->
    <ScalarVariable name="wheelset[22].Q_right" valueReference="2522" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1101 -->
    <ScalarVariable name="wheelset[23].Q_right" valueReference="2523" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1102 -->
    <ScalarVariable name="wheelset[24].Q_right" valueReference="2524" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1103 -->
    <ScalarVariable name="wheelset[25].Q_right" valueReference="2525" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1104 -->
    <ScalarVariable name="wheelset[26].Q_right" valueReference="2526" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1105 -->
    <ScalarVariable name="wheelset[27].Q_right" valueReference="2527" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1106 -->
    <ScalarVariable name="wheelset[28].Q_right" valueReference="2528" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1107 -->
    <ScalarVariable name="wheelset[29].Q_right" valueReference="2529" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1108 -->
    <ScalarVariable name="wheelset[30].Q_right" valueReference="2530" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1109 -->
    <ScalarVariable name="wheelset[31].Q_right" valueReference="2531" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1110 -->
    <ScalarVariable name="wheelset[32].Q_right" valueReference="2532" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1111 -->
    <ScalarVariable name="wheelset[33].Q_right" valueReference="2533" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1112 -->
    <ScalarVariable name="wheelset[34].Q_right" valueReference="2534" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1113 -->
    <ScalarVariable name="wheelset[35].Q_right" valueReference="2535" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1114 -->
    <ScalarVariable name="wheelset[36].Q_right" valueReference="2536" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1115 -->
    <ScalarVariable name="wheelset[37].Q_right" valueReference="2537" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1116 -->
    <ScalarVariable name="wheelset[38].Q_right" valueReference="2538" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1117 -->
    <ScalarVariable name="wheelset[39].Q_right" valueReference="2539" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1118 -->
    <ScalarVariable name="wheelset[40].Q_right" valueReference="2540" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1119 -->
    <ScalarVariable name="wheelset[41].Q_right" valueReference="2541" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1120 -->
    <ScalarVariable name="wheelset[42].Q_right" valueReference="2542" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1121 -->
    <ScalarVariable name="wheelset[43].Q_right" valueReference="2543" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1122 -->
    <ScalarVariable name="wheelset[44].Q_right" valueReference="2544" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1123 -->
    <ScalarVariable name="wheelset[45].Q_right" valueReference="2545" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1124 -->
    <ScalarVariable name="wheelset[46].Q_right" valueReference="2546" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1125 -->
    <ScalarVariable name="wheelset[47].Q_right" valueReference="2547" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1126 -->
    <ScalarVariable name="wheelset[48].Q_right" valueReference="2548" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1127 -->
    <ScalarVariable name="wheelset[49].Q_right" valueReference="2549" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1128 -->
    <ScalarVariable name="wheelset[50].Q_right" valueReference="2550" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1129 -->
    <ScalarVariable name="wheelset[51].Q_right" valueReference="2551" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1130 -->
    <ScalarVariable name="wheelset[52].Q_right" valueReference="2552" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1131 -->
    <ScalarVariable name="wheelset[53].Q_right" valueReference="2553" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1132 -->
    <ScalarVariable name="wheelset[54].Q_right" valueReference="2554" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1133 -->
    <ScalarVariable name="wheelset[55].Q_right" valueReference="2555" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1134 -->
    <ScalarVariable name="wheelset[56].Q_right" valueReference="2556" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1135 -->
    <ScalarVariable name="wheelset[57].Q_right" valueReference="2557" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1136 -->
    <ScalarVariable name="wheelset[58].Q_right" valueReference="2558" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1137 -->
    <ScalarVariable name="wheelset[59].Q_right" valueReference="2559" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1138 -->
    <ScalarVariable name="wheelset[60].Q_right" valueReference="2560" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1139 -->
    <ScalarVariable name="wheelset[61].Q_right" valueReference="2561" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1140 -->
    <ScalarVariable name="wheelset[62].Q_right" valueReference="2562" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1141 -->
    <ScalarVariable name="wheelset[63].Q_right" valueReference="2563" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1142 -->
    <ScalarVariable name="wheelset[64].Q_right" valueReference="2564" description="Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset&apos;s lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1143 -->
    <ScalarVariable name="wheelset[1].P_left" valueReference="2601" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1144 -->
    <ScalarVariable name="wheelset[2].P_left" valueReference="2602" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1145 -->
    <ScalarVariable name="wheelset[3].P_left" valueReference="2603" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1146 -->
    <ScalarVariable name="wheelset[4].P_left" valueReference="2604" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1147 -->
    <ScalarVariable name="wheelset[5].P_left" valueReference="2605" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1148 -->
    <ScalarVariable name="wheelset[6].P_left" valueReference="2606" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1149 -->
    <ScalarVariable name="wheelset[7].P_left" valueReference="2607" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1150 -->
    <ScalarVariable name="wheelset[8].P_left" valueReference="2608" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1151 -->
    <ScalarVariable name="wheelset[9].P_left" valueReference="2609" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1152 -->
    <ScalarVariable name="wheelset[10].P_left" valueReference="2610" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1153 -->
    <ScalarVariable name="wheelset[11].P_left" valueReference="2611" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1154 -->
    <ScalarVariable name="wheelset[12].P_left" valueReference="2612" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1155 -->
    <ScalarVariable name="wheelset[13].P_left" valueReference="2613" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1156 -->
    <ScalarVariable name="wheelset[14].P_left" valueReference="2614" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1157 -->
    <ScalarVariable name="wheelset[15].P_left" valueReference="2615" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1158 -->
    <ScalarVariable name="wheelset[16].P_left" valueReference="2616" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1159 -->
    <ScalarVariable name="wheelset[17].P_left" valueReference="2617" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1160 -->
    <ScalarVariable name="wheelset[18].P_left" valueReference="2618" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1161 -->
    <ScalarVariable name="wheelset[19].P_left" valueReference="2619" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1162 -->
    <ScalarVariable name="wheelset[20].P_left" valueReference="2620" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1163 -->
    <ScalarVariable name="wheelset[21].P_left" valueReference="2621" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1164 -->
    <ScalarVariable name="wheelset[22].P_left" valueReference="2622" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1165 -->
    <ScalarVariable name="wheelset[23].P_left" valueReference="2623" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1166 -->
    <ScalarVariable name="wheelset[24].P_left" valueReference="2624" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1167 -->
    <ScalarVariable name="wheelset[25].P_left" valueReference="2625" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1168 -->
    <ScalarVariable name="wheelset[26].P_left" valueReference="2626" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1169 -->
    <ScalarVariable name="wheelset[27].P_left" valueReference="2627" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1170 -->
    <ScalarVariable name="wheelset[28].P_left" valueReference="2628" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1171 -->
    <ScalarVariable name="wheelset[29].P_left" valueReference="2629" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1172 -->
    <ScalarVariable name="wheelset[30].P_left" valueReference="2630" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1173 -->
    <ScalarVariable name="wheelset[31].P_left" valueReference="2631" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1174 -->
    <ScalarVariable name="wheelset[32].P_left" valueReference="2632" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1175 -->
    <ScalarVariable name="wheelset[33].P_left" valueReference="2633" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1176 -->
    <ScalarVariable name="wheelset[34].P_left" valueReference="2634" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1177 -->
    <ScalarVariable name="wheelset[35].P_left" valueReference="2635" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1178 -->
    <ScalarVariable name="wheelset[36].P_left" valueReference="2636" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1179 -->
    <ScalarVariable name="wheelset[37].P_left" valueReference="2637" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1180 -->
    <ScalarVariable name="wheelset[38].P_left" valueReference="2638" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1181 -->
    <ScalarVariable name="wheelset[39].P_left" valueReference="2639" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1182 -->
    <ScalarVariable name="wheelset[40].P_left" valueReference="2640" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1183 -->
    <ScalarVariable name="wheelset[41].P_left" valueReference="2641" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1184 -->
    <ScalarVariable name="wheelset[42].P_left" valueReference="2642" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1185 -->
    <ScalarVariable name="wheelset[43].P_left" valueReference="2643" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1186 -->
    <ScalarVariable name="wheelset[44].P_left" valueReference="2644" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1187 -->
    <ScalarVariable name="wheelset[45].P_left" valueReference="2645" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1188 -->
    <ScalarVariable name="wheelset[46].P_left" valueReference="2646" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1189 -->
    <ScalarVariable name="wheelset[47].P_left" valueReference="2647" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1190 -->
    <ScalarVariable name="wheelset[48].P_left" valueReference="2648" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1191 -->
    <ScalarVariable name="wheelset[49].P_left" valueReference="2649" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1192 -->
    <ScalarVariable name="wheelset[50].P_left" valueReference="2650" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1193 -->
    <ScalarVariable name="wheelset[51].P_left" valueReference="2651" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1194 -->
    <ScalarVariable name="wheelset[52].P_left" valueReference="2652" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1195 -->
    <ScalarVariable name="wheelset[53].P_left" valueReference="2653" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1196 -->
    <ScalarVariable name="wheelset[54].P_left" valueReference="2654" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1197 -->
    <ScalarVariable name="wheelset[55].P_left" valueReference="2655" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1198 -->
    <ScalarVariable name="wheelset[56].P_left" valueReference="2656" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1199 -->
    <ScalarVariable name="wheelset[57].P_left" valueReference="2657" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1200 -->
    <ScalarVariable name="wheelset[58].P_left" valueReference="2658" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1201 -->
    <ScalarVariable name="wheelset[59].P_left" valueReference="2659" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1202 -->
    <ScalarVariable name="wheelset[60].P_left" valueReference="2660" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1203 -->
    <ScalarVariable name="wheelset[61].P_left" valueReference="2661" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1204 -->
    <ScalarVariable name="wheelset[62].P_left" valueReference="2662" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1205 -->
    <ScalarVariable name="wheelset[63].P_left" valueReference="2663" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1206 -->
    <ScalarVariable name="wheelset[64].P_left" valueReference="2664" description="Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1207 -->
    <ScalarVariable name="wheelset[1].P_right" valueReference="2701" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1208 -->
    <ScalarVariable name="wheelset[2].P_right" valueReference="2702" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1209 -->
    <ScalarVariable name="wheelset[3].P_right" valueReference="2703" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1210 -->
    <ScalarVariable name="wheelset[4].P_right" valueReference="2704" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1211 -->
    <ScalarVariable name="wheelset[5].P_right" valueReference="2705" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1212 -->
    <ScalarVariable name="wheelset[6].P_right" valueReference="2706" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1213 -->
    <ScalarVariable name="wheelset[7].P_right" valueReference="2707" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1214 -->
    <ScalarVariable name="wheelset[8].P_right" valueReference="2708" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1215 -->
    <ScalarVariable name="wheelset[9].P_right" valueReference="2709" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1216 -->
    <ScalarVariable name="wheelset[10].P_right" valueReference="2710" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1217 -->
    <ScalarVariable name="wheelset[11].P_right" valueReference="2711" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1218 -->
    <ScalarVariable name="wheelset[12].P_right" valueReference="2712" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1219 -->
    <ScalarVariable name="wheelset[13].P_right" valueReference="2713" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1220 -->
    <ScalarVariable name="wheelset[14].P_right" valueReference="2714" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1221 -->
    <ScalarVariable name="wheelset[15].P_right" valueReference="2715" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1222 -->
    <ScalarVariable name="wheelset[16].P_right" valueReference="2716" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1223 -->
    <ScalarVariable name="wheelset[17].P_right" valueReference="2717" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1224 -->
    <ScalarVariable name="wheelset[18].P_right" valueReference="2718" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1225 -->
    <ScalarVariable name="wheelset[19].P_right" valueReference="2719" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1226 -->
    <ScalarVariable name="wheelset[20].P_right" valueReference="2720" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1227 -->
    <ScalarVariable name="wheelset[21].P_right" valueReference="2721" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1228 -->
    <ScalarVariable name="wheelset[22].P_right" valueReference="2722" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1229 -->
    <ScalarVariable name="wheelset[23].P_right" valueReference="2723" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1230 -->
    <ScalarVariable name="wheelset[24].P_right" valueReference="2724" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1231 -->
    <ScalarVariable name="wheelset[25].P_right" valueReference="2725" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1232 -->
    <ScalarVariable name="wheelset[26].P_right" valueReference="2726" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1233 -->
    <ScalarVariable name="wheelset[27].P_right" valueReference="2727" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1234 -->
    <ScalarVariable name="wheelset[28].P_right" valueReference="2728" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1235 -->
    <ScalarVariable name="wheelset[29].P_right" valueReference="2729" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1236 -->
    <ScalarVariable name="wheelset[30].P_right" valueReference="2730" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1237 -->
    <ScalarVariable name="wheelset[31].P_right" valueReference="2731" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1238 -->
    <ScalarVariable name="wheelset[32].P_right" valueReference="2732" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1239 -->
    <ScalarVariable name="wheelset[33].P_right" valueReference="2733" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1240 -->
    <ScalarVariable name="wheelset[34].P_right" valueReference="2734" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1241 -->
    <ScalarVariable name="wheelset[35].P_right" valueReference="2735" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1242 -->
    <ScalarVariable name="wheelset[36].P_right" valueReference="2736" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1243 -->
    <ScalarVariable name="wheelset[37].P_right" valueReference="2737" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1244 -->
    <ScalarVariable name="wheelset[38].P_right" valueReference="2738" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1245 -->
    <ScalarVariable name="wheelset[39].P_right" valueReference="2739" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1246 -->
    <ScalarVariable name="wheelset[40].P_right" valueReference="2740" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1247 -->
    <ScalarVariable name="wheelset[41].P_right" valueReference="2741" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1248 -->
    <ScalarVariable name="wheelset[42].P_right" valueReference="2742" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1249 -->
    <ScalarVariable name="wheelset[43].P_right" valueReference="2743" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1250 -->
    <ScalarVariable name="wheelset[44].P_right" valueReference="2744" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1251 -->
    <ScalarVariable name="wheelset[45].P_right" valueReference="2745" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1252 -->
    <ScalarVariable name="wheelset[46].P_right" valueReference="2746" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1253 -->
    <ScalarVariable name="wheelset[47].P_right" valueReference="2747" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1254 -->
    <ScalarVariable name="wheelset[48].P_right" valueReference="2748" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1255 -->
    <ScalarVariable name="wheelset[49].P_right" valueReference="2749" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1256 -->
    <ScalarVariable name="wheelset[50].P_right" valueReference="2750" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1257 -->
    <ScalarVariable name="wheelset[51].P_right" valueReference="2751" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1258 -->
    <ScalarVariable name="wheelset[52].P_right" valueReference="2752" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1259 -->
    <ScalarVariable name="wheelset[53].P_right" valueReference="2753" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1260 -->
    <ScalarVariable name="wheelset[54].P_right" valueReference="2754" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1261 -->
    <ScalarVariable name="wheelset[55].P_right" valueReference="2755" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1262 -->
    <ScalarVariable name="wheelset[56].P_right" valueReference="2756" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1263 -->
    <ScalarVariable name="wheelset[57].P_right" valueReference="2757" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1264 -->
    <ScalarVariable name="wheelset[58].P_right" valueReference="2758" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1265 -->
    <ScalarVariable name="wheelset[59].P_right" valueReference="2759" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1266 -->
    <ScalarVariable name="wheelset[60].P_right" valueReference="2760" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1267 -->
    <ScalarVariable name="wheelset[61].P_right" valueReference="2761" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1268 -->
    <ScalarVariable name="wheelset[62].P_right" valueReference="2762" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1269 -->
    <ScalarVariable name="wheelset[63].P_right" valueReference="2763" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1270 -->
    <ScalarVariable name="wheelset[64].P_right" valueReference="2764" description="Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1271 -->
    <ScalarVariable name="gangway[1].dy" valueReference="2801" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1272 -->
    <ScalarVariable name="gangway[2].dy" valueReference="2802" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1273 -->
    <ScalarVariable name="gangway[3].dy" valueReference="2803" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1274 -->
    <ScalarVariable name="gangway[4].dy" valueReference="2804" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1275 -->
    <ScalarVariable name="gangway[5].dy" valueReference="2805" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1276 -->
    <ScalarVariable name="gangway[6].dy" valueReference="2806" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1277 -->
    <ScalarVariable name="gangway[7].dy" valueReference="2807" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1278 -->
    <ScalarVariable name="gangway[8].dy" valueReference="2808" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1279 -->
    <ScalarVariable name="gangway[9].dy" valueReference="2809" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1280 -->
    <ScalarVariable name="gangway[10].dy" valueReference="2810" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1281 -->
    <ScalarVariable name="gangway[11].dy" valueReference="2811" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1282 -->
    <ScalarVariable name="gangway[12].dy" valueReference="2812" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1283 -->
    <ScalarVariable name="gangway[13].dy" valueReference="2813" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1284 -->
    <ScalarVariable name="gangway[14].dy" valueReference="2814" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1285 -->
    <ScalarVariable name="gangway[15].dy" valueReference="2815" description="Lateral relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1286 -->
    <ScalarVariable name="gangway[1].dz" valueReference="2901" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1287 -->
    <ScalarVariable name="gangway[2].dz" valueReference="2902" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1288 -->
    <ScalarVariable name="gangway[3].dz" valueReference="2903" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1289 -->
    <ScalarVariable name="gangway[4].dz" valueReference="2904" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1290 -->
    <ScalarVariable name="gangway[5].dz" valueReference="2905" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1291 -->
    <ScalarVariable name="gangway[6].dz" valueReference="2906" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1292 -->
    <ScalarVariable name="gangway[7].dz" valueReference="2907" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1293 -->
    <ScalarVariable name="gangway[8].dz" valueReference="2908" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1294 -->
    <ScalarVariable name="gangway[9].dz" valueReference="2909" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1295 -->
    <ScalarVariable name="gangway[10].dz" valueReference="2910" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1296 -->
    <ScalarVariable name="gangway[11].dz" valueReference="2911" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1297 -->
    <ScalarVariable name="gangway[12].dz" valueReference="2912" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1298 -->
    <ScalarVariable name="gangway[13].dz" valueReference="2913" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1299 -->
    <ScalarVariable name="gangway[14].dz" valueReference="2914" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1300 -->
    <ScalarVariable name="gangway[15].dz" valueReference="2915" description="Vertical relative displacement at the gangway centre: car j+1&apos;s front end minus car j&apos;s rear end (from static equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1301 -->
    <ScalarVariable name="gangway[1].vy" valueReference="3001" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1302 -->
    <ScalarVariable name="gangway[2].vy" valueReference="3002" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1303 -->
    <ScalarVariable name="gangway[3].vy" valueReference="3003" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1304 -->
    <ScalarVariable name="gangway[4].vy" valueReference="3004" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1305 -->
    <ScalarVariable name="gangway[5].vy" valueReference="3005" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1306 -->
    <ScalarVariable name="gangway[6].vy" valueReference="3006" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1307 -->
    <ScalarVariable name="gangway[7].vy" valueReference="3007" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1308 -->
    <ScalarVariable name="gangway[8].vy" valueReference="3008" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1309 -->
    <ScalarVariable name="gangway[9].vy" valueReference="3009" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1310 -->
    <ScalarVariable name="gangway[10].vy" valueReference="3010" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1311 -->
    <ScalarVariable name="gangway[11].vy" valueReference="3011" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1312 -->
    <ScalarVariable name="gangway[12].vy" valueReference="3012" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1313 -->
    <ScalarVariable name="gangway[13].vy" valueReference="3013" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1314 -->
    <ScalarVariable name="gangway[14].vy" valueReference="3014" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1315 -->
    <ScalarVariable name="gangway[15].vy" valueReference="3015" description="Rate of gangway[j].dy" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1316 -->
    <ScalarVariable name="gangway[1].vz" valueReference="3101" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1317 -->
    <ScalarVariable name="gangway[2].vz" valueReference="3102" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1318 -->
    <ScalarVariable name="gangway[3].vz" valueReference="3103" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1319 -->
    <ScalarVariable name="gangway[4].vz" valueReference="3104" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1320 -->
    <ScalarVariable name="gangway[5].vz" valueReference="3105" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1321 -->
    <ScalarVariable name="gangway[6].vz" valueReference="3106" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1322 -->
    <ScalarVariable name="gangway[7].vz" valueReference="3107" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1323 -->
    <ScalarVariable name="gangway[8].vz" valueReference="3108" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1324 -->
    <ScalarVariable name="gangway[9].vz" valueReference="3109" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1325 -->
    <ScalarVariable name="gangway[10].vz" valueReference="3110" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1326 -->
    <ScalarVariable name="gangway[11].vz" valueReference="3111" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1327 -->
    <ScalarVariable name="gangway[12].vz" valueReference="3112" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1328 -->
    <ScalarVariable name="gangway[13].vz" valueReference="3113" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1329 -->
    <ScalarVariable name="gangway[14].vz" valueReference="3114" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1330 -->
    <ScalarVariable name="gangway[15].vz" valueReference="3115" description="Rate of gangway[j].dz" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1331 -->
    <ScalarVariable name="car[1].ay" valueReference="3201" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1332 -->
    <ScalarVariable name="car[2].ay" valueReference="3202" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1333 -->
    <ScalarVariable name="car[3].ay" valueReference="3203" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1334 -->
    <ScalarVariable name="car[4].ay" valueReference="3204" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1335 -->
    <ScalarVariable name="car[5].ay" valueReference="3205" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1336 -->
    <ScalarVariable name="car[6].ay" valueReference="3206" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1337 -->
    <ScalarVariable name="car[7].ay" valueReference="3207" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1338 -->
    <ScalarVariable name="car[8].ay" valueReference="3208" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1339 -->
    <ScalarVariable name="car[9].ay" valueReference="3209" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1340 -->
    <ScalarVariable name="car[10].ay" valueReference="3210" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1341 -->
    <ScalarVariable name="car[11].ay" valueReference="3211" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1342 -->
    <ScalarVariable name="car[12].ay" valueReference="3212" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1343 -->
    <ScalarVariable name="car[13].ay" valueReference="3213" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1344 -->
    <ScalarVariable name="car[14].ay" valueReference="3214" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1345 -->
    <ScalarVariable name="car[15].ay" valueReference="3215" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1346 -->
    <ScalarVariable name="car[16].ay" valueReference="3216" description="Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1347 -->
    <ScalarVariable name="car[1].az" valueReference="3301" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1348 -->
    <ScalarVariable name="car[2].az" valueReference="3302" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1349 -->
    <ScalarVariable name="car[3].az" valueReference="3303" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1350 -->
    <ScalarVariable name="car[4].az" valueReference="3304" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1351 -->
    <ScalarVariable name="car[5].az" valueReference="3305" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1352 -->
    <ScalarVariable name="car[6].az" valueReference="3306" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1353 -->
    <ScalarVariable name="car[7].az" valueReference="3307" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1354 -->
    <ScalarVariable name="car[8].az" valueReference="3308" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1355 -->
    <ScalarVariable name="car[9].az" valueReference="3309" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1356 -->
    <ScalarVariable name="car[10].az" valueReference="3310" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1357 -->
    <ScalarVariable name="car[11].az" valueReference="3311" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1358 -->
    <ScalarVariable name="car[12].az" valueReference="3312" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1359 -->
    <ScalarVariable name="car[13].az" valueReference="3313" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1360 -->
    <ScalarVariable name="car[14].az" valueReference="3314" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1361 -->
    <ScalarVariable name="car[15].az" valueReference="3315" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1362 -->
    <ScalarVariable name="car[16].az" valueReference="3316" description="Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1363 -->
    <ScalarVariable name="car[1].Q_max" valueReference="3401" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1364 -->
    <ScalarVariable name="car[2].Q_max" valueReference="3402" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1365 -->
    <ScalarVariable name="car[3].Q_max" valueReference="3403" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1366 -->
    <ScalarVariable name="car[4].Q_max" valueReference="3404" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1367 -->
    <ScalarVariable name="car[5].Q_max" valueReference="3405" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1368 -->
    <ScalarVariable name="car[6].Q_max" valueReference="3406" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1369 -->
    <ScalarVariable name="car[7].Q_max" valueReference="3407" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1370 -->
    <ScalarVariable name="car[8].Q_max" valueReference="3408" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1371 -->
    <ScalarVariable name="car[9].Q_max" valueReference="3409" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1372 -->
    <ScalarVariable name="car[10].Q_max" valueReference="3410" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1373 -->
    <ScalarVariable name="car[11].Q_max" valueReference="3411" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1374 -->
    <ScalarVariable name="car[12].Q_max" valueReference="3412" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1375 -->
    <ScalarVariable name="car[13].Q_max" valueReference="3413" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1376 -->
    <ScalarVariable name="car[14].Q_max" valueReference="3414" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1377 -->
    <ScalarVariable name="car[15].Q_max" valueReference="3415" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1378 -->
    <ScalarVariable name="car[16].Q_max" valueReference="3416" description="Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 1379 -->
    <ScalarVariable name="car[1].derailment_max" valueReference="3501" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1380 -->
    <ScalarVariable name="car[2].derailment_max" valueReference="3502" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1381 -->
    <ScalarVariable name="car[3].derailment_max" valueReference="3503" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1382 -->
    <ScalarVariable name="car[4].derailment_max" valueReference="3504" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1383 -->
    <ScalarVariable name="car[5].derailment_max" valueReference="3505" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1384 -->
    <ScalarVariable name="car[6].derailment_max" valueReference="3506" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1385 -->
    <ScalarVariable name="car[7].derailment_max" valueReference="3507" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1386 -->
    <ScalarVariable name="car[8].derailment_max" valueReference="3508" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1387 -->
    <ScalarVariable name="car[9].derailment_max" valueReference="3509" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1388 -->
    <ScalarVariable name="car[10].derailment_max" valueReference="3510" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1389 -->
    <ScalarVariable name="car[11].derailment_max" valueReference="3511" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1390 -->
    <ScalarVariable name="car[12].derailment_max" valueReference="3512" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1391 -->
    <ScalarVariable name="car[13].derailment_max" valueReference="3513" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1392 -->
    <ScalarVariable name="car[14].derailment_max" valueReference="3514" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1393 -->
    <ScalarVariable name="car[15].derailment_max" valueReference="3515" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1394 -->
    <ScalarVariable name="car[16].derailment_max" valueReference="3516" description="Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1395 -->
    <ScalarVariable name="car[1].offload_max" valueReference="3601" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1396 -->
    <ScalarVariable name="car[2].offload_max" valueReference="3602" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1397 -->
    <ScalarVariable name="car[3].offload_max" valueReference="3603" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1398 -->
    <ScalarVariable name="car[4].offload_max" valueReference="3604" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1399 -->
    <ScalarVariable name="car[5].offload_max" valueReference="3605" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1400 -->
    <ScalarVariable name="car[6].offload_max" valueReference="3606" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1401 -->
    <ScalarVariable name="car[7].offload_max" valueReference="3607" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1402 -->
    <ScalarVariable name="car[8].offload_max" valueReference="3608" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1403 -->
    <ScalarVariable name="car[9].offload_max" valueReference="3609" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1404 -->
    <ScalarVariable name="car[10].offload_max" valueReference="3610" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1405 -->
    <ScalarVariable name="car[11].offload_max" valueReference="3611" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1406 -->
    <ScalarVariable name="car[12].offload_max" valueReference="3612" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1407 -->
    <ScalarVariable name="car[13].offload_max" valueReference="3613" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1408 -->
    <ScalarVariable name="car[14].offload_max" valueReference="3614" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1409 -->
    <ScalarVariable name="car[15].offload_max" valueReference="3615" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1410 -->
    <ScalarVariable name="car[16].offload_max" valueReference="3616" description="Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1411 -->
    <ScalarVariable name="car[1].overturning_max" valueReference="3701" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1412 -->
    <ScalarVariable name="car[2].overturning_max" valueReference="3702" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1413 -->
    <ScalarVariable name="car[3].overturning_max" valueReference="3703" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1414 -->
    <ScalarVariable name="car[4].overturning_max" valueReference="3704" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1415 -->
    <ScalarVariable name="car[5].overturning_max" valueReference="3705" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1416 -->
    <ScalarVariable name="car[6].overturning_max" valueReference="3706" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1417 -->
    <ScalarVariable name="car[7].overturning_max" valueReference="3707" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1418 -->
    <ScalarVariable name="car[8].overturning_max" valueReference="3708" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1419 -->
    <ScalarVariable name="car[9].overturning_max" valueReference="3709" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1420 -->
    <ScalarVariable name="car[10].overturning_max" valueReference="3710" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1421 -->
    <ScalarVariable name="car[11].overturning_max" valueReference="3711" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1422 -->
    <ScalarVariable name="car[12].overturning_max" valueReference="3712" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1423 -->
    <ScalarVariable name="car[13].overturning_max" valueReference="3713" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1424 -->
    <ScalarVariable name="car[14].overturning_max" valueReference="3714" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1425 -->
    <ScalarVariable name="car[15].overturning_max" valueReference="3715" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1426 -->
    <ScalarVariable name="car[16].overturning_max" valueReference="3716" description="Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 1427 -->
    <ScalarVariable name="train.speed" valueReference="3900" description="Train speed (the parameter speed, passed on to the windshields)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 1428 -->
    <ScalarVariable name="n_dof" valueReference="3901" description="Free degrees of freedom integrated (15 per car; the 12 wheelset DOFs follow the rail)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 1429 -->
    <ScalarVariable name="steps" valueReference="3902" description="Internal Newmark steps taken so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
      <Unknown index="1374"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
      <Unknown index="1385"/>
      <Unknown index="1386"/>
      <Unknown index="1387"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1390"/>
      <Unknown index="1391"/>
      <Unknown index="1392"/>
      <Unknown index="1393"/>
      <Unknown index="1394"/>
      <Unknown index="1395"/>
      <Unknown index="1396"/>
      <Unknown index="1397"/>
      <Unknown index="1398"/>
      <Unknown index="1399"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1402"/>
      <Unknown index="1403"/>
      <Unknown index="1404"/>
      <Unknown index="1405"/>
      <Unknown index="1406"/>
      <Unknown index="1407"/>
      <Unknown index="1408"/>
      <Unknown index="1409"/>
      <Unknown index="1410"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
      <Unknown index="1374"/>
      <Unknown index="1375"/>
      <Unknown index="1376"/>
      <Unknown index="1377"/>
      <Unknown index="1378"/>
      <Unknown index="1379"/>
      <Unknown index="1380"/>
      <Unknown index="1381"/>
      <Unknown index="1382"/>
      <Unknown index="1383"/>
      <Unknown index="1384"/>
      <Unknown index="1385"/>
      <Unknown index="1386"/>
      <Unknown index="1387"/>
      <Unknown index="1388"/>
      <Unknown index="1389"/>
      <Unknown index="1390"/>
      <Unknown index="1391"/>
      <Unknown index="1392"/>
      <Unknown index="1393"/>
      <Unknown index="1394"/>
      <Unknown index="1395"/>
      <Unknown index="1396"/>
      <Unknown index="1397"/>
      <Unknown index="1398"/>
      <Unknown index="1399"/>
      <Unknown index="1400"/>
      <Unknown index="1401"/>
      <Unknown index="1402"/>
      <Unknown index="1403"/>
      <Unknown index="1404"/>
      <Unknown index="1405"/>
      <Unknown index="1406"/>
      <Unknown index="1407"/>
      <Unknown index="1408"/>
      <Unknown index="1409"/>
      <Unknown index="1410"/>
      <Unknown index="1411"/>
      <Unknown index="1412"/>
      <Unknown index="1413"/>
      <Unknown index="1414"/>
      <Unknown index="1415"/>
      <Unknown index="1416"/>
      <Unknown index="1417"/>
      <Unknown index="1418"/>
      <Unknown index="1419"/>
      <Unknown index="1420"/>
      <Unknown index="1421"/>
      <Unknown index="1422"/>
      <Unknown index="1423"/>
      <Unknown index="1424"/>
      <Unknown index="1425"/>
      <Unknown index="1426"/>
      <Unknown index="1427"/>
      <Unknown index="1428"/>
      <Unknown index="1429"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
