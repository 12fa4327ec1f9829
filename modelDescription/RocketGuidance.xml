<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RocketGuidance" guid="{43d65b34-12cf-df69-4616-9c690d9f48f0}" description="Command law of a canard rocket on a straight line (A. Codoban&apos;s method) or a curved path through the atmosphere: the canard deflection beta(t), incidence alpha(t) and speed V(t) through the powered stage, the thrust tail-off and the coast" version="0.2.0" generationTool="fmi-export (rocket-guidance workspace)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RocketGuidance" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
      <DisplayUnit name="deg/km" factor="57295.77951308232"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Atmosphere">
      <Enumeration>
        <Item name="paper" value="1" description="The paper&apos;s exponential density and linear sound speed, eqs. (28)-(29)"/>
        <Item name="isa76" value="2" description="The U.S. Standard Atmosphere 1976"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="StateSource">
      <Enumeration>
        <Item name="internal" value="1" description="The solver&apos;s own x and V"/>
        <Item name="measured" value="2" description="x and V taken from x_in and V_in at the start of each step"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="LineFeedback">
      <Enumeration>
        <Item name="off" value="1" description="The paper&apos;s feed-forward law (the inputs deviation_in, gamma_in are ignored)"/>
        <Item name="on" value="2" description="A curvature commanded on top of the path&apos;s from deviation_in, gamma_in and x_in at the start of each step"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Stage">
      <Enumeration>
        <Item name="powered" value="1" description="Full thrust"/>
        <Item name="transition" value="2" description="Linear thrust tail-off"/>
        <Item name="coast" value="3" description="No thrust"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls, bad parameters or tables, failed steps"/>
    <Category name="logStatusWarning" description="Warnings: Mach outside the aerodynamic table, unknown log categories"/>
    <Category name="logStatusDiscard" description="Discarded steps: the solver stopped inside a step, with the time and the reason"/>
    <Category name="logSolver" description="Solver trace: alpha, beta, V, iterations and contraction estimate after each step"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="25" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="theta" valueReference="1" description="Angle of the commanded line above the horizontal (-90 deg &lt; theta &lt; 90 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948963" max="1.5707963267948963" start="0.2617993877991494"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="h0" valueReference="2" description="Altitude of the line at x = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1000.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x0" valueReference="3" description="Initial distance along the line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="V0" valueReference="4" description="Initial speed (V0 &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="5e-324" start="900.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q0" valueReference="5" description="Initial pitch rate at t = 0 (d(alpha)/dt on the straight line; d(alpha)/dt + kappa V on a path)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="eps0" valueReference="6" description="Initial pitch acceleration at t = 0 (d2(alpha)/dt2 on the straight line; plus d2(gamma)/dt2 on a path)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="T0" valueReference="7" description="Full thrust (T0 &gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="23000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="t_a" valueReference="8" description="Burn time, tail-off included (t_a &gt; 0); the mass table must cover [0, t_a]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="5e-324" start="3.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="t_tr" valueReference="9" description="Duration of the linear thrust tail-off (0 &lt;= t_tr &lt;= t_a)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.4"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="m0" valueReference="10" description="Initial mass (m0 &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5e-324" start="600.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="m_f" valueReference="11" description="Mass after burn-out (0 &lt; m_f &lt;= m0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5e-324" start="400.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="S" valueReference="12" description="Reference area of the aerodynamic coefficients (S &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="5e-324" start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="l" valueReference="13" description="Reference length of the moment coefficients (l &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="5e-324" start="0.7"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="g" valueReference="14" description="Gravity (g &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="5e-324" start="9.80665"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="dt" valueReference="15" description="Largest internal step (dt &gt; 0); each communication step is split into steps no larger than this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="5e-324" start="0.001"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="alphaTolerance" valueReference="16" description="Stopping tolerance of the fixed-point iteration for alpha, the error bound of eq. (22) (alphaTolerance &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="5e-324" start="1e-12"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="cd0Factor" valueReference="40" description="Factor on the CD0 column of the aerodynamic table (dispersion, model error)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="claFactor" valueReference="41" description="Factor on the CLa column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="clbFactor" valueReference="42" description="Factor on the CLb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cmaFactor" valueReference="43" description="Factor on the Cma column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cmbFactor" valueReference="44" description="Factor on the Cmb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cmqFactor" valueReference="45" description="Factor on the Cmq column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="JFactor" valueReference="46" description="Factor on the J column of the mass table (JFactor &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="xiFactor" valueReference="47" description="Factor on the xi column of the mass table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="atmosphere" valueReference="101" description="Atmosphere model: paper (eqs. 28-29) or isa76 (U.S. Standard Atmosphere 1976)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Atmosphere" start="1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="aeroTable" valueReference="201" description="Aerodynamic table CSV (header mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq; Mach strictly increasing, at least 4 rows; outside its Mach range the end values are held): a path, absolute or relative to the resources folder (the working directory for the command line)" causality="parameter" variability="fixed" initial="exact">
      <String start="aero.csv"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="massTable" valueReference="202" description="Mass-properties table CSV (header t,J,xi; t strictly increasing, at least 4 rows, covering [0, t_a]): a path, absolute or relative to the resources folder (the working directory for the command line)" causality="parameter" variability="fixed" initial="exact">
      <String start="mass.csv"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="pathTable" valueReference="203" description="Commanded path CSV (header s,theta: arc length in m from the start of the path at altitude h0, the first row at s = 0, and the path angle in rad, -90 deg &lt; theta &lt; 90 deg; s strictly increasing, at least 4 rows; splined, straight beyond the last row; overrides theta), or empty for the straight line at theta; path.csv in the resources is the example pitch-over" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="windTable" valueReference="204" description="Wind profile CSV (header h,w_x,w_z: altitude in m, strictly increasing, at least 4 rows; the wind&apos;s horizontal component along the downrange direction and its vertical one, m/s, positive downrange and upward; splined in h, the end rows held beyond), or empty for still air; wind.csv in the resources is the example shear" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="thrustTable" valueReference="205" description="Thrust curve: a RASP .eng motor file (by its extension) or a CSV with header t,T (time in s from 0, thrust in N &gt;= 0, at least 2 rows), linear between its points, zero after the last, which ends the burn (T0, t_a and t_tr are then unused; the mass falls with the impulse from m0 to m_f); or empty for the law of T0, t_a, t_tr; motor.eng in the resources is a notional progressive-regressive motor" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="stateSource" valueReference="102" description="internal: the solver&apos;s own x and V; measured: x and V reset to x_in and V_in at the start of each step" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="StateSource" start="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="x_in" valueReference="20" description="Measured distance along the path (RocketPlant&apos;s x, the arc length of the foot of the normal): the solver&apos;s x when stateSource = measured, and where the line feedback reads the path&apos;s angle when lineFeedback = on" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="V_in" valueReference="21" description="Measured speed, used only when stateSource = measured (&gt; 0)" causality="input" variability="continuous">
      <Real unit="m/s" min="5e-324" start="900.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="w_x" valueReference="70" description="Wind added to windTable&apos;s, horizontal component along the downrange direction (gusts, turbulence, a measured wind from another unit), held over each communication step: RocketPlant flies in it, RocketGuidance&apos;s law from the start of each step" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="w_z" valueReference="71" description="Wind added to windTable&apos;s, vertical component (positive upward), held over each communication step, as w_x" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="lineFeedback" valueReference="103" description="off: the paper&apos;s feed-forward law; on: the loop on the measured deviation (deviation_in, gamma_in, x_in) commands a curvature on top of the path&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="LineFeedback" start="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="deviation_in" valueReference="22" description="Measured normal deviation from the path (RocketPlant&apos;s deviation, positive to the left of the direction of flight), used only when lineFeedback = on" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="gamma_in" valueReference="23" description="Measured flight-path angle (RocketPlant&apos;s gamma), used only when lineFeedback = on" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="lineBandwidth" valueReference="24" description="The loop&apos;s natural frequency omega, rad/s (&gt; 0); its command filter sits at 10 omega" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="5e-324" start="2.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="lineDamping" valueReference="25" description="The loop&apos;s damping ratio zeta (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="0.7"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="lineIntegral" valueReference="26" description="The loop&apos;s integral pole a, rad/s (&gt;= 0; 0: no integral action)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.6666666666666666"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="kappa_loop" valueReference="54" description="The loop&apos;s share of the curvature flown (kappa minus the path&apos;s), rad/m; 0 with lineFeedback = off" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/m" displayUnit="deg/km"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="alpha" valueReference="30" description="Incidence: angle from the velocity to the body axis, nose-up positive (in a wind, from the air-relative velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="beta" valueReference="31" description="Canard deflection that keeps the rocket on the path: the command (through the servo of servoFrequency, fed forward; clipped at canardLimit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="V" valueReference="32" description="Speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="x" valueReference="33" description="Distance along the path (arc length from its start)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="h" valueReference="34" description="Altitude (h0 + x sin(theta) on the straight line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="mach" valueReference="35" description="Mach number (of the airspeed in a wind)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q" valueReference="36" description="Pitch rate d(alpha)/dt + d(gamma)/dt (d(alpha)/dt on the straight line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="thrust" valueReference="37" description="Thrust (at a breakpoint, the left limit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="mass" valueReference="38" description="Mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="gamma" valueReference="50" description="Flight-path angle above the horizontal: the path&apos;s angle theta(x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="kappa" valueReference="51" description="Curvature of the path at x, d(theta)/ds, positive turning upward (0 on the straight line)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/m" displayUnit="deg/km"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="beta_hold" valueReference="53" description="For masters that hold inputs over a step: the mean of the command beta over the next communication step (of size holdStep, or the last step&apos;s), from the solver&apos;s own look-ahead; hold this at the plant" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="canardLimit" valueReference="64" description="Largest canard deflection, either side (&gt;= 0; 0 = none): RocketPlant clips its command there and its deflection stops there; RocketGuidance, where the law asks for more, clips beta and beta_hold there, holds the loop&apos;s integral, logs a warning once and sets saturated" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="servoFrequency" valueReference="61" description="Natural frequency of the canard servo, a second-order lag from the command to the deflection flown (&gt;= 0; 0 = ideal: the deflection is the command): RocketPlant flies it; RocketGuidance, told of it, sends the command whose servo response is the law&apos;s deflection, beta + (2 zeta/omega) beta&apos; + beta&apos;&apos;/omega^2, and beta_hold that command&apos;s mean" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="servoDamping" valueReference="62" description="Damping ratio zeta of the canard servo (&gt; 0; used when servoFrequency &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="0.7"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="servoRateLimit" valueReference="63" description="Largest deflection rate of the canard servo (&gt;= 0; 0 = none): RocketPlant&apos;s servo moves no faster (with servoFrequency &gt; 0); RocketGuidance warns, once per episode, where the law&apos;s beta changes faster (the servo cannot follow; the command is not changed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="holdStep" valueReference="19" description="The communication step beta_hold averages over, s (&gt;= 0; 0: the size of the last communication step, and before the first one the default experiment&apos;s step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="downrange" valueReference="52" description="Horizontal distance from the start of the path" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="iterations" valueReference="130" description="Fixed-point iterations of the last internal step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="saturated" valueReference="150" description="Whether the law&apos;s command at this point is beyond canardLimit (beta and beta_hold are then clipped and the loop&apos;s integral held); false without a limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="stage" valueReference="131" description="Flight stage of the last internal step" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="Stage"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 39 40 41 55 56 57 58 59"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
