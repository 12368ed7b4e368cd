<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of crates/tremor-imu-fmu by `cargo xtask model-description`; do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Manipulator"
  instantiationToken="{7a0f1d07-e971-2ae0-d8d9-1771ab4ba959}"
  description="Tip manipulator of an actively stabilised instrument (Micron-type piezo stage): a displacement command in the instrument frame {B} in, second-order actuator with saturation at its stroke, the true instrument-tip displacement plus the actuator's displacement out"
  generationTool="tremor-imu-fmu 0.1.0"
  license="MIT OR Apache-2.0"
  version="0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Manipulator"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"
    providesEvaluateDiscreteStates="false"
    recommendedIntermediateInputSmoothness="0"
    canHandleVariableCommunicationStepSize="true"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Dimensionless" description="dimensionless" unit="1"/>
    <Float64Type name="Time" description="second" unit="s"/>
    <Float64Type name="Frequency" description="hertz" unit="Hz"/>
    <Float64Type name="Length" description="metre" unit="m"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="sample_period" valueReference="1" description="Internal sample period T: the actuator is advanced by one exact zero-order-hold step per sample, at t_k = startTime + k T (sample 0 is the actuator at rest in the middle of its stroke)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="1e-6" max="1.0" start="0.001"/>
    <Float64 name="actuator.natural_frequency" valueReference="2" description="Natural frequency w_n / (2 pi) of the second-order actuator x'' + 2 zeta w_n x' + w_n^2 x = w_n^2 u (default 100 Hz: Micron's stage, bandwidth above 100 Hz); below Nyquist" causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" min="0.001" max="1000000.0" start="100.0"/>
    <Float64 name="actuator.damping" valueReference="3" description="Damping ratio zeta of the actuator" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.001" max="100.0" start="0.7"/>
    <Float64 name="actuator.range" valueReference="4" description="Full stroke per axis: command and position are clamped to +/- range / 2 (default 400 um)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="1e-9" max="1.0" start="0.0004"/>
    <Float64 name="command_b.x" valueReference="5" description="Displacement command in {B} (e.g. TremorImuEstimator's tremor.cancel_command_b); NaN is taken as 0 (back to the middle) and reported in actuator.saturated; held constant (zero-order hold) over each communication step, x component" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="command_b.y" valueReference="6" description="Displacement command in {B} (e.g. TremorImuEstimator's tremor.cancel_command_b); NaN is taken as 0 (back to the middle) and reported in actuator.saturated; held constant (zero-order hold) over each communication step, y component" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="command_b.z" valueReference="7" description="Displacement command in {B} (e.g. TremorImuEstimator's tremor.cancel_command_b); NaN is taken as 0 (back to the middle) and reported in actuator.saturated; held constant (zero-order hold) over each communication step, z component" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="instrument.tip_displacement_w.x" valueReference="8" description="True displacement of the instrument's tip without the actuator, in {W} (MotionSource's truth.tip_displacement_w); held constant (zero-order hold) over each communication step, x component" causality="input" variability="continuous" declaredType="Length" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="instrument.tip_displacement_w.y" valueReference="9" description="True displacement of the instrument's tip without the actuator, in {W} (MotionSource's truth.tip_displacement_w); held constant (zero-order hold) over each communication step, y component" causality="input" variability="continuous" declaredType="Length" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="instrument.tip_displacement_w.z" valueReference="10" description="True displacement of the instrument's tip without the actuator, in {W} (MotionSource's truth.tip_displacement_w); held constant (zero-order hold) over each communication step, z component" causality="input" variability="continuous" declaredType="Length" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="instrument.attitude_wb.w" valueReference="11" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, scalar part w w" causality="input" variability="continuous" declaredType="Dimensionless" min="-1000000.0" max="1000000.0" start="1.0"/>
    <Float64 name="instrument.attitude_wb.x" valueReference="12" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, vector part x" causality="input" variability="continuous" declaredType="Dimensionless" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="instrument.attitude_wb.y" valueReference="13" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, vector part y" causality="input" variability="continuous" declaredType="Dimensionless" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="instrument.attitude_wb.z" valueReference="14" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, vector part z" causality="input" variability="continuous" declaredType="Dimensionless" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="tip_displacement_w.x" valueReference="15" description="Displacement of the tool tip in {W}: instrument.tip_displacement_w plus the actuator's displacement rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, x component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="tip_displacement_w.y" valueReference="16" description="Displacement of the tool tip in {W}: instrument.tip_displacement_w plus the actuator's displacement rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, y component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="tip_displacement_w.z" valueReference="17" description="Displacement of the tool tip in {W}: instrument.tip_displacement_w plus the actuator's displacement rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, z component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="actuator.displacement_b.x" valueReference="18" description="Displacement of the tip by the actuator, in {B}; value at the last internal sample at or before the communication point, x component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="actuator.displacement_b.y" valueReference="19" description="Displacement of the tip by the actuator, in {B}; value at the last internal sample at or before the communication point, y component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="actuator.displacement_b.z" valueReference="20" description="Displacement of the tip by the actuator, in {B}; value at the last internal sample at or before the communication point, z component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="actuator.displacement_w.x" valueReference="21" description="actuator.displacement_b rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, x component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="actuator.displacement_w.y" valueReference="22" description="actuator.displacement_b rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, y component" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="actuator.displacement_w.z" valueReference="23" description="actuator.displacement_b rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, z component" causality="output" variability="continuous" declaredType="Length"/>
    <Int32 name="actuator.saturated" valueReference="24" description="Axes whose command or position was clamped at the stroke (or whose command was NaN) in the last sample: bit 0 x, 1 y, 2 z; value at the last internal sample at or before the communication point" causality="output" variability="discrete" min="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
  </ModelStructure>
</fmiModelDescription>
