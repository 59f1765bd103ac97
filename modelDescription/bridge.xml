<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bridge" guid="{f0b4fd9c-0652-52b0-9f5c-7af306dec504}" description="Multi-span simply supported box-girder bridge on piers: 3-D Euler-Bernoulli beam FE, Rayleigh damping, Newmark-beta or mode superposition, moving wheelset loads and deck wind (seed 001)" version="0.1.0" generationTool="railcosim fmi2-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="bridge" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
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
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg.m2/m">
      <BaseUnit kg="1" m="1"/>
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
    <ScalarVariable name="n_spans" valueReference="1" description="Number of simply supported spans" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10" min="1" max="20"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="elements_per_span" valueReference="2" description="Euler-Bernoulli beam elements between the bearings of a span (plus one per overhang)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="8" min="2" max="64"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="pier_elements" valueReference="3" description="Beam elements per pier" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4" min="1" max="32"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="n_modes" valueReference="4" description="0 = Newmark on the full FE system; n &gt; 0 = mode superposition of the first n modes of K phi = w^2 M phi (dense eigensolver: models of at most 4000 DOF)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="4000"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wind_seed" valueReference="5" description="Seed of the fluctuating wind field (the vehicle&apos;s wind_seed: same seed, same wind)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="wind_frequencies" valueReference="6" description="Frequency lines of the wind field (a power of two); the field repeats after wind_frequencies/wind_f_max seconds; the vehicle&apos;s wind_frequencies" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1024" min="2" max="16384"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="rigid_supports" valueReference="10" description="Bearings on rigid ground instead of piers (textbook simply supported spans)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="wind_barrier" valueReference="11" description="Wind barrier on the deck (selects the steady deck loads with or without barrier)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="buffeting" valueReference="12" description="Add buffeting from the fluctuating wind field to the steady wind (when wind_speed &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="mass_matrix" valueReference="15" description="External mass matrix: Matrix Market coordinate real symmetric (%%MatrixMarket header or .mtx) or Harwell-Boeing RSA/RUA as Ansys HBMAT writes it (any other file); empty = the built-in beam model" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="stiffness_matrix" valueReference="16" description="External stiffness matrix (Matrix Market or Harwell-Boeing, as mass_matrix), same DOFs as mass_matrix" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="dof_map" valueReference="17" description="DOF map of the deck&apos;s track-line nodes: a CSV (header span,x,v,w,rx,ry,rz; 1-based rows of M and K, 0 = fixed) or an Ansys HBMAT .mapping file with NAME.nodes.csv (node,span,x[,coupled]) beside it" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="span_length" valueReference="20" description="Girder length of one span, end to end (default 32.6 m, seed 001 §3.1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="32.6" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="bearing_spacing" valueReference="21" description="Distance between the bearing lines of a span = calculated span L (default 31.5 m); the girder overhangs (span_length - bearing_spacing)/2 at each end" causality="parameter" variability="fixed" initial="exact">
      <Real start="31.5" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="joint_gap" valueReference="22" description="Gap between the girder ends of adjacent spans (default 0.2 m); a load in the gap sees the nearer girder end" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="pier_height" valueReference="23" description="Pier height from the fixed base to the bearings (default 20 m)" causality="parameter" variability="fixed" initial="exact">
      <Real start="20.0" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="deck.E" valueReference="24" description="Young&apos;s modulus of the girder" causality="parameter" variability="fixed" initial="exact">
      <Real start="34500000000.0" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="deck.nu" valueReference="25" description="Poisson&apos;s ratio of the girder (G = E/(2(1+nu)))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" unit="1" min="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="deck.A" valueReference="26" description="Cross-section area of the girder (32 m box girder of published train-bridge codes)" causality="parameter" variability="fixed" initial="exact">
      <Real start="8.8889" unit="m2" min="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="deck.Iy" valueReference="27" description="Second moment for vertical bending (about the lateral axis)" causality="parameter" variability="fixed" initial="exact">
      <Real start="10.947" unit="m4" min="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="deck.Iz" valueReference="28" description="Second moment for lateral bending (about the vertical axis)" causality="parameter" variability="fixed" initial="exact">
      <Real start="86.216" unit="m4" min="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="deck.J" valueReference="29" description="Torsion constant of the girder" causality="parameter" variability="fixed" initial="exact">
      <Real start="22.65" unit="m4" min="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="deck.density" valueReference="30" description="Girder density; mass per length = deck.density*deck.A + added_mass" causality="parameter" variability="fixed" initial="exact">
      <Real start="2500.0" unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="added_mass" valueReference="31" description="Second-phase dead load (ballast, track, barriers) per length; default 14 t/m gives 36.22 t/m in total and a first vertical span frequency of 5.11 Hz (ASSUMED to meet physics.md&apos;s 5.1 Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real start="14000.0" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="deck.mass_moment" valueReference="32" description="Mass moment of inertia about the deck axis per length (ASSUMED: density*(Iy+Iz) + added_mass*(3.5 m)^2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="420000.0" unit="kg.m2/m" min="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="pier.E" valueReference="33" description="Young&apos;s modulus of the piers" causality="parameter" variability="fixed" initial="exact">
      <Real start="32500000000.0" unit="Pa" min="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="pier.nu" valueReference="34" description="Poisson&apos;s ratio of the piers" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" unit="1" min="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="pier.A" valueReference="35" description="Pier area (ASSUMED solid round-ended section 3 m along the track x 7 m across: 19.07 m2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="19.07" unit="m2" min="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="pier.Iy" valueReference="36" description="Pier second moment for longitudinal sway, about the lateral axis (ASSUMED section: 12.98 m4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="12.98" unit="m4" min="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="pier.Ix" valueReference="37" description="Pier second moment for lateral sway, about the track axis (ASSUMED section: 66.25 m4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="66.25" unit="m4" min="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="pier.J" valueReference="38" description="Pier torsion constant (ASSUMED section, rectangle formula: 46.0 m4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="46.0" unit="m4" min="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="pier.density" valueReference="39" description="Pier density" causality="parameter" variability="fixed" initial="exact">
      <Real start="2500.0" unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="damping_ratio" valueReference="40" description="Rayleigh damping ratio zeta at damping_f1 and damping_f2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" unit="1" min="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="damping_f1" valueReference="41" description="First Rayleigh target frequency; 0 = the closed-form first vertical span frequency (pi/2L^2)sqrt(E Iy/m)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="Hz" min="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="damping_f2" valueReference="42" description="Second Rayleigh target frequency; 0 = the closed-form first torsional span frequency (1/2L)sqrt(G J/mass_moment)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="Hz" min="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="track_eccentricity" valueReference="43" description="Lateral offset y of the loaded track&apos;s centre line from the deck centroid, positive leeward (+y)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.5" unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="track_height" valueReference="44" description="Height of the track centre line above the deck centroid (1.14 m deck top + 0.5 m track)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.64" unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="dt_max" valueReference="45" description="Largest internal Newmark step; each communication step is split into equal steps no longer than this" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001" unit="s" min="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="wind_speed" valueReference="46" description="Mean crosswind U (blowing towards +y); 0 = no wind. The steady loads scale with (U/wind_reference_speed)^2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m/s" min="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="air_density" valueReference="47" description="Air density rho for the buffeting slope terms" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.225" unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="wind_height" valueReference="48" description="Height Z of the deck above ground in the wind spectra (f = nZ/U); the vehicle&apos;s parameter of the same name: same values, same wind" causality="parameter" variability="fixed" initial="exact">
      <Real start="25.0" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="roughness_length" valueReference="49" description="Terrain roughness length z0 (u* = 0.4 U/ln(Z/z0)); the vehicle&apos;s parameter of the same name: same values, same wind" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="coherence_c" valueReference="50" description="Davenport coherence decay coefficient C; the vehicle&apos;s parameter of the same name: same values, same wind" causality="parameter" variability="fixed" initial="exact">
      <Real start="16.0" unit="1" min="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wind_f_max" valueReference="51" description="Highest frequency of the fluctuating wind; the vehicle&apos;s parameter of the same name: same values, same wind" causality="parameter" variability="fixed" initial="exact">
      <Real start="10.0" unit="Hz" min="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="wind_dx" valueReference="52" description="Spacing of the wind field&apos;s stations along x; the vehicle&apos;s parameter of the same name: same values, same wind" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.0" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wind_x_start" valueReference="53" description="x of the first wind station (the start of the station chain shared with the vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1000.0" unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="wind.drag_barrier" valueReference="54" description="Steady lateral deck load per length at wind_reference_speed with barrier (seed 001 Table 2: 2690.99)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2690.99" unit="N/m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="wind.lift_barrier" valueReference="55" description="Steady vertical (up) deck load per length with barrier (seed 001 Table 2: 3908.66)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3908.66" unit="N/m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="wind.moment_barrier" valueReference="56" description="Steady deck moment about +x per length with barrier (seed 001 Table 2: 10703.05)" causality="parameter" variability="fixed" initial="exact">
      <Real start="10703.05" unit="N.m/m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="wind.drag_open" valueReference="57" description="Steady lateral deck load per length without barrier (ASSUMED from seed Table 1: C_D 2.45 on H 2.85 m, 0.5 rho U^2 at 20 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1710.7" unit="N/m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="wind.lift_open" valueReference="58" description="Steady lift per length without barrier (ASSUMED from seed Table 1: C_L 0.12 on B 12.2 m)" causality="parameter" variability="fixed" initial="exact">
      <Real start="358.7" unit="N/m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="wind.moment_open" valueReference="59" description="Steady moment per length without barrier (ASSUMED from seed Table 1: C_M 0.11 on B^2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4011.0" unit="N.m/m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="wind.reference_speed" valueReference="60" description="Wind speed at which the steady loads are given (seed 001: 20 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="20.0" unit="m/s" min="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wind.deck_width" valueReference="61" description="Deck width B, the reference length of the slope coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real start="12.2" unit="m" min="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wind.dCD" valueReference="62" description="dC_D/d(alpha) of the deck (ASSUMED 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="1/rad"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wind.dCL" valueReference="63" description="dC_L/d(alpha) of the deck (ASSUMED 4.0, typical box girder)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.0" unit="1/rad"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wind.dCM" valueReference="64" description="dC_M/d(alpha) of the deck (ASSUMED 1.0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" unit="1/rad"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="load[1].x" valueReference="1001" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="load[2].x" valueReference="1002" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="load[3].x" valueReference="1003" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="load[4].x" valueReference="1004" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="load[5].x" valueReference="1005" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="load[6].x" valueReference="1006" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="load[7].x" valueReference="1007" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="load[8].x" valueReference="1008" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="load[9].x" valueReference="1009" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="load[10].x" valueReference="1010" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="load[11].x" valueReference="1011" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="load[12].x" valueReference="1012" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="load[13].x" valueReference="1013" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="load[14].x" valueReference="1014" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="load[15].x" valueReference="1015" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="load[16].x" valueReference="1016" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="load[17].x" valueReference="1017" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="load[18].x" valueReference="1018" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="load[19].x" valueReference="1019" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="load[20].x" valueReference="1020" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="load[21].x" valueReference="1021" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="load[22].x" valueReference="1022" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="load[23].x" valueReference="1023" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="load[24].x" valueReference="1024" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="load[25].x" valueReference="1025" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="load[26].x" valueReference="1026" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="load[27].x" valueReference="1027" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="load[28].x" valueReference="1028" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="load[29].x" valueReference="1029" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="load[30].x" valueReference="1030" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="load[31].x" valueReference="1031" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="load[32].x" valueReference="1032" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="load[33].x" valueReference="1033" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="load[34].x" valueReference="1034" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="load[35].x" valueReference="1035" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="load[36].x" valueReference="1036" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="load[37].x" valueReference="1037" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="load[38].x" valueReference="1038" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="load[39].x" valueReference="1039" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="load[40].x" valueReference="1040" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="load[41].x" valueReference="1041" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="load[42].x" valueReference="1042" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="load[43].x" valueReference="1043" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="load[44].x" valueReference="1044" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="load[45].x" valueReference="1045" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="load[46].x" valueReference="1046" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="load[47].x" valueReference="1047" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="load[48].x" valueReference="1048" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="load[49].x" valueReference="1049" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="load[50].x" valueReference="1050" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="load[51].x" valueReference="1051" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="load[52].x" valueReference="1052" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="load[53].x" valueReference="1053" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="load[54].x" valueReference="1054" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="load[55].x" valueReference="1055" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="load[56].x" valueReference="1056" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="load[57].x" valueReference="1057" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="load[58].x" valueReference="1058" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="load[59].x" valueReference="1059" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="load[60].x" valueReference="1060" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="load[61].x" valueReference="1061" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="load[62].x" valueReference="1062" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="load[63].x" valueReference="1063" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="load[64].x" valueReference="1064" description="Position of wheelset k along the track (x = 0 at the first abutment&apos;s bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="load[1].Fy" valueReference="1101" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="load[2].Fy" valueReference="1102" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="load[3].Fy" valueReference="1103" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="load[4].Fy" valueReference="1104" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="load[5].Fy" valueReference="1105" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="load[6].Fy" valueReference="1106" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="load[7].Fy" valueReference="1107" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="load[8].Fy" valueReference="1108" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="load[9].Fy" valueReference="1109" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="load[10].Fy" valueReference="1110" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="load[11].Fy" valueReference="1111" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="load[12].Fy" valueReference="1112" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="load[13].Fy" valueReference="1113" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="load[14].Fy" valueReference="1114" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="load[15].Fy" valueReference="1115" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="load[16].Fy" valueReference="1116" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="load[17].Fy" valueReference="1117" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="load[18].Fy" valueReference="1118" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="load[19].Fy" valueReference="1119" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="load[20].Fy" valueReference="1120" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="load[21].Fy" valueReference="1121" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="load[22].Fy" valueReference="1122" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="load[23].Fy" valueReference="1123" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="load[24].Fy" valueReference="1124" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="load[25].Fy" valueReference="1125" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="load[26].Fy" valueReference="1126" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="load[27].Fy" valueReference="1127" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="load[28].Fy" valueReference="1128" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="load[29].Fy" valueReference="1129" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="load[30].Fy" valueReference="1130" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="load[31].Fy" valueReference="1131" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="load[32].Fy" valueReference="1132" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="load[33].Fy" valueReference="1133" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="load[34].Fy" valueReference="1134" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="load[35].Fy" valueReference="1135" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="load[36].Fy" valueReference="1136" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="load[37].Fy" valueReference="1137" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="load[38].Fy" valueReference="1138" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="load[39].Fy" valueReference="1139" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="load[40].Fy" valueReference="1140" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="load[41].Fy" valueReference="1141" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="load[42].Fy" valueReference="1142" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="load[43].Fy" valueReference="1143" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="load[44].Fy" valueReference="1144" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="load[45].Fy" valueReference="1145" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="load[46].Fy" valueReference="1146" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="load[47].Fy" valueReference="1147" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="load[48].Fy" valueReference="1148" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="load[49].Fy" valueReference="1149" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="load[50].Fy" valueReference="1150" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="load[51].Fy" valueReference="1151" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="load[52].Fy" valueReference="1152" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="load[53].Fy" valueReference="1153" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="load[54].Fy" valueReference="1154" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="load[55].Fy" valueReference="1155" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="load[56].Fy" valueReference="1156" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="load[57].Fy" valueReference="1157" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="load[58].Fy" valueReference="1158" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="load[59].Fy" valueReference="1159" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="load[60].Fy" valueReference="1160" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="load[61].Fy" valueReference="1161" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="load[62].Fy" valueReference="1162" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="load[63].Fy" valueReference="1163" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="load[64].Fy" valueReference="1164" description="Lateral force wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="load[1].Fz" valueReference="1201" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="load[2].Fz" valueReference="1202" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="load[3].Fz" valueReference="1203" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="load[4].Fz" valueReference="1204" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="load[5].Fz" valueReference="1205" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="load[6].Fz" valueReference="1206" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="load[7].Fz" valueReference="1207" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="load[8].Fz" valueReference="1208" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="load[9].Fz" valueReference="1209" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="load[10].Fz" valueReference="1210" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="load[11].Fz" valueReference="1211" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="load[12].Fz" valueReference="1212" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="load[13].Fz" valueReference="1213" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="load[14].Fz" valueReference="1214" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="load[15].Fz" valueReference="1215" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="load[16].Fz" valueReference="1216" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="load[17].Fz" valueReference="1217" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="load[18].Fz" valueReference="1218" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="load[19].Fz" valueReference="1219" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="load[20].Fz" valueReference="1220" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="load[21].Fz" valueReference="1221" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="load[22].Fz" valueReference="1222" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="load[23].Fz" valueReference="1223" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="load[24].Fz" valueReference="1224" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="load[25].Fz" valueReference="1225" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="load[26].Fz" valueReference="1226" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="load[27].Fz" valueReference="1227" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="load[28].Fz" valueReference="1228" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="load[29].Fz" valueReference="1229" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="load[30].Fz" valueReference="1230" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="load[31].Fz" valueReference="1231" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="load[32].Fz" valueReference="1232" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="load[33].Fz" valueReference="1233" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="load[34].Fz" valueReference="1234" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="load[35].Fz" valueReference="1235" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="load[36].Fz" valueReference="1236" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="load[37].Fz" valueReference="1237" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="load[38].Fz" valueReference="1238" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="load[39].Fz" valueReference="1239" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="load[40].Fz" valueReference="1240" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="load[41].Fz" valueReference="1241" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="load[42].Fz" valueReference="1242" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="load[43].Fz" valueReference="1243" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="load[44].Fz" valueReference="1244" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="load[45].Fz" valueReference="1245" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="load[46].Fz" valueReference="1246" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="load[47].Fz" valueReference="1247" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="load[48].Fz" valueReference="1248" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="load[49].Fz" valueReference="1249" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="load[50].Fz" valueReference="1250" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="load[51].Fz" valueReference="1251" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="load[52].Fz" valueReference="1252" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="load[53].Fz" valueReference="1253" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="load[54].Fz" valueReference="1254" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="load[55].Fz" valueReference="1255" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="load[56].Fz" valueReference="1256" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="load[57].Fz" valueReference="1257" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="load[58].Fz" valueReference="1258" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="load[59].Fz" valueReference="1259" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="load[60].Fz" valueReference="1260" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="load[61].Fz" valueReference="1261" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="load[62].Fz" valueReference="1262" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="load[63].Fz" valueReference="1263" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="load[64].Fz" valueReference="1264" description="Vertical force wheelset k exerts on the track (its weight: &lt; 0)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="load[1].Mx" valueReference="1301" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="load[2].Mx" valueReference="1302" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="load[3].Mx" valueReference="1303" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="load[4].Mx" valueReference="1304" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="load[5].Mx" valueReference="1305" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="load[6].Mx" valueReference="1306" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="load[7].Mx" valueReference="1307" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="load[8].Mx" valueReference="1308" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="load[9].Mx" valueReference="1309" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="load[10].Mx" valueReference="1310" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="load[11].Mx" valueReference="1311" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="load[12].Mx" valueReference="1312" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="load[13].Mx" valueReference="1313" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="load[14].Mx" valueReference="1314" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="load[15].Mx" valueReference="1315" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="load[16].Mx" valueReference="1316" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="load[17].Mx" valueReference="1317" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="load[18].Mx" valueReference="1318" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="load[19].Mx" valueReference="1319" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="load[20].Mx" valueReference="1320" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="load[21].Mx" valueReference="1321" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="load[22].Mx" valueReference="1322" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="load[23].Mx" valueReference="1323" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="load[24].Mx" valueReference="1324" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="load[25].Mx" valueReference="1325" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="load[26].Mx" valueReference="1326" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="load[27].Mx" valueReference="1327" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="load[28].Mx" valueReference="1328" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="load[29].Mx" valueReference="1329" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="load[30].Mx" valueReference="1330" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="load[31].Mx" valueReference="1331" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="load[32].Mx" valueReference="1332" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="load[33].Mx" valueReference="1333" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="load[34].Mx" valueReference="1334" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="load[35].Mx" valueReference="1335" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="load[36].Mx" valueReference="1336" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="load[37].Mx" valueReference="1337" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="load[38].Mx" valueReference="1338" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="load[39].Mx" valueReference="1339" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="load[40].Mx" valueReference="1340" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="load[41].Mx" valueReference="1341" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="load[42].Mx" valueReference="1342" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="load[43].Mx" valueReference="1343" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="load[44].Mx" valueReference="1344" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="load[45].Mx" valueReference="1345" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="load[46].Mx" valueReference="1346" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="load[47].Mx" valueReference="1347" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="load[48].Mx" valueReference="1348" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="load[49].Mx" valueReference="1349" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="load[50].Mx" valueReference="1350" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="load[51].Mx" valueReference="1351" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="load[52].Mx" valueReference="1352" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="load[53].Mx" valueReference="1353" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="load[54].Mx" valueReference="1354" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="load[55].Mx" valueReference="1355" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="load[56].Mx" valueReference="1356" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="load[57].Mx" valueReference="1357" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="load[58].Mx" valueReference="1358" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="load[59].Mx" valueReference="1359" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="load[60].Mx" valueReference="1360" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="load[61].Mx" valueReference="1361" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="load[62].Mx" valueReference="1362" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="load[63].Mx" valueReference="1363" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="load[64].Mx" valueReference="1364" description="Moment about the track axis wheelset k exerts on the track" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="load[1].dy" valueReference="2001" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="load[2].dy" valueReference="2002" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="load[3].dy" valueReference="2003" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="load[4].dy" valueReference="2004" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="load[5].dy" valueReference="2005" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="load[6].dy" valueReference="2006" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="load[7].dy" valueReference="2007" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="load[8].dy" valueReference="2008" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="load[9].dy" valueReference="2009" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="load[10].dy" valueReference="2010" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="load[11].dy" valueReference="2011" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="load[12].dy" valueReference="2012" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="load[13].dy" valueReference="2013" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="load[14].dy" valueReference="2014" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="load[15].dy" valueReference="2015" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="load[16].dy" valueReference="2016" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="load[17].dy" valueReference="2017" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="load[18].dy" valueReference="2018" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="load[19].dy" valueReference="2019" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="load[20].dy" valueReference="2020" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="load[21].dy" valueReference="2021" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="load[22].dy" valueReference="2022" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="load[23].dy" valueReference="2023" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="load[24].dy" valueReference="2024" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="load[25].dy" valueReference="2025" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="load[26].dy" valueReference="2026" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="load[27].dy" valueReference="2027" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="load[28].dy" valueReference="2028" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="load[29].dy" valueReference="2029" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="load[30].dy" valueReference="2030" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="load[31].dy" valueReference="2031" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="load[32].dy" valueReference="2032" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="load[33].dy" valueReference="2033" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="load[34].dy" valueReference="2034" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="load[35].dy" valueReference="2035" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="load[36].dy" valueReference="2036" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="load[37].dy" valueReference="2037" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="load[38].dy" valueReference="2038" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="load[39].dy" valueReference="2039" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="load[40].dy" valueReference="2040" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="load[41].dy" valueReference="2041" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="load[42].dy" valueReference="2042" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="load[43].dy" valueReference="2043" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="load[44].dy" valueReference="2044" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="load[45].dy" valueReference="2045" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="load[46].dy" valueReference="2046" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="load[47].dy" valueReference="2047" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="load[48].dy" valueReference="2048" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="load[49].dy" valueReference="2049" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="load[50].dy" valueReference="2050" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="load[51].dy" valueReference="2051" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="load[52].dy" valueReference="2052" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="load[53].dy" valueReference="2053" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="load[54].dy" valueReference="2054" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="load[55].dy" valueReference="2055" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="load[56].dy" valueReference="2056" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="load[57].dy" valueReference="2057" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="load[58].dy" valueReference="2058" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="load[59].dy" valueReference="2059" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="load[60].dy" valueReference="2060" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="load[61].dy" valueReference="2061" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="load[62].dy" valueReference="2062" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="load[63].dy" valueReference="2063" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="load[64].dy" valueReference="2064" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="load[1].dz" valueReference="2101" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="load[2].dz" valueReference="2102" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="load[3].dz" valueReference="2103" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="load[4].dz" valueReference="2104" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="load[5].dz" valueReference="2105" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="load[6].dz" valueReference="2106" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="load[7].dz" valueReference="2107" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="load[8].dz" valueReference="2108" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="load[9].dz" valueReference="2109" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="load[10].dz" valueReference="2110" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="load[11].dz" valueReference="2111" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="load[12].dz" valueReference="2112" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="load[13].dz" valueReference="2113" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="load[14].dz" valueReference="2114" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="load[15].dz" valueReference="2115" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="load[16].dz" valueReference="2116" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="load[17].dz" valueReference="2117" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="load[18].dz" valueReference="2118" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="load[19].dz" valueReference="2119" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="load[20].dz" valueReference="2120" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="load[21].dz" valueReference="2121" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="load[22].dz" valueReference="2122" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="load[23].dz" valueReference="2123" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="load[24].dz" valueReference="2124" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="load[25].dz" valueReference="2125" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="load[26].dz" valueReference="2126" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="load[27].dz" valueReference="2127" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="load[28].dz" valueReference="2128" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="load[29].dz" valueReference="2129" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="load[30].dz" valueReference="2130" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="load[31].dz" valueReference="2131" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="load[32].dz" valueReference="2132" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="load[33].dz" valueReference="2133" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="load[34].dz" valueReference="2134" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="load[35].dz" valueReference="2135" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="load[36].dz" valueReference="2136" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="load[37].dz" valueReference="2137" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="load[38].dz" valueReference="2138" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="load[39].dz" valueReference="2139" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="load[40].dz" valueReference="2140" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="load[41].dz" valueReference="2141" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="load[42].dz" valueReference="2142" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="load[43].dz" valueReference="2143" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="load[44].dz" valueReference="2144" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="load[45].dz" valueReference="2145" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="load[46].dz" valueReference="2146" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="load[47].dz" valueReference="2147" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="load[48].dz" valueReference="2148" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="load[49].dz" valueReference="2149" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="load[50].dz" valueReference="2150" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="load[51].dz" valueReference="2151" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="load[52].dz" valueReference="2152" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="load[53].dz" valueReference="2153" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="load[54].dz" valueReference="2154" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="load[55].dz" valueReference="2155" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="load[56].dz" valueReference="2156" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="load[57].dz" valueReference="2157" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="load[58].dz" valueReference="2158" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="load[59].dz" valueReference="2159" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="load[60].dz" valueReference="2160" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="load[61].dz" valueReference="2161" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="load[62].dz" valueReference="2162" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="load[63].dz" valueReference="2163" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="load[64].dz" valueReference="2164" description="Vertical displacement of the track centre line at load[k].x, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="load[1].rx" valueReference="2201" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="load[2].rx" valueReference="2202" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="load[3].rx" valueReference="2203" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="load[4].rx" valueReference="2204" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="load[5].rx" valueReference="2205" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="load[6].rx" valueReference="2206" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="load[7].rx" valueReference="2207" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="load[8].rx" valueReference="2208" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="load[9].rx" valueReference="2209" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="load[10].rx" valueReference="2210" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="load[11].rx" valueReference="2211" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="load[12].rx" valueReference="2212" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="load[13].rx" valueReference="2213" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="load[14].rx" valueReference="2214" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="load[15].rx" valueReference="2215" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="load[16].rx" valueReference="2216" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="load[17].rx" valueReference="2217" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="load[18].rx" valueReference="2218" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="load[19].rx" valueReference="2219" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="load[20].rx" valueReference="2220" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="load[21].rx" valueReference="2221" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="load[22].rx" valueReference="2222" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="load[23].rx" valueReference="2223" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="load[24].rx" valueReference="2224" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="load[25].rx" valueReference="2225" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="load[26].rx" valueReference="2226" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="load[27].rx" valueReference="2227" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="load[28].rx" valueReference="2228" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="load[29].rx" valueReference="2229" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="load[30].rx" valueReference="2230" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="load[31].rx" valueReference="2231" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="load[32].rx" valueReference="2232" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="load[33].rx" valueReference="2233" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="load[34].rx" valueReference="2234" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="load[35].rx" valueReference="2235" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="load[36].rx" valueReference="2236" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="load[37].rx" valueReference="2237" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="load[38].rx" valueReference="2238" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="load[39].rx" valueReference="2239" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="load[40].rx" valueReference="2240" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="load[41].rx" valueReference="2241" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="load[42].rx" valueReference="2242" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="load[43].rx" valueReference="2243" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="load[44].rx" valueReference="2244" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="load[45].rx" valueReference="2245" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="load[46].rx" valueReference="2246" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="load[47].rx" valueReference="2247" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="load[48].rx" valueReference="2248" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="load[49].rx" valueReference="2249" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="load[50].rx" valueReference="2250" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="load[51].rx" valueReference="2251" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="load[52].rx" valueReference="2252" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="load[53].rx" valueReference="2253" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="load[54].rx" valueReference="2254" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="load[55].rx" valueReference="2255" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="load[56].rx" valueReference="2256" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="load[57].rx" valueReference="2257" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="load[58].rx" valueReference="2258" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="load[59].rx" valueReference="2259" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="load[60].rx" valueReference="2260" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="load[61].rx" valueReference="2261" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="load[62].rx" valueReference="2262" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="load[63].rx" valueReference="2263" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="load[64].rx" valueReference="2264" description="Roll (cross-level rotation) of the deck at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="load[1].vy" valueReference="2301" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="load[2].vy" valueReference="2302" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="load[3].vy" valueReference="2303" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="load[4].vy" valueReference="2304" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="load[5].vy" valueReference="2305" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="load[6].vy" valueReference="2306" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="load[7].vy" valueReference="2307" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="load[8].vy" valueReference="2308" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="load[9].vy" valueReference="2309" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="load[10].vy" valueReference="2310" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="load[11].vy" valueReference="2311" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="load[12].vy" valueReference="2312" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="load[13].vy" valueReference="2313" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="load[14].vy" valueReference="2314" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="load[15].vy" valueReference="2315" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="load[16].vy" valueReference="2316" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="load[17].vy" valueReference="2317" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="load[18].vy" valueReference="2318" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="load[19].vy" valueReference="2319" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="load[20].vy" valueReference="2320" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="load[21].vy" valueReference="2321" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="load[22].vy" valueReference="2322" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="load[23].vy" valueReference="2323" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="load[24].vy" valueReference="2324" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="load[25].vy" valueReference="2325" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="load[26].vy" valueReference="2326" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="load[27].vy" valueReference="2327" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="load[28].vy" valueReference="2328" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="load[29].vy" valueReference="2329" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="load[30].vy" valueReference="2330" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="load[31].vy" valueReference="2331" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="load[32].vy" valueReference="2332" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="load[33].vy" valueReference="2333" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="load[34].vy" valueReference="2334" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="load[35].vy" valueReference="2335" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="load[36].vy" valueReference="2336" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="load[37].vy" valueReference="2337" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="load[38].vy" valueReference="2338" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="load[39].vy" valueReference="2339" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="load[40].vy" valueReference="2340" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="load[41].vy" valueReference="2341" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="load[42].vy" valueReference="2342" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="load[43].vy" valueReference="2343" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="load[44].vy" valueReference="2344" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="load[45].vy" valueReference="2345" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="load[46].vy" valueReference="2346" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="load[47].vy" valueReference="2347" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="load[48].vy" valueReference="2348" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="load[49].vy" valueReference="2349" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="load[50].vy" valueReference="2350" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="load[51].vy" valueReference="2351" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="load[52].vy" valueReference="2352" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="load[53].vy" valueReference="2353" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="load[54].vy" valueReference="2354" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="load[55].vy" valueReference="2355" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="load[56].vy" valueReference="2356" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="load[57].vy" valueReference="2357" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="load[58].vy" valueReference="2358" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="load[59].vy" valueReference="2359" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="load[60].vy" valueReference="2360" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="load[61].vy" valueReference="2361" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="load[62].vy" valueReference="2362" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="load[63].vy" valueReference="2363" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="load[64].vy" valueReference="2364" description="Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="load[1].vz" valueReference="2401" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="load[2].vz" valueReference="2402" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="load[3].vz" valueReference="2403" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="load[4].vz" valueReference="2404" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="load[5].vz" valueReference="2405" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="load[6].vz" valueReference="2406" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="load[7].vz" valueReference="2407" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="load[8].vz" valueReference="2408" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="load[9].vz" valueReference="2409" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="load[10].vz" valueReference="2410" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="load[11].vz" valueReference="2411" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="load[12].vz" valueReference="2412" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="load[13].vz" valueReference="2413" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="load[14].vz" valueReference="2414" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="load[15].vz" valueReference="2415" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="load[16].vz" valueReference="2416" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="load[17].vz" valueReference="2417" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="load[18].vz" valueReference="2418" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="load[19].vz" valueReference="2419" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="load[20].vz" valueReference="2420" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="load[21].vz" valueReference="2421" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="load[22].vz" valueReference="2422" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="load[23].vz" valueReference="2423" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="load[24].vz" valueReference="2424" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="load[25].vz" valueReference="2425" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="load[26].vz" valueReference="2426" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="load[27].vz" valueReference="2427" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="load[28].vz" valueReference="2428" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="load[29].vz" valueReference="2429" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="load[30].vz" valueReference="2430" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="load[31].vz" valueReference="2431" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="load[32].vz" valueReference="2432" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="load[33].vz" valueReference="2433" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="load[34].vz" valueReference="2434" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="load[35].vz" valueReference="2435" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="load[36].vz" valueReference="2436" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="load[37].vz" valueReference="2437" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="load[38].vz" valueReference="2438" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="load[39].vz" valueReference="2439" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="load[40].vz" valueReference="2440" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="load[41].vz" valueReference="2441" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="load[42].vz" valueReference="2442" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="load[43].vz" valueReference="2443" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="load[44].vz" valueReference="2444" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="load[45].vz" valueReference="2445" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="load[46].vz" valueReference="2446" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="load[47].vz" valueReference="2447" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="load[48].vz" valueReference="2448" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="load[49].vz" valueReference="2449" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="load[50].vz" valueReference="2450" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="load[51].vz" valueReference="2451" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="load[52].vz" valueReference="2452" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="load[53].vz" valueReference="2453" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="load[54].vz" valueReference="2454" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="load[55].vz" valueReference="2455" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="load[56].vz" valueReference="2456" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="load[57].vz" valueReference="2457" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="load[58].vz" valueReference="2458" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="load[59].vz" valueReference="2459" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="load[60].vz" valueReference="2460" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="load[61].vz" valueReference="2461" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="load[62].vz" valueReference="2462" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="load[63].vz" valueReference="2463" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="load[64].vz" valueReference="2464" description="Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="load[1].wx" valueReference="2501" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="load[2].wx" valueReference="2502" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="load[3].wx" valueReference="2503" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="load[4].wx" valueReference="2504" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="load[5].wx" valueReference="2505" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="load[6].wx" valueReference="2506" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="load[7].wx" valueReference="2507" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="load[8].wx" valueReference="2508" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="load[9].wx" valueReference="2509" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="load[10].wx" valueReference="2510" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="load[11].wx" valueReference="2511" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="load[12].wx" valueReference="2512" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="load[13].wx" valueReference="2513" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="load[14].wx" valueReference="2514" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="load[15].wx" valueReference="2515" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="load[16].wx" valueReference="2516" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="load[17].wx" valueReference="2517" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="load[18].wx" valueReference="2518" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="load[19].wx" valueReference="2519" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="load[20].wx" valueReference="2520" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="load[21].wx" valueReference="2521" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="load[22].wx" valueReference="2522" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="load[23].wx" valueReference="2523" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="load[24].wx" valueReference="2524" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="load[25].wx" valueReference="2525" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="load[26].wx" valueReference="2526" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="load[27].wx" valueReference="2527" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="load[28].wx" valueReference="2528" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="load[29].wx" valueReference="2529" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="load[30].wx" valueReference="2530" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="load[31].wx" valueReference="2531" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="load[32].wx" valueReference="2532" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="load[33].wx" valueReference="2533" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="load[34].wx" valueReference="2534" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="load[35].wx" valueReference="2535" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="load[36].wx" valueReference="2536" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="load[37].wx" valueReference="2537" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="load[38].wx" valueReference="2538" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="load[39].wx" valueReference="2539" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="load[40].wx" valueReference="2540" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="load[41].wx" valueReference="2541" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="load[42].wx" valueReference="2542" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="load[43].wx" valueReference="2543" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="load[44].wx" valueReference="2544" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="load[45].wx" valueReference="2545" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="load[46].wx" valueReference="2546" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="load[47].wx" valueReference="2547" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="load[48].wx" valueReference="2548" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="load[49].wx" valueReference="2549" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="load[50].wx" valueReference="2550" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="load[51].wx" valueReference="2551" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="load[52].wx" valueReference="2552" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="load[53].wx" valueReference="2553" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="load[54].wx" valueReference="2554" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="load[55].wx" valueReference="2555" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="load[56].wx" valueReference="2556" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="load[57].wx" valueReference="2557" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="load[58].wx" valueReference="2558" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="load[59].wx" valueReference="2559" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="load[60].wx" valueReference="2560" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="load[61].wx" valueReference="2561" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="load[62].wx" valueReference="2562" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="load[63].wx" valueReference="2563" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="load[64].wx" valueReference="2564" description="Rate of rx at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="load[1].sy" valueReference="2601" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="load[2].sy" valueReference="2602" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="load[3].sy" valueReference="2603" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="load[4].sy" valueReference="2604" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="load[5].sy" valueReference="2605" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="load[6].sy" valueReference="2606" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="load[7].sy" valueReference="2607" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="load[8].sy" valueReference="2608" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="load[9].sy" valueReference="2609" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="load[10].sy" valueReference="2610" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="load[11].sy" valueReference="2611" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="load[12].sy" valueReference="2612" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="load[13].sy" valueReference="2613" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="load[14].sy" valueReference="2614" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="load[15].sy" valueReference="2615" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="load[16].sy" valueReference="2616" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="load[17].sy" valueReference="2617" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="load[18].sy" valueReference="2618" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="load[19].sy" valueReference="2619" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="load[20].sy" valueReference="2620" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="load[21].sy" valueReference="2621" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="load[22].sy" valueReference="2622" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="load[23].sy" valueReference="2623" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="load[24].sy" valueReference="2624" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="load[25].sy" valueReference="2625" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="load[26].sy" valueReference="2626" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="load[27].sy" valueReference="2627" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="load[28].sy" valueReference="2628" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="load[29].sy" valueReference="2629" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="load[30].sy" valueReference="2630" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="load[31].sy" valueReference="2631" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="load[32].sy" valueReference="2632" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="load[33].sy" valueReference="2633" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="load[34].sy" valueReference="2634" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="load[35].sy" valueReference="2635" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="load[36].sy" valueReference="2636" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="load[37].sy" valueReference="2637" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="load[38].sy" valueReference="2638" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="load[39].sy" valueReference="2639" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="load[40].sy" valueReference="2640" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="load[41].sy" valueReference="2641" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="load[42].sy" valueReference="2642" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="load[43].sy" valueReference="2643" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="load[44].sy" valueReference="2644" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="load[45].sy" valueReference="2645" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="load[46].sy" valueReference="2646" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="load[47].sy" valueReference="2647" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="load[48].sy" valueReference="2648" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="load[49].sy" valueReference="2649" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="load[50].sy" valueReference="2650" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="load[51].sy" valueReference="2651" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="load[52].sy" valueReference="2652" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="load[53].sy" valueReference="2653" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="load[54].sy" valueReference="2654" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="load[55].sy" valueReference="2655" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="load[56].sy" valueReference="2656" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="load[57].sy" valueReference="2657" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="load[58].sy" valueReference="2658" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="load[59].sy" valueReference="2659" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="load[60].sy" valueReference="2660" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="load[61].sy" valueReference="2661" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="load[62].sy" valueReference="2662" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="load[63].sy" valueReference="2663" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="load[64].sy" valueReference="2664" description="Slope d(dy)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="load[1].sz" valueReference="2701" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="load[2].sz" valueReference="2702" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="load[3].sz" valueReference="2703" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="load[4].sz" valueReference="2704" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="load[5].sz" valueReference="2705" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="load[6].sz" valueReference="2706" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="load[7].sz" valueReference="2707" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="load[8].sz" valueReference="2708" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="load[9].sz" valueReference="2709" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="load[10].sz" valueReference="2710" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="load[11].sz" valueReference="2711" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="load[12].sz" valueReference="2712" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="load[13].sz" valueReference="2713" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="load[14].sz" valueReference="2714" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="load[15].sz" valueReference="2715" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="load[16].sz" valueReference="2716" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="load[17].sz" valueReference="2717" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="load[18].sz" valueReference="2718" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="load[19].sz" valueReference="2719" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="load[20].sz" valueReference="2720" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="load[21].sz" valueReference="2721" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="load[22].sz" valueReference="2722" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="load[23].sz" valueReference="2723" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="load[24].sz" valueReference="2724" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="load[25].sz" valueReference="2725" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="load[26].sz" valueReference="2726" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="load[27].sz" valueReference="2727" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="load[28].sz" valueReference="2728" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="load[29].sz" valueReference="2729" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="load[30].sz" valueReference="2730" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="load[31].sz" valueReference="2731" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="load[32].sz" valueReference="2732" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="load[33].sz" valueReference="2733" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="load[34].sz" valueReference="2734" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="load[35].sz" valueReference="2735" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="load[36].sz" valueReference="2736" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="load[37].sz" valueReference="2737" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="load[38].sz" valueReference="2738" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="load[39].sz" valueReference="2739" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="load[40].sz" valueReference="2740" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="load[41].sz" valueReference="2741" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="load[42].sz" valueReference="2742" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="load[43].sz" valueReference="2743" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="load[44].sz" valueReference="2744" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="load[45].sz" valueReference="2745" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="load[46].sz" valueReference="2746" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="load[47].sz" valueReference="2747" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="load[48].sz" valueReference="2748" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="load[49].sz" valueReference="2749" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="load[50].sz" valueReference="2750" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="load[51].sz" valueReference="2751" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="load[52].sz" valueReference="2752" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="load[53].sz" valueReference="2753" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="load[54].sz" valueReference="2754" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="load[55].sz" valueReference="2755" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="load[56].sz" valueReference="2756" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="load[57].sz" valueReference="2757" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="load[58].sz" valueReference="2758" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="load[59].sz" valueReference="2759" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="load[60].sz" valueReference="2760" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="load[61].sz" valueReference="2761" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="load[62].sz" valueReference="2762" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="load[63].sz" valueReference="2763" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="load[64].sz" valueReference="2764" description="Slope d(dz)/dx of the track at load[k].x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="load[1].ay" valueReference="4001" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="load[2].ay" valueReference="4002" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="load[3].ay" valueReference="4003" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="load[4].ay" valueReference="4004" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="load[5].ay" valueReference="4005" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="load[6].ay" valueReference="4006" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="load[7].ay" valueReference="4007" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="load[8].ay" valueReference="4008" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="load[9].ay" valueReference="4009" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="load[10].ay" valueReference="4010" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="load[11].ay" valueReference="4011" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="load[12].ay" valueReference="4012" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="load[13].ay" valueReference="4013" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="load[14].ay" valueReference="4014" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="load[15].ay" valueReference="4015" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="load[16].ay" valueReference="4016" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="load[17].ay" valueReference="4017" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="load[18].ay" valueReference="4018" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="load[19].ay" valueReference="4019" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="load[20].ay" valueReference="4020" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="load[21].ay" valueReference="4021" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="load[22].ay" valueReference="4022" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="load[23].ay" valueReference="4023" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="load[24].ay" valueReference="4024" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="load[25].ay" valueReference="4025" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="load[26].ay" valueReference="4026" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="load[27].ay" valueReference="4027" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="load[28].ay" valueReference="4028" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="load[29].ay" valueReference="4029" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="load[30].ay" valueReference="4030" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="load[31].ay" valueReference="4031" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="load[32].ay" valueReference="4032" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="load[33].ay" valueReference="4033" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="load[34].ay" valueReference="4034" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="load[35].ay" valueReference="4035" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="load[36].ay" valueReference="4036" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="load[37].ay" valueReference="4037" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="load[38].ay" valueReference="4038" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="load[39].ay" valueReference="4039" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="load[40].ay" valueReference="4040" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="load[41].ay" valueReference="4041" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="load[42].ay" valueReference="4042" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="load[43].ay" valueReference="4043" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="load[44].ay" valueReference="4044" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="load[45].ay" valueReference="4045" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="load[46].ay" valueReference="4046" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="load[47].ay" valueReference="4047" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="load[48].ay" valueReference="4048" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="load[49].ay" valueReference="4049" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="load[50].ay" valueReference="4050" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="load[51].ay" valueReference="4051" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="load[52].ay" valueReference="4052" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="load[53].ay" valueReference="4053" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="load[54].ay" valueReference="4054" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="load[55].ay" valueReference="4055" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="load[56].ay" valueReference="4056" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="load[57].ay" valueReference="4057" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="load[58].ay" valueReference="4058" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="load[59].ay" valueReference="4059" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="load[60].ay" valueReference="4060" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="load[61].ay" valueReference="4061" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="load[62].ay" valueReference="4062" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="load[63].ay" valueReference="4063" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="load[64].ay" valueReference="4064" description="Lateral acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="load[1].az" valueReference="4101" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="load[2].az" valueReference="4102" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="load[3].az" valueReference="4103" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="load[4].az" valueReference="4104" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="load[5].az" valueReference="4105" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="load[6].az" valueReference="4106" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="load[7].az" valueReference="4107" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="load[8].az" valueReference="4108" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="load[9].az" valueReference="4109" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="load[10].az" valueReference="4110" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="load[11].az" valueReference="4111" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="load[12].az" valueReference="4112" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="load[13].az" valueReference="4113" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="load[14].az" valueReference="4114" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="load[15].az" valueReference="4115" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="load[16].az" valueReference="4116" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="load[17].az" valueReference="4117" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="load[18].az" valueReference="4118" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="load[19].az" valueReference="4119" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="load[20].az" valueReference="4120" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="load[21].az" valueReference="4121" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="load[22].az" valueReference="4122" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="load[23].az" valueReference="4123" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="load[24].az" valueReference="4124" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="load[25].az" valueReference="4125" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="load[26].az" valueReference="4126" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="load[27].az" valueReference="4127" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="load[28].az" valueReference="4128" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="load[29].az" valueReference="4129" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="load[30].az" valueReference="4130" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="load[31].az" valueReference="4131" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="load[32].az" valueReference="4132" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="load[33].az" valueReference="4133" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="load[34].az" valueReference="4134" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="load[35].az" valueReference="4135" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="load[36].az" valueReference="4136" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="load[37].az" valueReference="4137" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="load[38].az" valueReference="4138" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="load[39].az" valueReference="4139" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="load[40].az" valueReference="4140" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="load[41].az" valueReference="4141" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="load[42].az" valueReference="4142" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="load[43].az" valueReference="4143" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="load[44].az" valueReference="4144" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="load[45].az" valueReference="4145" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="load[46].az" valueReference="4146" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="load[47].az" valueReference="4147" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="load[48].az" valueReference="4148" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="load[49].az" valueReference="4149" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="load[50].az" valueReference="4150" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="load[51].az" valueReference="4151" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="load[52].az" valueReference="4152" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="load[53].az" valueReference="4153" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="load[54].az" valueReference="4154" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="load[55].az" valueReference="4155" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="load[56].az" valueReference="4156" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="load[57].az" valueReference="4157" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="load[58].az" valueReference="4158" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="load[59].az" valueReference="4159" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="load[60].az" valueReference="4160" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="load[61].az" valueReference="4161" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="load[62].az" valueReference="4162" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="load[63].az" valueReference="4163" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="load[64].az" valueReference="4164" description="Vertical acceleration of the track centre line at the fixed point x (material, no convective part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="load[1].ax" valueReference="4201" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="load[2].ax" valueReference="4202" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="load[3].ax" valueReference="4203" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="load[4].ax" valueReference="4204" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="load[5].ax" valueReference="4205" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="load[6].ax" valueReference="4206" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="load[7].ax" valueReference="4207" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="load[8].ax" valueReference="4208" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="load[9].ax" valueReference="4209" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="load[10].ax" valueReference="4210" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="load[11].ax" valueReference="4211" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="load[12].ax" valueReference="4212" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="load[13].ax" valueReference="4213" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="load[14].ax" valueReference="4214" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="load[15].ax" valueReference="4215" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="load[16].ax" valueReference="4216" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="load[17].ax" valueReference="4217" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="load[18].ax" valueReference="4218" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="load[19].ax" valueReference="4219" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="load[20].ax" valueReference="4220" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="load[21].ax" valueReference="4221" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="load[22].ax" valueReference="4222" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="load[23].ax" valueReference="4223" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="load[24].ax" valueReference="4224" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="load[25].ax" valueReference="4225" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="load[26].ax" valueReference="4226" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="load[27].ax" valueReference="4227" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="load[28].ax" valueReference="4228" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="load[29].ax" valueReference="4229" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="load[30].ax" valueReference="4230" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="load[31].ax" valueReference="4231" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="load[32].ax" valueReference="4232" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="load[33].ax" valueReference="4233" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="load[34].ax" valueReference="4234" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="load[35].ax" valueReference="4235" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="load[36].ax" valueReference="4236" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="load[37].ax" valueReference="4237" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="load[38].ax" valueReference="4238" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="load[39].ax" valueReference="4239" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="load[40].ax" valueReference="4240" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="load[41].ax" valueReference="4241" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="load[42].ax" valueReference="4242" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="load[43].ax" valueReference="4243" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="load[44].ax" valueReference="4244" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="load[45].ax" valueReference="4245" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="load[46].ax" valueReference="4246" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="load[47].ax" valueReference="4247" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="load[48].ax" valueReference="4248" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="load[49].ax" valueReference="4249" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="load[50].ax" valueReference="4250" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="load[51].ax" valueReference="4251" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="load[52].ax" valueReference="4252" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="load[53].ax" valueReference="4253" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="load[54].ax" valueReference="4254" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="load[55].ax" valueReference="4255" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="load[56].ax" valueReference="4256" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="load[57].ax" valueReference="4257" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="load[58].ax" valueReference="4258" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="load[59].ax" valueReference="4259" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="load[60].ax" valueReference="4260" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="load[61].ax" valueReference="4261" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="load[62].ax" valueReference="4262" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="load[63].ax" valueReference="4263" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="load[64].ax" valueReference="4264" description="Roll acceleration of the deck at the fixed point x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="span[1].mid.dy" valueReference="3001" description="Lateral displacement of the deck centroid at midspan of span 1 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="span[2].mid.dy" valueReference="3002" description="Lateral displacement of the deck centroid at midspan of span 2 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="span[3].mid.dy" valueReference="3003" description="Lateral displacement of the deck centroid at midspan of span 3 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="span[4].mid.dy" valueReference="3004" description="Lateral displacement of the deck centroid at midspan of span 4 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="span[5].mid.dy" valueReference="3005" description="Lateral displacement of the deck centroid at midspan of span 5 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="span[6].mid.dy" valueReference="3006" description="Lateral displacement of the deck centroid at midspan of span 6 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="span[7].mid.dy" valueReference="3007" description="Lateral displacement of the deck centroid at midspan of span 7 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="span[8].mid.dy" valueReference="3008" description="Lateral displacement of the deck centroid at midspan of span 8 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="span[9].mid.dy" valueReference="3009" description="Lateral displacement of the deck centroid at midspan of span 9 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="span[10].mid.dy" valueReference="3010" description="Lateral displacement of the deck centroid at midspan of span 10 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="span[11].mid.dy" valueReference="3011" description="Lateral displacement of the deck centroid at midspan of span 11 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="span[12].mid.dy" valueReference="3012" description="Lateral displacement of the deck centroid at midspan of span 12 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="span[13].mid.dy" valueReference="3013" description="Lateral displacement of the deck centroid at midspan of span 13 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="span[14].mid.dy" valueReference="3014" description="Lateral displacement of the deck centroid at midspan of span 14 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="span[15].mid.dy" valueReference="3015" description="Lateral displacement of the deck centroid at midspan of span 15 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="span[16].mid.dy" valueReference="3016" description="Lateral displacement of the deck centroid at midspan of span 16 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="span[17].mid.dy" valueReference="3017" description="Lateral displacement of the deck centroid at midspan of span 17 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="span[18].mid.dy" valueReference="3018" description="Lateral displacement of the deck centroid at midspan of span 18 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="span[19].mid.dy" valueReference="3019" description="Lateral displacement of the deck centroid at midspan of span 19 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="span[20].mid.dy" valueReference="3020" description="Lateral displacement of the deck centroid at midspan of span 20 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="span[1].mid.dz" valueReference="3101" description="Vertical displacement of the deck centroid at midspan of span 1 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="span[2].mid.dz" valueReference="3102" description="Vertical displacement of the deck centroid at midspan of span 2 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="span[3].mid.dz" valueReference="3103" description="Vertical displacement of the deck centroid at midspan of span 3 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="span[4].mid.dz" valueReference="3104" description="Vertical displacement of the deck centroid at midspan of span 4 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="span[5].mid.dz" valueReference="3105" description="Vertical displacement of the deck centroid at midspan of span 5 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="span[6].mid.dz" valueReference="3106" description="Vertical displacement of the deck centroid at midspan of span 6 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="span[7].mid.dz" valueReference="3107" description="Vertical displacement of the deck centroid at midspan of span 7 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="span[8].mid.dz" valueReference="3108" description="Vertical displacement of the deck centroid at midspan of span 8 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="span[9].mid.dz" valueReference="3109" description="Vertical displacement of the deck centroid at midspan of span 9 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="span[10].mid.dz" valueReference="3110" description="Vertical displacement of the deck centroid at midspan of span 10 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="span[11].mid.dz" valueReference="3111" description="Vertical displacement of the deck centroid at midspan of span 11 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="span[12].mid.dz" valueReference="3112" description="Vertical displacement of the deck centroid at midspan of span 12 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="span[13].mid.dz" valueReference="3113" description="Vertical displacement of the deck centroid at midspan of span 13 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="span[14].mid.dz" valueReference="3114" description="Vertical displacement of the deck centroid at midspan of span 14 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="span[15].mid.dz" valueReference="3115" description="Vertical displacement of the deck centroid at midspan of span 15 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="span[16].mid.dz" valueReference="3116" description="Vertical displacement of the deck centroid at midspan of span 16 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="span[17].mid.dz" valueReference="3117" description="Vertical displacement of the deck centroid at midspan of span 17 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="span[18].mid.dz" valueReference="3118" description="Vertical displacement of the deck centroid at midspan of span 18 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="span[19].mid.dz" valueReference="3119" description="Vertical displacement of the deck centroid at midspan of span 19 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="span[20].mid.dz" valueReference="3120" description="Vertical displacement of the deck centroid at midspan of span 20 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="span[1].mid.ay" valueReference="3201" description="Lateral acceleration of the deck centroid at midspan of span 1 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="span[2].mid.ay" valueReference="3202" description="Lateral acceleration of the deck centroid at midspan of span 2 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="span[3].mid.ay" valueReference="3203" description="Lateral acceleration of the deck centroid at midspan of span 3 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="span[4].mid.ay" valueReference="3204" description="Lateral acceleration of the deck centroid at midspan of span 4 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="span[5].mid.ay" valueReference="3205" description="Lateral acceleration of the deck centroid at midspan of span 5 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="span[6].mid.ay" valueReference="3206" description="Lateral acceleration of the deck centroid at midspan of span 6 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="span[7].mid.ay" valueReference="3207" description="Lateral acceleration of the deck centroid at midspan of span 7 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="span[8].mid.ay" valueReference="3208" description="Lateral acceleration of the deck centroid at midspan of span 8 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="span[9].mid.ay" valueReference="3209" description="Lateral acceleration of the deck centroid at midspan of span 9 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="span[10].mid.ay" valueReference="3210" description="Lateral acceleration of the deck centroid at midspan of span 10 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="span[11].mid.ay" valueReference="3211" description="Lateral acceleration of the deck centroid at midspan of span 11 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="span[12].mid.ay" valueReference="3212" description="Lateral acceleration of the deck centroid at midspan of span 12 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="span[13].mid.ay" valueReference="3213" description="Lateral acceleration of the deck centroid at midspan of span 13 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="span[14].mid.ay" valueReference="3214" description="Lateral acceleration of the deck centroid at midspan of span 14 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="span[15].mid.ay" valueReference="3215" description="Lateral acceleration of the deck centroid at midspan of span 15 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="span[16].mid.ay" valueReference="3216" description="Lateral acceleration of the deck centroid at midspan of span 16 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="span[17].mid.ay" valueReference="3217" description="Lateral acceleration of the deck centroid at midspan of span 17 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="span[18].mid.ay" valueReference="3218" description="Lateral acceleration of the deck centroid at midspan of span 18 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="span[19].mid.ay" valueReference="3219" description="Lateral acceleration of the deck centroid at midspan of span 19 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="span[20].mid.ay" valueReference="3220" description="Lateral acceleration of the deck centroid at midspan of span 20 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="span[1].mid.az" valueReference="3301" description="Vertical acceleration of the deck centroid at midspan of span 1 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="span[2].mid.az" valueReference="3302" description="Vertical acceleration of the deck centroid at midspan of span 2 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="span[3].mid.az" valueReference="3303" description="Vertical acceleration of the deck centroid at midspan of span 3 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="span[4].mid.az" valueReference="3304" description="Vertical acceleration of the deck centroid at midspan of span 4 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="span[5].mid.az" valueReference="3305" description="Vertical acceleration of the deck centroid at midspan of span 5 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="span[6].mid.az" valueReference="3306" description="Vertical acceleration of the deck centroid at midspan of span 6 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="span[7].mid.az" valueReference="3307" description="Vertical acceleration of the deck centroid at midspan of span 7 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="span[8].mid.az" valueReference="3308" description="Vertical acceleration of the deck centroid at midspan of span 8 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="span[9].mid.az" valueReference="3309" description="Vertical acceleration of the deck centroid at midspan of span 9 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="span[10].mid.az" valueReference="3310" description="Vertical acceleration of the deck centroid at midspan of span 10 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="span[11].mid.az" valueReference="3311" description="Vertical acceleration of the deck centroid at midspan of span 11 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="span[12].mid.az" valueReference="3312" description="Vertical acceleration of the deck centroid at midspan of span 12 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="span[13].mid.az" valueReference="3313" description="Vertical acceleration of the deck centroid at midspan of span 13 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="span[14].mid.az" valueReference="3314" description="Vertical acceleration of the deck centroid at midspan of span 14 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="span[15].mid.az" valueReference="3315" description="Vertical acceleration of the deck centroid at midspan of span 15 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="span[16].mid.az" valueReference="3316" description="Vertical acceleration of the deck centroid at midspan of span 16 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="span[17].mid.az" valueReference="3317" description="Vertical acceleration of the deck centroid at midspan of span 17 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="span[18].mid.az" valueReference="3318" description="Vertical acceleration of the deck centroid at midspan of span 18 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="span[19].mid.az" valueReference="3319" description="Vertical acceleration of the deck centroid at midspan of span 19 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="span[20].mid.az" valueReference="3320" description="Vertical acceleration of the deck centroid at midspan of span 20 (0 beyond n_spans; span 6 is the seed&apos;s node B138)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="n_dof" valueReference="3900" description="Degrees of freedom of the FE model" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="steps" valueReference="3901" description="Internal Newmark steps taken so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
