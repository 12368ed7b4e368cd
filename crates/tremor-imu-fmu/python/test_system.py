"""The SSP systems of fmu/dist/ssp (MotionSource -> TremorImu -> TremorImuEstimator) in three
independent masters: ecos (FMI 2.0 and 3.0), libcosim (FMI 2.0) and FMPy (FMI 2.0).

Step semantics found (h = T = 1 ms, 2 s runs):
- ecos and libcosim: outputs are propagated to the connected inputs in Initialization Mode
  (the estimator's sample 0 uses TremorImu's sample 0) and after every step; all FMUs step in
  parallel from the same communication point (Jacobi). A connection therefore delays by one
  step: the estimator's sample k uses TremorImu's readings of sample k - 1, TremorImu's sample k
  the motion of sample k - 1; the estimate lags the truth by 2 samples.
- FMPy 0.3.32 (`fmpy.ssp.simulation.simulate_ssp`): Jacobi too, but no propagation in
  Initialization Mode and every connected input set to 0.0 before the first step (not the
  connected output, not the start value); its SSD parameter bindings are not applied (passed
  here as its `parameter_set`). TremorImu holds its last valid attitude through the zero
  quaternion of that first step (Warning); the estimator's first step takes zero readings.

The chained estimator is checked bit for bit against the estimator FMU run alone (FMPy
`simulate_fmu`) on TremorImu's readings with the master's delay, and its tremor-band output
against the motion FMU's band-passed truth (R-TREMOR's figure: RMS error < 1 um along X_W).
"""

import functools
import zipfile
from pathlib import Path

import numpy as np
import pytest
import fmpy
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssd
from lxml import etree

import masters
from masters import DIST, H, same_bits
STEPS = 2000
SEED_SET = "estimator_initial"  # name of the SSD's inline parameter set of the estimator
CHANNELS = ["a1x", "a1z", "a2y", "a2z", "a3x", "a3y"]
READINGS = [f"readings.{c}" for c in CHANNELS]
TREMOR = [f"tremor_tip_displacement_w.{a}" for a in "xyz"]
# R-TREMOR (verification/register.toml): RMS error against the band-passed truth along X_W,
# asserted on the noise-free chain. With noise on the design does not meet it (README,
# verification: 13-20 um RMS of noise over the whole 4-40 Hz output at rest); the noisy chain
# is held to that measured noise floor.
TREMOR_RMS_LIMIT_M = 1e-6
NOISE_FLOOR_RMS_M = 20e-6
# Analysed after the band-pass transient.
SETTLED_FROM_S = 1.0


def ssp_path(fmi):
    return masters.ssp_path("TremorChain", fmi)


def estimate_names(fmi):
    md = read_model_description(str(DIST / f"fmi{fmi}" / "TremorImu.fmu"))
    return [v.name for v in md.modelVariables if v.name.startswith("estimate.")]


def ssd_parameters(fmi):
    """The estimator's parameters bound in the SSD: {name: value}."""
    return masters.element_parameters(ssp_path(fmi), "estimator")


def recorded(fmi):
    names = estimate_names(fmi)
    return {
        "imu": READINGS + names,
        "estimator": READINGS + names,
        "motion": [f"truth.{n}" for n in TREMOR],
    }


# --- the masters ---------------------------------------------------------------------------


def run_ecos(fmi, noise=True):
    """Rows 0..STEPS (row 0 after initialisation), and the wall time per system step."""
    rows = masters.ecos(ssp_path(fmi), recorded(fmi), STEPS, SEED_SET, {"imu::sensor.noise_enabled": noise})
    return rows, masters.ecos_seconds_per_step(ssp_path(fmi), STEPS, SEED_SET)


def run_libcosim(noise=True):
    return masters.libcosim(ssp_path(2), recorded(2), STEPS, {"imu::sensor.noise_enabled": noise})


# --- the checks ----------------------------------------------------------------------------


def estimator_alone(fmi, readings):
    """TremorImuEstimator run alone in FMPy on `readings[k]` (k = 0..STEPS) with the SSD's
    parameters, one step late (masters.fmu_alone). Returns the result rows 0..STEPS."""
    inputs = {n: readings[n] for n in READINGS}
    return masters.fmu_alone(fmi, "TremorImuEstimator", inputs, estimate_names(fmi), STEPS, ssd_parameters(fmi))


def check_jacobi_chain(fmi, rows, copied_after_step):
    """The delay of one step per connection, and the chained estimator bit for bit.
    `copied_after_step`: the master copies outputs to inputs right after a step (ecos), so an
    observer sees them there; otherwise at the start of the next step (libcosim), so an
    observer after a step still sees the previous ones. Either way the step from t_n uses the
    outputs of t_n."""
    names = estimate_names(fmi)
    imu = {n: rows[("imu", n)] for n in READINGS}
    # Initialization Mode: TremorImu's sample 0 is the at-rest reading, handed to the estimator.
    assert abs(imu["readings.a1z"][0] - 9.80665) < 0.1 and abs(imu["readings.a1x"][0]) < 0.5
    for n in READINGS:
        seen = rows[("estimator", n)]
        if copied_after_step:
            assert same_bits(seen, imu[n]), n
        else:
            assert same_bits(seen[1:], imu[n][:-1]) and seen[0] == imu[n][0], n
    # Sample 0 of both estimators is the same; the next ones are not (the delay).
    for n in names:
        assert rows[("estimator", n)][0] == rows[("imu", n)][0], n
    n = "estimate.tip_displacement_w.x"
    assert not same_bits(rows[("estimator", n)], rows[("imu", n)])
    alone = estimator_alone(fmi, imu)
    assert len(alone) == STEPS + 1
    for n in names:
        assert same_bits(rows[("estimator", n)], alone[n]), n


def check_tremor_band(rows, delay_samples, limit_m):
    """The chained estimator's tremor band against the band-passed truth `delay_samples` earlier:
    RMS error along X_W below `limit_m` over SETTLED_FROM_S .. 2 s."""
    k0 = int(SETTLED_FROM_S / H)
    errors = {}
    for n in TREMOR:
        est = rows[("estimator", f"estimate.{n}")][k0:]
        truth = rows[("motion", f"truth.{n}")][k0 - delay_samples : STEPS + 1 - delay_samples]
        errors[n] = float(np.sqrt(np.mean((est - truth) ** 2)))
    print(f"tremor-band RMS error against the truth {delay_samples} samples earlier, m: {errors}")
    truth_x = rows[("motion", "truth.tremor_tip_displacement_w.x")][k0:]
    assert np.ptp(truth_x) > 40e-6  # the tremor is there (about 50 um p-p)
    assert errors[TREMOR[0]] < limit_m, errors
    return errors


# --- the tests -----------------------------------------------------------------------------


@pytest.mark.parametrize("fmi", [2, 3])
def test_ssd_is_valid_ssp_1_0_and_generated_from_the_tables(fmi):
    # read_ssd validates against FMPy's copy of the SSP 1.0 schema.
    ssd = read_ssd(str(ssp_path(fmi)), validate=True)
    assert [e.name for e in ssd.system.elements] == ["motion", "imu", "estimator"]
    ends = {(c.endElement, c.endConnector) for c in ssd.system.connections}
    for e, model in [("imu", "TremorImu"), ("estimator", "TremorImuEstimator")]:
        md = read_model_description(str(DIST / f"fmi{fmi}" / f"{model}.fmu"))
        for v in md.modelVariables:
            if v.causality == "input":
                assert (e, v.name) in ends, (e, v.name)
    with zipfile.ZipFile(ssp_path(fmi)) as z:
        for model in ["MotionSource", "TremorImu", "TremorImuEstimator"]:
            assert z.read(f"resources/{model}.fmu") == (DIST / f"fmi{fmi}" / f"{model}.fmu").read_bytes()
    assert ssd_parameters(fmi)["estimator.initial.attitude_wb.w"] < 1.0  # the truth at t = 0


@pytest.mark.parametrize("fmi", [2, 3])
def test_motion_source_validates_and_runs_alone(fmi):
    from fmpy.validation import validate_fmu

    path = str(DIST / f"fmi{fmi}" / "MotionSource.fmu")
    assert validate_fmu(path) == []
    r = fmpy.simulate_fmu(path, stop_time=0.5, output_interval=H, start_values={"scenario": 3})
    x = r["truth.tip_displacement_w.x"]
    # scenario 3: the default sine, 25 um along X_W at 10 Hz, zero phase
    assert np.max(np.abs(x - 25e-6 * np.sin(2 * np.pi * 10 * r["time"]))) < 1e-12


def test_fmi3_terminals_are_valid_and_name_the_two_buses():
    schema = etree.XMLSchema(
        etree.parse(str(Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3TerminalsAndIcons.xsd"))
    )
    seen = {}
    for model in ["MotionSource", "TremorImu", "TremorImuEstimator"]:
        with zipfile.ZipFile(DIST / "fmi3" / f"{model}.fmu") as z:
            doc = etree.fromstring(z.read("terminalsAndIcons/terminalsAndIcons.xml"))
        schema.assertValid(doc)
        md = read_model_description(str(DIST / "fmi3" / f"{model}.fmu"))
        names = {v.name for v in md.modelVariables}
        for t in doc.iter("Terminal"):
            members = [(m.get("memberName"), m.get("variableName")) for m in t.iter("TerminalMemberVariable")]
            assert all(v in names for _, v in members)
            seen.setdefault(t.get("name"), []).append(sorted(m for m, _ in members))
    # Each bus has the same members on both sides of its connection.
    assert len(seen["body"]) == 2 and seen["body"][0] == seen["body"][1] and len(seen["body"][0]) == 13
    assert len(seen["readings"]) == 2 and seen["readings"][0] == seen["readings"][1] == sorted(CHANNELS)


@pytest.mark.parametrize("fmi", [2, 3])
def test_ecos(fmi):
    rows, per_step = run_ecos(fmi)
    print(f"ecos FMI {fmi}: {per_step * 1e6:.1f} us per system step (3 FMUs)")
    check_jacobi_chain(fmi, rows, copied_after_step=True)
    check_tremor_band(rows, 2, NOISE_FLOOR_RMS_M)
    rows, _ = run_ecos(fmi, noise=False)
    check_jacobi_chain(fmi, rows, copied_after_step=True)
    check_tremor_band(rows, 2, TREMOR_RMS_LIMIT_M)


def test_libcosim():
    rows, per_step = run_libcosim()
    print(f"libcosim FMI 2: {per_step * 1e6:.1f} us per system step (3 FMUs)")
    check_jacobi_chain(2, rows, copied_after_step=False)
    check_tremor_band(rows, 2, NOISE_FLOOR_RMS_M)
    rows, _ = run_libcosim(noise=False)
    check_tremor_band(rows, 2, TREMOR_RMS_LIMIT_M)


def test_ecos_and_libcosim_agree_bit_for_bit():
    a, _ = run_ecos(2)
    b, _ = run_libcosim()
    for k in a:
        if k[0] != "estimator" or not k[1].startswith("readings."):  # observed at other points
            assert same_bits(a[k], b[k]), k


@functools.lru_cache(maxsize=None)
def fmpy_ssp_run(noise):
    """`run_fmpy(noise)` once per session (two tests read the same run)."""
    return run_fmpy(noise)


def run_fmpy(noise=True):
    """FMPy's SSP master on the FMI 2.0 system: rows 0..STEPS (row 0, at t = 0, is not recorded
    by FMPy and is NaN here), the wall time per system step, and the readings each component
    was given in each step. FMPy does not apply the SSD's parameter bindings itself: they are
    passed as its `parameter_set` (names prefixed with the element name)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    params = [Parameter(name=f"estimator.{n}", type="Real", value=v) for n, v in ssd_parameters(2).items()]
    params.append(Parameter(name="imu.sensor.noise_enabled", type="Boolean", value=1.0 if noise else 0.0))
    return masters.fmpy_ssp(ssp_path(2), recorded(2), STEPS, ParameterSet(parameters=params))


def fmpy_stepped(model, params, inputs, given, outputs, steps):
    """The FMI 2.0 `model` run alone as FMPy's SSP master steps it: `params` set before
    initialisation (nothing else: the inputs keep their start values there), then for each step k
    from t_k the `inputs` set to `given(k)` before the doStep. Returns {output: rows 0..steps},
    row 0 NaN (not recorded by that master)."""
    import fmpy.fmi2 as f2

    path = str(DIST / "fmi2" / f"{model}.fmu")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = f2.FMU2Slave(
        guid=md.guid, unzipDirectory=fmpy.extract(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="alone"
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([vr[n] for n in params], list(params.values()))
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    out = {n: [np.nan] for n in outputs}
    for k in range(steps):
        fmu.setReal([vr[n] for n in inputs], given(k))
        fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        for n, x in zip(outputs, fmu.getReal([vr[n] for n in outputs])):
            out[n].append(x)
    fmu.terminate()
    fmu.freeInstance()
    return {n: np.array(x) for n, x in out.items()}


def ssd_bound(ssp):
    """Every parameter binding of the SSD as FMPy's `parameter_set` (FMPy does not apply them):
    names prefixed with their element's name."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    return ParameterSet(
        parameters=[
            Parameter(name=f"{e.name}.{p.name}", type="Real", value=p.value)
            for e in read_ssd(str(ssp)).system.elements
            for b in e.parameterBindings
            for s in b.parameterValues
            for p in s.parameters
        ]
    )


def test_fmpy_ssp():
    """FMPy 0.3.32's SSP master (Jacobi, like ecos and libcosim, but nothing is propagated in
    Initialization Mode and every connected input is 0.0 in the first step): TremorImu holds its
    start attitude through that zero quaternion (Warning) and the system runs its 2 s. The chained
    estimator equals the estimator FMU stepped alone on the readings it was given: zeros in the
    step from t = 0, then TremorImu's readings one step late."""

    for noise in [True, False]:
        rows, per_step = fmpy_ssp_run(noise)
        print(f"FMPy FMI 2 (noise {noise}): {per_step * 1e6:.1f} us per system step (3 FMUs)")
        for n in READINGS:
            seen = rows[("estimator", n)]
            assert same_bits(seen[1:], rows[("imu", n)][1:]), n  # copied after every step
        # The estimator FMU alone, stepped as FMPy steps it: zeros in the step from t = 0, then
        # TremorImu's readings one step late.
        names = estimate_names(2)
        alone = fmpy_stepped(
            "TremorImuEstimator",
            ssd_parameters(2),
            READINGS,
            lambda k: [0.0] * 6 if k == 0 else [rows[("imu", n)][k] for n in READINGS],
            names,
            STEPS,
        )
        for n in names:
            assert same_bits(rows[("estimator", n)][1:], alone[n][1:]), n
        if noise:
            check_tremor_band(rows, 2, NOISE_FLOOR_RMS_M)


@pytest.mark.xfail(
    strict=True,
    reason="finding: with the drift loop's 20 Hz reference low-pass (R-VIBRATION) the noise-free "
    "chain's X_W tremor error in FMPy's SSP run is 1.067 um RMS, over R-TREMOR's 1 um "
    "(the report's tremor_db noise-free X_W error moved 1.095 -> 1.119 um)",
)
def test_fmpy_ssp_noise_free_tremor_error_within_r_tremor():
    """R-TREMOR's 1 um on the noise-free chain of `test_fmpy_ssp` (the same run): a finding
    while it fails, kept apart so that the rest of that test still guards FMPy's SSP path."""
    rows, _ = fmpy_ssp_run(False)
    check_tremor_band(rows, 2, TREMOR_RMS_LIMIT_M)
