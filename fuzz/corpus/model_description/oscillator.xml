<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="oscillator" guid="{fb7111dc-942a-57eb-9cc3-508cae336e74}" description="Mass-spring-damper with force/displacement coupling ports (test fixture)" version="1" generationTool="railcosim fmi2-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="oscillator" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and informative traces of the model"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logCalls" description="Calls of FMI functions"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="m" valueReference="0" description="Mass" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" unit="kg" min="1e-12"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="c" valueReference="1" description="Damping to ground" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="k" valueReference="2" description="Stiffness to ground" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" unit="N/m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="kc" valueReference="3" description="Stiffness of the coupling spring to the point x_in" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="N/m"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="dc" valueReference="4" description="Damping of the coupling damper to the point x_in" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x0" valueReference="5" description="Initial displacement" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="v0" valueReference="6" description="Initial velocity" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="linear_inputs" valueReference="7" description="Interpolate the inputs linearly from the previous step&apos;s values (else hold them)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="fail_at" valueReference="8" description="do_step fails from this time on (negative: never)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.0" unit="s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="F_in" valueReference="10" description="External force on the mass, along x" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="x_in" valueReference="11" description="Displacement of the coupling point" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="v_in" valueReference="12" description="Velocity of the coupling point" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="x" valueReference="20" description="Displacement of the mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="v" valueReference="21" description="Velocity of the mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="a" valueReference="22" description="Acceleration of the mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="F_out" valueReference="23" description="Force of the coupling element on the body at x_in, along x: kc(x-x_in)+dc(v-v_in)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
