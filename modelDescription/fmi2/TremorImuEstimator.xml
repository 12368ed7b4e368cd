<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of crates/tremor-imu-fmu by `cargo xtask model-description`; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TremorImuEstimator"
  guid="{fca4f997-7e89-49d2-d59e-0d6c0348a483}"
  description="All-accelerometer (6A) estimator of Ang, Khosla and Riviere: six accelerometer readings in, angular velocity, attitude and tool-tip (tremor) estimates out"
  generationTool="tremor-imu-fmu 0.1.0"
  license="MIT OR Apache-2.0"
  version="0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="TremorImuEstimator"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2/s4">
      <BaseUnit m="2" s="-4"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="OmegaVariant" description="Estimator variant: how the angular velocity is recovered from the differential accelerations, open loop or drift-bounded">
      <Enumeration>
        <Item name="paper" value="1" description="Eqs. (3)-(4) as printed, open loop: integrate the whole differential acceleration; the attitude drifts tens of degrees within seconds with sensor noise (the design under verification)"/>
        <Item name="centripetal_compensated" value="2" description="Open loop, centripetal term of eq. (2) subtracted before integrating (review note 5); its error feedback is unstable: with sensor noise it runs away within seconds even at rest, so use it noise-free or for short runs"/>
        <Item name="drift_bounded" value="3" description="Product default: centripetal-compensated rate with a tilt loop on the measured gravity direction and a yaw-rate leak (tremor_imu::drift); tilt and rates bounded for hours, tremor band from the rate path"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="CancelMethod" description="Tremor canceller method (tremor_imu::tremor::Method)">
      <Enumeration>
        <Item name="wflc" value="1" description="WFLC-FLC (Riviere, Rader, Thakor 1998): one tracked frequency per axis, envelope time constant cancel.time_constant"/>
        <Item name="bmflc" value="2" description="BMFLC (Veluvolu, Latt, Ang 2007): 6-16 Hz in 0.5 Hz bins adapted by LMS"/>
        <Item name="bmflc_kf" value="3" description="BMFLC-KF (Veluvolu, Ang 2011): the BMFLC's weights by a Kalman filter"/>
        <Item name="wiener" value="4" description="Adaptive causal Wiener predictor: 200-tap FIR from the normal equations on running correlations, target reconstructed through the band-pass's inverse, noise part from the estimator's in-band floor (the default)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="State-machine transitions and other events"/>
    <Category name="logSensorData" description="Bad sensor readings (missing, at or beyond the range, stuck) and their recovery, with the channel and what replaced it"/>
    <Category name="logStatusWarning" description="Calls that return a warning"/>
    <Category name="logStatusError" description="Calls that return an error: the message names the problem"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="readings.a1x" valueReference="1" description="Accelerometer reading (specific force along the sensing axis, +G0 with the axis up at rest; starts at the at-rest value with Z_B up), eq. (18) order; held constant (zero-order hold) over each communication step. NaN = missing sample; a missing, out-of-range or stuck reading is replaced (see screening.*), channel a1x" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="readings.a1z" valueReference="2" description="Accelerometer reading (specific force along the sensing axis, +G0 with the axis up at rest; starts at the at-rest value with Z_B up), eq. (18) order; held constant (zero-order hold) over each communication step. NaN = missing sample; a missing, out-of-range or stuck reading is replaced (see screening.*), channel a1z" causality="input" variability="continuous">
      <Real unit="m/s2" start="9.80665"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="readings.a2y" valueReference="3" description="Accelerometer reading (specific force along the sensing axis, +G0 with the axis up at rest; starts at the at-rest value with Z_B up), eq. (18) order; held constant (zero-order hold) over each communication step. NaN = missing sample; a missing, out-of-range or stuck reading is replaced (see screening.*), channel a2y" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="readings.a2z" valueReference="4" description="Accelerometer reading (specific force along the sensing axis, +G0 with the axis up at rest; starts at the at-rest value with Z_B up), eq. (18) order; held constant (zero-order hold) over each communication step. NaN = missing sample; a missing, out-of-range or stuck reading is replaced (see screening.*), channel a2z" causality="input" variability="continuous">
      <Real unit="m/s2" start="9.80665"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="readings.a3x" valueReference="5" description="Accelerometer reading (specific force along the sensing axis, +G0 with the axis up at rest; starts at the at-rest value with Z_B up), eq. (18) order; held constant (zero-order hold) over each communication step. NaN = missing sample; a missing, out-of-range or stuck reading is replaced (see screening.*), channel a3x" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="readings.a3y" valueReference="6" description="Accelerometer reading (specific force along the sensing axis, +G0 with the axis up at rest; starts at the at-rest value with Z_B up), eq. (18) order; held constant (zero-order hold) over each communication step. NaN = missing sample; a missing, out-of-range or stuck reading is replaced (see screening.*), channel a3y" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="sample_period" valueReference="7" description="Internal sample period T of the sensors and the estimator, independent of the communication step; samples at t_k = startTime + k T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="geometry.p1.x" valueReference="8" description="Position of sensor {1} in {B}, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.012"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="geometry.p1.y" valueReference="9" description="Position of sensor {1} in {B}, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="-0.012"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="geometry.p1.z" valueReference="10" description="Position of sensor {1} in {B}, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="geometry.p2.x" valueReference="11" description="Position of sensor {2} in {B}, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="-0.012"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="geometry.p2.y" valueReference="12" description="Position of sensor {2} in {B}, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.012"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="geometry.p2.z" valueReference="13" description="Position of sensor {2} in {B}, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="geometry.p3.x" valueReference="14" description="Position of sensor {3} in {B}, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="geometry.p3.y" valueReference="15" description="Position of sensor {3} in {B}, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="-0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="geometry.p3.z" valueReference="16" description="Position of sensor {3} in {B}, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="geometry.tip_distance" valueReference="17" description="l1 of eq. (15): the tool tip is at [0, 0, l1] in {B}" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.15"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="estimator.omega_variant" valueReference="18" description="Estimator variant: paper (eqs. 3-4 as printed, open loop), centripetal_compensated (open loop, unstable with noise after seconds) or drift_bounded (default); estimator.variant, when nonzero, overrides it" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="OmegaVariant" start="3"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="estimator.variant" valueReference="19" description="Estimator variant as an Integer, for importers that skip Enumerations (ecos, libcosim): 0 = as estimator.omega_variant says (default: drift_bounded), 1 = paper, 2 = centripetal_compensated, 3 = drift_bounded; when nonzero it wins over the enumeration" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="estimator.band_pass.highpass" valueReference="20" description="Corner of the 4th-order Butterworth high-pass of the tremor band" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="1000000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="estimator.band_pass.lowpass" valueReference="21" description="Corner of the 2nd-order Butterworth low-pass of the tremor band (below Nyquist)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" max="1000000000.0" start="40.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="estimator.channel_noise_variance.a1x" valueReference="22" description="Per-sample noise variance the estimator assumes for the fusion weights of eq. (14), channel a1x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s4" min="0.0" max="1000000000000.0" start="0.00385"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="estimator.channel_noise_variance.a1z" valueReference="23" description="Per-sample noise variance the estimator assumes for the fusion weights of eq. (14), channel a1z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s4" min="0.0" max="1000000000000.0" start="0.00385"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="estimator.channel_noise_variance.a2y" valueReference="24" description="Per-sample noise variance the estimator assumes for the fusion weights of eq. (14), channel a2y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s4" min="0.0" max="1000000000000.0" start="0.00385"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="estimator.channel_noise_variance.a2z" valueReference="25" description="Per-sample noise variance the estimator assumes for the fusion weights of eq. (14), channel a2z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s4" min="0.0" max="1000000000000.0" start="0.00385"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="estimator.channel_noise_variance.a3x" valueReference="26" description="Per-sample noise variance the estimator assumes for the fusion weights of eq. (14), channel a3x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s4" min="0.0" max="1000000000000.0" start="0.00385"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="estimator.channel_noise_variance.a3y" valueReference="27" description="Per-sample noise variance the estimator assumes for the fusion weights of eq. (14), channel a3y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s4" min="0.0" max="1000000000000.0" start="0.00385"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="estimator.initial.attitude_wb.w" valueReference="28" description="Initial attitude q_WB of the estimator (normalised), scalar part w w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="estimator.initial.attitude_wb.x" valueReference="29" description="Initial attitude q_WB of the estimator (normalised), vector part x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="estimator.initial.attitude_wb.y" valueReference="30" description="Initial attitude q_WB of the estimator (normalised), vector part y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="estimator.initial.attitude_wb.z" valueReference="31" description="Initial attitude q_WB of the estimator (normalised), vector part z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="estimator.initial.angular_velocity_b.x" valueReference="32" description="Initial angular velocity of the estimator in {B} (constant of eq. 3), x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="estimator.initial.angular_velocity_b.y" valueReference="33" description="Initial angular velocity of the estimator in {B} (constant of eq. 3), y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="estimator.initial.angular_velocity_b.z" valueReference="34" description="Initial angular velocity of the estimator in {B} (constant of eq. 3), z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="estimator.initial.velocity_w.x" valueReference="35" description="Initial velocity of the origin of {B} in {W} (constant of eq. 11), x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="estimator.initial.velocity_w.y" valueReference="36" description="Initial velocity of the origin of {B} in {W} (constant of eq. 11), y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="estimator.initial.velocity_w.z" valueReference="37" description="Initial velocity of the origin of {B} in {W} (constant of eq. 11), z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="screening.range" valueReference="38" description="Sensor range: a reading with |r| &gt;= range is at or beyond the rail and is replaced so that its pair difference (eq. 3) keeps its last value (default 2 g, the ADXL-202E full scale)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="1000000000.0" start="19.6133"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="screening.stuck_updates" valueReference="39" description="A reading bit-identical for this many consecutive updates (doSteps that take samples) while another good channel changed is stuck and is replaced so that its pair difference (eq. 3) keeps its last value; 0 = no stuck test" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="50"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="estimate.angular_velocity_b.x" valueReference="40" description="Estimated angular velocity of {B} relative to {W}, in {B} (Omega, eq. 4); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="estimate.angular_velocity_b.y" valueReference="41" description="Estimated angular velocity of {B} relative to {W}, in {B} (Omega, eq. 4); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="estimate.angular_velocity_b.z" valueReference="42" description="Estimated angular velocity of {B} relative to {W}, in {B} (Omega, eq. 4); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="estimate.angular_acceleration_b.x" valueReference="43" description="Estimated angular acceleration in {B} (alpha, eq. 2); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="estimate.angular_acceleration_b.y" valueReference="44" description="Estimated angular acceleration in {B} (alpha, eq. 2); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="estimate.angular_acceleration_b.z" valueReference="45" description="Estimated angular acceleration in {B} (alpha, eq. 2); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="estimate.angular_displacement_b.x" valueReference="46" description="Angular displacement Theta of eq. (5), the integral of the estimated body rate; value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="estimate.angular_displacement_b.y" valueReference="47" description="Angular displacement Theta of eq. (5), the integral of the estimated body rate; value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="estimate.angular_displacement_b.z" valueReference="48" description="Angular displacement Theta of eq. (5), the integral of the estimated body rate; value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="estimate.attitude_wb.w" valueReference="49" description="Estimated attitude q_WB (eqs. 6-8), body to world; value of the last internal sample at or before the communication point, scalar part w w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="estimate.attitude_wb.x" valueReference="50" description="Estimated attitude q_WB (eqs. 6-8), body to world; value of the last internal sample at or before the communication point, vector part x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="estimate.attitude_wb.y" valueReference="51" description="Estimated attitude q_WB (eqs. 6-8), body to world; value of the last internal sample at or before the communication point, vector part y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="estimate.attitude_wb.z" valueReference="52" description="Estimated attitude q_WB (eqs. 6-8), body to world; value of the last internal sample at or before the communication point, vector part z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="estimate.origin_specific_force_b.x" valueReference="53" description="Fused specific force at the origin of {B}, in {B} (eq. 14); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="estimate.origin_specific_force_b.y" valueReference="54" description="Fused specific force at the origin of {B}, in {B} (eq. 14); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="estimate.origin_specific_force_b.z" valueReference="55" description="Fused specific force at the origin of {B}, in {B} (eq. 14); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="estimate.origin_acceleration_w.x" valueReference="56" description="Estimated acceleration of the origin of {B} in {W}, gravity removed (A_E, eq. 10); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="estimate.origin_acceleration_w.y" valueReference="57" description="Estimated acceleration of the origin of {B} in {W}, gravity removed (A_E, eq. 10); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="estimate.origin_acceleration_w.z" valueReference="58" description="Estimated acceleration of the origin of {B} in {W}, gravity removed (A_E, eq. 10); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="estimate.origin_velocity_w.x" valueReference="59" description="Estimated velocity of the origin of {B} in {W} (U_E, eq. 11); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="estimate.origin_velocity_w.y" valueReference="60" description="Estimated velocity of the origin of {B} in {W} (U_E, eq. 11); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="estimate.origin_velocity_w.z" valueReference="61" description="Estimated velocity of the origin of {B} in {W} (U_E, eq. 11); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="estimate.origin_displacement_w.x" valueReference="62" description="Estimated displacement of the origin of {B} since the start, in {W}; value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="estimate.origin_displacement_w.y" valueReference="63" description="Estimated displacement of the origin of {B} since the start, in {W}; value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="estimate.origin_displacement_w.z" valueReference="64" description="Estimated displacement of the origin of {B} since the start, in {W}; value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="estimate.tip_velocity_w.x" valueReference="65" description="Estimated tool-tip velocity in {W} (U_tip, eq. 15); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="estimate.tip_velocity_w.y" valueReference="66" description="Estimated tool-tip velocity in {W} (U_tip, eq. 15); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="estimate.tip_velocity_w.z" valueReference="67" description="Estimated tool-tip velocity in {W} (U_tip, eq. 15); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="estimate.tip_displacement_w.x" valueReference="68" description="Estimated tool-tip displacement since the start, in {W} (eq. 16); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="estimate.tip_displacement_w.y" valueReference="69" description="Estimated tool-tip displacement since the start, in {W} (eq. 16); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="estimate.tip_displacement_w.z" valueReference="70" description="Estimated tool-tip displacement since the start, in {W} (eq. 16); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="estimate.tremor_tip_displacement_w.x" valueReference="71" description="Tool-tip displacement in the tremor band (band-pass of estimate.tip_displacement_w; drift_bounded: of the double integral of the tip acceleration, same transfer function), in {W}; value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="estimate.tremor_tip_displacement_w.y" valueReference="72" description="Tool-tip displacement in the tremor band (band-pass of estimate.tip_displacement_w; drift_bounded: of the double integral of the tip acceleration, same transfer function), in {W}; value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="estimate.tremor_tip_displacement_w.z" valueReference="73" description="Tool-tip displacement in the tremor band (band-pass of estimate.tip_displacement_w; drift_bounded: of the double integral of the tip acceleration, same transfer function), in {W}; value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="estimate.tremor_tip_displacement_b.x" valueReference="74" description="Tool-tip displacement in the tremor band in the instrument frame {B} (estimate.tremor_tip_displacement_w rotated by the inverse attitude): what a tool-mounted manipulator cancels; does not depend on a yaw offset; value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="estimate.tremor_tip_displacement_b.y" valueReference="75" description="Tool-tip displacement in the tremor band in the instrument frame {B} (estimate.tremor_tip_displacement_w rotated by the inverse attitude): what a tool-mounted manipulator cancels; does not depend on a yaw offset; value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="estimate.tremor_tip_displacement_b.z" valueReference="76" description="Tool-tip displacement in the tremor band in the instrument frame {B} (estimate.tremor_tip_displacement_w rotated by the inverse attitude): what a tool-mounted manipulator cancels; does not depend on a yaw offset; value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="cancel.method" valueReference="77" description="Tremor canceller method; the WFLC parameters below apply to wflc only" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="CancelMethod" start="4"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="cancel.noise_scale" valueReference="78" description="Scale of the input noise model the Wiener predictor and the supervisor use: 1 = the estimator's in-band floor for estimator.channel_noise_variance (tremor_imu::inband, at 10 Hz, per axis), 0 = noise-free readings" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="cancel.supervised" valueReference="79" description="Supervisor on: per axis the command fades out (tremor.cancel_gain_b) while the canceller's own prediction error is not below the in-band signal, the signal is within 2.5x the noise floor, or a reading was bad" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="cancel.lead" valueReference="80" description="How far beyond the next sample tremor.cancel_command_b predicts the tremor: the delay of what follows (the manipulator's group delay 2 zeta / w_n, 2.23 ms for 100 Hz and damping 0.7, plus one sample T per step of delay a co-simulation master adds between the readings and the manipulator)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1.0" start="0.0022281692032865346"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="cancel.amplitude_floor" valueReference="81" description="Tremor amplitude (of the band-passed displacement) below which the WFLC's frequency update is attenuated, so that with no tremor the frequency holds (about a fiftieth of the smallest tremor to track)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-12" max="1.0" start="5e-7"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="cancel.time_constant" valueReference="82" description="Envelope time constant tau of the WFLC-FLC adaptation: weight gain mu = 2 T / tau, frequency gain mu^2 / 2 (damping 1/sqrt(2)), bias gain mu / 10 (tremor_imu::tremor::WflcConfig::with_time_constant)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="1000.0" start="0.1"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="cancel.initial_frequency" valueReference="83" description="Tremor frequency of the WFLC at the first sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.1" max="1000.0" start="10.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="cancel.frequency_min" valueReference="84" description="Lower end of the band the tracked frequency is clamped to" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.1" max="1000.0" start="6.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="cancel.frequency_max" valueReference="85" description="Upper end of the band the tracked frequency is clamped to (below Nyquist)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.1" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="tremor.frequency_b.x" valueReference="86" description="Tremor frequency tracked by the WFLC on each axis of {B} (on estimate.tremor_tip_displacement_b); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="tremor.frequency_b.y" valueReference="87" description="Tremor frequency tracked by the WFLC on each axis of {B} (on estimate.tremor_tip_displacement_b); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="tremor.frequency_b.z" valueReference="88" description="Tremor frequency tracked by the WFLC on each axis of {B} (on estimate.tremor_tip_displacement_b); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="tremor.amplitude_b.x" valueReference="89" description="Tremor amplitude (zero to peak of the fundamental, before the band-pass) on each axis of {B}; value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="tremor.amplitude_b.y" valueReference="90" description="Tremor amplitude (zero to peak of the fundamental, before the band-pass) on each axis of {B}; value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="tremor.amplitude_b.z" valueReference="91" description="Tremor amplitude (zero to peak of the fundamental, before the band-pass) on each axis of {B}; value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="tremor.estimate_b.x" valueReference="92" description="Zero-phase tremor displacement of the tool tip in {B} at this sample: the FLC fit of the band-passed output mapped back through the band-pass's response at the tracked frequency (no phase lead); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="tremor.estimate_b.y" valueReference="93" description="Zero-phase tremor displacement of the tool tip in {B} at this sample: the FLC fit of the band-passed output mapped back through the band-pass's response at the tracked frequency (no phase lead); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="tremor.estimate_b.z" valueReference="94" description="Zero-phase tremor displacement of the tool tip in {B} at this sample: the FLC fit of the band-passed output mapped back through the band-pass's response at the tracked frequency (no phase lead); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="tremor.estimate_w.x" valueReference="95" description="tremor.estimate_b rotated into {W} by the estimated attitude estimate.attitude_wb; value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="tremor.estimate_w.y" valueReference="96" description="tremor.estimate_b rotated into {W} by the estimated attitude estimate.attitude_wb; value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="tremor.estimate_w.z" valueReference="97" description="tremor.estimate_b rotated into {W} by the estimated attitude estimate.attitude_wb; value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="tremor.cancel_command_b.x" valueReference="98" description="Displacement command in {B} for a tip manipulator: minus the zero-phase tremor estimate cancel.lead after the next sample; never NaN (a bad input adapts nothing and the command continues from the fit); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="tremor.cancel_command_b.y" valueReference="99" description="Displacement command in {B} for a tip manipulator: minus the zero-phase tremor estimate cancel.lead after the next sample; never NaN (a bad input adapts nothing and the command continues from the fit); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="tremor.cancel_command_b.z" valueReference="100" description="Displacement command in {B} for a tip manipulator: minus the zero-phase tremor estimate cancel.lead after the next sample; never NaN (a bad input adapts nothing and the command continues from the fit); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="tremor.cancel_gain_b.x" valueReference="101" description="Supervisor's gain per axis of {B} in [0, 1]: the command is minus this times the predicted tremor; value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="tremor.cancel_gain_b.y" valueReference="102" description="Supervisor's gain per axis of {B} in [0, 1]: the command is minus this times the predicted tremor; value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="tremor.cancel_gain_b.z" valueReference="103" description="Supervisor's gain per axis of {B} in [0, 1]: the command is minus this times the predicted tremor; value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="status.missing" valueReference="104" description="Channels whose reading is NaN (missing), bit i set for channel i of eq. (18): 1 a1x, 2 a1z, 4 a2y, 8 a2z, 16 a3x, 32 a3y; value of the last update" causality="output" variability="discrete">
      <Integer min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="status.saturated" valueReference="105" description="Channels whose reading is at or beyond screening.range, bit i set for channel i of eq. (18): 1 a1x, 2 a1z, 4 a2y, 8 a2z, 16 a3x, 32 a3y; value of the last update" causality="output" variability="discrete">
      <Integer min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="status.stuck" valueReference="106" description="Channels whose reading is stuck, bit i set for channel i of eq. (18): 1 a1x, 2 a1z, 4 a2y, 8 a2z, 16 a3x, 32 a3y; value of the last update" causality="output" variability="discrete">
      <Integer min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="status.data_valid" valueReference="107" description="True when no reading of the last update was replaced (status.missing, status.saturated and status.stuck all 0)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="status.replaced_samples" valueReference="108" description="Number of samples since the start in which at least one reading was replaced (saturates at 2^31-1)" causality="output" variability="discrete">
      <Integer min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="tremor.cancel_engaged" valueReference="109" description="Axes the supervisor has engaged (prediction error below the signal): bit 0 x, 1 y, 2 z; value of the last internal sample at or before the communication point" causality="output" variability="discrete">
      <Integer min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="estimator.bias.learning" valueReference="110" description="Learn the channel biases at rest and shorten the yaw-rate leak to estimator.bias.zero_rate_time_constant there (drift_bounded only); false: the drift bounding alone" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="estimator.bias.gravity_tolerance" valueReference="111" description="Stationary detector: the magnitude of the low-passed fused readings within this of its gravity-magnitude reference (the magnitude this unit reads at rest, within 155 mg of G0) (drift_bounded only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1e-6" max="1000.0" start="0.3"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="estimator.bias.highpass_threshold" valueReference="112" description="Stationary detector: RMS high-pass content (above about 0.3 Hz) of the low-passed fused readings below this (drift_bounded only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="1e-6" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="estimator.bias.hold_time" valueReference="113" description="Stationary detector: both conditions held this long declare rest (drift_bounded only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="3600.0" start="1.5"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="estimator.bias.zero_rate_time_constant" valueReference="114" description="Time constant of the leak of the vertical rate at rest (zero-rate update) (drift_bounded only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1000000.0" start="0.01"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="estimator.bias.learning_time_constant" valueReference="115" description="Fading memory of the angular-acceleration bias learnt at rest (a running mean until this much rest is learnt) (drift_bounded only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1000000000.0" start="5.0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="estimator.bias.force_learning_time_constant" valueReference="116" description="Fading memory of the specific-force bias along gravity learnt at rest (drift_bounded only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1000000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="estimator.bias.turn_on_calibration" valueReference="117" description="Turn-on calibration: the first this many seconds are taken as rest whatever the detector says (0: none) (drift_bounded only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="3600.0" start="0.0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="bias.angular_acceleration_b.x" valueReference="118" description="Learnt angular-acceleration bias in {B}, subtracted from eq. (2) (0 unless drift_bounded); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="bias.angular_acceleration_b.y" valueReference="119" description="Learnt angular-acceleration bias in {B}, subtracted from eq. (2) (0 unless drift_bounded); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="bias.angular_acceleration_b.z" valueReference="120" description="Learnt angular-acceleration bias in {B}, subtracted from eq. (2) (0 unless drift_bounded); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="bias.specific_force_b.x" valueReference="121" description="Learnt bias of the fused specific force of eq. (14) in {B}: its components along the gravity directions seen at rest (the rest is indistinguishable from tilt); value of the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="bias.specific_force_b.y" valueReference="122" description="Learnt bias of the fused specific force of eq. (14) in {B}: its components along the gravity directions seen at rest (the rest is indistinguishable from tilt); value of the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="bias.specific_force_b.z" valueReference="123" description="Learnt bias of the fused specific force of eq. (14) in {B}: its components along the gravity directions seen at rest (the rest is indistinguishable from tilt); value of the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="bias.stationary" valueReference="124" description="True while the stationary detector declares rest (drift_bounded only); value of the last internal sample at or before the communication point" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="41" dependencies=""/>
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
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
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
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
