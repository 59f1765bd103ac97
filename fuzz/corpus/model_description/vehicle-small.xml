<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="vehicle" guid="{2dfb9a60-f641-595d-ba1a-6b4adacb7c90}" description="CRH2-type train of up to 16 cars (27 DOF each: body, 2 bogies, 4 wheelsets) with linear suspensions, displacement-compatible wheel-rail interaction, German track irregularity, crosswind with buffeting and the safety indices of seed 001" version="0.1.0" generationTool="railcosim fmi2-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="vehicle" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1" />
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1" />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and informative traces of the model" />
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning" />
    <Category name="logStatusError" description="Calls that returned fmi2Error" />
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal" />
    <Category name="logCalls" description="Calls of FMI functions" />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="13.0" tolerance="1e-6" stepSize="0.001" />
  <ModelVariables>
    
    <ScalarVariable name="n_cars" valueReference="1" description="Number of cars (1 … 16)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="16" min="1" max="16" />
    </ScalarVariable>
    
    <ScalarVariable name="irregularity_seed" valueReference="2" description="Seed of the random track irregularity" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" />
    </ScalarVariable>
    
    <ScalarVariable name="wind_seed" valueReference="3" description="Seed of the fluctuating wind field (the bridge's wind_seed: same seed, same wind)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" />
    </ScalarVariable>
    
    <ScalarVariable name="wheelset[1].track.dy" valueReference="1001" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="wheelset[2].track.dy" valueReference="1002" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="wheelset[3].track.dy" valueReference="1003" description="Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="wheelset[1].x" valueReference="2001" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="wheelset[2].x" valueReference="2002" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="wheelset[3].x" valueReference="2003" description="Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    
    </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" />
      <Unknown index="8" />
      <Unknown index="9" />
      </Outputs>
    <InitialUnknowns>
      <Unknown index="7" />
      <Unknown index="8" />
      <Unknown index="9" />
      </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>