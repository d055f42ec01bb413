<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the model's variable declarations; do not edit. Regenerate it
     with fmu-build and its option write-model-description (see README.md). -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="RailVehicle"
  instantiationToken="{dddf6f88-d182-8ff8-dc83-d9c13bb44e49}"
  description="Rail vehicle with two redundancies: a rigid frame on four unilateral wheel contacts and two drive groups with a redundant frictional constraint each; Omarov et al., MJSS 5(23), 2014"
  version="0.1.0"
  generationTool="RailDrive (fmu-interface)"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="RailVehicle"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="false"
    needsCompletedIntegratorStep="true"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="RailVehicle"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="1"
    providesIntermediateUpdate="true"
    mightReturnEarlyFromDoStep="true"
    canReturnEarlyAfterIntermediateUpdate="true"
    hasEventMode="true"
    providesEvaluateDiscreteStates="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Mechanism">
      <Item name="rigid_axle" value="1" description="both branches driven from one rotor angle: statically indeterminate (paper eq. 2)"/>
      <Item name="differential" value="2" description="ideal massless differential: M12 = M13 at every instant (paper eq. 7)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="every contact-mode and rolling-direction change: time, wheel, old and new mode, force and limit"/>
    <Category name="logStatusWarning" description="warnings (fmi3Warning)"/>
    <Category name="logStatusDiscard" description="steps the FMU could not complete (fmi3Discard)"/>
    <Category name="logStatusError" description="errors (fmi3Error): the function, the variable and the offending value"/>
    <Category name="logAll" description="all of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="161" causality="independent" variability="continuous" unit="s" description="simulation time"/>
    <Enumeration name="mechanism" valueReference="0" description="both drive groups: 1 rigid_axle (statically indeterminate, paper eq. 2), 2 differential (paper eq. 7)" causality="parameter" variability="fixed" initial="exact" declaredType="Mechanism" start="1"/>
    <Float64 name="J1" valueReference="1" description="rotor moment of inertia of each drive group, reduced to the wheel axis" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="850"/>
    <Float64 name="J2" valueReference="2" description="moment of inertia of each group's left branch (wheel 2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="400"/>
    <Float64 name="J3" valueReference="3" description="moment of inertia of each group's right branch (wheel 3)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="400"/>
    <Float64 name="c12" valueReference="4" description="torsional stiffness of each group's left branch" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="4000000"/>
    <Float64 name="c13" valueReference="5" description="torsional stiffness of each group's right branch" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="4000000"/>
    <Float64 name="b12" valueReference="6" description="damping of each group's left branch" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="10000"/>
    <Float64 name="b13" valueReference="7" description="damping of each group's right branch" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="10000"/>
    <Float64 name="motor.a" valueReference="8" description="motor characteristic M = a - b*w1 of each group: stall torque a" causality="parameter" variability="fixed" initial="exact" unit="N.m" start="7200"/>
    <Float64 name="motor.b" valueReference="9" description="motor characteristic M = a - b*w1 of each group: slope b" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="25400"/>
    <Float64 name="r_A2" valueReference="10" description="radius of wheel A2 (front left)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.4989"/>
    <Float64 name="r_A3" valueReference="11" description="radius of wheel A3 (front right)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.5011"/>
    <Float64 name="r_B2" valueReference="12" description="radius of wheel B2 (rear left)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.4989"/>
    <Float64 name="r_B3" valueReference="13" description="radius of wheel B3 (rear right)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.5011"/>
    <Float64 name="k" valueReference="14" description="coefficient of rolling friction (a length)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0012"/>
    <Float64 name="fk_ratio" valueReference="15" description="kinetic / static friction coefficient, in (0, 1]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.6"/>
    <Float64 name="M" valueReference="16" description="mass of the frame with everything it carries (assumption: four loads of 412 kN)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="168000"/>
    <Float64 name="Iy" valueReference="17" description="pitch moment of inertia about the centre of mass (assumption)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="560000"/>
    <Float64 name="Ix" valueReference="18" description="roll moment of inertia about the centre of mass (assumption)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="182000"/>
    <Float64 name="a" valueReference="19" description="half wheel base: wheel pairs at x = +a (A) and -a (B) (assumption)" causality="parameter" variability="fixed" initial="exact" unit="m" start="2"/>
    <Float64 name="b" valueReference="20" description="half track gauge: left wheels at y = +b, right at -b (assumption)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.75"/>
    <Float64 name="cx" valueReference="21" description="centre of mass ahead of the wheel rectangle's centre; |cx| &lt; a" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="cy" valueReference="22" description="centre of mass left of the wheel rectangle's centre; |cy| &lt; b" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="h" valueReference="23" description="height of the centre of mass above rail level (weight transfer)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5"/>
    <Float64 name="kv" valueReference="24" description="vertical stiffness of each wheel's track and suspension (assumption)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="100000000"/>
    <Float64 name="dv" valueReference="25" description="vertical damping of each wheel's track and suspension (assumption)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="500000"/>
    <Float64 name="e_A2" valueReference="26" description="mounting error of wheel A2: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="e_A3" valueReference="27" description="mounting error of wheel A3: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="e_B2" valueReference="28" description="mounting error of wheel B2: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="e_B3" valueReference="29" description="mounting error of wheel B3: positive, the wheel sits lower" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <String name="track" valueReference="30" description="track file: CSV with the header s,z2,z3 (track position, left and right rail height, m; s increasing; linear between rows, constant beyond), an absolute path or one relative to the working directory; empty: a perfect track. Read at initialization" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="A.tau_ext" valueReference="31" description="external motor torque of drive group A, added to its characteristic" causality="input" variability="continuous" unit="N.m" displayUnit="kN.m" start="0"/>
    <Float64 name="B.tau_ext" valueReference="32" description="external motor torque of drive group B, added to its characteristic" causality="input" variability="continuous" unit="N.m" displayUnit="kN.m" start="0"/>
    <Float64 name="A2.f0" valueReference="33" description="static friction (adhesion) coefficient of the rail under wheel A2" causality="input" variability="continuous" unit="1" start="0.25"/>
    <Float64 name="A3.f0" valueReference="34" description="static friction (adhesion) coefficient of the rail under wheel A3" causality="input" variability="continuous" unit="1" start="0.25"/>
    <Float64 name="B2.f0" valueReference="35" description="static friction (adhesion) coefficient of the rail under wheel B2" causality="input" variability="continuous" unit="1" start="0.25"/>
    <Float64 name="B3.f0" valueReference="36" description="static friction (adhesion) coefficient of the rail under wheel B3" causality="input" variability="continuous" unit="1" start="0.25"/>
    <Float64 name="A2.zr" valueReference="37" description="rail height offset under wheel A2, added to the track profile" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="A3.zr" valueReference="38" description="rail height offset under wheel A3, added to the track profile" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="B2.zr" valueReference="39" description="rail height offset under wheel B2, added to the track profile" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="B3.zr" valueReference="40" description="rail height offset under wheel B3, added to the track profile" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="A2.zr_rate" valueReference="41" description="rate of A2.zr for model exchange, which has no input derivatives: the rail under wheel A2 moves at A2.zr_rate plus the input derivative of A2.zr (co-simulation's); give one of the two" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="A3.zr_rate" valueReference="42" description="rate of A3.zr for model exchange, which has no input derivatives: the rail under wheel A3 moves at A3.zr_rate plus the input derivative of A3.zr (co-simulation's); give one of the two" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="B2.zr_rate" valueReference="43" description="rate of B2.zr for model exchange, which has no input derivatives: the rail under wheel B2 moves at B2.zr_rate plus the input derivative of B2.zr (co-simulation's); give one of the two" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="B3.zr_rate" valueReference="44" description="rate of B3.zr for model exchange, which has no input derivatives: the rail under wheel B3 moves at B3.zr_rate plus the input derivative of B3.zr (co-simulation's); give one of the two" causality="input" variability="continuous" unit="m/s" start="0"/>
    <Float64 name="A.M12" valueReference="45" description="moment in group A's left branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="A.M13" valueReference="46" description="moment in group A's right branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="A.w1" valueReference="47" description="rotor speed of group A, reduced to the wheel axis" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1"/>
    <Float64 name="A.M_motor" valueReference="48" description="motor torque of group A: a - b*w1 + tau_ext" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="A.M12_peak" valueReference="49" description="running maximum of abs(A.M12) over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="A.M13_peak" valueReference="50" description="running maximum of abs(A.M13) over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="B.M12" valueReference="51" description="moment in group B's left branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="B.M13" valueReference="52" description="moment in group B's right branch, elastic plus dissipative" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="B.w1" valueReference="53" description="rotor speed of group B, reduced to the wheel axis" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1"/>
    <Float64 name="B.M_motor" valueReference="54" description="motor torque of group B: a - b*w1 + tau_ext" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="B.M12_peak" valueReference="55" description="running maximum of abs(B.M12) over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="B.M13_peak" valueReference="56" description="running maximum of abs(B.M13) over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="A2.P" valueReference="57" description="vertical load on wheel A2; 0 while lifted" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A2.F" valueReference="58" description="tangential rail force on the vehicle at wheel A2, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A2.v0" valueReference="59" description="slip velocity of wheel A2: v - r_A2*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s"/>
    <Float64 name="A2.w" valueReference="60" description="speed of wheel A2" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1"/>
    <Float64 name="A2.P_peak" valueReference="61" description="running maximum of A2.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A2.P_min" valueReference="62" description="running minimum of A2.P over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A2.W_slip" valueReference="63" description="friction work dissipated at wheel A2 (a wear indicator)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="A3.P" valueReference="64" description="vertical load on wheel A3; 0 while lifted" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A3.F" valueReference="65" description="tangential rail force on the vehicle at wheel A3, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A3.v0" valueReference="66" description="slip velocity of wheel A3: v - r_A3*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s"/>
    <Float64 name="A3.w" valueReference="67" description="speed of wheel A3" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1"/>
    <Float64 name="A3.P_peak" valueReference="68" description="running maximum of A3.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A3.P_min" valueReference="69" description="running minimum of A3.P over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="A3.W_slip" valueReference="70" description="friction work dissipated at wheel A3 (a wear indicator)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="B2.P" valueReference="71" description="vertical load on wheel B2; 0 while lifted" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B2.F" valueReference="72" description="tangential rail force on the vehicle at wheel B2, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B2.v0" valueReference="73" description="slip velocity of wheel B2: v - r_B2*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s"/>
    <Float64 name="B2.w" valueReference="74" description="speed of wheel B2" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1"/>
    <Float64 name="B2.P_peak" valueReference="75" description="running maximum of B2.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B2.P_min" valueReference="76" description="running minimum of B2.P over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B2.W_slip" valueReference="77" description="friction work dissipated at wheel B2 (a wear indicator)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="B3.P" valueReference="78" description="vertical load on wheel B3; 0 while lifted" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B3.F" valueReference="79" description="tangential rail force on the vehicle at wheel B3, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B3.v0" valueReference="80" description="slip velocity of wheel B3: v - r_B3*w (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s"/>
    <Float64 name="B3.w" valueReference="81" description="speed of wheel B3" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1"/>
    <Float64 name="B3.P_peak" valueReference="82" description="running maximum of B3.P over the internal solution (touch-down shocks)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B3.P_min" valueReference="83" description="running minimum of B3.P over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N" displayUnit="kN"/>
    <Float64 name="B3.W_slip" valueReference="84" description="friction work dissipated at wheel B3 (a wear indicator)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Int32 name="A2.mode" valueReference="85" description="contact mode of wheel A2: 0 stick, +1 skid, -1 spin; lifted: the sign of A2.v0" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="A3.mode" valueReference="86" description="contact mode of wheel A3: 0 stick, +1 skid, -1 spin; lifted: the sign of A3.v0" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="B2.mode" valueReference="87" description="contact mode of wheel B2: 0 stick, +1 skid, -1 spin; lifted: the sign of B2.v0" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="B3.mode" valueReference="88" description="contact mode of wheel B3: 0 stick, +1 skid, -1 spin; lifted: the sign of B3.v0" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Boolean name="A2.contact" valueReference="89" description="wheel A2 is in contact with its rail" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Boolean name="A3.contact" valueReference="90" description="wheel A3 is in contact with its rail" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Boolean name="B2.contact" valueReference="91" description="wheel B2 is in contact with its rail" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Boolean name="B3.contact" valueReference="92" description="wheel B3 is in contact with its rail" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="A2.slips" valueReference="93" description="number of stick -&gt; slip transitions of wheel A2 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="A3.slips" valueReference="94" description="number of stick -&gt; slip transitions of wheel A3 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="B2.slips" valueReference="95" description="number of stick -&gt; slip transitions of wheel B2 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="B3.slips" valueReference="96" description="number of stick -&gt; slip transitions of wheel B3 (a touch-down in slip is not one)" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="A2.lift_offs" valueReference="97" description="number of lift-offs of wheel A2" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="A3.lift_offs" valueReference="98" description="number of lift-offs of wheel A3" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="B2.lift_offs" valueReference="99" description="number of lift-offs of wheel B2" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="B3.lift_offs" valueReference="100" description="number of lift-offs of wheel B3" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Float64 name="v" valueReference="101" description="vehicle velocity, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s" nominal="1"/>
    <Float64 name="x" valueReference="102" description="vehicle position along the track" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m" nominal="1"/>
    <Float64 name="z" valueReference="103" description="heave of the wheel rectangle's centre, from the unloaded perfect track" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m" nominal="0.001"/>
    <Float64 name="sx" valueReference="104" description="pitch slope of the frame, front up positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="1" nominal="0.001"/>
    <Float64 name="sy" valueReference="105" description="roll slope of the frame, left up positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="1" nominal="0.001"/>
    <Boolean name="at_rest" valueReference="106" description="the vehicle is held at rest by rolling resistance" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Float64 name="E_motor" valueReference="107" description="work done by both motors" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="E_kinetic" valueReference="108" description="kinetic energy: rotating parts, translation, frame heave, pitch and roll" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J"/>
    <Float64 name="E_elastic" valueReference="109" description="elastic energy: the shafts and the track springs in contact" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J"/>
    <Float64 name="E_potential" valueReference="110" description="change of the frame's gravity potential since the start" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J"/>
    <Float64 name="E_damping" valueReference="111" description="energy dissipated by the shaft and track damping" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J"/>
    <Float64 name="E_rolling" valueReference="112" description="energy dissipated by rolling resistance" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="E_released" valueReference="113" description="track spring energy released at lift-offs, less that taken up at touch-downs" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J"/>
    <Float64 name="W_rail" valueReference="114" description="work of the moving rails (rail-height inputs and the profile under a moving wheel)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="W_transfer" valueReference="115" description="work of the weight-transfer term h*F_total on the frame's pitch" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="A.phi1" valueReference="116" description="rotor angle of group A, reduced to the wheel axis (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="1"/>
    <Float64 name="A.q2" valueReference="117" description="twist of group A's left branch (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="A.q3" valueReference="118" description="twist of group A's right branch (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="A.delta" valueReference="119" description="differential of group A: half the angle between its output shafts, 0 for the rigid axle (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="B.phi1" valueReference="120" description="rotor angle of group B, reduced to the wheel axis (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="1"/>
    <Float64 name="B.q2" valueReference="121" description="twist of group B's left branch (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="B.q3" valueReference="122" description="twist of group B's right branch (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="B.delta" valueReference="123" description="differential of group B: half the angle between its output shafts, 0 for the rigid axle (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.01"/>
    <Float64 name="z_rate" valueReference="124" description="heave rate of the frame (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="0.01"/>
    <Float64 name="sx_rate" valueReference="125" description="pitch rate of the frame (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="1/s" nominal="0.01"/>
    <Float64 name="sy_rate" valueReference="126" description="roll rate of the frame (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="1/s" nominal="0.01"/>
    <Float64 name="E_damping_shafts" valueReference="127" description="energy dissipated by the shaft damping (a continuous state; E_damping less the track's)" causality="local" variability="continuous" initial="calculated" unit="J" nominal="1"/>
    <Float64 name="E_damping_track" valueReference="128" description="energy dissipated by the track damping (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="J" nominal="1"/>
    <Float64 name="der(A.phi1)" valueReference="129" description="rotor speed of group A" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="116"/>
    <Float64 name="der(A.w1)" valueReference="130" description="rotor acceleration of group A" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="47"/>
    <Float64 name="der(A.q2)" valueReference="131" description="twist rate of group A's left branch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="117"/>
    <Float64 name="der(A2.w)" valueReference="132" description="acceleration of wheel A2" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="60"/>
    <Float64 name="der(A.q3)" valueReference="133" description="twist rate of group A's right branch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="118"/>
    <Float64 name="der(A3.w)" valueReference="134" description="acceleration of wheel A3" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="67"/>
    <Float64 name="der(A.delta)" valueReference="135" description="rate of group A's differential half angle" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="119"/>
    <Float64 name="der(B.phi1)" valueReference="136" description="rotor speed of group B" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="120"/>
    <Float64 name="der(B.w1)" valueReference="137" description="rotor acceleration of group B" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="53"/>
    <Float64 name="der(B.q2)" valueReference="138" description="twist rate of group B's left branch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="121"/>
    <Float64 name="der(B2.w)" valueReference="139" description="acceleration of wheel B2" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="74"/>
    <Float64 name="der(B.q3)" valueReference="140" description="twist rate of group B's right branch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="122"/>
    <Float64 name="der(B3.w)" valueReference="141" description="acceleration of wheel B3" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="81"/>
    <Float64 name="der(B.delta)" valueReference="142" description="rate of group B's differential half angle" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="123"/>
    <Float64 name="der(x)" valueReference="143" description="vehicle velocity, as the derivative of x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="102"/>
    <Float64 name="der(v)" valueReference="144" description="vehicle acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="101"/>
    <Float64 name="der(z)" valueReference="145" description="heave rate" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="103"/>
    <Float64 name="der(sx)" valueReference="146" description="pitch rate" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="104"/>
    <Float64 name="der(sy)" valueReference="147" description="roll rate" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="105"/>
    <Float64 name="der(z_rate)" valueReference="148" description="heave acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="124"/>
    <Float64 name="der(sx_rate)" valueReference="149" description="pitch acceleration" causality="local" variability="continuous" initial="calculated" unit="1/s2" derivative="125"/>
    <Float64 name="der(sy_rate)" valueReference="150" description="roll acceleration" causality="local" variability="continuous" initial="calculated" unit="1/s2" derivative="126"/>
    <Float64 name="der(E_motor)" valueReference="151" description="power of both motors" causality="local" variability="continuous" initial="calculated" unit="W" derivative="107"/>
    <Float64 name="der(E_damping_shafts)" valueReference="152" description="power dissipated by the shaft damping" causality="local" variability="continuous" initial="calculated" unit="W" derivative="127"/>
    <Float64 name="der(E_rolling)" valueReference="153" description="power dissipated by rolling resistance" causality="local" variability="continuous" initial="calculated" unit="W" derivative="112"/>
    <Float64 name="der(A2.W_slip)" valueReference="154" description="friction power at wheel A2" causality="local" variability="continuous" initial="calculated" unit="W" derivative="63"/>
    <Float64 name="der(A3.W_slip)" valueReference="155" description="friction power at wheel A3" causality="local" variability="continuous" initial="calculated" unit="W" derivative="70"/>
    <Float64 name="der(B2.W_slip)" valueReference="156" description="friction power at wheel B2" causality="local" variability="continuous" initial="calculated" unit="W" derivative="77"/>
    <Float64 name="der(B3.W_slip)" valueReference="157" description="friction power at wheel B3" causality="local" variability="continuous" initial="calculated" unit="W" derivative="84"/>
    <Float64 name="der(E_damping_track)" valueReference="158" description="power dissipated by the track damping" causality="local" variability="continuous" initial="calculated" unit="W" derivative="128"/>
    <Float64 name="der(W_rail)" valueReference="159" description="power of the moving rails" causality="local" variability="continuous" initial="calculated" unit="W" derivative="114"/>
    <Float64 name="der(W_transfer)" valueReference="160" description="power of the weight-transfer term" causality="local" variability="continuous" initial="calculated" unit="W" derivative="115"/>
    <Float64 name="event_indicator_1" valueReference="162" description="switching function 1 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_2" valueReference="163" description="switching function 2 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_3" valueReference="164" description="switching function 3 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_4" valueReference="165" description="switching function 4 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_5" valueReference="166" description="switching function 5 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_6" valueReference="167" description="switching function 6 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_7" valueReference="168" description="switching function 7 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_8" valueReference="169" description="switching function 8 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_9" valueReference="170" description="switching function 9 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_10" valueReference="171" description="switching function 10 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_11" valueReference="172" description="switching function 11 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_12" valueReference="173" description="switching function 12 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_13" valueReference="174" description="switching function 13 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_14" valueReference="175" description="switching function 14 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_15" valueReference="176" description="switching function 15 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_16" valueReference="177" description="switching function 16 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_17" valueReference="178" description="switching function 17 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_18" valueReference="179" description="switching function 18 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_19" valueReference="180" description="switching function 19 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_20" valueReference="181" description="switching function 20 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_21" valueReference="182" description="switching function 21 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_22" valueReference="183" description="switching function 22 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_23" valueReference="184" description="switching function 23 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_24" valueReference="185" description="switching function 24 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_25" valueReference="186" description="switching function 25 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_26" valueReference="187" description="switching function 26 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="45" dependencies="47 60 67 117 118"/>
    <Output valueReference="46" dependencies="47 60 67 117 118"/>
    <Output valueReference="47" dependencies="47"/>
    <Output valueReference="48" dependencies="31 47"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <Output valueReference="51" dependencies="53 74 81 121 122"/>
    <Output valueReference="52" dependencies="53 74 81 121 122"/>
    <Output valueReference="53" dependencies="53"/>
    <Output valueReference="54" dependencies="32 53"/>
    <Output valueReference="55"/>
    <Output valueReference="56"/>
    <Output valueReference="57" dependencies="37 41 101 102 103 104 105 124 125 126"/>
    <Output valueReference="58" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <Output valueReference="59" dependencies="60 101"/>
    <Output valueReference="60" dependencies="60"/>
    <Output valueReference="61"/>
    <Output valueReference="62"/>
    <Output valueReference="63" dependencies="63"/>
    <Output valueReference="64" dependencies="38 42 101 102 103 104 105 124 125 126"/>
    <Output valueReference="65" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <Output valueReference="66" dependencies="67 101"/>
    <Output valueReference="67" dependencies="67"/>
    <Output valueReference="68"/>
    <Output valueReference="69"/>
    <Output valueReference="70" dependencies="70"/>
    <Output valueReference="71" dependencies="39 43 101 102 103 104 105 124 125 126"/>
    <Output valueReference="72" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <Output valueReference="73" dependencies="74 101"/>
    <Output valueReference="74" dependencies="74"/>
    <Output valueReference="75"/>
    <Output valueReference="76"/>
    <Output valueReference="77" dependencies="77"/>
    <Output valueReference="78" dependencies="40 44 101 102 103 104 105 124 125 126"/>
    <Output valueReference="79" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <Output valueReference="80" dependencies="81 101"/>
    <Output valueReference="81" dependencies="81"/>
    <Output valueReference="82"/>
    <Output valueReference="83"/>
    <Output valueReference="84" dependencies="84"/>
    <Output valueReference="85"/>
    <Output valueReference="86"/>
    <Output valueReference="87"/>
    <Output valueReference="88"/>
    <Output valueReference="89"/>
    <Output valueReference="90"/>
    <Output valueReference="91"/>
    <Output valueReference="92"/>
    <Output valueReference="93"/>
    <Output valueReference="94"/>
    <Output valueReference="95"/>
    <Output valueReference="96"/>
    <Output valueReference="97"/>
    <Output valueReference="98"/>
    <Output valueReference="99"/>
    <Output valueReference="100"/>
    <Output valueReference="101" dependencies="101"/>
    <Output valueReference="102" dependencies="102"/>
    <Output valueReference="103" dependencies="103"/>
    <Output valueReference="104" dependencies="104"/>
    <Output valueReference="105" dependencies="105"/>
    <Output valueReference="106"/>
    <Output valueReference="107" dependencies="107"/>
    <Output valueReference="108" dependencies="47 53 60 67 74 81 101 124 125 126"/>
    <Output valueReference="109" dependencies="37 38 39 40 102 103 104 105 117 118 121 122"/>
    <Output valueReference="110" dependencies="103 104 105"/>
    <Output valueReference="111" dependencies="127 128"/>
    <Output valueReference="112" dependencies="112"/>
    <Output valueReference="113"/>
    <Output valueReference="114" dependencies="114"/>
    <Output valueReference="115" dependencies="115"/>
    <ContinuousStateDerivative valueReference="129" dependencies="47"/>
    <ContinuousStateDerivative valueReference="130" dependencies="31 47 60 67 117 118"/>
    <ContinuousStateDerivative valueReference="131" dependencies="47 60 67 117 118"/>
    <ContinuousStateDerivative valueReference="132" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <ContinuousStateDerivative valueReference="133" dependencies="47 60 67 117 118"/>
    <ContinuousStateDerivative valueReference="134" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <ContinuousStateDerivative valueReference="135" dependencies="47 60 67 117 118"/>
    <ContinuousStateDerivative valueReference="136" dependencies="53"/>
    <ContinuousStateDerivative valueReference="137" dependencies="32 53 74 81 121 122"/>
    <ContinuousStateDerivative valueReference="138" dependencies="53 74 81 121 122"/>
    <ContinuousStateDerivative valueReference="139" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <ContinuousStateDerivative valueReference="140" dependencies="53 74 81 121 122"/>
    <ContinuousStateDerivative valueReference="141" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <ContinuousStateDerivative valueReference="142" dependencies="53 74 81 121 122"/>
    <ContinuousStateDerivative valueReference="143" dependencies="101"/>
    <ContinuousStateDerivative valueReference="144" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <ContinuousStateDerivative valueReference="145" dependencies="124"/>
    <ContinuousStateDerivative valueReference="146" dependencies="125"/>
    <ContinuousStateDerivative valueReference="147" dependencies="126"/>
    <ContinuousStateDerivative valueReference="148" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <ContinuousStateDerivative valueReference="149" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <ContinuousStateDerivative valueReference="150" dependencies="37 38 39 40 41 42 43 44 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="151" dependencies="31 32 47 53"/>
    <ContinuousStateDerivative valueReference="152" dependencies="47 53 60 67 74 81 117 118 121 122"/>
    <ContinuousStateDerivative valueReference="153" dependencies="37 38 39 40 41 42 43 44 60 67 74 81 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="154" dependencies="33 37 41 60 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="155" dependencies="34 38 42 67 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="156" dependencies="35 39 43 74 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="157" dependencies="36 40 44 81 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="158" dependencies="37 38 39 40 41 42 43 44 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="159" dependencies="37 38 39 40 41 42 43 44 101 102 103 104 105 124 125 126"/>
    <ContinuousStateDerivative valueReference="160" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 47 53 60 67 74 81 101 102 103 104 105 117 118 121 122 124 125 126"/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46" dependencies=""/>
    <InitialUnknown valueReference="47" dependencies=""/>
    <InitialUnknown valueReference="48" dependencies="8 31"/>
    <InitialUnknown valueReference="49" dependencies=""/>
    <InitialUnknown valueReference="50" dependencies=""/>
    <InitialUnknown valueReference="51" dependencies=""/>
    <InitialUnknown valueReference="52" dependencies=""/>
    <InitialUnknown valueReference="53" dependencies=""/>
    <InitialUnknown valueReference="54" dependencies="8 32"/>
    <InitialUnknown valueReference="55" dependencies=""/>
    <InitialUnknown valueReference="56" dependencies=""/>
    <InitialUnknown valueReference="57" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="59" dependencies=""/>
    <InitialUnknown valueReference="60" dependencies=""/>
    <InitialUnknown valueReference="61" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="62" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="63" dependencies=""/>
    <InitialUnknown valueReference="64" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="65" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="66" dependencies=""/>
    <InitialUnknown valueReference="67" dependencies=""/>
    <InitialUnknown valueReference="68" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="69" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="70" dependencies=""/>
    <InitialUnknown valueReference="71" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="72" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="73" dependencies=""/>
    <InitialUnknown valueReference="74" dependencies=""/>
    <InitialUnknown valueReference="75" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="76" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="77" dependencies=""/>
    <InitialUnknown valueReference="78" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="79" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="80" dependencies=""/>
    <InitialUnknown valueReference="81" dependencies=""/>
    <InitialUnknown valueReference="82" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="83" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="84" dependencies=""/>
    <InitialUnknown valueReference="85" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="86" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="87" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="88" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="89" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="90" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="91" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="92" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="93" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="94" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="95" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="96" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="97" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="98" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="99" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="100" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="101" dependencies=""/>
    <InitialUnknown valueReference="102" dependencies=""/>
    <InitialUnknown valueReference="103" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="104" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="105" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="106" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 24 25 26 27 28 29 31 32 33 34 35 36 37 38 39 40"/>
    <InitialUnknown valueReference="107" dependencies=""/>
    <InitialUnknown valueReference="108" dependencies=""/>
    <InitialUnknown valueReference="109" dependencies="16 17 18 19 20 21 22 24 25 26 27 28 29 37 38 39 40"/>
    <InitialUnknown valueReference="110" dependencies=""/>
    <InitialUnknown valueReference="111" dependencies=""/>
    <InitialUnknown valueReference="112" dependencies=""/>
    <InitialUnknown valueReference="113" dependencies=""/>
    <InitialUnknown valueReference="114" dependencies=""/>
    <InitialUnknown valueReference="115" dependencies=""/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <EventIndicator valueReference="162"/>
    <EventIndicator valueReference="163"/>
    <EventIndicator valueReference="164"/>
    <EventIndicator valueReference="165"/>
    <EventIndicator valueReference="166"/>
    <EventIndicator valueReference="167"/>
    <EventIndicator valueReference="168"/>
    <EventIndicator valueReference="169"/>
    <EventIndicator valueReference="170"/>
    <EventIndicator valueReference="171"/>
    <EventIndicator valueReference="172"/>
    <EventIndicator valueReference="173"/>
    <EventIndicator valueReference="174"/>
    <EventIndicator valueReference="175"/>
    <EventIndicator valueReference="176"/>
    <EventIndicator valueReference="177"/>
    <EventIndicator valueReference="178"/>
    <EventIndicator valueReference="179"/>
    <EventIndicator valueReference="180"/>
    <EventIndicator valueReference="181"/>
    <EventIndicator valueReference="182"/>
    <EventIndicator valueReference="183"/>
    <EventIndicator valueReference="184"/>
    <EventIndicator valueReference="185"/>
    <EventIndicator valueReference="186"/>
    <EventIndicator valueReference="187"/>
  </ModelStructure>
</fmiModelDescription>
