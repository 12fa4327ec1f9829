<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RocketPlant" instantiationToken="{86583f1d-2b99-ecf9-e9d4-2bc43984a8b2}" description="The canard rocket flown forward in time (planar rigid body: position, speed, flight-path angle, attitude, pitch rate) under a canard deflection from outside" version="0.1.0" generationTool="fmi3-slave (rocket-guidance workspace)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="RocketPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="theta" valueReference="1" description="Angle of the commanded line above the horizontal (-90 deg &lt; theta &lt; 90 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.2617993877991494"/>
    <Float64 name="h0" valueReference="2" description="Altitude of the line at x = 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="1000.0"/>
    <Float64 name="x0" valueReference="3" description="Initial distance along the line" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="V0" valueReference="4" description="Initial speed (V0 &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="900.0"/>
    <Float64 name="q0" valueReference="5" description="Initial pitch rate at t = 0 (d(alpha)/dt on the straight line; d(alpha)/dt + kappa V on a path)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="eps0" valueReference="6" description="Initial pitch acceleration at t = 0 (d2(alpha)/dt2 on the straight line; plus d2(gamma)/dt2 on a path)" causality="parameter" variability="fixed" initial="exact" unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    <Float64 name="T0" valueReference="7" description="Full thrust (T0 &gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="N" start="23000.0"/>
    <Float64 name="t_a" valueReference="8" description="Burn time, tail-off included (t_a &gt; 0); the mass table must cover [0, t_a]" causality="parameter" variability="fixed" initial="exact" unit="s" start="3.0"/>
    <Float64 name="t_tr" valueReference="9" description="Duration of the linear thrust tail-off (0 &lt;= t_tr &lt;= t_a)" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.4"/>
    <Float64 name="m0" valueReference="10" description="Initial mass (m0 &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="600.0"/>
    <Float64 name="m_f" valueReference="11" description="Mass after burn-out (0 &lt; m_f &lt;= m0)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="400.0"/>
    <Float64 name="S" valueReference="12" description="Reference area of the aerodynamic coefficients (S &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m2" start="1.0"/>
    <Float64 name="l" valueReference="13" description="Reference length of the moment coefficients (l &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.7"/>
    <Float64 name="g" valueReference="14" description="Gravity (g &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.80665"/>
    <Float64 name="dt" valueReference="15" description="Largest internal step (dt &gt; 0); each communication step is split into steps no larger than this" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.001"/>
    <Float64 name="cd0Factor" valueReference="40" description="Factor on the CD0 column of the aerodynamic table (dispersion, model error)" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="claFactor" valueReference="41" description="Factor on the CLa column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="clbFactor" valueReference="42" description="Factor on the CLb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="cmaFactor" valueReference="43" description="Factor on the Cma column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="cmbFactor" valueReference="44" description="Factor on the Cmb column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="cmqFactor" valueReference="45" description="Factor on the Cmq column of the aerodynamic table" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="JFactor" valueReference="46" description="Factor on the J column of the mass table (JFactor &gt; 0)" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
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
    <Float64 name="thrustFactor" valueReference="16" description="Multiplicative thrust error of the real rocket (&gt;= 0; 1 = nominal)" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="beta" valueReference="20" description="Canard deflection: held constant over each communication step, or, with its derivatives set (fmi2SetRealInputDerivatives, orders 1 and 2), the polynomial they give over that step" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="x" valueReference="30" description="Distance along the commanded path of the foot of the normal from the rocket (= pathDistance; the guidance&apos;s x_in)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="V" valueReference="31" description="Speed" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="h" valueReference="32" description="Altitude" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="gamma" valueReference="33" description="Flight-path angle above the horizontal" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="alpha" valueReference="34" description="Incidence: pitch attitude minus flight-path angle" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="q" valueReference="35" description="Pitch rate" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="deviation" valueReference="36" description="Signed normal distance from the commanded path, positive to the left of the direction of flight (above a climbing path)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pathDistance" valueReference="37" description="Arc length along the commanded path of the foot of the normal from the rocket" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="downrange" valueReference="38" description="Horizontal distance from the start of the path" causality="output" variability="continuous" initial="calculated" unit="m"/>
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
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
    <InitialUnknown valueReference="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 40 41 42 43 44 45 46 47 101 201 202 203 16"/>
  </ModelStructure>
</fmiModelDescription>
