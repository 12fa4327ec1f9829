<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RocketPlant" instantiationToken="{6c7d9d21-71ff-c0d7-c2ec-a52cff198d66}" description="The canard rocket flown forward in time (planar rigid body: position, speed, flight-path angle, attitude, pitch rate) under a canard deflection from outside" version="0.2.0" generationTool="fmi-export (rocket-guidance workspace)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="RocketPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <EnumerationType name="Atmosphere">
      <Item name="paper" value="1" description="The paper&apos;s exponential density and linear sound speed, eqs. (28)-(29)"/>
      <Item name="isa76" value="2" description="The U.S. Standard Atmosphere 1976"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls, bad parameters or tables, failed steps"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded steps, with the time and the reason"/>
    <Category name="logPlant" description="Plant trace: position, deviation and incidence after each step"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="25" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="theta" valueReference="1" description="Angle of the commanded line above the horizontal (-90 deg &lt; theta &lt; 90 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-1.5707963267948963" max="1.5707963267948963" start="0.2617993877991494"/>
    <Float64 name="h0" valueReference="2" description="Altitude of the line at x = 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="1000.0"/>
    <Float64 name="x0" valueReference="3" description="Initial distance along the line" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="V0" valueReference="4" description="Initial speed (V0 &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="5e-324" start="900.0"/>
    <Float64 name="q0" valueReference="5" description="Initial pitch rate at t = 0 (d(alpha)/dt on the straight line; d(alpha)/dt + kappa V on a path)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="eps0" valueReference="6" description="Initial pitch acceleration at t = 0 (d2(alpha)/dt2 on the straight line; plus d2(gamma)/dt2 on a path)" causality="parameter" variability="fixed" initial="exact" unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    <Float64 name="T0" valueReference="7" description="Full thrust (T0 &gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" start="23000.0"/>
    <Float64 name="t_a" valueReference="8" description="Burn time, tail-off included (t_a &gt; 0); the mass table must cover [0, t_a]" causality="parameter" variability="fixed" initial="exact" unit="s" min="5e-324" start="3.0"/>
    <Float64 name="t_tr" valueReference="9" description="Duration of the linear thrust tail-off (0 &lt;= t_tr &lt;= t_a)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.4"/>
    <Float64 name="m0" valueReference="10" description="Initial mass (m0 &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5e-324" start="600.0"/>
    <Float64 name="m_f" valueReference="11" description="Mass after burn-out (0 &lt; m_f &lt;= m0)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5e-324" start="400.0"/>
    <Float64 name="S" valueReference="12" description="Reference area of the aerodynamic coefficients (S &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="5e-324" start="1.0"/>
    <Float64 name="l" valueReference="13" description="Reference length of the moment coefficients (l &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="5e-324" start="0.7"/>
    <Float64 name="g" valueReference="14" description="Gravity (g &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="5e-324" start="9.80665"/>
    <Float64 name="dt" valueReference="15" description="Largest internal step (dt &gt; 0); each communication step is split into steps no larger than this" causality="parameter" variability="fixed" initial="exact" unit="s" min="5e-324" start="0.001"/>
    <Float64 name="cd0Factor" valueReference="40" description="Factor on the CD0 column of the aerodynamic table (dispersion, model error)" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="claFactor" valueReference="41" description="Factor on the CLa column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="clbFactor" valueReference="42" description="Factor on the CLb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="cmaFactor" valueReference="43" description="Factor on the Cma column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="cmbFactor" valueReference="44" description="Factor on the Cmb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="cmqFactor" valueReference="45" description="Factor on the Cmq column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="JFactor" valueReference="46" description="Factor on the J column of the mass table (JFactor &gt; 0)" causality="parameter" variability="fixed" initial="exact" min="5e-324" start="1.0"/>
    <Float64 name="xiFactor" valueReference="47" description="Factor on the xi column of the mass table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Enumeration name="atmosphere" valueReference="101" description="Atmosphere model: paper (eqs. 28-29) or isa76 (U.S. Standard Atmosphere 1976)" causality="parameter" variability="fixed" initial="exact" declaredType="Atmosphere" start="1"/>
    <String name="aeroTable" valueReference="201" description="Aerodynamic table CSV (header mach,CD0,kD,CDfd,CLa,CLb,Cma,Cmb,Cmq; Mach strictly increasing, at least 4 rows; outside its Mach range the end values are held): a path, absolute or relative to the resources folder (the working directory for the command line)" causality="parameter" variability="fixed" initial="exact">
      <Start value="aero.csv"/>
    </String>
    <String name="massTable" valueReference="202" description="Mass-properties table CSV (header t,J,xi; t strictly increasing, at least 4 rows, covering [0, t_a]): a path, absolute or relative to the resources folder (the working directory for the command line)" causality="parameter" variability="fixed" initial="exact">
      <Start value="mass.csv"/>
    </String>
    <String name="pathTable" valueReference="203" description="Commanded path CSV (header s,theta: arc length in m from the start of the path at altitude h0, the first row at s = 0, and the path angle in rad, -90 deg &lt; theta &lt; 90 deg; s strictly increasing, at least 4 rows; splined, straight beyond the last row; overrides theta), or empty for the straight line at theta; path.csv in the resources is the example pitch-over" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="windTable" valueReference="204" description="Wind profile CSV (header h,w_x,w_z: altitude in m, strictly increasing, at least 4 rows; the wind&apos;s horizontal component along the downrange direction and its vertical one, m/s, positive downrange and upward; splined in h, the end rows held beyond), or empty for still air; wind.csv in the resources is the example shear" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="thrustTable" valueReference="205" description="Thrust curve: a RASP .eng motor file (by its extension) or a CSV with header t,T (time in s from 0, thrust in N &gt;= 0, at least 2 rows), linear between its points, zero after the last, which ends the burn (T0, t_a and t_tr are then unused; the mass falls with the impulse from m0 to m_f); or empty for the law of T0, t_a, t_tr; motor.eng in the resources is a notional progressive-regressive motor" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="thrustFactor" valueReference="16" description="Multiplicative thrust error of the real rocket (&gt;= 0; 1 = nominal)" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1.0"/>
    <Float64 name="thrustScale" valueReference="60" description="Motor-to-motor thrust factor (&gt;= 0; 1 = nominal), multiplying thrustFactor: a dispersion&apos;s" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1.0"/>
    <Float64 name="servoFrequency" valueReference="61" description="Natural frequency of the canard servo, a second-order lag from the command to the deflection flown (&gt;= 0; 0 = ideal: the deflection is the command): RocketPlant flies it; RocketGuidance, told of it, sends the command whose servo response is the law&apos;s deflection, beta + (2 zeta/omega) beta&apos; + beta&apos;&apos;/omega^2, and beta_hold that command&apos;s mean" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="0.0"/>
    <Float64 name="servoDamping" valueReference="62" description="Damping ratio zeta of the canard servo (&gt; 0; used when servoFrequency &gt; 0)" causality="parameter" variability="fixed" initial="exact" min="5e-324" start="0.7"/>
    <Float64 name="servoRateLimit" valueReference="63" description="Largest deflection rate of the canard servo (&gt;= 0; 0 = none): RocketPlant&apos;s servo moves no faster (with servoFrequency &gt; 0); RocketGuidance warns, once per episode, where the law&apos;s beta changes faster (the servo cannot follow; the command is not changed)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    <Float64 name="canardLimit" valueReference="64" description="Largest canard deflection, either side (&gt;= 0; 0 = none): RocketPlant clips its command there and its deflection stops there; RocketGuidance, where the law asks for more, clips beta and beta_hold there, holds the loop&apos;s integral, logs a warning once and sets saturated" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    <Float64 name="gammaError0" valueReference="65" description="Launch error: the flight-path angle at t = 0 minus the path&apos;s" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="pitchError0" valueReference="66" description="Launch error: the pitch attitude at t = 0 minus the law&apos;s (the path&apos;s angle plus its trimmed incidence)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tipOffRate" valueReference="67" description="Launch error: the pitch rate at t = 0 added to q0 (tip-off)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="thrustAngle" valueReference="68" description="Thrust misalignment in the plane of flight, positive towards the body&apos;s upper side (|thrustAngle| &lt; 90 deg): a nose-down moment nozzleArm T sin(thrustAngle)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-1.5707963267948963" max="1.5707963267948963" start="0.0"/>
    <Float64 name="nozzleArm" valueReference="69" description="Distance of the nozzle aft of the centre of mass, the misaligned thrust&apos;s arm" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="w_x" valueReference="70" description="Wind added to windTable&apos;s, horizontal component along the downrange direction (gusts, turbulence, a measured wind from another unit), held over each communication step: RocketPlant flies in it, RocketGuidance&apos;s law from the start of each step" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="w_z" valueReference="71" description="Wind added to windTable&apos;s, vertical component (positive upward), held over each communication step, as w_x" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="beta" valueReference="20" description="Canard deflection: held constant over each communication step, or, with its first and second derivatives set (FMI 2.0&apos;s input derivatives), the polynomial they give over that step; with FMI 3.0&apos;s intermediate update, also set at each internal substep" causality="input" variability="continuous" intermediateUpdate="true" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="x" valueReference="30" description="Distance along the commanded path of the foot of the normal from the rocket (= pathDistance; the guidance&apos;s x_in)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="V" valueReference="31" description="Ground speed" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="h" valueReference="32" description="Altitude" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="gamma" valueReference="33" description="Ground flight-path angle above the horizontal" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="alpha" valueReference="34" description="Incidence to the air: pitch attitude minus the air-relative flight-path angle (minus gamma in still air)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="q" valueReference="35" description="Pitch rate" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="deviation" valueReference="36" description="Signed normal distance from the commanded path, positive to the left of the direction of flight (above a climbing path)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pathDistance" valueReference="37" description="Arc length along the commanded path of the foot of the normal from the rocket" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="downrange" valueReference="38" description="Horizontal distance from the start of the path" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="mach" valueReference="39" description="Mach number: airspeed over the speed of sound at the altitude, in the atmosphere model" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="airspeed" valueReference="80" description="Airspeed: the speed relative to the air (V in still air)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="beta_actual" valueReference="81" description="Canard deflection flown: the servo&apos;s output (the command beta, clipped at canardLimit, with an ideal servo)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <UInt64 name="aero.n" valueReference="300" description="Rows of the aerodynamic table given as the aero.* arrays (FMI 3.0, set in configuration mode)" causality="structuralParameter" variability="fixed" initial="exact" min="4" max="100000" start="29"/>
    <Float64 name="aero.mach" valueReference="301" description="Aerodynamic table as arrays: Mach number (strictly increasing, &gt;= 0)" causality="parameter" variability="fixed" initial="exact" start="0.3 0.4 0.5 0.6 0.7 0.8 0.85 0.9 0.95 1.0 1.05 1.1 1.15 1.2 1.25 1.4 1.6 1.8 2.0 2.25 2.5 2.75 3.0 3.25 3.5 3.75 4.0 4.25 4.5">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.CD0" valueReference="302" description="Aerodynamic table as arrays: zero-lift drag coefficient CD0" causality="parameter" variability="fixed" initial="exact" start="0.0300317 0.0305125 0.0314582 0.0328087 0.0345342 0.0366185 0.037792 0.0402821 0.0447667 0.0504174 0.0564059 0.0619043 0.0660843 0.0681181 0.0671775 0.0603944 0.0539693 0.0492447 0.0455813 0.0419898 0.0391516 0.0368437 0.0349263 0.0333063 0.0319187 0.030717 0.0296664 0.0287404 0.0279186">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.kD" valueReference="303" description="Aerodynamic table as arrays: induced-drag factor kD, 1/rad" causality="parameter" variability="fixed" initial="exact" start="0.98557 0.991262 0.998841 1.00854 1.02067 1.03571 1.04452 1.06555 1.10489 1.15475 1.20736 1.25494 1.28971 1.30389 1.2897 1.18258 1.05713 0.961623 0.887499 0.815234 0.758512 0.712655 0.674718 0.642756 0.615422 0.591757 0.571051 0.552771 0.536508">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.CDfd" valueReference="304" description="Aerodynamic table as arrays: canard drag factor CDfd, 1/rad" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.CLa" valueReference="305" description="Aerodynamic table as arrays: lift slope CLa, 1/rad" causality="parameter" variability="fixed" initial="exact" start="0.98557 0.991262 0.998841 1.00854 1.02067 1.03571 1.04452 1.06555 1.10489 1.15475 1.20736 1.25494 1.28971 1.30389 1.2897 1.18258 1.05713 0.961623 0.887499 0.815234 0.758512 0.712655 0.674718 0.642756 0.615422 0.591757 0.571051 0.552771 0.536508">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.CLb" valueReference="306" description="Aerodynamic table as arrays: canard lift slope CLb, 1/rad" causality="parameter" variability="fixed" initial="exact" start="0.159954 0.161691 0.164031 0.167071 0.170953 0.175889 0.178848 0.184298 0.193157 0.203627 0.213911 0.222215 0.22674 0.225691 0.217271 0.18479 0.155157 0.134607 0.119349 0.104893 0.0937793 0.08492 0.0776663 0.0716031 0.0664504 0.0620118 0.0581448 0.0547431 0.0517259">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.Cma" valueReference="307" description="Aerodynamic table as arrays: moment slope Cma about F, 1/rad" causality="parameter" variability="fixed" initial="exact" start="0.155938 0.15395 0.151397 0.148294 0.14468 0.140646 0.138528 0.123751 0.0876152 0.0359249 -0.024947 -0.0875534 -0.143284 -0.182689 -0.196228 -0.146452 -0.0577641 0.0170391 0.0775936 0.13815 0.186522 0.226086 0.259087 0.287066 0.31111 0.332011 0.350356 0.366596 0.381079">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.Cmb" valueReference="308" description="Aerodynamic table as arrays: canard moment slope Cmb about F, 1/rad" causality="parameter" variability="fixed" initial="exact" start="0.337046 0.340706 0.345638 0.352043 0.360223 0.370623 0.376858 0.387947 0.4055 0.425849 0.445394 0.460643 0.468208 0.464763 0.446957 0.380139 0.31918 0.276905 0.245517 0.21578 0.192917 0.174693 0.159771 0.147298 0.136698 0.127567 0.119612 0.112614 0.106408">
      <Dimension valueReference="300"/>
    </Float64>
    <Float64 name="aero.Cmq" valueReference="309" description="Aerodynamic table as arrays: pitch damping Cmq, per unit q l/(2V)" causality="parameter" variability="fixed" initial="exact" start="-7.68587 -7.7301 -7.78885 -7.86372 -7.957 -8.07182 -8.13864 -8.33741 -8.74544 -9.29226 -9.90331 -10.4954 -10.9752 -11.242 -11.193 -10.2778 -9.14356 -8.26504 -7.57808 -6.90523 -6.37536 -5.94605 -5.59033 -5.29027 -5.03343 -4.81088 -4.61604 -4.44394 -4.29076">
      <Dimension valueReference="300"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="80" dependencies=""/>
    <Output valueReference="81" dependencies=""/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 204 205 16 60 61 62 63 64 65 66 67 68 69 300 301 302 303 304 305 306 307 308 309"/>
  </ModelStructure>
</fmiModelDescription>
