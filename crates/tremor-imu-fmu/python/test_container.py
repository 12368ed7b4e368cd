"""The FMI 3.0 system (MotionSource -> TremorImu -> TremorImuEstimator) as an FMPy container FMU
(`fmpy.container_fmu`, FMPy 0.3.32), in its sequential and its parallel mode, simulated with
`fmpy.simulate_fmu`. The connections are read from the SSD of fmu/dist/ssp, so the container
wires exactly what the SSP systems wire; the SSD's parameter set becomes container parameters
mapped onto the estimator.

Step semantics found: the sequential mode is ecos's (bit-identical); the parallel mode is not
implemented in FMPy 0.3.32's container binary.
"""

import uuid
from pathlib import Path

import fmpy
from fmpy import read_model_description
from fmpy.container_fmu import Configuration
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Connection
from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable, Unknown
from fmpy.ssp.ssd import read_ssd

from masters import DIST, H, same_bits
from test_system import NOISE_FLOOR_RMS_M, READINGS, STEPS, TREMOR, check_tremor_band, ssd_parameters, ssp_path

MODELS = {"motion": "MotionSource", "imu": "TremorImu", "estimator": "TremorImuEstimator"}


def container(tmp: Path, parallel: bool) -> tuple[Path, list[str]]:
    """Build the container FMU; returns its path and the names of its outputs
    (`<element>.<variable>`)."""
    ssd = read_ssd(str(ssp_path(3)))
    mds = {e: read_model_description(str(DIST / "fmi3" / f"{m}.fmu")) for e, m in MODELS.items()}
    comps = {e: Component(name=e, filename=DIST / "fmi3" / f"{m}.fmu", modelDescription=mds[e]) for e, m in MODELS.items()}
    var = {e: {v.name: v for v in md.modelVariables} for e, md in mds.items()}
    connections = [
        Connection(
            startElement=comps[c.startElement],
            startConnectors=[var[c.startElement][c.startConnector]],
            endElement=comps[c.endElement],
            endConnectors=[var[c.endElement][c.endConnector]],
        )
        for c in ssd.system.connections
    ]
    md = ModelDescription(
        fmiVersion="3.0",
        modelName="TremorChainContainer",
        instantiationToken="{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"tremor-imu:TremorChainContainer:{parallel}")) + "}",
        coSimulation=CoSimulation(modelIdentifier="container_fmu", fixedInternalStepSize=H),
        defaultExperiment=DefaultExperiment(startTime="0", stopTime=str(STEPS * H), stepSize=str(H)),
    )
    mappings = {}

    def expose(name, causality, element, v, start=None, variability="discrete"):
        cv = ModelVariable(name=name, type=v.type, causality=causality, variability=variability)
        # Start values as literals (the container parses strings); repr round-trips a float.
        cv.start = None if start is None else ("true" if start else "false") if isinstance(start, bool) else repr(start)
        md.modelVariables.append(cv)
        mappings[cv] = [(comps[element], v)] if element else []
        if causality == "output":
            md.outputs.append(Unknown(variable=cv))

    time_var = ModelVariable(name="time", type="Float64", causality="independent", variability="continuous")
    md.modelVariables.append(time_var)
    # The container serves value reference 0 as `time` itself: the variables of its
    # configuration are value references 1, 2, ... (measured: a mapping for `time` shifts all).
    for n, x in ssd_parameters(3).items():
        expose(f"estimator.{n}", "parameter", "estimator", var["estimator"][n], start=x, variability="fixed")
    # No Boolean: the container (0.1.0) reads every mapped variable with fmi3GetFloat64 after
    # initialisation, which TremorImu rejects for its Boolean `sensor.noise_enabled` (measured);
    # the sensor noise therefore stays at its default, on.
    outputs = []
    estimates = [n for n in var["imu"] if n.startswith("estimate.")]
    for e, names in [("imu", READINGS + estimates), ("estimator", READINGS + estimates), ("motion", [f"truth.{n}" for n in TREMOR])]:
        for n in names:
            causality = var[e][n].causality
            if causality == "input":
                continue  # an estimator input: seen through the imu output it is connected to
            expose(f"{e}.{n}", "output", e, var[e][n])
            outputs.append(f"{e}.{n}")
    config = Configuration(
        parallelDoStep=parallel, modelDescription=md, components=list(comps.values()), connections=connections, variableMappings=mappings
    )
    path = tmp / f"TremorChain_container_{'parallel' if parallel else 'sequential'}.fmu"
    unzip = tmp / "unzip"
    unzip.mkdir(exist_ok=True)
    create_container_fmu(config, unzip, path)
    return path, outputs


def run(tmp, parallel):
    path, outputs = container(tmp, parallel)
    r = fmpy.simulate_fmu(str(path), stop_time=STEPS * H, output_interval=H, output=outputs)
    assert len(r) == STEPS + 1, len(r)
    return {tuple(n.split(".", 1)): r[n] for n in outputs}


def test_container_sequential_equals_ecos_bit_for_bit(tmp_path):
    """Sequential mode: outputs propagated in Initialization Mode (TremorImu's sample 0, the
    at-rest reading, reaches the estimator), then every component steps and the connections are
    copied after the step (FMPy's log of the FMI calls): the semantics of ecos, one step of delay
    per connection. Every recorded output equals ecos's FMI 3.0 run of the SSP bit for bit."""
    from test_system import run_ecos

    rows = run(tmp_path, parallel=False)
    assert abs(rows[("imu", "readings.a1z")][0] - 9.80665) < 0.1 and abs(rows[("imu", "readings.a1x")][0]) < 0.5
    ecos, _ = run_ecos(3)
    common = [k for k in rows if k in ecos]
    assert len(common) == len(rows)
    for k in common:
        assert same_bits(rows[k], ecos[k]), k
    check_tremor_band(rows, 2, NOISE_FLOOR_RMS_M)


def test_container_parallel_mode_is_not_implemented_in_fmpy_0_3_32(tmp_path):
    """Parallel mode: FMPy 0.3.32's container binary (container 0.1.0) panics ("not yet
    implemented", container-fmu/src/lib.rs) and aborts the process in the first parallel
    doStep. Run in a subprocess; when FMPy implements it this test fails and the parallel
    mode is to be checked like the sequential one."""
    import subprocess
    import sys

    path, outputs = container(tmp_path, parallel=True)
    code = (
        "import fmpy, sys\n"
        f"fmpy.simulate_fmu({str(path)!r}, stop_time=0.01, output_interval={H}, output={outputs[:3]!r})\n"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode != 0 and "not yet implemented" in p.stderr, (p.returncode, p.stderr[-2000:])
