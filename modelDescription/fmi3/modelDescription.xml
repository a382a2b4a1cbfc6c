<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="railtwin" instantiationToken="{8afb0a77-a08e-c8e4-f7d1-19f1954d749b}" description="Metro vehicle (10 DOF) on a direct-fixation track with failed rail fasteners: Euler-Bernoulli rail of Hermite elements on discrete fasteners, Hertz contact, Newmark-beta (Wang, Mao &amp; Hu 2015, corrected as in docs/model.md)" version="0.1.0" generationTool="railtwin-fmu (generated from fmu/src/variables.rs)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="railtwin" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard (the model cannot go on)"/>
    <Category name="logStatusError" description="Messages with status fmi3Error (always passed to the logger)"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal (always passed to the logger)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4.5" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000002" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <UInt64 name="n_fasteners" valueReference="1000000" description="Number of fasteners the arrays fastener_gamma and fastener_stiffness_factor describe, counted from the rail start (structural parameter: set it in Configuration Mode; fasteners beyond the configured rail must keep gamma 0 and factor 1)" causality="structuralParameter" variability="fixed" min="1" max="1000000" start="512"/>
    <UInt64 name="n_sensors" valueReference="1000001" description="Number of rail sensors: the length of sensor_x_m and sensor_rail_displacement_m (structural parameter: set it in Configuration Mode; new sensor k, counted from 1, starts at 65.2 m + (k - 1) * 0.3125 m)" causality="structuralParameter" variability="fixed" min="1" max="100000" start="16"/>
    <Float64 name="run.speed_kmh" valueReference="0" description="Constant vehicle speed (paper Section 5: 80 km/h)" causality="parameter" variability="fixed" initial="exact" unit="km/h" min="2.2250738585072014e-308" start="80"/>
    <Float64 name="run.x_front_start_m" valueReference="1" description="Position of the leading wheelset at the start time (x = 0 in the paper)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="run.dt_s" valueReference="2" description="Internal Newmark time step: a communication step is sub-stepped with it, landing on the communication point (within 1e-6 of it); no internal step is shorter than 1 % of it (a shorter rest is folded into the last step)" causality="parameter" variability="fixed" initial="exact" unit="s" min="2.2250738585072014e-308" max="0.01" start="0.0001"/>
    <Float64 name="run.tolerance_m" valueReference="3" description="Convergence tolerance of the wheel/rail coupling iteration (paper Eq. 21: 1e-6 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="2.2250738585072014e-308" start="0.000001"/>
    <Int32 name="run.max_iterations" valueReference="4" description="Largest number of coupling iterations in one time step; more ends the run (fmi3DoStep returns terminateSimulation = true)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="50"/>
    <Float64 name="run.gravity_m_s2" valueReference="5" description="Gravitational acceleration (docs/model.md: 9.8)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="2.2250738585072014e-308" start="9.8"/>
    <Float64 name="vehicle.carbody_mass_kg" valueReference="6" description="Car body mass m_v (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="2.2250738585072014e-308" start="21800"/>
    <Float64 name="vehicle.bogie_mass_kg" valueReference="7" description="Mass of one bogie m_t (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="2.2250738585072014e-308" start="1300"/>
    <Float64 name="vehicle.wheelset_mass_kg" valueReference="8" description="Mass of one wheelset m_w (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="2.2250738585072014e-308" start="900"/>
    <Float64 name="vehicle.carbody_pitch_inertia_kg_m2" valueReference="9" description="Car body pitch moment of inertia I_v (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="2.2250738585072014e-308" start="250000"/>
    <Float64 name="vehicle.bogie_pitch_inertia_kg_m2" valueReference="10" description="Bogie pitch moment of inertia I_t (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="2.2250738585072014e-308" start="800"/>
    <Float64 name="vehicle.primary_stiffness_n_per_m" valueReference="11" description="Primary suspension stiffness k_p per wheelset (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="2.2250738585072014e-308" start="1400000"/>
    <Float64 name="vehicle.secondary_stiffness_n_per_m" valueReference="12" description="Secondary suspension stiffness k_s per bogie (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="2.2250738585072014e-308" start="480000"/>
    <Float64 name="vehicle.primary_damping_n_s_per_m" valueReference="13" description="Primary suspension damping c_p per wheelset (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="30000"/>
    <Float64 name="vehicle.secondary_damping_n_s_per_m" valueReference="14" description="Secondary suspension damping c_s per bogie (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="160000"/>
    <Float64 name="vehicle.bogie_half_spacing_m" valueReference="15" description="Half the distance between the bogie centres l_t (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="2.2250738585072014e-308" start="6.3"/>
    <Float64 name="vehicle.axle_half_spacing_m" valueReference="16" description="Half the axle distance of a bogie l_w (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="m" min="2.2250738585072014e-308" start="1.1"/>
    <Float64 name="track.x_start_m" valueReference="17" description="Position of the rail&apos;s first (clamped) end; must lie on the node grid" causality="parameter" variability="fixed" initial="exact" unit="m" start="-39.8"/>
    <Float64 name="track.x_end_m" valueReference="18" description="Position of the rail&apos;s last (clamped) end; must lie on the node grid. The vehicle reaching it ends the run (fmi3DoStep returns terminateSimulation = true)" causality="parameter" variability="fixed" initial="exact" unit="m" start="125.2"/>
    <Float64 name="track.first_fastener_x_m" valueReference="19" description="Origin of the fastener grid: fasteners sit at first_fastener_x_m + k * fastener_spacing_m" causality="parameter" variability="fixed" initial="exact" unit="m" start="-39.8"/>
    <Int32 name="track.elements_per_spacing" valueReference="20" description="Rail beam elements per fastener spacing (1 = the paper&apos;s mesh)" causality="parameter" variability="fixed" initial="exact" min="1" max="64" start="1"/>
    <Float64 name="track.rail_mass_kg_per_m" valueReference="21" description="Rail mass per unit length m_r (Table 2)" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="2.2250738585072014e-308" start="60.64"/>
    <Float64 name="track.rail_youngs_modulus_pa" valueReference="22" description="Young&apos;s modulus of the rail E_r (Table 2)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="2.2250738585072014e-308" start="206000000000"/>
    <Float64 name="track.rail_second_moment_m4" valueReference="23" description="Second moment of area of the rail I_r (Table 2)" causality="parameter" variability="fixed" initial="exact" unit="m4" min="2.2250738585072014e-308" start="0.00003217"/>
    <Float64 name="track.fastener_spacing_m" valueReference="24" description="Fastener spacing l_s (Table 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="2.2250738585072014e-308" start="0.625"/>
    <Float64 name="track.fastener_stiffness_n_per_m" valueReference="25" description="Stiffness of a healthy fastener k_f (Table 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0" start="16256000"/>
    <Float64 name="track.fastener_damping_n_s_per_m" valueReference="26" description="Damping of a healthy fastener c_f (Table 2, unit corrected to N s/m)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="10000"/>
    <Float64 name="contact.hertz_constant_n_per_m1_5" valueReference="27" description="Hertz contact constant C_H (Eq. 11)" causality="parameter" variability="fixed" initial="exact" unit="N/m1.5" min="2.2250738585072014e-308" start="93700000000"/>
    <Float64 name="fastener_gamma" valueReference="28" description="Invalidation factor of each fastener counted from the rail start, element 1 the first fastener at or after track.x_start_m (elements count from 1 in messages, as names do: element k is C index k - 1) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed); the paper&apos;s failed fastener at 65.2 m is element 169 (C index 168)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0">
      <Dimension valueReference="1000000"/>
    </Float64>
    <Float64 name="sensor_x_m" valueReference="540" description="Position of each rail sensor along the track (must lie on the rail)" causality="parameter" variability="fixed" initial="exact" unit="m" start="65.2 65.5125 65.825 66.1375 66.45 66.7625 67.075 67.3875 67.7 68.0125 68.325 68.6375 68.95 69.2625 69.575 69.8875">
      <Dimension valueReference="1000001"/>
    </Float64>
    <Float64 name="rail_irregularity_m[1]" valueReference="556" description="Vertical rail irregularity under wheelset 1 (downward positive = a dip), held over the communication step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="rail_irregularity_m[2]" valueReference="557" description="Vertical rail irregularity under wheelset 2 (downward positive = a dip), held over the communication step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="rail_irregularity_m[3]" valueReference="558" description="Vertical rail irregularity under wheelset 3 (downward positive = a dip), held over the communication step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="rail_irregularity_m[4]" valueReference="559" description="Vertical rail irregularity under wheelset 4 (downward positive = a dip), held over the communication step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="contact_force_n[1]" valueReference="560" description="Wheel/rail contact force of wheelset 1 (compression positive)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="contact_force_n[2]" valueReference="561" description="Wheel/rail contact force of wheelset 2 (compression positive)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="contact_force_n[3]" valueReference="562" description="Wheel/rail contact force of wheelset 3 (compression positive)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="contact_force_n[4]" valueReference="563" description="Wheel/rail contact force of wheelset 4 (compression positive)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="carbody_displacement_m" valueReference="564" description="Car body vertical displacement Zv (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="carbody_pitch_rad" valueReference="565" description="Car body pitch thv (front-down positive)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="bogie_displacement_m[1]" valueReference="566" description="Vertical displacement of bogie 1 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bogie_pitch_rad[1]" valueReference="567" description="Pitch of bogie 1 (front-down positive)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="bogie_displacement_m[2]" valueReference="568" description="Vertical displacement of bogie 2 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bogie_pitch_rad[2]" valueReference="569" description="Pitch of bogie 2 (front-down positive)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="wheelset_displacement_m[1]" valueReference="570" description="Vertical displacement of wheelset 1 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheelset_displacement_m[2]" valueReference="571" description="Vertical displacement of wheelset 2 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheelset_displacement_m[3]" valueReference="572" description="Vertical displacement of wheelset 3 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheelset_displacement_m[4]" valueReference="573" description="Vertical displacement of wheelset 4 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="carbody_acceleration_m_s2" valueReference="574" description="Car body vertical acceleration at its centre of mass (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="x_front_m" valueReference="575" description="Position of the leading wheelset along the track" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_displacement_under_wheel_m[1]" valueReference="576" description="Rail displacement under wheelset 1 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_displacement_under_wheel_m[2]" valueReference="577" description="Rail displacement under wheelset 2 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_displacement_under_wheel_m[3]" valueReference="578" description="Rail displacement under wheelset 3 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rail_displacement_under_wheel_m[4]" valueReference="579" description="Rail displacement under wheelset 4 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="sensor_rail_displacement_m" valueReference="580" description="Rail displacement at each sensor (at sensor_x_m, downward positive)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension valueReference="1000001"/>
    </Float64>
    <Int32 name="coupling_iterations" valueReference="596" description="Wheel/rail coupling iterations of the last internal time step" causality="local" variability="discrete" initial="calculated"/>
    <Float64 name="fastener_stiffness_factor" valueReference="597" description="Stiffness factor of each fastener counted from the rail start (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)" causality="parameter" variability="fixed" initial="exact" min="0" max="100" start="1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1">
      <Dimension valueReference="1000000"/>
    </Float64>
    <String name="rail_profile_file" valueReference="1109" description="Path of a rail profile CSV (header x_m,z_m; m, downward positive; absolute or relative to the host&apos;s working directory), read at fmi3ExitInitializationMode; each wheel sees it at its position, added to rail_irregularity_m[j]. Empty: a smooth rail" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Int32 name="track.rail_beam" valueReference="1110" description="Beam theory of the rail: 0 = Euler-Bernoulli (the paper&apos;s Hermite elements), 1 = Timoshenko (shear deformation and rotary inertia, Friedman &amp; Kosmatka 1993)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="track.rail_shear_coefficient" valueReference="1111" description="Timoshenko shear coefficient kappa of the rail section (dimensionless; used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact" min="0.1" max="1" start="0.4"/>
    <Float64 name="track.rail_area_m2" valueReference="1112" description="Cross-section area of the rail A_r (60E1: 7.67e-3 m2; used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0.0001" max="0.05" start="0.00767"/>
    <Float64 name="track.rail_shear_modulus_pa" valueReference="1113" description="Shear modulus of the rail G_r, E/3 .. E/2 (used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="2.2250738585072014e-308" start="79200000000"/>
    <Int32 name="track.rail_rotary_inertia" valueReference="1114" description="Whether the Timoshenko rail carries the rotary inertia of its sections m_r I_r / A_r: 1 = yes (a full Timoshenko beam), 0 = shear deformation only (used only with track.rail_beam = 1)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Float64 name="track.pad_length_m" valueReference="1115" description="Rail pad length along the rail, 0 .. track.fastener_spacing_m: each fastener&apos;s stiffness and damping spread uniformly over it (0 = point fasteners, the paper&apos;s model)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0"/>
    <Int32 name="rail_profile_interpolation" valueReference="1116" description="How the points of rail_profile_file are read between them: 0 = linearly, 1 = through the natural cubic spline that passes through them (slope and curvature continuous; for measured profiles, whose linear reading puts a kink at every point). 1 needs a rail_profile_file" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="560"/>
    <Output valueReference="561"/>
    <Output valueReference="562"/>
    <Output valueReference="563"/>
    <Output valueReference="564"/>
    <Output valueReference="565"/>
    <Output valueReference="566"/>
    <Output valueReference="567"/>
    <Output valueReference="568"/>
    <Output valueReference="569"/>
    <Output valueReference="570"/>
    <Output valueReference="571"/>
    <Output valueReference="572"/>
    <Output valueReference="573"/>
    <Output valueReference="574"/>
    <Output valueReference="575"/>
    <Output valueReference="576"/>
    <Output valueReference="577"/>
    <Output valueReference="578"/>
    <Output valueReference="579"/>
    <Output valueReference="580"/>
    <InitialUnknown valueReference="560"/>
    <InitialUnknown valueReference="561"/>
    <InitialUnknown valueReference="562"/>
    <InitialUnknown valueReference="563"/>
    <InitialUnknown valueReference="564"/>
    <InitialUnknown valueReference="565"/>
    <InitialUnknown valueReference="566"/>
    <InitialUnknown valueReference="567"/>
    <InitialUnknown valueReference="568"/>
    <InitialUnknown valueReference="569"/>
    <InitialUnknown valueReference="570"/>
    <InitialUnknown valueReference="571"/>
    <InitialUnknown valueReference="572"/>
    <InitialUnknown valueReference="573"/>
    <InitialUnknown valueReference="574"/>
    <InitialUnknown valueReference="575"/>
    <InitialUnknown valueReference="576"/>
    <InitialUnknown valueReference="577"/>
    <InitialUnknown valueReference="578"/>
    <InitialUnknown valueReference="579"/>
    <InitialUnknown valueReference="580"/>
  </ModelStructure>
</fmiModelDescription>
