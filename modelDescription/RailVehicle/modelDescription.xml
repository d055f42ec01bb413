<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the model's variable declarations; do not edit. Regenerate it
     with fmu-build and its option write-model-description (see README.md). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="RailVehicle"
  guid="{ca4c3114-7d9a-ad8d-4e5a-97bccd936ec8}"
  description="Rail vehicle with two redundancies: a rigid frame on four unilateral wheel contacts and two drive groups with a redundant frictional constraint each; Omarov et al., MJSS 5(23), 2014"
  version="0.1.0"
  generationTool="RailDrive (fmu-interface)"
  variableNamingConvention="structured"
  numberOfEventIndicators="26">
  <ModelExchange
    modelIdentifier="RailVehicle"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="RailVehicle"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/mm" factor="0.000001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mechanism">
      <Enumeration>
        <Item name="rigid_axle" value="1" description="both branches driven from one rotor angle: statically indeterminate (paper eq. 2)"/>
        <Item name="differential" value="2" description="ideal massless differential: M12 = M13 at every instant (paper eq. 7)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="every contact-mode and rolling-direction change: time, wheel, old and new mode, force and limit"/>
    <Category name="logStatusWarning" description="warnings (fmi2Warning)"/>
    <Category name="logStatusDiscard" description="steps the FMU could not complete (fmi2Discard)"/>
    <Category name="logStatusError" description="errors (fmi2Error): the function, the variable and the offending value"/>
    <Category name="logAll" description="all of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="mechanism" valueReference="0" description="both drive groups: 1 rigid_axle (statically indeterminate, paper eq. 2), 2 differential (paper eq. 7)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Mechanism" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="J1" valueReference="1" description="rotor moment of inertia of each drive group, reduced to the wheel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="850"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="J2" valueReference="2" description="moment of inertia of each group's left branch (wheel 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="400"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="J3" valueReference="3" description="moment of inertia of each group's right branch (wheel 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="400"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="c12" valueReference="4" description="torsional stiffness of each group's left branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="4000000"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="c13" valueReference="5" description="torsional stiffness of each group's right branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="4000000"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="b12" valueReference="6" description="damping of each group's left branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="10000"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="b13" valueReference="7" description="damping of each group's right branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="10000"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="motor.a" valueReference="8" description="motor characteristic M = a - b*w1 of each group: stall torque a" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="7200"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="motor.b" valueReference="9" description="motor characteristic M = a - b*w1 of each group: slope b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="25400"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="r_A2" valueReference="10" description="radius of wheel A2 (front left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4989"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="r_A3" valueReference="11" description="radius of wheel A3 (front right)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5011"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="r_B2" valueReference="12" description="radius of wheel B2 (rear left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4989"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="r_B3" valueReference="13" description="radius of wheel B3 (rear right)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5011"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="k" valueReference="14" description="coefficient of rolling friction (a length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0012"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="fk_ratio" valueReference="15" description="kinetic / static friction coefficient, in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.6"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="M" valueReference="16" description="mass of the frame with everything it carries (assumption: four loads of 412 kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="168000"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="Iy" valueReference="17" description="pitch moment of inertia about the centre of mass (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="560000"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="Ix" valueReference="18" description="roll moment of inertia about the centre of mass (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="182000"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="a" valueReference="19" description="half wheel base: wheel pairs at x = +a (A) and -a (B) (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="b" valueReference="20" description="half track gauge: left wheels at y = +b, right at -b (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.75"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cx" valueReference="21" description="centre of mass ahead of the wheel rectangle's centre; |cx| &lt; a" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cy" valueReference="22" description="centre of mass left of the wheel rectangle's centre; |cy| &lt; b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="h" valueReference="23" description="height of the centre of mass above rail level (weight transfer)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="kv" valueReference="24" description="vertical stiffness of each wheel's track and suspension (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="100000000"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="dv" valueReference="25" description="vertical damping of each wheel's track and suspension (assumption)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="500000"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="e_A2" valueReference="26" description="mounting error of wheel A2: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="e_A3" valueReference="27" description="mounting error of wheel A3: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="e_B2" valueReference="28" description="mounting error of wheel B2: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="e_B3" valueReference="29" description="mounting error of wheel B3: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="track" valueReference="30" description="track file: CSV with the header s,z2,z3 (track position, left and right rail height, m; s increasing; linear between rows, constant beyond), an absolute path or one relative to the working directory; empty: a perfect track. Read at initialization" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="A.tau_ext" valueReference="31" description="external motor torque of drive group A, added to its characteristic" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="B.tau_ext" valueReference="32" description="external motor torque of drive group B, added to its characteristic" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="A2.f0" valueReference="33" description="static friction (adhesion) coefficient of the rail under wheel A2" causality="input" variability="continuous">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="A3.f0" valueReference="34" description="static friction (adhesion) coefficient of the rail under wheel A3" causality="input" variability="continuous">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="B2.f0" valueReference="35" description="static friction (adhesion) coefficient of the rail under wheel B2" causality="input" variability="continuous">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="B3.f0" valueReference="36" description="static friction (adhesion) coefficient of the rail under wheel B3" causality="input" variability="continuous">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="A2.zr" valueReference="37" description="rail height offset under wheel A2, added to the track profile" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="A3.zr" valueReference="38" description="rail height offset under wheel A3, added to the track profile" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="B2.zr" valueReference="39" description="rail height offset under wheel B2, added to the track profile" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="B3.zr" valueReference="40" description="rail height offset under wheel B3, added to the track profile" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="A2.zr_rate" valueReference="41" description="rate of A2.zr for model exchange, which has no input derivatives: the rail under wheel A2 moves at A2.zr_rate plus the input derivative of A2.zr (co-simulation's); give one of the two" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="A3.zr_rate" valueReference="42" description="rate of A3.zr for model exchange, which has no input derivatives: the rail under wheel A3 moves at A3.zr_rate plus the input derivative of A3.zr (co-simulation's); give one of the two" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="B2.zr_rate" valueReference="43" description="rate of B2.zr for model exchange, which has no input derivatives: the rail under wheel B2 moves at B2.zr_rate plus the input derivative of B2.zr (co-simulation's); give one of the two" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="B3.zr_rate" valueReference="44" description="rate of B3.zr for model exchange, which has no input derivatives: the rail under wheel B3 moves at B3.zr_rate plus the input derivative of B3.zr (co-simulation's); give one of the two" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="A.M12" valueReference="45" description="moment in group A's left branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="A.M13" valueReference="46" description="moment in group A's right branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="A.w1" valueReference="47" description="rotor speed of group A, reduced to the wheel axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="A.M_motor" valueReference="48" description="motor torque of group A: a - b*w1 + tau_ext" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="A.M12_peak" valueReference="49" description="running maximum of abs(A.M12) over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="A.M13_peak" valueReference="50" description="running maximum of abs(A.M13) over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="B.M12" valueReference="51" description="moment in group B's left branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="B.M13" valueReference="52" description="moment in group B's right branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="B.w1" valueReference="53" description="rotor speed of group B, reduced to the wheel axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="B.M_motor" valueReference="54" description="motor torque of group B: a - b*w1 + tau_ext" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="B.M12_peak" valueReference="55" description="running maximum of abs(B.M12) over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="B.M13_peak" valueReference="56" description="running maximum of abs(B.M13) over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="A2.P" valueReference="57" description="vertical load on wheel A2; 0 while lifted" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="A2.F" valueReference="58" description="tangential rail force on the vehicle at wheel A2, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="A2.v0" valueReference="59" description="slip velocity of wheel A2: v - r_A2*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="A2.w" valueReference="60" description="speed of wheel A2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="A2.P_peak" valueReference="61" description="running maximum of A2.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="A2.P_min" valueReference="62" description="running minimum of A2.P over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="A2.W_slip" valueReference="63" description="friction work dissipated at wheel A2 (a wear indicator)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="A3.P" valueReference="64" description="vertical load on wheel A3; 0 while lifted" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="A3.F" valueReference="65" description="tangential rail force on the vehicle at wheel A3, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="A3.v0" valueReference="66" description="slip velocity of wheel A3: v - r_A3*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="A3.w" valueReference="67" description="speed of wheel A3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="A3.P_peak" valueReference="68" description="running maximum of A3.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="A3.P_min" valueReference="69" description="running minimum of A3.P over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="A3.W_slip" valueReference="70" description="friction work dissipated at wheel A3 (a wear indicator)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="B2.P" valueReference="71" description="vertical load on wheel B2; 0 while lifted" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="B2.F" valueReference="72" description="tangential rail force on the vehicle at wheel B2, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="B2.v0" valueReference="73" description="slip velocity of wheel B2: v - r_B2*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="B2.w" valueReference="74" description="speed of wheel B2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="B2.P_peak" valueReference="75" description="running maximum of B2.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="B2.P_min" valueReference="76" description="running minimum of B2.P over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="B2.W_slip" valueReference="77" description="friction work dissipated at wheel B2 (a wear indicator)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="B3.P" valueReference="78" description="vertical load on wheel B3; 0 while lifted" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="B3.F" valueReference="79" description="tangential rail force on the vehicle at wheel B3, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="B3.v0" valueReference="80" description="slip velocity of wheel B3: v - r_B3*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="B3.w" valueReference="81" description="speed of wheel B3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="B3.P_peak" valueReference="82" description="running maximum of B3.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="B3.P_min" valueReference="83" description="running minimum of B3.P over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="B3.W_slip" valueReference="84" description="friction work dissipated at wheel B3 (a wear indicator)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="A2.mode" valueReference="85" description="contact mode of wheel A2: 0 stick, +1 skid, -1 spin; lifted: the sign of A2.v0" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="A3.mode" valueReference="86" description="contact mode of wheel A3: 0 stick, +1 skid, -1 spin; lifted: the sign of A3.v0" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="B2.mode" valueReference="87" description="contact mode of wheel B2: 0 stick, +1 skid, -1 spin; lifted: the sign of B2.v0" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="B3.mode" valueReference="88" description="contact mode of wheel B3: 0 stick, +1 skid, -1 spin; lifted: the sign of B3.v0" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="A2.contact" valueReference="89" description="wheel A2 is in contact with its rail" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="A3.contact" valueReference="90" description="wheel A3 is in contact with its rail" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="B2.contact" valueReference="91" description="wheel B2 is in contact with its rail" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="B3.contact" valueReference="92" description="wheel B3 is in contact with its rail" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="A2.slips" valueReference="93" description="number of stick -&gt; slip transitions of wheel A2 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="A3.slips" valueReference="94" description="number of stick -&gt; slip transitions of wheel A3 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="B2.slips" valueReference="95" description="number of stick -&gt; slip transitions of wheel B2 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="B3.slips" valueReference="96" description="number of stick -&gt; slip transitions of wheel B3 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="A2.lift_offs" valueReference="97" description="number of lift-offs of wheel A2" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="A3.lift_offs" valueReference="98" description="number of lift-offs of wheel A3" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="B2.lift_offs" valueReference="99" description="number of lift-offs of wheel B2" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="B3.lift_offs" valueReference="100" description="number of lift-offs of wheel B3" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="v" valueReference="101" description="vehicle velocity, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="x" valueReference="102" description="vehicle position along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="z" valueReference="103" description="heave of the wheel rectangle's centre, from the unloaded perfect track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="sx" valueReference="104" description="pitch slope of the frame, front up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="sy" valueReference="105" description="roll slope of the frame, left up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="at_rest" valueReference="106" description="the vehicle is held at rest by rolling resistance" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="E_motor" valueReference="107" description="work done by both motors" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="E_kinetic" valueReference="108" description="kinetic energy: rotating parts, translation, frame heave, pitch and roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="E_elastic" valueReference="109" description="elastic energy: the shafts and the track springs in contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="E_potential" valueReference="110" description="change of the frame's gravity potential since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="E_damping" valueReference="111" description="energy dissipated by the shaft and track damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="E_rolling" valueReference="112" description="energy dissipated by rolling resistance" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="E_released" valueReference="113" description="track spring energy released at lift-offs, less that taken up at touch-downs" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="W_rail" valueReference="114" description="work of the moving rails (rail-height inputs and the profile under a moving wheel)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="W_transfer" valueReference="115" description="work of the weight-transfer term h*F_total on the frame's pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="A.phi1" valueReference="116" description="rotor angle of group A, reduced to the wheel axis (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="A.q2" valueReference="117" description="twist of group A's left branch (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="A.q3" valueReference="118" description="twist of group A's right branch (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="A.delta" valueReference="119" description="differential of group A: half the angle between its output shafts, 0 for the rigid axle (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="B.phi1" valueReference="120" description="rotor angle of group B, reduced to the wheel axis (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="B.q2" valueReference="121" description="twist of group B's left branch (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="B.q3" valueReference="122" description="twist of group B's right branch (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="B.delta" valueReference="123" description="differential of group B: half the angle between its output shafts, 0 for the rigid axle (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="z_rate" valueReference="124" description="heave rate of the frame (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="sx_rate" valueReference="125" description="pitch rate of the frame (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="sy_rate" valueReference="126" description="roll rate of the frame (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" nominal="0.01"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="E_damping_shafts" valueReference="127" description="energy dissipated by the shaft damping (a continuous state; E_damping less the track's)" causality="local" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="E_damping_track" valueReference="128" description="energy dissipated by the track damping (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="der(A.phi1)" valueReference="129" description="rotor speed of group A" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="117"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="der(A.w1)" valueReference="130" description="rotor acceleration of group A" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="48"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="der(A.q2)" valueReference="131" description="twist rate of group A's left branch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="118"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="der(A2.w)" valueReference="132" description="acceleration of wheel A2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="61"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="der(A.q3)" valueReference="133" description="twist rate of group A's right branch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="119"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="der(A3.w)" valueReference="134" description="acceleration of wheel A3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="68"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="der(A.delta)" valueReference="135" description="rate of group A's differential half angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="120"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="der(B.phi1)" valueReference="136" description="rotor speed of group B" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="121"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="der(B.w1)" valueReference="137" description="rotor acceleration of group B" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="54"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="der(B.q2)" valueReference="138" description="twist rate of group B's left branch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="122"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="der(B2.w)" valueReference="139" description="acceleration of wheel B2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="75"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="der(B.q3)" valueReference="140" description="twist rate of group B's right branch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="123"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="der(B3.w)" valueReference="141" description="acceleration of wheel B3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="82"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="der(B.delta)" valueReference="142" description="rate of group B's differential half angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="124"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="der(x)" valueReference="143" description="vehicle velocity, as the derivative of x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="103"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="der(v)" valueReference="144" description="vehicle acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="102"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="der(z)" valueReference="145" description="heave rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="104"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="der(sx)" valueReference="146" description="pitch rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="105"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="der(sy)" valueReference="147" description="roll rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="106"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="der(z_rate)" valueReference="148" description="heave acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="125"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="der(sx_rate)" valueReference="149" description="pitch acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="126"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="der(sy_rate)" valueReference="150" description="roll acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s2" derivative="127"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="der(E_motor)" valueReference="151" description="power of both motors" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="108"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="der(E_damping_shafts)" valueReference="152" description="power dissipated by the shaft damping" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="128"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="der(E_rolling)" valueReference="153" description="power dissipated by rolling resistance" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="113"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="der(A2.W_slip)" valueReference="154" description="friction power at wheel A2" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="64"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="der(A3.W_slip)" valueReference="155" description="friction power at wheel A3" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="71"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="der(B2.W_slip)" valueReference="156" description="friction power at wheel B2" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="78"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="der(B3.W_slip)" valueReference="157" description="friction power at wheel B3" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="85"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="der(E_damping_track)" valueReference="158" description="power dissipated by the track damping" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="129"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="der(W_rail)" valueReference="159" description="power of the moving rails" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="115"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="der(W_transfer)" valueReference="160" description="power of the weight-transfer term" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="116"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="46" dependencies="48 61 68 118 119"/>
      <Unknown index="47" dependencies="48 61 68 118 119"/>
      <Unknown index="48" dependencies="48"/>
      <Unknown index="49" dependencies="32 48"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52" dependencies="54 75 82 122 123"/>
      <Unknown index="53" dependencies="54 75 82 122 123"/>
      <Unknown index="54" dependencies="54"/>
      <Unknown index="55" dependencies="33 54"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58" dependencies="38 42 102 103 104 105 106 125 126 127"/>
      <Unknown index="59" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="60" dependencies="61 102"/>
      <Unknown index="61" dependencies="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64" dependencies="64"/>
      <Unknown index="65" dependencies="39 43 102 103 104 105 106 125 126 127"/>
      <Unknown index="66" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="67" dependencies="68 102"/>
      <Unknown index="68" dependencies="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71" dependencies="71"/>
      <Unknown index="72" dependencies="40 44 102 103 104 105 106 125 126 127"/>
      <Unknown index="73" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="74" dependencies="75 102"/>
      <Unknown index="75" dependencies="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78" dependencies="78"/>
      <Unknown index="79" dependencies="41 45 102 103 104 105 106 125 126 127"/>
      <Unknown index="80" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="81" dependencies="82 102"/>
      <Unknown index="82" dependencies="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85" dependencies="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102" dependencies="102"/>
      <Unknown index="103" dependencies="103"/>
      <Unknown index="104" dependencies="104"/>
      <Unknown index="105" dependencies="105"/>
      <Unknown index="106" dependencies="106"/>
      <Unknown index="107"/>
      <Unknown index="108" dependencies="108"/>
      <Unknown index="109" dependencies="48 54 61 68 75 82 102 125 126 127"/>
      <Unknown index="110" dependencies="38 39 40 41 103 104 105 106 118 119 122 123"/>
      <Unknown index="111" dependencies="104 105 106"/>
      <Unknown index="112" dependencies="128 129"/>
      <Unknown index="113" dependencies="113"/>
      <Unknown index="114"/>
      <Unknown index="115" dependencies="115"/>
      <Unknown index="116" dependencies="116"/>
    </Outputs>
    <Derivatives>
      <Unknown index="130" dependencies="48"/>
      <Unknown index="131" dependencies="32 48 61 68 118 119"/>
      <Unknown index="132" dependencies="48 61 68 118 119"/>
      <Unknown index="133" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="134" dependencies="48 61 68 118 119"/>
      <Unknown index="135" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="136" dependencies="48 61 68 118 119"/>
      <Unknown index="137" dependencies="54"/>
      <Unknown index="138" dependencies="33 54 75 82 122 123"/>
      <Unknown index="139" dependencies="54 75 82 122 123"/>
      <Unknown index="140" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="141" dependencies="54 75 82 122 123"/>
      <Unknown index="142" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="143" dependencies="54 75 82 122 123"/>
      <Unknown index="144" dependencies="102"/>
      <Unknown index="145" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="146" dependencies="125"/>
      <Unknown index="147" dependencies="126"/>
      <Unknown index="148" dependencies="127"/>
      <Unknown index="149" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="150" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
      <Unknown index="151" dependencies="38 39 40 41 42 43 44 45 102 103 104 105 106 125 126 127"/>
      <Unknown index="152" dependencies="32 33 48 54"/>
      <Unknown index="153" dependencies="48 54 61 68 75 82 118 119 122 123"/>
      <Unknown index="154" dependencies="38 39 40 41 42 43 44 45 61 68 75 82 102 103 104 105 106 125 126 127"/>
      <Unknown index="155" dependencies="34 38 42 61 102 103 104 105 106 125 126 127"/>
      <Unknown index="156" dependencies="35 39 43 68 102 103 104 105 106 125 126 127"/>
      <Unknown index="157" dependencies="36 40 44 75 102 103 104 105 106 125 126 127"/>
      <Unknown index="158" dependencies="37 41 45 82 102 103 104 105 106 125 126 127"/>
      <Unknown index="159" dependencies="38 39 40 41 42 43 44 45 102 103 104 105 106 125 126 127"/>
      <Unknown index="160" dependencies="38 39 40 41 42 43 44 45 102 103 104 105 106 125 126 127"/>
      <Unknown index="161" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 48 54 61 68 75 82 102 103 104 105 106 118 119 122 123 125 126 127"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies="9 32"/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies="9 33"/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="63" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="70" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="77" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="84" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="90" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="91" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="92" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="93" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="98" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="99" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="100" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="101" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="105" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="106" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41"/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies="17 18 19 20 21 22 23 25 26 27 28 29 30 38 39 40 41"/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
