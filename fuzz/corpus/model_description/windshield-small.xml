<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="windshield" guid="{a78606fb-3b36-559a-8d10-7f29390bbd78}" description="U-section rubber outer windshield of a high-speed train: modal superposition of measured modes under mapped aerodynamic pressure (seed 000)" version="0.1.0" generationTool="railcosim fmi2-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="windshield" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1" />
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2" />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2" />
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="kg/m2">
      <BaseUnit kg="1" m="-2" />
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and informative traces of the model" />
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning" />
    <Category name="logStatusError" description="Calls that returned fmi2Error" />
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal" />
    <Category name="logCalls" description="Calls of FMI functions" />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="6.0" tolerance="1e-6" stepSize="0.001" />
  <ModelVariables>
    
    <ScalarVariable name="modal_data" valueReference="1" description="Folder holding modes.csv and shapes.csv (measured modal data of one lateral part); empty = the bundled default in resources/modal" causality="parameter" variability="fixed" initial="exact">
      <String start="" />
    </ScalarVariable>
    
    <ScalarVariable name="n_modes" valueReference="2" description="Number of modes superposed (1 … modes in the file, at most 12)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="6" min="1" max="12" />
    </ScalarVariable>
    
    <ScalarVariable name="load_source" valueReference="3" description="Aerodynamic load sources, '+'-separated: synthetic (ASSUMED generator scaled by 0.5*rho_air*speed^2), file (pressure_file), inputs (only the left.p/right.p inputs); the p inputs always add" causality="parameter" variability="fixed" initial="exact">
      <String start="synthetic" />
    </ScalarVariable>
    
    <ScalarVariable name="speed" valueReference="200" description="Train speed V; the synthetic load scales with 0.5*rho_air*V^2 (default 400 km/h, the seed case)" causality="input" variability="continuous">
      <Real start="111.11111111111111" unit="m/s" />
    </ScalarVariable>
    
    <ScalarVariable name="base.dy" valueReference="201" description="Lateral displacement of car j+1's front end relative to car j's rear end" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="base.dz" valueReference="202" description="Vertical displacement of car j+1's front end relative to car j's rear end" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="left.w[1]" valueReference="1001" description="Normal displacement of test point 1 of the left part, positive outward" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="left.w[2]" valueReference="1002" description="Normal displacement of test point 2 of the left part, positive outward" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="left.w[3]" valueReference="1003" description="Normal displacement of test point 3 of the left part, positive outward" causality="output" variability="continuous" initial="calculated">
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