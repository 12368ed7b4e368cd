<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of crates/tremor-imu-fmu by `cargo xtask model-description`; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Manipulator"
  guid="{7a0f1d07-e971-2ae0-d8d9-1771ab4ba959}"
  description="Tip manipulator of an actively stabilised instrument (Micron-type piezo stage): a displacement command in the instrument frame {B} in, second-order actuator with saturation at its stroke, the true instrument-tip displacement plus the actuator's displacement out"
  generationTool="tremor-imu-fmu 0.1.0"
  license="MIT OR Apache-2.0"
  version="0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Manipulator"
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
  </UnitDefinitions>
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
    <ScalarVariable name="sample_period" valueReference="1" description="Internal sample period T: the actuator is advanced by one exact zero-order-hold step per sample, at t_k = startTime + k T (sample 0 is the actuator at rest in the middle of its stroke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="actuator.natural_frequency" valueReference="2" description="Natural frequency w_n / (2 pi) of the second-order actuator x'' + 2 zeta w_n x' + w_n^2 x = w_n^2 u (default 100 Hz: Micron's stage, bandwidth above 100 Hz); below Nyquist" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="1000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="actuator.damping" valueReference="3" description="Damping ratio zeta of the actuator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="100.0" start="0.7"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="actuator.range" valueReference="4" description="Full stroke per axis: command and position are clamped to +/- range / 2 (default 400 um)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-9" max="1.0" start="0.0004"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="command_b.x" valueReference="5" description="Displacement command in {B} (e.g. TremorImuEstimator's tremor.cancel_command_b); NaN is taken as 0 (back to the middle) and reported in actuator.saturated; held constant (zero-order hold) over each communication step, x component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="command_b.y" valueReference="6" description="Displacement command in {B} (e.g. TremorImuEstimator's tremor.cancel_command_b); NaN is taken as 0 (back to the middle) and reported in actuator.saturated; held constant (zero-order hold) over each communication step, y component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="command_b.z" valueReference="7" description="Displacement command in {B} (e.g. TremorImuEstimator's tremor.cancel_command_b); NaN is taken as 0 (back to the middle) and reported in actuator.saturated; held constant (zero-order hold) over each communication step, z component" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="instrument.tip_displacement_w.x" valueReference="8" description="True displacement of the instrument's tip without the actuator, in {W} (MotionSource's truth.tip_displacement_w); held constant (zero-order hold) over each communication step, x component" causality="input" variability="continuous">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="instrument.tip_displacement_w.y" valueReference="9" description="True displacement of the instrument's tip without the actuator, in {W} (MotionSource's truth.tip_displacement_w); held constant (zero-order hold) over each communication step, y component" causality="input" variability="continuous">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="instrument.tip_displacement_w.z" valueReference="10" description="True displacement of the instrument's tip without the actuator, in {W} (MotionSource's truth.tip_displacement_w); held constant (zero-order hold) over each communication step, z component" causality="input" variability="continuous">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="instrument.attitude_wb.w" valueReference="11" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, scalar part w w" causality="input" variability="continuous">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="instrument.attitude_wb.x" valueReference="12" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, vector part x" causality="input" variability="continuous">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="instrument.attitude_wb.y" valueReference="13" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, vector part y" causality="input" variability="continuous">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="instrument.attitude_wb.z" valueReference="14" description="True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {B} into {W}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation); held constant (zero-order hold) over each communication step, vector part z" causality="input" variability="continuous">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="tip_displacement_w.x" valueReference="15" description="Displacement of the tool tip in {W}: instrument.tip_displacement_w plus the actuator's displacement rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="tip_displacement_w.y" valueReference="16" description="Displacement of the tool tip in {W}: instrument.tip_displacement_w plus the actuator's displacement rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="tip_displacement_w.z" valueReference="17" description="Displacement of the tool tip in {W}: instrument.tip_displacement_w plus the actuator's displacement rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="actuator.displacement_b.x" valueReference="18" description="Displacement of the tip by the actuator, in {B}; value at the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="actuator.displacement_b.y" valueReference="19" description="Displacement of the tip by the actuator, in {B}; value at the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="actuator.displacement_b.z" valueReference="20" description="Displacement of the tip by the actuator, in {B}; value at the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="actuator.displacement_w.x" valueReference="21" description="actuator.displacement_b rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, x component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="actuator.displacement_w.y" valueReference="22" description="actuator.displacement_b rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, y component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="actuator.displacement_w.z" valueReference="23" description="actuator.displacement_b rotated into {W} by instrument.attitude_wb; value at the last internal sample at or before the communication point, z component" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="actuator.saturated" valueReference="24" description="Axes whose command or position was clamped at the stroke (or whose command was NaN) in the last sample: bit 0 x, 1 y, 2 z; value at the last internal sample at or before the communication point" causality="output" variability="discrete">
      <Integer min="0" max="2147483647"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
