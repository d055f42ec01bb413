<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the model's variable declarations; do not edit. Regenerate it
     with fmu-build and its option write-model-description (see README.md). -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="RailDrive"
  instantiationToken="{8ce439fa-cdaf-e922-55c8-882bb66e4e91}"
  description="Rail vehicle drive with a redundant frictional constraint (rigid axle, self-oscillating) or an ideal differential; Omarov et al., MJSS 5(23), 2014"
  version="0.1.0"
  generationTool="RailDrive (fmu-interface)"
  variableNamingConvention="structured">
  <ModelExchange
    modelIdentifier="RailDrive"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="true"
    providesAdjointDerivatives="false"
    needsCompletedIntegratorStep="true"
    providesEvaluateDiscreteStates="false"/>
  <CoSimulation
    modelIdentifier="RailDrive"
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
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
  <DefaultExperiment startTime="0" stopTime="60" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="67" causality="independent" variability="continuous" unit="s" description="simulation time"/>
    <Enumeration name="mechanism" valueReference="0" description="1 rigid_axle (statically indeterminate, paper eq. 2), 2 differential (paper eq. 7)" causality="parameter" variability="fixed" initial="exact" declaredType="Mechanism" start="1"/>
    <Float64 name="J1" valueReference="1" description="rotor moment of inertia, reduced to the wheel axis" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="850"/>
    <Float64 name="J2" valueReference="2" description="moment of inertia of the left branch (wheel 2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="400"/>
    <Float64 name="J3" valueReference="3" description="moment of inertia of the right branch (wheel 3)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="400"/>
    <Float64 name="c12" valueReference="4" description="torsional stiffness of the left branch" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="4000000"/>
    <Float64 name="c13" valueReference="5" description="torsional stiffness of the right branch" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="4000000"/>
    <Float64 name="b12" valueReference="6" description="damping of the left branch" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="10000"/>
    <Float64 name="b13" valueReference="7" description="damping of the right branch" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="10000"/>
    <Float64 name="motor.a" valueReference="8" description="motor characteristic M = a - b*w1: stall torque a" causality="parameter" variability="fixed" initial="exact" unit="N.m" start="7200"/>
    <Float64 name="motor.b" valueReference="9" description="motor characteristic M = a - b*w1: slope b" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="25400"/>
    <Float64 name="r2" valueReference="10" description="radius of wheel 2 (left)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.4989"/>
    <Float64 name="r3" valueReference="11" description="radius of wheel 3 (right)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.5011"/>
    <Float64 name="k" valueReference="12" description="coefficient of rolling friction (a length)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0012"/>
    <Float64 name="fk_ratio" valueReference="13" description="kinetic / static friction coefficient, in (0, 1]" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.6"/>
    <Float64 name="m" valueReference="14" description="mass carried by this drive (half the vehicle)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="95000"/>
    <Float64 name="tau_ext" valueReference="15" description="external motor torque, added to the characteristic" causality="input" variability="continuous" unit="N.m" displayUnit="kN.m" start="0"/>
    <Float64 name="f0_2" valueReference="16" description="static friction (adhesion) coefficient of the rail under wheel 2" causality="input" variability="continuous" unit="1" start="0.25"/>
    <Float64 name="f0_3" valueReference="17" description="static friction (adhesion) coefficient of the rail under wheel 3" causality="input" variability="continuous" unit="1" start="0.25"/>
    <Float64 name="P2" valueReference="18" description="vertical load on wheel 2; 0 = wheel lifted off the rail" causality="input" variability="continuous" unit="N" start="412000"/>
    <Float64 name="P3" valueReference="19" description="vertical load on wheel 3; 0 = wheel lifted off the rail" causality="input" variability="continuous" unit="N" start="412000"/>
    <Float64 name="M12" valueReference="20" description="moment in the left branch, elastic plus dissipative (paper M12R)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="M13" valueReference="21" description="moment in the right branch, elastic plus dissipative (paper M13R)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="v20" valueReference="22" description="slip velocity of contact 2: v - r2*w2 (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s"/>
    <Float64 name="v30" valueReference="23" description="slip velocity of contact 3: v - r3*w3 (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s"/>
    <Float64 name="w1" valueReference="24" description="rotor speed, reduced to the wheel axis" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1.1368568281938325"/>
    <Float64 name="w2" valueReference="25" description="speed of wheel 2" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1.1368568281938325"/>
    <Float64 name="w3" valueReference="26" description="speed of wheel 3" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s" displayUnit="rpm" nominal="1.1368568281938325"/>
    <Float64 name="v" valueReference="27" description="vehicle velocity, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s" nominal="0.5696789566079294"/>
    <Float64 name="x" valueReference="28" description="vehicle position" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m" nominal="1"/>
    <Float64 name="F2" valueReference="29" description="tangential rail force on the vehicle at wheel 2, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="F3" valueReference="30" description="tangential rail force on the vehicle at wheel 3, forward positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="M_motor" valueReference="31" description="total motor torque a - b*w1 + tau_ext" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Int32 name="mode_2" valueReference="32" description="contact mode of wheel 2: 0 stick, +1 skid (v20 &gt; 0), -1 spin (v20 &lt; 0)" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="mode_3" valueReference="33" description="contact mode of wheel 3: 0 stick, +1 skid (v30 &gt; 0), -1 spin (v30 &lt; 0)" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Boolean name="at_rest" valueReference="34" description="the vehicle is held at rest by rolling resistance" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Float64 name="M12_peak" valueReference="35" description="running maximum of abs(M12) over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="M13_peak" valueReference="36" description="running maximum of abs(M13) over the internal solution" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N.m" displayUnit="kN.m"/>
    <Int32 name="slips_2" valueReference="37" description="number of stick -&gt; slip transitions of wheel 2" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Int32 name="slips_3" valueReference="38" description="number of stick -&gt; slip transitions of wheel 3" causality="output" variability="discrete" initial="calculated" intermediateUpdate="true"/>
    <Float64 name="W_slip_2" valueReference="39" description="friction work dissipated at contact 2 (a wear indicator)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="W_slip_3" valueReference="40" description="friction work dissipated at contact 3 (a wear indicator)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="E_motor" valueReference="41" description="work done by the motor" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="E_kinetic" valueReference="42" description="kinetic energy of rotor, wheels and vehicle" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J"/>
    <Float64 name="E_elastic" valueReference="43" description="elastic energy stored in the two branches" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J"/>
    <Float64 name="E_damping" valueReference="44" description="energy dissipated by the branch damping" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="E_rolling" valueReference="45" description="energy dissipated by rolling resistance" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="J" nominal="1"/>
    <Float64 name="phi1" valueReference="46" description="rotor angle, reduced to the wheel axis" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="1"/>
    <Float64 name="phi2" valueReference="47" description="angle of wheel 2" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="phi3" valueReference="48" description="angle of wheel 3" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="delta" valueReference="49" description="differential: half the angle between its output shafts (0 for the rigid axle)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="1"/>
    <Int32 name="mechanism_code" valueReference="50" description="mechanism as a plain Integer, for importers without Enumeration support (libcosim): 0 = as mechanism (default), 1 rigid_axle, 2 differential" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Float64 name="e2" valueReference="51" description="twist of branch 2: phi1 + delta - phi2 (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.012903324999999998"/>
    <Float64 name="e3" valueReference="52" description="twist of branch 3: phi1 - delta - phi3 (a continuous state)" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="0.012903324999999998"/>
    <Float64 name="der(phi1)" valueReference="53" description="rotor speed, as the derivative of phi1" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="46"/>
    <Float64 name="der(w1)" valueReference="54" description="rotor acceleration" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="24"/>
    <Float64 name="der(e2)" valueReference="55" description="twist rate of branch 2" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="51"/>
    <Float64 name="der(w2)" valueReference="56" description="acceleration of wheel 2" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="25"/>
    <Float64 name="der(e3)" valueReference="57" description="twist rate of branch 3" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="52"/>
    <Float64 name="der(w3)" valueReference="58" description="acceleration of wheel 3" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="26"/>
    <Float64 name="der(delta)" valueReference="59" description="rate of the differential's half angle (0 for the rigid axle)" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="49"/>
    <Float64 name="der(x)" valueReference="60" description="vehicle velocity, as the derivative of x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="28"/>
    <Float64 name="der(v)" valueReference="61" description="vehicle acceleration" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="27"/>
    <Float64 name="der(E_motor)" valueReference="62" description="motor power" causality="local" variability="continuous" initial="calculated" unit="W" derivative="41"/>
    <Float64 name="der(W_slip_2)" valueReference="63" description="friction power at contact 2" causality="local" variability="continuous" initial="calculated" unit="W" derivative="39"/>
    <Float64 name="der(W_slip_3)" valueReference="64" description="friction power at contact 3" causality="local" variability="continuous" initial="calculated" unit="W" derivative="40"/>
    <Float64 name="der(E_damping)" valueReference="65" description="power dissipated by the branch damping" causality="local" variability="continuous" initial="calculated" unit="W" derivative="44"/>
    <Float64 name="der(E_rolling)" valueReference="66" description="power dissipated by rolling resistance" causality="local" variability="continuous" initial="calculated" unit="W" derivative="45"/>
    <Float64 name="event_indicator_1" valueReference="68" description="switching function 1 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_2" valueReference="69" description="switching function 2 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_3" valueReference="70" description="switching function 3 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_4" valueReference="71" description="switching function 4 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_5" valueReference="72" description="switching function 5 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_6" valueReference="73" description="switching function 6 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_7" valueReference="74" description="switching function 7 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator_8" valueReference="75" description="switching function 8 of the contact modes (model exchange's event indicator; positive while the modes are consistent)" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies="24 25 26 51 52"/>
    <Output valueReference="21" dependencies="24 25 26 51 52"/>
    <Output valueReference="22" dependencies="25 27"/>
    <Output valueReference="23" dependencies="26 27"/>
    <Output valueReference="24" dependencies="24"/>
    <Output valueReference="25" dependencies="25"/>
    <Output valueReference="26" dependencies="26"/>
    <Output valueReference="27" dependencies="27"/>
    <Output valueReference="28" dependencies="28"/>
    <Output valueReference="29" dependencies="16 17 18 19 24 25 26 51 52"/>
    <Output valueReference="30" dependencies="16 17 18 19 24 25 26 51 52"/>
    <Output valueReference="31" dependencies="15 24"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="34"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="38"/>
    <Output valueReference="39" dependencies="39"/>
    <Output valueReference="40" dependencies="40"/>
    <Output valueReference="41" dependencies="41"/>
    <Output valueReference="42" dependencies="24 25 26 27"/>
    <Output valueReference="43" dependencies="51 52"/>
    <Output valueReference="44" dependencies="44"/>
    <Output valueReference="45" dependencies="45"/>
    <ContinuousStateDerivative valueReference="53" dependencies="24"/>
    <ContinuousStateDerivative valueReference="54" dependencies="15 24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="55" dependencies="24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="56" dependencies="16 17 18 19 24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="57" dependencies="24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="58" dependencies="16 17 18 19 24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="59" dependencies="24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="60" dependencies="27"/>
    <ContinuousStateDerivative valueReference="61" dependencies="16 17 18 19 24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="62" dependencies="15 24"/>
    <ContinuousStateDerivative valueReference="63" dependencies="16 18 25 27"/>
    <ContinuousStateDerivative valueReference="64" dependencies="17 19 26 27"/>
    <ContinuousStateDerivative valueReference="65" dependencies="24 25 26 51 52"/>
    <ContinuousStateDerivative valueReference="66" dependencies="18 19 25 26"/>
    <InitialUnknown valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="21" dependencies=""/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="26" dependencies=""/>
    <InitialUnknown valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="28" dependencies=""/>
    <InitialUnknown valueReference="29" dependencies=""/>
    <InitialUnknown valueReference="30" dependencies=""/>
    <InitialUnknown valueReference="31" dependencies="8 15"/>
    <InitialUnknown valueReference="32" dependencies=""/>
    <InitialUnknown valueReference="33" dependencies=""/>
    <InitialUnknown valueReference="34" dependencies=""/>
    <InitialUnknown valueReference="35" dependencies=""/>
    <InitialUnknown valueReference="36" dependencies=""/>
    <InitialUnknown valueReference="37" dependencies=""/>
    <InitialUnknown valueReference="38" dependencies=""/>
    <InitialUnknown valueReference="39" dependencies=""/>
    <InitialUnknown valueReference="40" dependencies=""/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="42" dependencies=""/>
    <InitialUnknown valueReference="43" dependencies=""/>
    <InitialUnknown valueReference="44" dependencies=""/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <EventIndicator valueReference="68"/>
    <EventIndicator valueReference="69"/>
    <EventIndicator valueReference="70"/>
    <EventIndicator valueReference="71"/>
    <EventIndicator valueReference="72"/>
    <EventIndicator valueReference="73"/>
    <EventIndicator valueReference="74"/>
    <EventIndicator valueReference="75"/>
  </ModelStructure>
</fmiModelDescription>
