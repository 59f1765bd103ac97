<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="bridge" guid="{3484a6ed-1c24-54be-9ac5-01b996dec07b}" description="Multi-span simply supported box-girder bridge on piers: 3-D Euler-Bernoulli beam FE, Rayleigh damping, Newmark-beta or mode superposition, moving wheelset loads and deck wind (seed 001)" version="0.1.0" generationTool="railcosim fmi2-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="bridge" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="1" />
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2" />
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1" />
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
    <Unit name="1/rad">
      <BaseUnit rad="-1" />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2" />
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1" />
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3" />
    </Unit>
    <Unit name="kg.m2/m">
      <BaseUnit kg="1" m="1" />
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
    
    <ScalarVariable name="n_spans" valueReference="1" description="Number of simply supported spans (at most 20)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10" min="1" max="20" />
    </ScalarVariable>
    
    <ScalarVariable name="elements_per_span" valueReference="2" description="Euler-Bernoulli beam elements between the bearings of a span (plus one per overhang)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="8" min="2" />
    </ScalarVariable>
    
    <ScalarVariable name="pier_elements" valueReference="3" description="Beam elements per pier" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4" min="1" />
    </ScalarVariable>
    
    <ScalarVariable name="load[1].x" valueReference="1001" description="Position of wheelset k along the track (x = 0 at the first abutment's bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="load[2].x" valueReference="1002" description="Position of wheelset k along the track (x = 0 at the first abutment's bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="load[3].x" valueReference="1003" description="Position of wheelset k along the track (x = 0 at the first abutment's bearing line)" causality="input" variability="continuous">
      <Real start="0.0" unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="load[1].dy" valueReference="2001" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="load[2].dy" valueReference="2002" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" />
    </ScalarVariable>
    
    <ScalarVariable name="load[3].dy" valueReference="2003" description="Lateral displacement of the track centre line at load[k].x (0 off the bridge)" causality="output" variability="continuous" initial="calculated">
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