<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the model's variable declarations; do not edit. Regenerate it
     with fmu-build and its option write-model-description (see README.md). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="RailDrive"
  guid="{e0260394-0bc1-6aa9-9500-1615149c0842}"
  description="Rail vehicle drive with a redundant frictional constraint (rigid axle, self-oscillating) or an ideal differential; Omarov et al., MJSS 5(23), 2014"
  version="0.1.0"
  generationTool="RailDrive (fmu-interface)"
  variableNamingConvention="structured"
  numberOfEventIndicators="8">
  <ModelExchange
    modelIdentifier="RailDrive"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>
  <CoSimulation
    modelIdentifier="RailDrive"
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
  <DefaultExperiment startTime="0" stopTime="60" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="mechanism" valueReference="0" description="1 rigid_axle (statically indeterminate, paper eq. 2), 2 differential (paper eq. 7)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Mechanism" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="J1" valueReference="1" description="rotor moment of inertia, reduced to the wheel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="850"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="J2" valueReference="2" description="moment of inertia of the left branch (wheel 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="400"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="J3" valueReference="3" description="moment of inertia of the right branch (wheel 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="400"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="c12" valueReference="4" description="torsional stiffness of the left branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="4000000"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="c13" valueReference="5" description="torsional stiffness of the right branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="4000000"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="b12" valueReference="6" description="damping of the left branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="10000"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="b13" valueReference="7" description="damping of the right branch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="10000"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="motor.a" valueReference="8" description="motor characteristic M = a - b*w1: stall torque a" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="7200"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="motor.b" valueReference="9" description="motor characteristic M = a - b*w1: slope b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="25400"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="r2" valueReference="10" description="radius of wheel 2 (left)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4989"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="r3" valueReference="11" description="radius of wheel 3 (right)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5011"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="k" valueReference="12" description="coefficient of rolling friction (a length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0012"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="fk_ratio" valueReference="13" description="kinetic / static friction coefficient, in (0, 1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.6"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="m" valueReference="14" description="mass carried by this drive (half the vehicle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="95000"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="tau_ext" valueReference="15" description="external motor torque, added to the characteristic" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="f0_2" valueReference="16" description="static friction (adhesion) coefficient of the rail under wheel 2" causality="input" variability="continuous">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="f0_3" valueReference="17" description="static friction (adhesion) coefficient of the rail under wheel 3" causality="input" variability="continuous">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="P2" valueReference="18" description="vertical load on wheel 2; 0 = wheel lifted off the rail" causality="input" variability="continuous">
      <Real unit="N" start="412000"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="P3" valueReference="19" description="vertical load on wheel 3; 0 = wheel lifted off the rail" causality="input" variability="continuous">
      <Real unit="N" start="412000"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="M12" valueReference="20" description="moment in the left branch, elastic plus dissipative (paper M12R)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="M13" valueReference="21" description="moment in the right branch, elastic plus dissipative (paper M13R)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="v20" valueReference="22" description="slip velocity of contact 2: v - r2*w2 (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="v30" valueReference="23" description="slip velocity of contact 3: v - r3*w3 (&gt; 0 skid, &lt; 0 spin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="w1" valueReference="24" description="rotor speed, reduced to the wheel axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1.1368568281938325"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="w2" valueReference="25" description="speed of wheel 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1.1368568281938325"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="w3" valueReference="26" description="speed of wheel 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="1.1368568281938325"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="v" valueReference="27" description="vehicle velocity, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.5696789566079294"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="x" valueReference="28" description="vehicle position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="F2" valueReference="29" description="tangential rail force on the vehicle at wheel 2, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="F3" valueReference="30" description="tangential rail force on the vehicle at wheel 3, forward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="M_motor" valueReference="31" description="total motor torque a - b*w1 + tau_ext" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="mode_2" valueReference="32" description="contact mode of wheel 2: 0 stick, +1 skid (v20 &gt; 0), -1 spin (v20 &lt; 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="mode_3" valueReference="33" description="contact mode of wheel 3: 0 stick, +1 skid (v30 &gt; 0), -1 spin (v30 &lt; 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="at_rest" valueReference="34" description="the vehicle is held at rest by rolling resistance" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="M12_peak" valueReference="35" description="running maximum of abs(M12) over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="M13_peak" valueReference="36" description="running maximum of abs(M13) over the internal solution" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="slips_2" valueReference="37" description="number of stick -&gt; slip transitions of wheel 2" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="slips_3" valueReference="38" description="number of stick -&gt; slip transitions of wheel 3" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="W_slip_2" valueReference="39" description="friction work dissipated at contact 2 (a wear indicator)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="W_slip_3" valueReference="40" description="friction work dissipated at contact 3 (a wear indicator)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="E_motor" valueReference="41" description="work done by the motor" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="E_kinetic" valueReference="42" description="kinetic energy of rotor, wheels and vehicle" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="E_elastic" valueReference="43" description="elastic energy stored in the two branches" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="E_damping" valueReference="44" description="energy dissipated by the branch damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="E_rolling" valueReference="45" description="energy dissipated by rolling resistance" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="phi1" valueReference="46" description="rotor angle, reduced to the wheel axis" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="phi2" valueReference="47" description="angle of wheel 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="phi3" valueReference="48" description="angle of wheel 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="delta" valueReference="49" description="differential: half the angle between its output shafts (0 for the rigid axle)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="mechanism_code" valueReference="50" description="mechanism as a plain Integer, for importers without Enumeration support (libcosim): 0 = as mechanism (default), 1 rigid_axle, 2 differential" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="e2" valueReference="51" description="twist of branch 2: phi1 + delta - phi2 (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.012903324999999998"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="e3" valueReference="52" description="twist of branch 3: phi1 - delta - phi3 (a continuous state)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="0.012903324999999998"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="der(phi1)" valueReference="53" description="rotor speed, as the derivative of phi1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="der(w1)" valueReference="54" description="rotor acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="25"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="der(e2)" valueReference="55" description="twist rate of branch 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="52"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="der(w2)" valueReference="56" description="acceleration of wheel 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="26"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="der(e3)" valueReference="57" description="twist rate of branch 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="53"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="der(w3)" valueReference="58" description="acceleration of wheel 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="27"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="der(delta)" valueReference="59" description="rate of the differential's half angle (0 for the rigid axle)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="50"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="der(x)" valueReference="60" description="vehicle velocity, as the derivative of x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="29"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="der(v)" valueReference="61" description="vehicle acceleration" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="28"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="der(E_motor)" valueReference="62" description="motor power" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="42"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="der(W_slip_2)" valueReference="63" description="friction power at contact 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="40"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="der(W_slip_3)" valueReference="64" description="friction power at contact 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="41"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="der(E_damping)" valueReference="65" description="power dissipated by the branch damping" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="45"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="der(E_rolling)" valueReference="66" description="power dissipated by rolling resistance" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="46"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="25 26 27 52 53"/>
      <Unknown index="22" dependencies="25 26 27 52 53"/>
      <Unknown index="23" dependencies="26 28"/>
      <Unknown index="24" dependencies="27 28"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="26"/>
      <Unknown index="27" dependencies="27"/>
      <Unknown index="28" dependencies="28"/>
      <Unknown index="29" dependencies="29"/>
      <Unknown index="30" dependencies="17 18 19 20 25 26 27 52 53"/>
      <Unknown index="31" dependencies="17 18 19 20 25 26 27 52 53"/>
      <Unknown index="32" dependencies="16 25"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40" dependencies="40"/>
      <Unknown index="41" dependencies="41"/>
      <Unknown index="42" dependencies="42"/>
      <Unknown index="43" dependencies="25 26 27 28"/>
      <Unknown index="44" dependencies="52 53"/>
      <Unknown index="45" dependencies="45"/>
      <Unknown index="46" dependencies="46"/>
    </Outputs>
    <Derivatives>
      <Unknown index="54" dependencies="25"/>
      <Unknown index="55" dependencies="16 25 26 27 52 53"/>
      <Unknown index="56" dependencies="25 26 27 52 53"/>
      <Unknown index="57" dependencies="17 18 19 20 25 26 27 52 53"/>
      <Unknown index="58" dependencies="25 26 27 52 53"/>
      <Unknown index="59" dependencies="17 18 19 20 25 26 27 52 53"/>
      <Unknown index="60" dependencies="25 26 27 52 53"/>
      <Unknown index="61" dependencies="28"/>
      <Unknown index="62" dependencies="17 18 19 20 25 26 27 52 53"/>
      <Unknown index="63" dependencies="16 25"/>
      <Unknown index="64" dependencies="17 19 26 28"/>
      <Unknown index="65" dependencies="18 20 27 28"/>
      <Unknown index="66" dependencies="25 26 27 52 53"/>
      <Unknown index="67" dependencies="19 20 26 27"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies="9 16"/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47"/>
      <Unknown index="50"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
