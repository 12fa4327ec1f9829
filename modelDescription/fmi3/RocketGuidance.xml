<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RocketGuidance" instantiationToken="{43d65b34-12cf-df69-4616-9c690d9f48f0}" description="Command law of a canard rocket on a straight line (A. Codoban&apos;s method) or a curved path through the atmosphere: the canard deflection beta(t), incidence alpha(t) and speed V(t) through the powered stage, the thrust tail-off and the coast" version="0.2.0" generationTool="fmi-export (rocket-guidance workspace)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="RocketGuidance" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="2" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <EnumerationType name="StateSource">
      <Item name="internal" value="1" description="The solver&apos;s own x and V"/>
      <Item name="measured" value="2" description="x and V taken from x_in and V_in at the start of each step"/>
    </EnumerationType>
    <EnumerationType name="LineFeedback">
      <Item name="off" value="1" description="The paper&apos;s feed-forward law (the inputs deviation_in, gamma_in are ignored)"/>
      <Item name="on" value="2" description="A curvature commanded on top of the path&apos;s from deviation_in, gamma_in and x_in at the start of each step"/>
    </EnumerationType>
    <EnumerationType name="Stage">
      <Item name="powered" value="1" description="Full thrust"/>
      <Item name="transition" value="2" description="Linear thrust tail-off"/>
      <Item name="coast" value="3" description="No thrust"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls, bad parameters or tables, failed steps"/>
    <Category name="logStatusWarning" description="Warnings: Mach outside the aerodynamic table, unknown log categories"/>
    <Category name="logStatusDiscard" description="Discarded steps: the solver stopped inside a step, with the time and the reason"/>
    <Category name="logSolver" description="Solver trace: alpha, beta, V, iterations and contraction estimate after each step"/>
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
    <Float64 name="alphaTolerance" valueReference="16" description="Stopping tolerance of the fixed-point iteration for alpha, the error bound of eq. (22) (alphaTolerance &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="5e-324" start="1e-12"/>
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
    <Enumeration name="stateSource" valueReference="102" description="internal: the solver&apos;s own x and V; measured: x and V reset to x_in and V_in at the start of each step" causality="parameter" variability="fixed" initial="exact" declaredType="StateSource" start="1"/>
    <Float64 name="x_in" valueReference="20" description="Measured distance along the path (RocketPlant&apos;s x, the arc length of the foot of the normal): the solver&apos;s x when stateSource = measured, and where the line feedback reads the path&apos;s angle when lineFeedback = on" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="V_in" valueReference="21" description="Measured speed, used only when stateSource = measured (&gt; 0)" causality="input" variability="continuous" unit="m/s" min="5e-324" start="900.0"/>
    <Float64 name="w_x" valueReference="70" description="Wind added to windTable&apos;s, horizontal component along the downrange direction (gusts, turbulence, a measured wind from another unit), held over each communication step: RocketPlant flies in it, RocketGuidance&apos;s law from the start of each step" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="w_z" valueReference="71" description="Wind added to windTable&apos;s, vertical component (positive upward), held over each communication step, as w_x" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Enumeration name="lineFeedback" valueReference="103" description="off: the paper&apos;s feed-forward law; on: the loop on the measured deviation (deviation_in, gamma_in, x_in) commands a curvature on top of the path&apos;s" causality="parameter" variability="fixed" initial="exact" declaredType="LineFeedback" start="1"/>
    <Float64 name="deviation_in" valueReference="22" description="Measured normal deviation from the path (RocketPlant&apos;s deviation, positive to the left of the direction of flight), used only when lineFeedback = on" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="gamma_in" valueReference="23" description="Measured flight-path angle (RocketPlant&apos;s gamma), used only when lineFeedback = on" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="lineBandwidth" valueReference="24" description="The loop&apos;s natural frequency omega, rad/s (&gt; 0); its command filter sits at 10 omega" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="5e-324" start="2.0"/>
    <Float64 name="lineDamping" valueReference="25" description="The loop&apos;s damping ratio zeta (&gt; 0)" causality="parameter" variability="fixed" initial="exact" min="5e-324" start="0.7"/>
    <Float64 name="lineIntegral" valueReference="26" description="The loop&apos;s integral pole a, rad/s (&gt;= 0; 0: no integral action)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" start="0.6666666666666666"/>
    <Float64 name="kappa_loop" valueReference="54" description="The loop&apos;s share of the curvature flown (kappa minus the path&apos;s), rad/m; 0 with lineFeedback = off" causality="output" variability="continuous" initial="calculated" unit="rad/m" displayUnit="deg/km"/>
    <Float64 name="alpha" valueReference="30" description="Incidence: angle from the velocity to the body axis, nose-up positive (in a wind, from the air-relative velocity)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="beta" valueReference="31" description="Canard deflection that keeps the rocket on the path: the command (through the servo of servoFrequency, fed forward; clipped at canardLimit)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="V" valueReference="32" description="Speed" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x" valueReference="33" description="Distance along the path (arc length from its start)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="h" valueReference="34" description="Altitude (h0 + x sin(theta) on the straight line)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="mach" valueReference="35" description="Mach number (of the airspeed in a wind)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="q" valueReference="36" description="Pitch rate d(alpha)/dt + d(gamma)/dt (d(alpha)/dt on the straight line)" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="thrust" valueReference="37" description="Thrust (at a breakpoint, the left limit)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="mass" valueReference="38" description="Mass" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="gamma" valueReference="50" description="Flight-path angle above the horizontal: the path&apos;s angle theta(x)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="kappa" valueReference="51" description="Curvature of the path at x, d(theta)/ds, positive turning upward (0 on the straight line)" causality="output" variability="continuous" initial="calculated" unit="rad/m" displayUnit="deg/km"/>
    <Float64 name="beta_hold" valueReference="53" description="For masters that hold inputs over a step: the mean of the command beta over the next communication step (of size holdStep, or the last step&apos;s), from the solver&apos;s own look-ahead; hold this at the plant" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="canardLimit" valueReference="64" description="Largest canard deflection, either side (&gt;= 0; 0 = none): RocketPlant clips its command there and its deflection stops there; RocketGuidance, where the law asks for more, clips beta and beta_hold there, holds the loop&apos;s integral, logs a warning once and sets saturated" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    <Float64 name="servoFrequency" valueReference="61" description="Natural frequency of the canard servo, a second-order lag from the command to the deflection flown (&gt;= 0; 0 = ideal: the deflection is the command): RocketPlant flies it; RocketGuidance, told of it, sends the command whose servo response is the law&apos;s deflection, beta + (2 zeta/omega) beta&apos; + beta&apos;&apos;/omega^2, and beta_hold that command&apos;s mean" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.0" start="0.0"/>
    <Float64 name="servoDamping" valueReference="62" description="Damping ratio zeta of the canard servo (&gt; 0; used when servoFrequency &gt; 0)" causality="parameter" variability="fixed" initial="exact" min="5e-324" start="0.7"/>
    <Float64 name="servoRateLimit" valueReference="63" description="Largest deflection rate of the canard servo (&gt;= 0; 0 = none): RocketPlant&apos;s servo moves no faster (with servoFrequency &gt; 0); RocketGuidance warns, once per episode, where the law&apos;s beta changes faster (the servo cannot follow; the command is not changed)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    <Float64 name="holdStep" valueReference="19" description="The communication step beta_hold averages over, s (&gt;= 0; 0: the size of the last communication step, and before the first one the default experiment&apos;s step)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.0"/>
    <Float64 name="downrange" valueReference="52" description="Horizontal distance from the start of the path" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Int32 name="iterations" valueReference="130" description="Fixed-point iterations of the last internal step" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="saturated" valueReference="150" description="Whether the law&apos;s command at this point is beyond canardLimit (beta and beta_hold are then clipped and the loop&apos;s integral held); false without a limit" causality="output" variability="discrete" initial="calculated"/>
    <Enumeration name="stage" valueReference="131" description="Flight stage of the last internal step" causality="output" variability="discrete" initial="calculated" declaredType="Stage"/>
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
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="130" dependencies=""/>
    <Output valueReference="150" dependencies=""/>
    <Output valueReference="131" dependencies=""/>
    <InitialUnknown valueReference="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
    <InitialUnknown valueReference="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 40 41 42 43 44 45 46 47 101 201 202 203 204 205 102 103 24 25 26 64 61 62 63 19 300 301 302 303 304 305 306 307 308 309"/>
  </ModelStructure>
</fmiModelDescription>
