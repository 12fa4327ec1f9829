<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RocketPlant" guid="{6c7d9d21-71ff-c0d7-c2ec-a52cff198d66}" description="The canard rocket flown forward in time (planar rigid body: position, speed, flight-path angle, attitude, pitch rate) under a canard deflection from outside" version="0.2.0" generationTool="fmi-export (rocket-guidance workspace)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RocketPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls, bad parameters or tables, failed steps"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded steps, with the time and the reason"/>
    <Category name="logPlant" description="Plant trace: position, deviation and incidence after each step"/>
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
    <ScalarVariable name="cd0Factor" valueReference="40" description="Factor on the CD0 column of the aerodynamic table (dispersion, model error)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="claFactor" valueReference="41" description="Factor on the CLa column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="clbFactor" valueReference="42" description="Factor on the CLb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cmaFactor" valueReference="43" description="Factor on the Cma column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cmbFactor" valueReference="44" description="Factor on the Cmb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cmqFactor" valueReference="45" description="Factor on the Cmq column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="JFactor" valueReference="46" description="Factor on the J column of the mass table (JFactor &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="1.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="xiFactor" valueReference="47" description="Factor on the xi column of the mass table" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="atmosphere" valueReference="101" description="Atmosphere model: paper (eqs. 28-29) or isa76 (U.S. Standard Atmosphere 1976)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Atmosphere" start="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="aeroTable" valueReference="201" description="Aerodynamic table CSV (header mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq; Mach strictly increasing, at least 4 rows; outside its Mach range the end values are held): a path, absolute or relative to the resources folder (the working directory for the command line)" causality="parameter" variability="fixed" initial="exact">
      <String start="aero.csv"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="massTable" valueReference="202" description="Mass-properties table CSV (header t,J,xi; t strictly increasing, at least 4 rows, covering [0, t_a]): a path, absolute or relative to the resources folder (the working directory for the command line)" causality="parameter" variability="fixed" initial="exact">
      <String start="mass.csv"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="pathTable" valueReference="203" description="Commanded path CSV (header s,theta: arc length in m from the start of the path at altitude h0, the first row at s = 0, and the path angle in rad, -90 deg &lt; theta &lt; 90 deg; s strictly increasing, at least 4 rows; splined, straight beyond the last row; overrides theta), or empty for the straight line at theta; path.csv in the resources is the example pitch-over" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="windTable" valueReference="204" description="Wind profile CSV (header h,w_x,w_z: altitude in m, strictly increasing, at least 4 rows; the wind&apos;s horizontal component along the downrange direction and its vertical one, m/s, positive downrange and upward; splined in h, the end rows held beyond), or empty for still air; wind.csv in the resources is the example shear" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="thrustTable" valueReference="205" description="Thrust curve: a RASP .eng motor file (by its extension) or a CSV with header t,T (time in s from 0, thrust in N &gt;= 0, at least 2 rows), linear between its points, zero after the last, which ends the burn (T0, t_a and t_tr are then unused; the mass falls with the impulse from m0 to m_f); or empty for the law of T0, t_a, t_tr; motor.eng in the resources is a notional progressive-regressive motor" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="thrustFactor" valueReference="16" description="Multiplicative thrust error of the real rocket (&gt;= 0; 1 = nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="thrustScale" valueReference="60" description="Motor-to-motor thrust factor (&gt;= 0; 1 = nominal), multiplying thrustFactor: a dispersion&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="servoFrequency" valueReference="61" description="Natural frequency of the canard servo, a second-order lag from the command to the deflection flown (&gt;= 0; 0 = ideal: the deflection is the command): RocketPlant flies it; RocketGuidance, told of it, sends the command whose servo response is the law&apos;s deflection, beta + (2 zeta/omega) beta&apos; + beta&apos;&apos;/omega^2, and beta_hold that command&apos;s mean" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="servoDamping" valueReference="62" description="Damping ratio zeta of the canard servo (&gt; 0; used when servoFrequency &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="0.7"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="servoRateLimit" valueReference="63" description="Largest deflection rate of the canard servo (&gt;= 0; 0 = none): RocketPlant&apos;s servo moves no faster (with servoFrequency &gt; 0); RocketGuidance warns, once per episode, where the law&apos;s beta changes faster (the servo cannot follow; the command is not changed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="canardLimit" valueReference="64" description="Largest canard deflection, either side (&gt;= 0; 0 = none): RocketPlant clips its command there and its deflection stops there; RocketGuidance, where the law asks for more, clips beta and beta_hold there, holds the loop&apos;s integral, logs a warning once and sets saturated" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="gammaError0" valueReference="65" description="Launch error: the flight-path angle at t = 0 minus the path&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="pitchError0" valueReference="66" description="Launch error: the pitch attitude at t = 0 minus the law&apos;s (the path&apos;s angle plus its trimmed incidence)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="tipOffRate" valueReference="67" description="Launch error: the pitch rate at t = 0 added to q0 (tip-off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="thrustAngle" valueReference="68" description="Thrust misalignment in the plane of flight, positive towards the body&apos;s upper side (|thrustAngle| &lt; 90 deg): a nose-down moment nozzleArm T sin(thrustAngle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948963" max="1.5707963267948963" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="nozzleArm" valueReference="69" description="Distance of the nozzle aft of the centre of mass, the misaligned thrust&apos;s arm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="w_x" valueReference="70" description="Wind added to windTable&apos;s, horizontal component along the downrange direction (gusts, turbulence, a measured wind from another unit), held over each communication step: RocketPlant flies in it, RocketGuidance&apos;s law from the start of each step" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="w_z" valueReference="71" description="Wind added to windTable&apos;s, vertical component (positive upward), held over each communication step, as w_x" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="beta" valueReference="20" description="Canard deflection: held constant over each communication step, or, with its first and second derivatives set (FMI 2.0&apos;s input derivatives), the polynomial they give over that step; with FMI 3.0&apos;s intermediate update, also set at each internal substep" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="x" valueReference="30" description="Distance along the commanded path of the foot of the normal from the rocket (= pathDistance; the guidance&apos;s x_in)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="V" valueReference="31" description="Ground speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="h" valueReference="32" description="Altitude" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="gamma" valueReference="33" description="Ground flight-path angle above the horizontal" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="alpha" valueReference="34" description="Incidence to the air: pitch attitude minus the air-relative flight-path angle (minus gamma in still air)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q" valueReference="35" description="Pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="deviation" valueReference="36" description="Signed normal distance from the commanded path, positive to the left of the direction of flight (above a climbing path)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="pathDistance" valueReference="37" description="Arc length along the commanded path of the foot of the normal from the rocket" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="downrange" valueReference="38" description="Horizontal distance from the start of the path" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="mach" valueReference="39" description="Mach number: airspeed over the speed of sound at the altitude, in the atmosphere model" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="airspeed" valueReference="80" description="Airspeed: the speed relative to the air (V in still air)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="beta_actual" valueReference="81" description="Canard deflection flown: the servo&apos;s output (the command beta, clipped at canardLimit, with an ideal servo)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="55" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
