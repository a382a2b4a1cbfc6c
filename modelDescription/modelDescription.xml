<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="railtwin" guid="{8afb0a77-a08e-c8e4-f7d1-19f1954d749b}" description="Metro vehicle (10 DOF) on a direct-fixation track with failed rail fasteners: Euler-Bernoulli rail of Hermite elements on discrete fasteners, Hertz contact, Newmark-beta (Wang, Mao &amp; Hu 2015, corrected as in docs/model.md)" version="0.1.0" generationTool="railtwin-fmu (generated from fmu/src/variables.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="railtwin" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="km/h">
      <BaseUnit m="1" s="-1" factor="0.2777777777777778"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="N/m1.5"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, early stops, state save and restore"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (the model cannot go on)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always passed to the logger)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always passed to the logger)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4.5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="run.speed_kmh" valueReference="0" description="Constant vehicle speed (paper Section 5: 80 km/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="km/h" min="2.2250738585072014e-308" start="80"/>
    </ScalarVariable>
    <ScalarVariable name="run.x_front_start_m" valueReference="1" description="Position of the leading wheelset at the start time (x = 0 in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="run.dt_s" valueReference="2" description="Internal Newmark time step: a communication step is sub-stepped with it, landing on the communication point (within 1e-6 of it); no internal step is shorter than 1 % of it (a shorter rest is folded into the last step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="2.2250738585072014e-308" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="run.tolerance_m" valueReference="3" description="Convergence tolerance of the wheel/rail coupling iteration (paper Eq. 21: 1e-6 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="run.max_iterations" valueReference="4" description="Largest number of coupling iterations in one time step; more ends the run (fmi2Discard)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="run.gravity_m_s2" valueReference="5" description="Gravitational acceleration (docs/model.md: 9.8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="2.2250738585072014e-308" start="9.8"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.carbody_mass_kg" valueReference="6" description="Car body mass m_v (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="2.2250738585072014e-308" start="21800"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_mass_kg" valueReference="7" description="Mass of one bogie m_t (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="2.2250738585072014e-308" start="1300"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelset_mass_kg" valueReference="8" description="Mass of one wheelset m_w (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="2.2250738585072014e-308" start="900"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.carbody_pitch_inertia_kg_m2" valueReference="9" description="Car body pitch moment of inertia I_v (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="2.2250738585072014e-308" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_pitch_inertia_kg_m2" valueReference="10" description="Bogie pitch moment of inertia I_t (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="2.2250738585072014e-308" start="800"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary_stiffness_n_per_m" valueReference="11" description="Primary suspension stiffness k_p per wheelset (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="2.2250738585072014e-308" start="1400000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary_stiffness_n_per_m" valueReference="12" description="Secondary suspension stiffness k_s per bogie (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="2.2250738585072014e-308" start="480000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.primary_damping_n_s_per_m" valueReference="13" description="Primary suspension damping c_p per wheelset (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="30000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.secondary_damping_n_s_per_m" valueReference="14" description="Secondary suspension damping c_s per bogie (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="160000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.bogie_half_spacing_m" valueReference="15" description="Half the distance between the bogie centres l_t (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="6.3"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.axle_half_spacing_m" valueReference="16" description="Half the axle distance of a bogie l_w (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="track.x_start_m" valueReference="17" description="Position of the rail&apos;s first (clamped) end; must lie on the node grid" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-39.8"/>
    </ScalarVariable>
    <ScalarVariable name="track.x_end_m" valueReference="18" description="Position of the rail&apos;s last (clamped) end; must lie on the node grid. The vehicle reaching it ends the run (fmi2Discard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="125.2"/>
    </ScalarVariable>
    <ScalarVariable name="track.first_fastener_x_m" valueReference="19" description="Origin of the fastener grid: fasteners sit at first_fastener_x_m + k * fastener_spacing_m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-39.8"/>
    </ScalarVariable>
    <ScalarVariable name="track.elements_per_spacing" valueReference="20" description="Rail beam elements per fastener spacing (1 = the paper&apos;s mesh)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_mass_kg_per_m" valueReference="21" description="Rail mass per unit length m_r (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="2.2250738585072014e-308" start="60.64"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_youngs_modulus_pa" valueReference="22" description="Young&apos;s modulus of the rail E_r (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="2.2250738585072014e-308" start="206000000000"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_second_moment_m4" valueReference="23" description="Second moment of area of the rail I_r (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="2.2250738585072014e-308" start="0.00003217"/>
    </ScalarVariable>
    <ScalarVariable name="track.fastener_spacing_m" valueReference="24" description="Fastener spacing l_s (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="2.2250738585072014e-308" start="0.625"/>
    </ScalarVariable>
    <ScalarVariable name="track.fastener_stiffness_n_per_m" valueReference="25" description="Stiffness of a healthy fastener k_f (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="16256000"/>
    </ScalarVariable>
    <ScalarVariable name="track.fastener_damping_n_s_per_m" valueReference="26" description="Damping of a healthy fastener c_f (Table 2, unit corrected to N s/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="contact.hertz_constant_n_per_m1_5" valueReference="27" description="Hertz contact constant C_H (Eq. 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="2.2250738585072014e-308" start="93700000000"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[1]" valueReference="28" description="Invalidation factor of fastener 1 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[2]" valueReference="29" description="Invalidation factor of fastener 2 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[3]" valueReference="30" description="Invalidation factor of fastener 3 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[4]" valueReference="31" description="Invalidation factor of fastener 4 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[5]" valueReference="32" description="Invalidation factor of fastener 5 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[6]" valueReference="33" description="Invalidation factor of fastener 6 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[7]" valueReference="34" description="Invalidation factor of fastener 7 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[8]" valueReference="35" description="Invalidation factor of fastener 8 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[9]" valueReference="36" description="Invalidation factor of fastener 9 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[10]" valueReference="37" description="Invalidation factor of fastener 10 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[11]" valueReference="38" description="Invalidation factor of fastener 11 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[12]" valueReference="39" description="Invalidation factor of fastener 12 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[13]" valueReference="40" description="Invalidation factor of fastener 13 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[14]" valueReference="41" description="Invalidation factor of fastener 14 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[15]" valueReference="42" description="Invalidation factor of fastener 15 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[16]" valueReference="43" description="Invalidation factor of fastener 16 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[17]" valueReference="44" description="Invalidation factor of fastener 17 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[18]" valueReference="45" description="Invalidation factor of fastener 18 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[19]" valueReference="46" description="Invalidation factor of fastener 19 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[20]" valueReference="47" description="Invalidation factor of fastener 20 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[21]" valueReference="48" description="Invalidation factor of fastener 21 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[22]" valueReference="49" description="Invalidation factor of fastener 22 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[23]" valueReference="50" description="Invalidation factor of fastener 23 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[24]" valueReference="51" description="Invalidation factor of fastener 24 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[25]" valueReference="52" description="Invalidation factor of fastener 25 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[26]" valueReference="53" description="Invalidation factor of fastener 26 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[27]" valueReference="54" description="Invalidation factor of fastener 27 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[28]" valueReference="55" description="Invalidation factor of fastener 28 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[29]" valueReference="56" description="Invalidation factor of fastener 29 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[30]" valueReference="57" description="Invalidation factor of fastener 30 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[31]" valueReference="58" description="Invalidation factor of fastener 31 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[32]" valueReference="59" description="Invalidation factor of fastener 32 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[33]" valueReference="60" description="Invalidation factor of fastener 33 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[34]" valueReference="61" description="Invalidation factor of fastener 34 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[35]" valueReference="62" description="Invalidation factor of fastener 35 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[36]" valueReference="63" description="Invalidation factor of fastener 36 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[37]" valueReference="64" description="Invalidation factor of fastener 37 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[38]" valueReference="65" description="Invalidation factor of fastener 38 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[39]" valueReference="66" description="Invalidation factor of fastener 39 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[40]" valueReference="67" description="Invalidation factor of fastener 40 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[41]" valueReference="68" description="Invalidation factor of fastener 41 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[42]" valueReference="69" description="Invalidation factor of fastener 42 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[43]" valueReference="70" description="Invalidation factor of fastener 43 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[44]" valueReference="71" description="Invalidation factor of fastener 44 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[45]" valueReference="72" description="Invalidation factor of fastener 45 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[46]" valueReference="73" description="Invalidation factor of fastener 46 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[47]" valueReference="74" description="Invalidation factor of fastener 47 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[48]" valueReference="75" description="Invalidation factor of fastener 48 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[49]" valueReference="76" description="Invalidation factor of fastener 49 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[50]" valueReference="77" description="Invalidation factor of fastener 50 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[51]" valueReference="78" description="Invalidation factor of fastener 51 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[52]" valueReference="79" description="Invalidation factor of fastener 52 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[53]" valueReference="80" description="Invalidation factor of fastener 53 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[54]" valueReference="81" description="Invalidation factor of fastener 54 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[55]" valueReference="82" description="Invalidation factor of fastener 55 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[56]" valueReference="83" description="Invalidation factor of fastener 56 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[57]" valueReference="84" description="Invalidation factor of fastener 57 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[58]" valueReference="85" description="Invalidation factor of fastener 58 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[59]" valueReference="86" description="Invalidation factor of fastener 59 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[60]" valueReference="87" description="Invalidation factor of fastener 60 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[61]" valueReference="88" description="Invalidation factor of fastener 61 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[62]" valueReference="89" description="Invalidation factor of fastener 62 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[63]" valueReference="90" description="Invalidation factor of fastener 63 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[64]" valueReference="91" description="Invalidation factor of fastener 64 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[65]" valueReference="92" description="Invalidation factor of fastener 65 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[66]" valueReference="93" description="Invalidation factor of fastener 66 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[67]" valueReference="94" description="Invalidation factor of fastener 67 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[68]" valueReference="95" description="Invalidation factor of fastener 68 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[69]" valueReference="96" description="Invalidation factor of fastener 69 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[70]" valueReference="97" description="Invalidation factor of fastener 70 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[71]" valueReference="98" description="Invalidation factor of fastener 71 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[72]" valueReference="99" description="Invalidation factor of fastener 72 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[73]" valueReference="100" description="Invalidation factor of fastener 73 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[74]" valueReference="101" description="Invalidation factor of fastener 74 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[75]" valueReference="102" description="Invalidation factor of fastener 75 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[76]" valueReference="103" description="Invalidation factor of fastener 76 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[77]" valueReference="104" description="Invalidation factor of fastener 77 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[78]" valueReference="105" description="Invalidation factor of fastener 78 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[79]" valueReference="106" description="Invalidation factor of fastener 79 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[80]" valueReference="107" description="Invalidation factor of fastener 80 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[81]" valueReference="108" description="Invalidation factor of fastener 81 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[82]" valueReference="109" description="Invalidation factor of fastener 82 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[83]" valueReference="110" description="Invalidation factor of fastener 83 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[84]" valueReference="111" description="Invalidation factor of fastener 84 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[85]" valueReference="112" description="Invalidation factor of fastener 85 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[86]" valueReference="113" description="Invalidation factor of fastener 86 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[87]" valueReference="114" description="Invalidation factor of fastener 87 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[88]" valueReference="115" description="Invalidation factor of fastener 88 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[89]" valueReference="116" description="Invalidation factor of fastener 89 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[90]" valueReference="117" description="Invalidation factor of fastener 90 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[91]" valueReference="118" description="Invalidation factor of fastener 91 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[92]" valueReference="119" description="Invalidation factor of fastener 92 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[93]" valueReference="120" description="Invalidation factor of fastener 93 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[94]" valueReference="121" description="Invalidation factor of fastener 94 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[95]" valueReference="122" description="Invalidation factor of fastener 95 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[96]" valueReference="123" description="Invalidation factor of fastener 96 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[97]" valueReference="124" description="Invalidation factor of fastener 97 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[98]" valueReference="125" description="Invalidation factor of fastener 98 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[99]" valueReference="126" description="Invalidation factor of fastener 99 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[100]" valueReference="127" description="Invalidation factor of fastener 100 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[101]" valueReference="128" description="Invalidation factor of fastener 101 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[102]" valueReference="129" description="Invalidation factor of fastener 102 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[103]" valueReference="130" description="Invalidation factor of fastener 103 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[104]" valueReference="131" description="Invalidation factor of fastener 104 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[105]" valueReference="132" description="Invalidation factor of fastener 105 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[106]" valueReference="133" description="Invalidation factor of fastener 106 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[107]" valueReference="134" description="Invalidation factor of fastener 107 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[108]" valueReference="135" description="Invalidation factor of fastener 108 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[109]" valueReference="136" description="Invalidation factor of fastener 109 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[110]" valueReference="137" description="Invalidation factor of fastener 110 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[111]" valueReference="138" description="Invalidation factor of fastener 111 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[112]" valueReference="139" description="Invalidation factor of fastener 112 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[113]" valueReference="140" description="Invalidation factor of fastener 113 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[114]" valueReference="141" description="Invalidation factor of fastener 114 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[115]" valueReference="142" description="Invalidation factor of fastener 115 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[116]" valueReference="143" description="Invalidation factor of fastener 116 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[117]" valueReference="144" description="Invalidation factor of fastener 117 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[118]" valueReference="145" description="Invalidation factor of fastener 118 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[119]" valueReference="146" description="Invalidation factor of fastener 119 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[120]" valueReference="147" description="Invalidation factor of fastener 120 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[121]" valueReference="148" description="Invalidation factor of fastener 121 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[122]" valueReference="149" description="Invalidation factor of fastener 122 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[123]" valueReference="150" description="Invalidation factor of fastener 123 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[124]" valueReference="151" description="Invalidation factor of fastener 124 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[125]" valueReference="152" description="Invalidation factor of fastener 125 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[126]" valueReference="153" description="Invalidation factor of fastener 126 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[127]" valueReference="154" description="Invalidation factor of fastener 127 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[128]" valueReference="155" description="Invalidation factor of fastener 128 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[129]" valueReference="156" description="Invalidation factor of fastener 129 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[130]" valueReference="157" description="Invalidation factor of fastener 130 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[131]" valueReference="158" description="Invalidation factor of fastener 131 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[132]" valueReference="159" description="Invalidation factor of fastener 132 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[133]" valueReference="160" description="Invalidation factor of fastener 133 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[134]" valueReference="161" description="Invalidation factor of fastener 134 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[135]" valueReference="162" description="Invalidation factor of fastener 135 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[136]" valueReference="163" description="Invalidation factor of fastener 136 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[137]" valueReference="164" description="Invalidation factor of fastener 137 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[138]" valueReference="165" description="Invalidation factor of fastener 138 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[139]" valueReference="166" description="Invalidation factor of fastener 139 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[140]" valueReference="167" description="Invalidation factor of fastener 140 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[141]" valueReference="168" description="Invalidation factor of fastener 141 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[142]" valueReference="169" description="Invalidation factor of fastener 142 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[143]" valueReference="170" description="Invalidation factor of fastener 143 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[144]" valueReference="171" description="Invalidation factor of fastener 144 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[145]" valueReference="172" description="Invalidation factor of fastener 145 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[146]" valueReference="173" description="Invalidation factor of fastener 146 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[147]" valueReference="174" description="Invalidation factor of fastener 147 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[148]" valueReference="175" description="Invalidation factor of fastener 148 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[149]" valueReference="176" description="Invalidation factor of fastener 149 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[150]" valueReference="177" description="Invalidation factor of fastener 150 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[151]" valueReference="178" description="Invalidation factor of fastener 151 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[152]" valueReference="179" description="Invalidation factor of fastener 152 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[153]" valueReference="180" description="Invalidation factor of fastener 153 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[154]" valueReference="181" description="Invalidation factor of fastener 154 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[155]" valueReference="182" description="Invalidation factor of fastener 155 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[156]" valueReference="183" description="Invalidation factor of fastener 156 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[157]" valueReference="184" description="Invalidation factor of fastener 157 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[158]" valueReference="185" description="Invalidation factor of fastener 158 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[159]" valueReference="186" description="Invalidation factor of fastener 159 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[160]" valueReference="187" description="Invalidation factor of fastener 160 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[161]" valueReference="188" description="Invalidation factor of fastener 161 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[162]" valueReference="189" description="Invalidation factor of fastener 162 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[163]" valueReference="190" description="Invalidation factor of fastener 163 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[164]" valueReference="191" description="Invalidation factor of fastener 164 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[165]" valueReference="192" description="Invalidation factor of fastener 165 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[166]" valueReference="193" description="Invalidation factor of fastener 166 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[167]" valueReference="194" description="Invalidation factor of fastener 167 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[168]" valueReference="195" description="Invalidation factor of fastener 168 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[169]" valueReference="196" description="Invalidation factor of fastener 169 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[170]" valueReference="197" description="Invalidation factor of fastener 170 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[171]" valueReference="198" description="Invalidation factor of fastener 171 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[172]" valueReference="199" description="Invalidation factor of fastener 172 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[173]" valueReference="200" description="Invalidation factor of fastener 173 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[174]" valueReference="201" description="Invalidation factor of fastener 174 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[175]" valueReference="202" description="Invalidation factor of fastener 175 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[176]" valueReference="203" description="Invalidation factor of fastener 176 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[177]" valueReference="204" description="Invalidation factor of fastener 177 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[178]" valueReference="205" description="Invalidation factor of fastener 178 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[179]" valueReference="206" description="Invalidation factor of fastener 179 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[180]" valueReference="207" description="Invalidation factor of fastener 180 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[181]" valueReference="208" description="Invalidation factor of fastener 181 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[182]" valueReference="209" description="Invalidation factor of fastener 182 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[183]" valueReference="210" description="Invalidation factor of fastener 183 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[184]" valueReference="211" description="Invalidation factor of fastener 184 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[185]" valueReference="212" description="Invalidation factor of fastener 185 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[186]" valueReference="213" description="Invalidation factor of fastener 186 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[187]" valueReference="214" description="Invalidation factor of fastener 187 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[188]" valueReference="215" description="Invalidation factor of fastener 188 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[189]" valueReference="216" description="Invalidation factor of fastener 189 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[190]" valueReference="217" description="Invalidation factor of fastener 190 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[191]" valueReference="218" description="Invalidation factor of fastener 191 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[192]" valueReference="219" description="Invalidation factor of fastener 192 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[193]" valueReference="220" description="Invalidation factor of fastener 193 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[194]" valueReference="221" description="Invalidation factor of fastener 194 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[195]" valueReference="222" description="Invalidation factor of fastener 195 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[196]" valueReference="223" description="Invalidation factor of fastener 196 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[197]" valueReference="224" description="Invalidation factor of fastener 197 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[198]" valueReference="225" description="Invalidation factor of fastener 198 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[199]" valueReference="226" description="Invalidation factor of fastener 199 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[200]" valueReference="227" description="Invalidation factor of fastener 200 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[201]" valueReference="228" description="Invalidation factor of fastener 201 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[202]" valueReference="229" description="Invalidation factor of fastener 202 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[203]" valueReference="230" description="Invalidation factor of fastener 203 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[204]" valueReference="231" description="Invalidation factor of fastener 204 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[205]" valueReference="232" description="Invalidation factor of fastener 205 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[206]" valueReference="233" description="Invalidation factor of fastener 206 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[207]" valueReference="234" description="Invalidation factor of fastener 207 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[208]" valueReference="235" description="Invalidation factor of fastener 208 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[209]" valueReference="236" description="Invalidation factor of fastener 209 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[210]" valueReference="237" description="Invalidation factor of fastener 210 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[211]" valueReference="238" description="Invalidation factor of fastener 211 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[212]" valueReference="239" description="Invalidation factor of fastener 212 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[213]" valueReference="240" description="Invalidation factor of fastener 213 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[214]" valueReference="241" description="Invalidation factor of fastener 214 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[215]" valueReference="242" description="Invalidation factor of fastener 215 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[216]" valueReference="243" description="Invalidation factor of fastener 216 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[217]" valueReference="244" description="Invalidation factor of fastener 217 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[218]" valueReference="245" description="Invalidation factor of fastener 218 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[219]" valueReference="246" description="Invalidation factor of fastener 219 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[220]" valueReference="247" description="Invalidation factor of fastener 220 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[221]" valueReference="248" description="Invalidation factor of fastener 221 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[222]" valueReference="249" description="Invalidation factor of fastener 222 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[223]" valueReference="250" description="Invalidation factor of fastener 223 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[224]" valueReference="251" description="Invalidation factor of fastener 224 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[225]" valueReference="252" description="Invalidation factor of fastener 225 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[226]" valueReference="253" description="Invalidation factor of fastener 226 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[227]" valueReference="254" description="Invalidation factor of fastener 227 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[228]" valueReference="255" description="Invalidation factor of fastener 228 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[229]" valueReference="256" description="Invalidation factor of fastener 229 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[230]" valueReference="257" description="Invalidation factor of fastener 230 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[231]" valueReference="258" description="Invalidation factor of fastener 231 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[232]" valueReference="259" description="Invalidation factor of fastener 232 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[233]" valueReference="260" description="Invalidation factor of fastener 233 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[234]" valueReference="261" description="Invalidation factor of fastener 234 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[235]" valueReference="262" description="Invalidation factor of fastener 235 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[236]" valueReference="263" description="Invalidation factor of fastener 236 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[237]" valueReference="264" description="Invalidation factor of fastener 237 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[238]" valueReference="265" description="Invalidation factor of fastener 238 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[239]" valueReference="266" description="Invalidation factor of fastener 239 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[240]" valueReference="267" description="Invalidation factor of fastener 240 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[241]" valueReference="268" description="Invalidation factor of fastener 241 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[242]" valueReference="269" description="Invalidation factor of fastener 242 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[243]" valueReference="270" description="Invalidation factor of fastener 243 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[244]" valueReference="271" description="Invalidation factor of fastener 244 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[245]" valueReference="272" description="Invalidation factor of fastener 245 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[246]" valueReference="273" description="Invalidation factor of fastener 246 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[247]" valueReference="274" description="Invalidation factor of fastener 247 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[248]" valueReference="275" description="Invalidation factor of fastener 248 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[249]" valueReference="276" description="Invalidation factor of fastener 249 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[250]" valueReference="277" description="Invalidation factor of fastener 250 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[251]" valueReference="278" description="Invalidation factor of fastener 251 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[252]" valueReference="279" description="Invalidation factor of fastener 252 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[253]" valueReference="280" description="Invalidation factor of fastener 253 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[254]" valueReference="281" description="Invalidation factor of fastener 254 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[255]" valueReference="282" description="Invalidation factor of fastener 255 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[256]" valueReference="283" description="Invalidation factor of fastener 256 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[257]" valueReference="284" description="Invalidation factor of fastener 257 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[258]" valueReference="285" description="Invalidation factor of fastener 258 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[259]" valueReference="286" description="Invalidation factor of fastener 259 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[260]" valueReference="287" description="Invalidation factor of fastener 260 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[261]" valueReference="288" description="Invalidation factor of fastener 261 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[262]" valueReference="289" description="Invalidation factor of fastener 262 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[263]" valueReference="290" description="Invalidation factor of fastener 263 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[264]" valueReference="291" description="Invalidation factor of fastener 264 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[265]" valueReference="292" description="Invalidation factor of fastener 265 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[266]" valueReference="293" description="Invalidation factor of fastener 266 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[267]" valueReference="294" description="Invalidation factor of fastener 267 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[268]" valueReference="295" description="Invalidation factor of fastener 268 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[269]" valueReference="296" description="Invalidation factor of fastener 269 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[270]" valueReference="297" description="Invalidation factor of fastener 270 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[271]" valueReference="298" description="Invalidation factor of fastener 271 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[272]" valueReference="299" description="Invalidation factor of fastener 272 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[273]" valueReference="300" description="Invalidation factor of fastener 273 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[274]" valueReference="301" description="Invalidation factor of fastener 274 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[275]" valueReference="302" description="Invalidation factor of fastener 275 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[276]" valueReference="303" description="Invalidation factor of fastener 276 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[277]" valueReference="304" description="Invalidation factor of fastener 277 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[278]" valueReference="305" description="Invalidation factor of fastener 278 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[279]" valueReference="306" description="Invalidation factor of fastener 279 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[280]" valueReference="307" description="Invalidation factor of fastener 280 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[281]" valueReference="308" description="Invalidation factor of fastener 281 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[282]" valueReference="309" description="Invalidation factor of fastener 282 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[283]" valueReference="310" description="Invalidation factor of fastener 283 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[284]" valueReference="311" description="Invalidation factor of fastener 284 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[285]" valueReference="312" description="Invalidation factor of fastener 285 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[286]" valueReference="313" description="Invalidation factor of fastener 286 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[287]" valueReference="314" description="Invalidation factor of fastener 287 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[288]" valueReference="315" description="Invalidation factor of fastener 288 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[289]" valueReference="316" description="Invalidation factor of fastener 289 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[290]" valueReference="317" description="Invalidation factor of fastener 290 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[291]" valueReference="318" description="Invalidation factor of fastener 291 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[292]" valueReference="319" description="Invalidation factor of fastener 292 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[293]" valueReference="320" description="Invalidation factor of fastener 293 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[294]" valueReference="321" description="Invalidation factor of fastener 294 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[295]" valueReference="322" description="Invalidation factor of fastener 295 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[296]" valueReference="323" description="Invalidation factor of fastener 296 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[297]" valueReference="324" description="Invalidation factor of fastener 297 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[298]" valueReference="325" description="Invalidation factor of fastener 298 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[299]" valueReference="326" description="Invalidation factor of fastener 299 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[300]" valueReference="327" description="Invalidation factor of fastener 300 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[301]" valueReference="328" description="Invalidation factor of fastener 301 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[302]" valueReference="329" description="Invalidation factor of fastener 302 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[303]" valueReference="330" description="Invalidation factor of fastener 303 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[304]" valueReference="331" description="Invalidation factor of fastener 304 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[305]" valueReference="332" description="Invalidation factor of fastener 305 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[306]" valueReference="333" description="Invalidation factor of fastener 306 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[307]" valueReference="334" description="Invalidation factor of fastener 307 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[308]" valueReference="335" description="Invalidation factor of fastener 308 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[309]" valueReference="336" description="Invalidation factor of fastener 309 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[310]" valueReference="337" description="Invalidation factor of fastener 310 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[311]" valueReference="338" description="Invalidation factor of fastener 311 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[312]" valueReference="339" description="Invalidation factor of fastener 312 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[313]" valueReference="340" description="Invalidation factor of fastener 313 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[314]" valueReference="341" description="Invalidation factor of fastener 314 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[315]" valueReference="342" description="Invalidation factor of fastener 315 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[316]" valueReference="343" description="Invalidation factor of fastener 316 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[317]" valueReference="344" description="Invalidation factor of fastener 317 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[318]" valueReference="345" description="Invalidation factor of fastener 318 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[319]" valueReference="346" description="Invalidation factor of fastener 319 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[320]" valueReference="347" description="Invalidation factor of fastener 320 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[321]" valueReference="348" description="Invalidation factor of fastener 321 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[322]" valueReference="349" description="Invalidation factor of fastener 322 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[323]" valueReference="350" description="Invalidation factor of fastener 323 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[324]" valueReference="351" description="Invalidation factor of fastener 324 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[325]" valueReference="352" description="Invalidation factor of fastener 325 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[326]" valueReference="353" description="Invalidation factor of fastener 326 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[327]" valueReference="354" description="Invalidation factor of fastener 327 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[328]" valueReference="355" description="Invalidation factor of fastener 328 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[329]" valueReference="356" description="Invalidation factor of fastener 329 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[330]" valueReference="357" description="Invalidation factor of fastener 330 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[331]" valueReference="358" description="Invalidation factor of fastener 331 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[332]" valueReference="359" description="Invalidation factor of fastener 332 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[333]" valueReference="360" description="Invalidation factor of fastener 333 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[334]" valueReference="361" description="Invalidation factor of fastener 334 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[335]" valueReference="362" description="Invalidation factor of fastener 335 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[336]" valueReference="363" description="Invalidation factor of fastener 336 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[337]" valueReference="364" description="Invalidation factor of fastener 337 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[338]" valueReference="365" description="Invalidation factor of fastener 338 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[339]" valueReference="366" description="Invalidation factor of fastener 339 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[340]" valueReference="367" description="Invalidation factor of fastener 340 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[341]" valueReference="368" description="Invalidation factor of fastener 341 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[342]" valueReference="369" description="Invalidation factor of fastener 342 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[343]" valueReference="370" description="Invalidation factor of fastener 343 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[344]" valueReference="371" description="Invalidation factor of fastener 344 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[345]" valueReference="372" description="Invalidation factor of fastener 345 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[346]" valueReference="373" description="Invalidation factor of fastener 346 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[347]" valueReference="374" description="Invalidation factor of fastener 347 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[348]" valueReference="375" description="Invalidation factor of fastener 348 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[349]" valueReference="376" description="Invalidation factor of fastener 349 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[350]" valueReference="377" description="Invalidation factor of fastener 350 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[351]" valueReference="378" description="Invalidation factor of fastener 351 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[352]" valueReference="379" description="Invalidation factor of fastener 352 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[353]" valueReference="380" description="Invalidation factor of fastener 353 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[354]" valueReference="381" description="Invalidation factor of fastener 354 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[355]" valueReference="382" description="Invalidation factor of fastener 355 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[356]" valueReference="383" description="Invalidation factor of fastener 356 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[357]" valueReference="384" description="Invalidation factor of fastener 357 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[358]" valueReference="385" description="Invalidation factor of fastener 358 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[359]" valueReference="386" description="Invalidation factor of fastener 359 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[360]" valueReference="387" description="Invalidation factor of fastener 360 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[361]" valueReference="388" description="Invalidation factor of fastener 361 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[362]" valueReference="389" description="Invalidation factor of fastener 362 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[363]" valueReference="390" description="Invalidation factor of fastener 363 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[364]" valueReference="391" description="Invalidation factor of fastener 364 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[365]" valueReference="392" description="Invalidation factor of fastener 365 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[366]" valueReference="393" description="Invalidation factor of fastener 366 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[367]" valueReference="394" description="Invalidation factor of fastener 367 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[368]" valueReference="395" description="Invalidation factor of fastener 368 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[369]" valueReference="396" description="Invalidation factor of fastener 369 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[370]" valueReference="397" description="Invalidation factor of fastener 370 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[371]" valueReference="398" description="Invalidation factor of fastener 371 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[372]" valueReference="399" description="Invalidation factor of fastener 372 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[373]" valueReference="400" description="Invalidation factor of fastener 373 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[374]" valueReference="401" description="Invalidation factor of fastener 374 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[375]" valueReference="402" description="Invalidation factor of fastener 375 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[376]" valueReference="403" description="Invalidation factor of fastener 376 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[377]" valueReference="404" description="Invalidation factor of fastener 377 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[378]" valueReference="405" description="Invalidation factor of fastener 378 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[379]" valueReference="406" description="Invalidation factor of fastener 379 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[380]" valueReference="407" description="Invalidation factor of fastener 380 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[381]" valueReference="408" description="Invalidation factor of fastener 381 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[382]" valueReference="409" description="Invalidation factor of fastener 382 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[383]" valueReference="410" description="Invalidation factor of fastener 383 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[384]" valueReference="411" description="Invalidation factor of fastener 384 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[385]" valueReference="412" description="Invalidation factor of fastener 385 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[386]" valueReference="413" description="Invalidation factor of fastener 386 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[387]" valueReference="414" description="Invalidation factor of fastener 387 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[388]" valueReference="415" description="Invalidation factor of fastener 388 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[389]" valueReference="416" description="Invalidation factor of fastener 389 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[390]" valueReference="417" description="Invalidation factor of fastener 390 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[391]" valueReference="418" description="Invalidation factor of fastener 391 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[392]" valueReference="419" description="Invalidation factor of fastener 392 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[393]" valueReference="420" description="Invalidation factor of fastener 393 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[394]" valueReference="421" description="Invalidation factor of fastener 394 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[395]" valueReference="422" description="Invalidation factor of fastener 395 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[396]" valueReference="423" description="Invalidation factor of fastener 396 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[397]" valueReference="424" description="Invalidation factor of fastener 397 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[398]" valueReference="425" description="Invalidation factor of fastener 398 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[399]" valueReference="426" description="Invalidation factor of fastener 399 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[400]" valueReference="427" description="Invalidation factor of fastener 400 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[401]" valueReference="428" description="Invalidation factor of fastener 401 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[402]" valueReference="429" description="Invalidation factor of fastener 402 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[403]" valueReference="430" description="Invalidation factor of fastener 403 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[404]" valueReference="431" description="Invalidation factor of fastener 404 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[405]" valueReference="432" description="Invalidation factor of fastener 405 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[406]" valueReference="433" description="Invalidation factor of fastener 406 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[407]" valueReference="434" description="Invalidation factor of fastener 407 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[408]" valueReference="435" description="Invalidation factor of fastener 408 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[409]" valueReference="436" description="Invalidation factor of fastener 409 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[410]" valueReference="437" description="Invalidation factor of fastener 410 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[411]" valueReference="438" description="Invalidation factor of fastener 411 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[412]" valueReference="439" description="Invalidation factor of fastener 412 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[413]" valueReference="440" description="Invalidation factor of fastener 413 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[414]" valueReference="441" description="Invalidation factor of fastener 414 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[415]" valueReference="442" description="Invalidation factor of fastener 415 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[416]" valueReference="443" description="Invalidation factor of fastener 416 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[417]" valueReference="444" description="Invalidation factor of fastener 417 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[418]" valueReference="445" description="Invalidation factor of fastener 418 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[419]" valueReference="446" description="Invalidation factor of fastener 419 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[420]" valueReference="447" description="Invalidation factor of fastener 420 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[421]" valueReference="448" description="Invalidation factor of fastener 421 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[422]" valueReference="449" description="Invalidation factor of fastener 422 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[423]" valueReference="450" description="Invalidation factor of fastener 423 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[424]" valueReference="451" description="Invalidation factor of fastener 424 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[425]" valueReference="452" description="Invalidation factor of fastener 425 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[426]" valueReference="453" description="Invalidation factor of fastener 426 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[427]" valueReference="454" description="Invalidation factor of fastener 427 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[428]" valueReference="455" description="Invalidation factor of fastener 428 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[429]" valueReference="456" description="Invalidation factor of fastener 429 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[430]" valueReference="457" description="Invalidation factor of fastener 430 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[431]" valueReference="458" description="Invalidation factor of fastener 431 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[432]" valueReference="459" description="Invalidation factor of fastener 432 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[433]" valueReference="460" description="Invalidation factor of fastener 433 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[434]" valueReference="461" description="Invalidation factor of fastener 434 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[435]" valueReference="462" description="Invalidation factor of fastener 435 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[436]" valueReference="463" description="Invalidation factor of fastener 436 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[437]" valueReference="464" description="Invalidation factor of fastener 437 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[438]" valueReference="465" description="Invalidation factor of fastener 438 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[439]" valueReference="466" description="Invalidation factor of fastener 439 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[440]" valueReference="467" description="Invalidation factor of fastener 440 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[441]" valueReference="468" description="Invalidation factor of fastener 441 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[442]" valueReference="469" description="Invalidation factor of fastener 442 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[443]" valueReference="470" description="Invalidation factor of fastener 443 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[444]" valueReference="471" description="Invalidation factor of fastener 444 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[445]" valueReference="472" description="Invalidation factor of fastener 445 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[446]" valueReference="473" description="Invalidation factor of fastener 446 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[447]" valueReference="474" description="Invalidation factor of fastener 447 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[448]" valueReference="475" description="Invalidation factor of fastener 448 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[449]" valueReference="476" description="Invalidation factor of fastener 449 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[450]" valueReference="477" description="Invalidation factor of fastener 450 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[451]" valueReference="478" description="Invalidation factor of fastener 451 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[452]" valueReference="479" description="Invalidation factor of fastener 452 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[453]" valueReference="480" description="Invalidation factor of fastener 453 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[454]" valueReference="481" description="Invalidation factor of fastener 454 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[455]" valueReference="482" description="Invalidation factor of fastener 455 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[456]" valueReference="483" description="Invalidation factor of fastener 456 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[457]" valueReference="484" description="Invalidation factor of fastener 457 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[458]" valueReference="485" description="Invalidation factor of fastener 458 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[459]" valueReference="486" description="Invalidation factor of fastener 459 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[460]" valueReference="487" description="Invalidation factor of fastener 460 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[461]" valueReference="488" description="Invalidation factor of fastener 461 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[462]" valueReference="489" description="Invalidation factor of fastener 462 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[463]" valueReference="490" description="Invalidation factor of fastener 463 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[464]" valueReference="491" description="Invalidation factor of fastener 464 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[465]" valueReference="492" description="Invalidation factor of fastener 465 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[466]" valueReference="493" description="Invalidation factor of fastener 466 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[467]" valueReference="494" description="Invalidation factor of fastener 467 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[468]" valueReference="495" description="Invalidation factor of fastener 468 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[469]" valueReference="496" description="Invalidation factor of fastener 469 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[470]" valueReference="497" description="Invalidation factor of fastener 470 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[471]" valueReference="498" description="Invalidation factor of fastener 471 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[472]" valueReference="499" description="Invalidation factor of fastener 472 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[473]" valueReference="500" description="Invalidation factor of fastener 473 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[474]" valueReference="501" description="Invalidation factor of fastener 474 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[475]" valueReference="502" description="Invalidation factor of fastener 475 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[476]" valueReference="503" description="Invalidation factor of fastener 476 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[477]" valueReference="504" description="Invalidation factor of fastener 477 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[478]" valueReference="505" description="Invalidation factor of fastener 478 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[479]" valueReference="506" description="Invalidation factor of fastener 479 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[480]" valueReference="507" description="Invalidation factor of fastener 480 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[481]" valueReference="508" description="Invalidation factor of fastener 481 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[482]" valueReference="509" description="Invalidation factor of fastener 482 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[483]" valueReference="510" description="Invalidation factor of fastener 483 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[484]" valueReference="511" description="Invalidation factor of fastener 484 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[485]" valueReference="512" description="Invalidation factor of fastener 485 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[486]" valueReference="513" description="Invalidation factor of fastener 486 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[487]" valueReference="514" description="Invalidation factor of fastener 487 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[488]" valueReference="515" description="Invalidation factor of fastener 488 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[489]" valueReference="516" description="Invalidation factor of fastener 489 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[490]" valueReference="517" description="Invalidation factor of fastener 490 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[491]" valueReference="518" description="Invalidation factor of fastener 491 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[492]" valueReference="519" description="Invalidation factor of fastener 492 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[493]" valueReference="520" description="Invalidation factor of fastener 493 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[494]" valueReference="521" description="Invalidation factor of fastener 494 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[495]" valueReference="522" description="Invalidation factor of fastener 495 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[496]" valueReference="523" description="Invalidation factor of fastener 496 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[497]" valueReference="524" description="Invalidation factor of fastener 497 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[498]" valueReference="525" description="Invalidation factor of fastener 498 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[499]" valueReference="526" description="Invalidation factor of fastener 499 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[500]" valueReference="527" description="Invalidation factor of fastener 500 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[501]" valueReference="528" description="Invalidation factor of fastener 501 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[502]" valueReference="529" description="Invalidation factor of fastener 502 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[503]" valueReference="530" description="Invalidation factor of fastener 503 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[504]" valueReference="531" description="Invalidation factor of fastener 504 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[505]" valueReference="532" description="Invalidation factor of fastener 505 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[506]" valueReference="533" description="Invalidation factor of fastener 506 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[507]" valueReference="534" description="Invalidation factor of fastener 507 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[508]" valueReference="535" description="Invalidation factor of fastener 508 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[509]" valueReference="536" description="Invalidation factor of fastener 509 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[510]" valueReference="537" description="Invalidation factor of fastener 510 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[511]" valueReference="538" description="Invalidation factor of fastener 511 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_gamma[512]" valueReference="539" description="Invalidation factor of fastener 512 counted from the rail start (1 = the first) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[1]" valueReference="540" description="Position of rail sensor 1 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="65.2"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[2]" valueReference="541" description="Position of rail sensor 2 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="65.5125"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[3]" valueReference="542" description="Position of rail sensor 3 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="65.825"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[4]" valueReference="543" description="Position of rail sensor 4 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="66.1375"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[5]" valueReference="544" description="Position of rail sensor 5 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="66.45"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[6]" valueReference="545" description="Position of rail sensor 6 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="66.7625"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[7]" valueReference="546" description="Position of rail sensor 7 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="67.075"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[8]" valueReference="547" description="Position of rail sensor 8 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="67.3875"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[9]" valueReference="548" description="Position of rail sensor 9 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="67.7"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[10]" valueReference="549" description="Position of rail sensor 10 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="68.0125"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[11]" valueReference="550" description="Position of rail sensor 11 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="68.325"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[12]" valueReference="551" description="Position of rail sensor 12 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="68.6375"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[13]" valueReference="552" description="Position of rail sensor 13 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="68.95"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[14]" valueReference="553" description="Position of rail sensor 14 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="69.2625"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[15]" valueReference="554" description="Position of rail sensor 15 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="69.575"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_x_m[16]" valueReference="555" description="Position of rail sensor 16 along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="69.8875"/>
    </ScalarVariable>
    <ScalarVariable name="rail_irregularity_m[1]" valueReference="556" description="Vertical rail irregularity under wheelset 1 (downward positive = a dip), held over the communication step" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rail_irregularity_m[2]" valueReference="557" description="Vertical rail irregularity under wheelset 2 (downward positive = a dip), held over the communication step" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rail_irregularity_m[3]" valueReference="558" description="Vertical rail irregularity under wheelset 3 (downward positive = a dip), held over the communication step" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rail_irregularity_m[4]" valueReference="559" description="Vertical rail irregularity under wheelset 4 (downward positive = a dip), held over the communication step" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force_n[1]" valueReference="560" description="Wheel/rail contact force of wheelset 1 (compression positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force_n[2]" valueReference="561" description="Wheel/rail contact force of wheelset 2 (compression positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force_n[3]" valueReference="562" description="Wheel/rail contact force of wheelset 3 (compression positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force_n[4]" valueReference="563" description="Wheel/rail contact force of wheelset 4 (compression positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="carbody_displacement_m" valueReference="564" description="Car body vertical displacement Zv (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="carbody_pitch_rad" valueReference="565" description="Car body pitch thv (front-down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie_displacement_m[1]" valueReference="566" description="Vertical displacement of bogie 1 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie_pitch_rad[1]" valueReference="567" description="Pitch of bogie 1 (front-down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="bogie_displacement_m[2]" valueReference="568" description="Vertical displacement of bogie 2 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bogie_pitch_rad[2]" valueReference="569" description="Pitch of bogie 2 (front-down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_displacement_m[1]" valueReference="570" description="Vertical displacement of wheelset 1 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_displacement_m[2]" valueReference="571" description="Vertical displacement of wheelset 2 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_displacement_m[3]" valueReference="572" description="Vertical displacement of wheelset 3 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset_displacement_m[4]" valueReference="573" description="Vertical displacement of wheelset 4 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="carbody_acceleration_m_s2" valueReference="574" description="Car body vertical acceleration at its centre of mass (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_front_m" valueReference="575" description="Position of the leading wheelset along the track" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_displacement_under_wheel_m[1]" valueReference="576" description="Rail displacement under wheelset 1 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_displacement_under_wheel_m[2]" valueReference="577" description="Rail displacement under wheelset 2 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_displacement_under_wheel_m[3]" valueReference="578" description="Rail displacement under wheelset 3 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail_displacement_under_wheel_m[4]" valueReference="579" description="Rail displacement under wheelset 4 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[1]" valueReference="580" description="Rail displacement at sensor 1 (at sensor_x_m[1], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[2]" valueReference="581" description="Rail displacement at sensor 2 (at sensor_x_m[2], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[3]" valueReference="582" description="Rail displacement at sensor 3 (at sensor_x_m[3], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[4]" valueReference="583" description="Rail displacement at sensor 4 (at sensor_x_m[4], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[5]" valueReference="584" description="Rail displacement at sensor 5 (at sensor_x_m[5], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[6]" valueReference="585" description="Rail displacement at sensor 6 (at sensor_x_m[6], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[7]" valueReference="586" description="Rail displacement at sensor 7 (at sensor_x_m[7], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[8]" valueReference="587" description="Rail displacement at sensor 8 (at sensor_x_m[8], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[9]" valueReference="588" description="Rail displacement at sensor 9 (at sensor_x_m[9], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[10]" valueReference="589" description="Rail displacement at sensor 10 (at sensor_x_m[10], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[11]" valueReference="590" description="Rail displacement at sensor 11 (at sensor_x_m[11], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[12]" valueReference="591" description="Rail displacement at sensor 12 (at sensor_x_m[12], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[13]" valueReference="592" description="Rail displacement at sensor 13 (at sensor_x_m[13], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[14]" valueReference="593" description="Rail displacement at sensor 14 (at sensor_x_m[14], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[15]" valueReference="594" description="Rail displacement at sensor 15 (at sensor_x_m[15], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_rail_displacement_m[16]" valueReference="595" description="Rail displacement at sensor 16 (at sensor_x_m[16], downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="coupling_iterations" valueReference="596" description="Wheel/rail coupling iterations of the last internal time step" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[1]" valueReference="597" description="Stiffness factor of fastener 1 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[2]" valueReference="598" description="Stiffness factor of fastener 2 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[3]" valueReference="599" description="Stiffness factor of fastener 3 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[4]" valueReference="600" description="Stiffness factor of fastener 4 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[5]" valueReference="601" description="Stiffness factor of fastener 5 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[6]" valueReference="602" description="Stiffness factor of fastener 6 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[7]" valueReference="603" description="Stiffness factor of fastener 7 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[8]" valueReference="604" description="Stiffness factor of fastener 8 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[9]" valueReference="605" description="Stiffness factor of fastener 9 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[10]" valueReference="606" description="Stiffness factor of fastener 10 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[11]" valueReference="607" description="Stiffness factor of fastener 11 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[12]" valueReference="608" description="Stiffness factor of fastener 12 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[13]" valueReference="609" description="Stiffness factor of fastener 13 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[14]" valueReference="610" description="Stiffness factor of fastener 14 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[15]" valueReference="611" description="Stiffness factor of fastener 15 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[16]" valueReference="612" description="Stiffness factor of fastener 16 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[17]" valueReference="613" description="Stiffness factor of fastener 17 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[18]" valueReference="614" description="Stiffness factor of fastener 18 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[19]" valueReference="615" description="Stiffness factor of fastener 19 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[20]" valueReference="616" description="Stiffness factor of fastener 20 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[21]" valueReference="617" description="Stiffness factor of fastener 21 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[22]" valueReference="618" description="Stiffness factor of fastener 22 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[23]" valueReference="619" description="Stiffness factor of fastener 23 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[24]" valueReference="620" description="Stiffness factor of fastener 24 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[25]" valueReference="621" description="Stiffness factor of fastener 25 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[26]" valueReference="622" description="Stiffness factor of fastener 26 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[27]" valueReference="623" description="Stiffness factor of fastener 27 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[28]" valueReference="624" description="Stiffness factor of fastener 28 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[29]" valueReference="625" description="Stiffness factor of fastener 29 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[30]" valueReference="626" description="Stiffness factor of fastener 30 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[31]" valueReference="627" description="Stiffness factor of fastener 31 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[32]" valueReference="628" description="Stiffness factor of fastener 32 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[33]" valueReference="629" description="Stiffness factor of fastener 33 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[34]" valueReference="630" description="Stiffness factor of fastener 34 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[35]" valueReference="631" description="Stiffness factor of fastener 35 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[36]" valueReference="632" description="Stiffness factor of fastener 36 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[37]" valueReference="633" description="Stiffness factor of fastener 37 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[38]" valueReference="634" description="Stiffness factor of fastener 38 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[39]" valueReference="635" description="Stiffness factor of fastener 39 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[40]" valueReference="636" description="Stiffness factor of fastener 40 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[41]" valueReference="637" description="Stiffness factor of fastener 41 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[42]" valueReference="638" description="Stiffness factor of fastener 42 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[43]" valueReference="639" description="Stiffness factor of fastener 43 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[44]" valueReference="640" description="Stiffness factor of fastener 44 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[45]" valueReference="641" description="Stiffness factor of fastener 45 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[46]" valueReference="642" description="Stiffness factor of fastener 46 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[47]" valueReference="643" description="Stiffness factor of fastener 47 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[48]" valueReference="644" description="Stiffness factor of fastener 48 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[49]" valueReference="645" description="Stiffness factor of fastener 49 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[50]" valueReference="646" description="Stiffness factor of fastener 50 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[51]" valueReference="647" description="Stiffness factor of fastener 51 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[52]" valueReference="648" description="Stiffness factor of fastener 52 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[53]" valueReference="649" description="Stiffness factor of fastener 53 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[54]" valueReference="650" description="Stiffness factor of fastener 54 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[55]" valueReference="651" description="Stiffness factor of fastener 55 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[56]" valueReference="652" description="Stiffness factor of fastener 56 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[57]" valueReference="653" description="Stiffness factor of fastener 57 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[58]" valueReference="654" description="Stiffness factor of fastener 58 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[59]" valueReference="655" description="Stiffness factor of fastener 59 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[60]" valueReference="656" description="Stiffness factor of fastener 60 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[61]" valueReference="657" description="Stiffness factor of fastener 61 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[62]" valueReference="658" description="Stiffness factor of fastener 62 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[63]" valueReference="659" description="Stiffness factor of fastener 63 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[64]" valueReference="660" description="Stiffness factor of fastener 64 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[65]" valueReference="661" description="Stiffness factor of fastener 65 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[66]" valueReference="662" description="Stiffness factor of fastener 66 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[67]" valueReference="663" description="Stiffness factor of fastener 67 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[68]" valueReference="664" description="Stiffness factor of fastener 68 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[69]" valueReference="665" description="Stiffness factor of fastener 69 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[70]" valueReference="666" description="Stiffness factor of fastener 70 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[71]" valueReference="667" description="Stiffness factor of fastener 71 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[72]" valueReference="668" description="Stiffness factor of fastener 72 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[73]" valueReference="669" description="Stiffness factor of fastener 73 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[74]" valueReference="670" description="Stiffness factor of fastener 74 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[75]" valueReference="671" description="Stiffness factor of fastener 75 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[76]" valueReference="672" description="Stiffness factor of fastener 76 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[77]" valueReference="673" description="Stiffness factor of fastener 77 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[78]" valueReference="674" description="Stiffness factor of fastener 78 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[79]" valueReference="675" description="Stiffness factor of fastener 79 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[80]" valueReference="676" description="Stiffness factor of fastener 80 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[81]" valueReference="677" description="Stiffness factor of fastener 81 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[82]" valueReference="678" description="Stiffness factor of fastener 82 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[83]" valueReference="679" description="Stiffness factor of fastener 83 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[84]" valueReference="680" description="Stiffness factor of fastener 84 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[85]" valueReference="681" description="Stiffness factor of fastener 85 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[86]" valueReference="682" description="Stiffness factor of fastener 86 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[87]" valueReference="683" description="Stiffness factor of fastener 87 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[88]" valueReference="684" description="Stiffness factor of fastener 88 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[89]" valueReference="685" description="Stiffness factor of fastener 89 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[90]" valueReference="686" description="Stiffness factor of fastener 90 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[91]" valueReference="687" description="Stiffness factor of fastener 91 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[92]" valueReference="688" description="Stiffness factor of fastener 92 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[93]" valueReference="689" description="Stiffness factor of fastener 93 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[94]" valueReference="690" description="Stiffness factor of fastener 94 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[95]" valueReference="691" description="Stiffness factor of fastener 95 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[96]" valueReference="692" description="Stiffness factor of fastener 96 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[97]" valueReference="693" description="Stiffness factor of fastener 97 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[98]" valueReference="694" description="Stiffness factor of fastener 98 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[99]" valueReference="695" description="Stiffness factor of fastener 99 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[100]" valueReference="696" description="Stiffness factor of fastener 100 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[101]" valueReference="697" description="Stiffness factor of fastener 101 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[102]" valueReference="698" description="Stiffness factor of fastener 102 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[103]" valueReference="699" description="Stiffness factor of fastener 103 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[104]" valueReference="700" description="Stiffness factor of fastener 104 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[105]" valueReference="701" description="Stiffness factor of fastener 105 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[106]" valueReference="702" description="Stiffness factor of fastener 106 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[107]" valueReference="703" description="Stiffness factor of fastener 107 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[108]" valueReference="704" description="Stiffness factor of fastener 108 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[109]" valueReference="705" description="Stiffness factor of fastener 109 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[110]" valueReference="706" description="Stiffness factor of fastener 110 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[111]" valueReference="707" description="Stiffness factor of fastener 111 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[112]" valueReference="708" description="Stiffness factor of fastener 112 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[113]" valueReference="709" description="Stiffness factor of fastener 113 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[114]" valueReference="710" description="Stiffness factor of fastener 114 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[115]" valueReference="711" description="Stiffness factor of fastener 115 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[116]" valueReference="712" description="Stiffness factor of fastener 116 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[117]" valueReference="713" description="Stiffness factor of fastener 117 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[118]" valueReference="714" description="Stiffness factor of fastener 118 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[119]" valueReference="715" description="Stiffness factor of fastener 119 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[120]" valueReference="716" description="Stiffness factor of fastener 120 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[121]" valueReference="717" description="Stiffness factor of fastener 121 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[122]" valueReference="718" description="Stiffness factor of fastener 122 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[123]" valueReference="719" description="Stiffness factor of fastener 123 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[124]" valueReference="720" description="Stiffness factor of fastener 124 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[125]" valueReference="721" description="Stiffness factor of fastener 125 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[126]" valueReference="722" description="Stiffness factor of fastener 126 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[127]" valueReference="723" description="Stiffness factor of fastener 127 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[128]" valueReference="724" description="Stiffness factor of fastener 128 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[129]" valueReference="725" description="Stiffness factor of fastener 129 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[130]" valueReference="726" description="Stiffness factor of fastener 130 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[131]" valueReference="727" description="Stiffness factor of fastener 131 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[132]" valueReference="728" description="Stiffness factor of fastener 132 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[133]" valueReference="729" description="Stiffness factor of fastener 133 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[134]" valueReference="730" description="Stiffness factor of fastener 134 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[135]" valueReference="731" description="Stiffness factor of fastener 135 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[136]" valueReference="732" description="Stiffness factor of fastener 136 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[137]" valueReference="733" description="Stiffness factor of fastener 137 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[138]" valueReference="734" description="Stiffness factor of fastener 138 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[139]" valueReference="735" description="Stiffness factor of fastener 139 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[140]" valueReference="736" description="Stiffness factor of fastener 140 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[141]" valueReference="737" description="Stiffness factor of fastener 141 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[142]" valueReference="738" description="Stiffness factor of fastener 142 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[143]" valueReference="739" description="Stiffness factor of fastener 143 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[144]" valueReference="740" description="Stiffness factor of fastener 144 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[145]" valueReference="741" description="Stiffness factor of fastener 145 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[146]" valueReference="742" description="Stiffness factor of fastener 146 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[147]" valueReference="743" description="Stiffness factor of fastener 147 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[148]" valueReference="744" description="Stiffness factor of fastener 148 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[149]" valueReference="745" description="Stiffness factor of fastener 149 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[150]" valueReference="746" description="Stiffness factor of fastener 150 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[151]" valueReference="747" description="Stiffness factor of fastener 151 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[152]" valueReference="748" description="Stiffness factor of fastener 152 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[153]" valueReference="749" description="Stiffness factor of fastener 153 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[154]" valueReference="750" description="Stiffness factor of fastener 154 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[155]" valueReference="751" description="Stiffness factor of fastener 155 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[156]" valueReference="752" description="Stiffness factor of fastener 156 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[157]" valueReference="753" description="Stiffness factor of fastener 157 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[158]" valueReference="754" description="Stiffness factor of fastener 158 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[159]" valueReference="755" description="Stiffness factor of fastener 159 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[160]" valueReference="756" description="Stiffness factor of fastener 160 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[161]" valueReference="757" description="Stiffness factor of fastener 161 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[162]" valueReference="758" description="Stiffness factor of fastener 162 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[163]" valueReference="759" description="Stiffness factor of fastener 163 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[164]" valueReference="760" description="Stiffness factor of fastener 164 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[165]" valueReference="761" description="Stiffness factor of fastener 165 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[166]" valueReference="762" description="Stiffness factor of fastener 166 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[167]" valueReference="763" description="Stiffness factor of fastener 167 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[168]" valueReference="764" description="Stiffness factor of fastener 168 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[169]" valueReference="765" description="Stiffness factor of fastener 169 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[170]" valueReference="766" description="Stiffness factor of fastener 170 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[171]" valueReference="767" description="Stiffness factor of fastener 171 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[172]" valueReference="768" description="Stiffness factor of fastener 172 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[173]" valueReference="769" description="Stiffness factor of fastener 173 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[174]" valueReference="770" description="Stiffness factor of fastener 174 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[175]" valueReference="771" description="Stiffness factor of fastener 175 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[176]" valueReference="772" description="Stiffness factor of fastener 176 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[177]" valueReference="773" description="Stiffness factor of fastener 177 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[178]" valueReference="774" description="Stiffness factor of fastener 178 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[179]" valueReference="775" description="Stiffness factor of fastener 179 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[180]" valueReference="776" description="Stiffness factor of fastener 180 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[181]" valueReference="777" description="Stiffness factor of fastener 181 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[182]" valueReference="778" description="Stiffness factor of fastener 182 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[183]" valueReference="779" description="Stiffness factor of fastener 183 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[184]" valueReference="780" description="Stiffness factor of fastener 184 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[185]" valueReference="781" description="Stiffness factor of fastener 185 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[186]" valueReference="782" description="Stiffness factor of fastener 186 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[187]" valueReference="783" description="Stiffness factor of fastener 187 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[188]" valueReference="784" description="Stiffness factor of fastener 188 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[189]" valueReference="785" description="Stiffness factor of fastener 189 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[190]" valueReference="786" description="Stiffness factor of fastener 190 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[191]" valueReference="787" description="Stiffness factor of fastener 191 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[192]" valueReference="788" description="Stiffness factor of fastener 192 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[193]" valueReference="789" description="Stiffness factor of fastener 193 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[194]" valueReference="790" description="Stiffness factor of fastener 194 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[195]" valueReference="791" description="Stiffness factor of fastener 195 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[196]" valueReference="792" description="Stiffness factor of fastener 196 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[197]" valueReference="793" description="Stiffness factor of fastener 197 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[198]" valueReference="794" description="Stiffness factor of fastener 198 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[199]" valueReference="795" description="Stiffness factor of fastener 199 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[200]" valueReference="796" description="Stiffness factor of fastener 200 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[201]" valueReference="797" description="Stiffness factor of fastener 201 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[202]" valueReference="798" description="Stiffness factor of fastener 202 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[203]" valueReference="799" description="Stiffness factor of fastener 203 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[204]" valueReference="800" description="Stiffness factor of fastener 204 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[205]" valueReference="801" description="Stiffness factor of fastener 205 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[206]" valueReference="802" description="Stiffness factor of fastener 206 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[207]" valueReference="803" description="Stiffness factor of fastener 207 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[208]" valueReference="804" description="Stiffness factor of fastener 208 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[209]" valueReference="805" description="Stiffness factor of fastener 209 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[210]" valueReference="806" description="Stiffness factor of fastener 210 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[211]" valueReference="807" description="Stiffness factor of fastener 211 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[212]" valueReference="808" description="Stiffness factor of fastener 212 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[213]" valueReference="809" description="Stiffness factor of fastener 213 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[214]" valueReference="810" description="Stiffness factor of fastener 214 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[215]" valueReference="811" description="Stiffness factor of fastener 215 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[216]" valueReference="812" description="Stiffness factor of fastener 216 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[217]" valueReference="813" description="Stiffness factor of fastener 217 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[218]" valueReference="814" description="Stiffness factor of fastener 218 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[219]" valueReference="815" description="Stiffness factor of fastener 219 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[220]" valueReference="816" description="Stiffness factor of fastener 220 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[221]" valueReference="817" description="Stiffness factor of fastener 221 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[222]" valueReference="818" description="Stiffness factor of fastener 222 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[223]" valueReference="819" description="Stiffness factor of fastener 223 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[224]" valueReference="820" description="Stiffness factor of fastener 224 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[225]" valueReference="821" description="Stiffness factor of fastener 225 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[226]" valueReference="822" description="Stiffness factor of fastener 226 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[227]" valueReference="823" description="Stiffness factor of fastener 227 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[228]" valueReference="824" description="Stiffness factor of fastener 228 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[229]" valueReference="825" description="Stiffness factor of fastener 229 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[230]" valueReference="826" description="Stiffness factor of fastener 230 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[231]" valueReference="827" description="Stiffness factor of fastener 231 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[232]" valueReference="828" description="Stiffness factor of fastener 232 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[233]" valueReference="829" description="Stiffness factor of fastener 233 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[234]" valueReference="830" description="Stiffness factor of fastener 234 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[235]" valueReference="831" description="Stiffness factor of fastener 235 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[236]" valueReference="832" description="Stiffness factor of fastener 236 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[237]" valueReference="833" description="Stiffness factor of fastener 237 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[238]" valueReference="834" description="Stiffness factor of fastener 238 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[239]" valueReference="835" description="Stiffness factor of fastener 239 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[240]" valueReference="836" description="Stiffness factor of fastener 240 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[241]" valueReference="837" description="Stiffness factor of fastener 241 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[242]" valueReference="838" description="Stiffness factor of fastener 242 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[243]" valueReference="839" description="Stiffness factor of fastener 243 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[244]" valueReference="840" description="Stiffness factor of fastener 244 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[245]" valueReference="841" description="Stiffness factor of fastener 245 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[246]" valueReference="842" description="Stiffness factor of fastener 246 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[247]" valueReference="843" description="Stiffness factor of fastener 247 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[248]" valueReference="844" description="Stiffness factor of fastener 248 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[249]" valueReference="845" description="Stiffness factor of fastener 249 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[250]" valueReference="846" description="Stiffness factor of fastener 250 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[251]" valueReference="847" description="Stiffness factor of fastener 251 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[252]" valueReference="848" description="Stiffness factor of fastener 252 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[253]" valueReference="849" description="Stiffness factor of fastener 253 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[254]" valueReference="850" description="Stiffness factor of fastener 254 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[255]" valueReference="851" description="Stiffness factor of fastener 255 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[256]" valueReference="852" description="Stiffness factor of fastener 256 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[257]" valueReference="853" description="Stiffness factor of fastener 257 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[258]" valueReference="854" description="Stiffness factor of fastener 258 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[259]" valueReference="855" description="Stiffness factor of fastener 259 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[260]" valueReference="856" description="Stiffness factor of fastener 260 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[261]" valueReference="857" description="Stiffness factor of fastener 261 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[262]" valueReference="858" description="Stiffness factor of fastener 262 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[263]" valueReference="859" description="Stiffness factor of fastener 263 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[264]" valueReference="860" description="Stiffness factor of fastener 264 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[265]" valueReference="861" description="Stiffness factor of fastener 265 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[266]" valueReference="862" description="Stiffness factor of fastener 266 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[267]" valueReference="863" description="Stiffness factor of fastener 267 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[268]" valueReference="864" description="Stiffness factor of fastener 268 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[269]" valueReference="865" description="Stiffness factor of fastener 269 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[270]" valueReference="866" description="Stiffness factor of fastener 270 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[271]" valueReference="867" description="Stiffness factor of fastener 271 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[272]" valueReference="868" description="Stiffness factor of fastener 272 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[273]" valueReference="869" description="Stiffness factor of fastener 273 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[274]" valueReference="870" description="Stiffness factor of fastener 274 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[275]" valueReference="871" description="Stiffness factor of fastener 275 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[276]" valueReference="872" description="Stiffness factor of fastener 276 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[277]" valueReference="873" description="Stiffness factor of fastener 277 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[278]" valueReference="874" description="Stiffness factor of fastener 278 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[279]" valueReference="875" description="Stiffness factor of fastener 279 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[280]" valueReference="876" description="Stiffness factor of fastener 280 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[281]" valueReference="877" description="Stiffness factor of fastener 281 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[282]" valueReference="878" description="Stiffness factor of fastener 282 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[283]" valueReference="879" description="Stiffness factor of fastener 283 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[284]" valueReference="880" description="Stiffness factor of fastener 284 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[285]" valueReference="881" description="Stiffness factor of fastener 285 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[286]" valueReference="882" description="Stiffness factor of fastener 286 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[287]" valueReference="883" description="Stiffness factor of fastener 287 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[288]" valueReference="884" description="Stiffness factor of fastener 288 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[289]" valueReference="885" description="Stiffness factor of fastener 289 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[290]" valueReference="886" description="Stiffness factor of fastener 290 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[291]" valueReference="887" description="Stiffness factor of fastener 291 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[292]" valueReference="888" description="Stiffness factor of fastener 292 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[293]" valueReference="889" description="Stiffness factor of fastener 293 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[294]" valueReference="890" description="Stiffness factor of fastener 294 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[295]" valueReference="891" description="Stiffness factor of fastener 295 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[296]" valueReference="892" description="Stiffness factor of fastener 296 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[297]" valueReference="893" description="Stiffness factor of fastener 297 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[298]" valueReference="894" description="Stiffness factor of fastener 298 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[299]" valueReference="895" description="Stiffness factor of fastener 299 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[300]" valueReference="896" description="Stiffness factor of fastener 300 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[301]" valueReference="897" description="Stiffness factor of fastener 301 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[302]" valueReference="898" description="Stiffness factor of fastener 302 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[303]" valueReference="899" description="Stiffness factor of fastener 303 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[304]" valueReference="900" description="Stiffness factor of fastener 304 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[305]" valueReference="901" description="Stiffness factor of fastener 305 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[306]" valueReference="902" description="Stiffness factor of fastener 306 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[307]" valueReference="903" description="Stiffness factor of fastener 307 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[308]" valueReference="904" description="Stiffness factor of fastener 308 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[309]" valueReference="905" description="Stiffness factor of fastener 309 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[310]" valueReference="906" description="Stiffness factor of fastener 310 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[311]" valueReference="907" description="Stiffness factor of fastener 311 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[312]" valueReference="908" description="Stiffness factor of fastener 312 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[313]" valueReference="909" description="Stiffness factor of fastener 313 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[314]" valueReference="910" description="Stiffness factor of fastener 314 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[315]" valueReference="911" description="Stiffness factor of fastener 315 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[316]" valueReference="912" description="Stiffness factor of fastener 316 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[317]" valueReference="913" description="Stiffness factor of fastener 317 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[318]" valueReference="914" description="Stiffness factor of fastener 318 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[319]" valueReference="915" description="Stiffness factor of fastener 319 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[320]" valueReference="916" description="Stiffness factor of fastener 320 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[321]" valueReference="917" description="Stiffness factor of fastener 321 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[322]" valueReference="918" description="Stiffness factor of fastener 322 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[323]" valueReference="919" description="Stiffness factor of fastener 323 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[324]" valueReference="920" description="Stiffness factor of fastener 324 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[325]" valueReference="921" description="Stiffness factor of fastener 325 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[326]" valueReference="922" description="Stiffness factor of fastener 326 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[327]" valueReference="923" description="Stiffness factor of fastener 327 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[328]" valueReference="924" description="Stiffness factor of fastener 328 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[329]" valueReference="925" description="Stiffness factor of fastener 329 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[330]" valueReference="926" description="Stiffness factor of fastener 330 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[331]" valueReference="927" description="Stiffness factor of fastener 331 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[332]" valueReference="928" description="Stiffness factor of fastener 332 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[333]" valueReference="929" description="Stiffness factor of fastener 333 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[334]" valueReference="930" description="Stiffness factor of fastener 334 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[335]" valueReference="931" description="Stiffness factor of fastener 335 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[336]" valueReference="932" description="Stiffness factor of fastener 336 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[337]" valueReference="933" description="Stiffness factor of fastener 337 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[338]" valueReference="934" description="Stiffness factor of fastener 338 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[339]" valueReference="935" description="Stiffness factor of fastener 339 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[340]" valueReference="936" description="Stiffness factor of fastener 340 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[341]" valueReference="937" description="Stiffness factor of fastener 341 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[342]" valueReference="938" description="Stiffness factor of fastener 342 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[343]" valueReference="939" description="Stiffness factor of fastener 343 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[344]" valueReference="940" description="Stiffness factor of fastener 344 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[345]" valueReference="941" description="Stiffness factor of fastener 345 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[346]" valueReference="942" description="Stiffness factor of fastener 346 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[347]" valueReference="943" description="Stiffness factor of fastener 347 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[348]" valueReference="944" description="Stiffness factor of fastener 348 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[349]" valueReference="945" description="Stiffness factor of fastener 349 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[350]" valueReference="946" description="Stiffness factor of fastener 350 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[351]" valueReference="947" description="Stiffness factor of fastener 351 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[352]" valueReference="948" description="Stiffness factor of fastener 352 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[353]" valueReference="949" description="Stiffness factor of fastener 353 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[354]" valueReference="950" description="Stiffness factor of fastener 354 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[355]" valueReference="951" description="Stiffness factor of fastener 355 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[356]" valueReference="952" description="Stiffness factor of fastener 356 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[357]" valueReference="953" description="Stiffness factor of fastener 357 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[358]" valueReference="954" description="Stiffness factor of fastener 358 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[359]" valueReference="955" description="Stiffness factor of fastener 359 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[360]" valueReference="956" description="Stiffness factor of fastener 360 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[361]" valueReference="957" description="Stiffness factor of fastener 361 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[362]" valueReference="958" description="Stiffness factor of fastener 362 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[363]" valueReference="959" description="Stiffness factor of fastener 363 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[364]" valueReference="960" description="Stiffness factor of fastener 364 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[365]" valueReference="961" description="Stiffness factor of fastener 365 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[366]" valueReference="962" description="Stiffness factor of fastener 366 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[367]" valueReference="963" description="Stiffness factor of fastener 367 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[368]" valueReference="964" description="Stiffness factor of fastener 368 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[369]" valueReference="965" description="Stiffness factor of fastener 369 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[370]" valueReference="966" description="Stiffness factor of fastener 370 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[371]" valueReference="967" description="Stiffness factor of fastener 371 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[372]" valueReference="968" description="Stiffness factor of fastener 372 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[373]" valueReference="969" description="Stiffness factor of fastener 373 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[374]" valueReference="970" description="Stiffness factor of fastener 374 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[375]" valueReference="971" description="Stiffness factor of fastener 375 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[376]" valueReference="972" description="Stiffness factor of fastener 376 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[377]" valueReference="973" description="Stiffness factor of fastener 377 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[378]" valueReference="974" description="Stiffness factor of fastener 378 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[379]" valueReference="975" description="Stiffness factor of fastener 379 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[380]" valueReference="976" description="Stiffness factor of fastener 380 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[381]" valueReference="977" description="Stiffness factor of fastener 381 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[382]" valueReference="978" description="Stiffness factor of fastener 382 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[383]" valueReference="979" description="Stiffness factor of fastener 383 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[384]" valueReference="980" description="Stiffness factor of fastener 384 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[385]" valueReference="981" description="Stiffness factor of fastener 385 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[386]" valueReference="982" description="Stiffness factor of fastener 386 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[387]" valueReference="983" description="Stiffness factor of fastener 387 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[388]" valueReference="984" description="Stiffness factor of fastener 388 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[389]" valueReference="985" description="Stiffness factor of fastener 389 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[390]" valueReference="986" description="Stiffness factor of fastener 390 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[391]" valueReference="987" description="Stiffness factor of fastener 391 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[392]" valueReference="988" description="Stiffness factor of fastener 392 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[393]" valueReference="989" description="Stiffness factor of fastener 393 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[394]" valueReference="990" description="Stiffness factor of fastener 394 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[395]" valueReference="991" description="Stiffness factor of fastener 395 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[396]" valueReference="992" description="Stiffness factor of fastener 396 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[397]" valueReference="993" description="Stiffness factor of fastener 397 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[398]" valueReference="994" description="Stiffness factor of fastener 398 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[399]" valueReference="995" description="Stiffness factor of fastener 399 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[400]" valueReference="996" description="Stiffness factor of fastener 400 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[401]" valueReference="997" description="Stiffness factor of fastener 401 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[402]" valueReference="998" description="Stiffness factor of fastener 402 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[403]" valueReference="999" description="Stiffness factor of fastener 403 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[404]" valueReference="1000" description="Stiffness factor of fastener 404 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[405]" valueReference="1001" description="Stiffness factor of fastener 405 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[406]" valueReference="1002" description="Stiffness factor of fastener 406 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[407]" valueReference="1003" description="Stiffness factor of fastener 407 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[408]" valueReference="1004" description="Stiffness factor of fastener 408 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[409]" valueReference="1005" description="Stiffness factor of fastener 409 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[410]" valueReference="1006" description="Stiffness factor of fastener 410 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[411]" valueReference="1007" description="Stiffness factor of fastener 411 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[412]" valueReference="1008" description="Stiffness factor of fastener 412 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[413]" valueReference="1009" description="Stiffness factor of fastener 413 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[414]" valueReference="1010" description="Stiffness factor of fastener 414 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[415]" valueReference="1011" description="Stiffness factor of fastener 415 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[416]" valueReference="1012" description="Stiffness factor of fastener 416 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[417]" valueReference="1013" description="Stiffness factor of fastener 417 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[418]" valueReference="1014" description="Stiffness factor of fastener 418 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[419]" valueReference="1015" description="Stiffness factor of fastener 419 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[420]" valueReference="1016" description="Stiffness factor of fastener 420 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[421]" valueReference="1017" description="Stiffness factor of fastener 421 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[422]" valueReference="1018" description="Stiffness factor of fastener 422 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[423]" valueReference="1019" description="Stiffness factor of fastener 423 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[424]" valueReference="1020" description="Stiffness factor of fastener 424 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[425]" valueReference="1021" description="Stiffness factor of fastener 425 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[426]" valueReference="1022" description="Stiffness factor of fastener 426 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[427]" valueReference="1023" description="Stiffness factor of fastener 427 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[428]" valueReference="1024" description="Stiffness factor of fastener 428 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[429]" valueReference="1025" description="Stiffness factor of fastener 429 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[430]" valueReference="1026" description="Stiffness factor of fastener 430 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[431]" valueReference="1027" description="Stiffness factor of fastener 431 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[432]" valueReference="1028" description="Stiffness factor of fastener 432 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[433]" valueReference="1029" description="Stiffness factor of fastener 433 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[434]" valueReference="1030" description="Stiffness factor of fastener 434 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[435]" valueReference="1031" description="Stiffness factor of fastener 435 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[436]" valueReference="1032" description="Stiffness factor of fastener 436 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[437]" valueReference="1033" description="Stiffness factor of fastener 437 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[438]" valueReference="1034" description="Stiffness factor of fastener 438 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[439]" valueReference="1035" description="Stiffness factor of fastener 439 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[440]" valueReference="1036" description="Stiffness factor of fastener 440 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[441]" valueReference="1037" description="Stiffness factor of fastener 441 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[442]" valueReference="1038" description="Stiffness factor of fastener 442 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[443]" valueReference="1039" description="Stiffness factor of fastener 443 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[444]" valueReference="1040" description="Stiffness factor of fastener 444 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[445]" valueReference="1041" description="Stiffness factor of fastener 445 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[446]" valueReference="1042" description="Stiffness factor of fastener 446 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[447]" valueReference="1043" description="Stiffness factor of fastener 447 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[448]" valueReference="1044" description="Stiffness factor of fastener 448 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[449]" valueReference="1045" description="Stiffness factor of fastener 449 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[450]" valueReference="1046" description="Stiffness factor of fastener 450 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[451]" valueReference="1047" description="Stiffness factor of fastener 451 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[452]" valueReference="1048" description="Stiffness factor of fastener 452 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[453]" valueReference="1049" description="Stiffness factor of fastener 453 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[454]" valueReference="1050" description="Stiffness factor of fastener 454 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[455]" valueReference="1051" description="Stiffness factor of fastener 455 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[456]" valueReference="1052" description="Stiffness factor of fastener 456 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[457]" valueReference="1053" description="Stiffness factor of fastener 457 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[458]" valueReference="1054" description="Stiffness factor of fastener 458 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[459]" valueReference="1055" description="Stiffness factor of fastener 459 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[460]" valueReference="1056" description="Stiffness factor of fastener 460 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[461]" valueReference="1057" description="Stiffness factor of fastener 461 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[462]" valueReference="1058" description="Stiffness factor of fastener 462 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[463]" valueReference="1059" description="Stiffness factor of fastener 463 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[464]" valueReference="1060" description="Stiffness factor of fastener 464 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[465]" valueReference="1061" description="Stiffness factor of fastener 465 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[466]" valueReference="1062" description="Stiffness factor of fastener 466 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[467]" valueReference="1063" description="Stiffness factor of fastener 467 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[468]" valueReference="1064" description="Stiffness factor of fastener 468 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[469]" valueReference="1065" description="Stiffness factor of fastener 469 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[470]" valueReference="1066" description="Stiffness factor of fastener 470 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[471]" valueReference="1067" description="Stiffness factor of fastener 471 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[472]" valueReference="1068" description="Stiffness factor of fastener 472 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[473]" valueReference="1069" description="Stiffness factor of fastener 473 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[474]" valueReference="1070" description="Stiffness factor of fastener 474 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[475]" valueReference="1071" description="Stiffness factor of fastener 475 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[476]" valueReference="1072" description="Stiffness factor of fastener 476 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[477]" valueReference="1073" description="Stiffness factor of fastener 477 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[478]" valueReference="1074" description="Stiffness factor of fastener 478 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[479]" valueReference="1075" description="Stiffness factor of fastener 479 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[480]" valueReference="1076" description="Stiffness factor of fastener 480 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[481]" valueReference="1077" description="Stiffness factor of fastener 481 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[482]" valueReference="1078" description="Stiffness factor of fastener 482 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[483]" valueReference="1079" description="Stiffness factor of fastener 483 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[484]" valueReference="1080" description="Stiffness factor of fastener 484 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[485]" valueReference="1081" description="Stiffness factor of fastener 485 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[486]" valueReference="1082" description="Stiffness factor of fastener 486 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[487]" valueReference="1083" description="Stiffness factor of fastener 487 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[488]" valueReference="1084" description="Stiffness factor of fastener 488 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[489]" valueReference="1085" description="Stiffness factor of fastener 489 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[490]" valueReference="1086" description="Stiffness factor of fastener 490 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[491]" valueReference="1087" description="Stiffness factor of fastener 491 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[492]" valueReference="1088" description="Stiffness factor of fastener 492 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[493]" valueReference="1089" description="Stiffness factor of fastener 493 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[494]" valueReference="1090" description="Stiffness factor of fastener 494 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[495]" valueReference="1091" description="Stiffness factor of fastener 495 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[496]" valueReference="1092" description="Stiffness factor of fastener 496 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[497]" valueReference="1093" description="Stiffness factor of fastener 497 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[498]" valueReference="1094" description="Stiffness factor of fastener 498 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[499]" valueReference="1095" description="Stiffness factor of fastener 499 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[500]" valueReference="1096" description="Stiffness factor of fastener 500 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[501]" valueReference="1097" description="Stiffness factor of fastener 501 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[502]" valueReference="1098" description="Stiffness factor of fastener 502 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[503]" valueReference="1099" description="Stiffness factor of fastener 503 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[504]" valueReference="1100" description="Stiffness factor of fastener 504 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[505]" valueReference="1101" description="Stiffness factor of fastener 505 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[506]" valueReference="1102" description="Stiffness factor of fastener 506 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[507]" valueReference="1103" description="Stiffness factor of fastener 507 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[508]" valueReference="1104" description="Stiffness factor of fastener 508 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[509]" valueReference="1105" description="Stiffness factor of fastener 509 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[510]" valueReference="1106" description="Stiffness factor of fastener 510 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[511]" valueReference="1107" description="Stiffness factor of fastener 511 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fastener_stiffness_factor[512]" valueReference="1108" description="Stiffness factor of fastener 512 counted from the rail start (1 = the first) (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rail_profile_file" valueReference="1109" description="Path of a rail profile CSV (header x_m,z_m; m, downward positive; absolute or relative to the host&apos;s working directory), read at fmi2ExitInitializationMode; each wheel sees it at its position, added to rail_irregularity_m[j]. Empty: a smooth rail" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_beam" valueReference="1110" description="Beam theory of the rail: 0 = Euler-Bernoulli (the paper&apos;s Hermite elements), 1 = Timoshenko (shear deformation and rotary inertia, Friedman &amp; Kosmatka 1993)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_shear_coefficient" valueReference="1111" description="Timoshenko shear coefficient kappa of the rail section (dimensionless; used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="1" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_area_m2" valueReference="1112" description="Cross-section area of the rail A_r (60E1: 7.67e-3 m2; used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0.0001" max="0.05" start="0.00767"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_shear_modulus_pa" valueReference="1113" description="Shear modulus of the rail G_r, E/3 .. E/2 (used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="2.2250738585072014e-308" start="79200000000"/>
    </ScalarVariable>
    <ScalarVariable name="track.rail_rotary_inertia" valueReference="1114" description="Whether the Timoshenko rail carries the rotary inertia of its sections m_r I_r / A_r: 1 = yes (a full Timoshenko beam), 0 = shear deformation only (used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="track.pad_length_m" valueReference="1115" description="Rail pad length along the rail, 0 .. track.fastener_spacing_m: each fastener&apos;s stiffness and damping spread uniformly over it (0 = point fasteners, the paper&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rail_profile_interpolation" valueReference="1116" description="How the points of rail_profile_file are read between them: 0 = linearly, 1 = through the natural cubic spline that passes through them (slope and curvature continuous; for measured profiles, whose linear reading puts a kink at every point). 1 needs a rail_profile_file" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
