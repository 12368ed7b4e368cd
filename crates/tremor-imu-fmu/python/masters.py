"""The co-simulation masters of the system tests, run the same way for every SSP system of
fmu/dist/ssp: ecos (FMI 2.0 and 3.0) and libcosim (FMI 2.0) over a whole system, and FMPy's
simulate_fmu for one FMU on recorded inputs. Shared by test_system.py, test_cancel.py and
test_container.py.

`want` is what to record, {element name: [variable name]}; the rows returned are
{(element, variable): array of samples 0..steps}, sample 0 after initialisation.
"""

import time
from pathlib import Path

import numpy as np
import pytest
import fmpy
from fmpy.ssp.ssd import read_ssd

ROOT = Path(__file__).resolve().parents[3]
DIST = ROOT / "fmu" / "dist"
H = 1e-3


def ssp_path(system, fmi):
    """fmu/dist/ssp/<system>_fmi<fmi>.ssp, which `cargo xtask fmu` writes."""
    p = DIST / "ssp" / f"{system}_fmi{fmi}.ssp"
    if not p.exists():
        pytest.fail(f"{p} is missing: run `cargo xtask fmu` first")
    return p


def element_parameters(ssp, element):
    """The parameters the SSD binds on `element`: {name: value}."""
    ssd = read_ssd(str(ssp))
    el = next(e for e in ssd.system.elements if e.name == element)
    return {p.name: float(p.value) for b in el.parameterBindings for s in b.parameterValues for p in s.parameters}


def same_bits(a, b):
    return np.array_equal(np.asarray(a, np.float64).view(np.uint64), np.asarray(b, np.float64).view(np.uint64))


def ecos(ssp, want, steps, parameter_set, booleans=None):
    """The system in ecos, stepped one communication step at a time and recorded after each;
    `booleans` ({"element::variable": value}) are set before initialisation."""
    from ecospy import EcosSimulation

    rows = {(e, n): [] for e, ns in want.items() for n in ns}
    sim = EcosSimulation(step_size=H, ssp_path=str(ssp))
    try:
        for name, value in (booleans or {}).items():
            sim.set_bool(name, value)
        sim.init(parameter_set=parameter_set)

        def record():
            for (e, n), col in rows.items():
                col.append(sim.get_real(f"{e}::{n}"))

        record()
        for _ in range(steps):
            sim.step()
            record()
        sim.terminate()
    finally:
        sim.free()
    return {k: np.array(v) for k, v in rows.items()}


def ecos_seconds_per_step(ssp, steps, parameter_set):
    """Wall time per system step of `steps` steps in one call, nothing recorded."""
    from ecospy import EcosSimulation

    sim = EcosSimulation(step_size=H, ssp_path=str(ssp))
    try:
        sim.init(parameter_set=parameter_set)
        t0 = time.perf_counter()
        sim.step(steps)
        per_step = (time.perf_counter() - t0) / steps
        sim.terminate()
    finally:
        sim.free()
    return per_step


def libcosim(ssp, want, steps, booleans=None):
    """The system in libcosim with a time-series observer; `booleans` ({"element::variable":
    value}) are initial values. Returns the rows and the wall time per system step."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    # libcosim takes the step size in nanoseconds.
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=round(H * 1e9))
    obs = CosimObserver.create_time_series(buffer_size=steps + 10)
    ex.add_observer(obs)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    elements = set(want) | {k.split("::")[0] for k in booleans or {}}
    vr = {e: {v.name.decode(): v.reference for v in ex.slave_variables(index[e])} for e in elements}
    for key, value in (booleans or {}).items():
        e, n = key.split("::")
        ex.boolean_initial_value(index[e], vr[e][n], value)
    for e, ns in want.items():
        for n in ns:
            obs.start_time_series(index[e], vr[e][n], CosimVariableType.REAL)
    t0 = time.perf_counter()
    assert ex.step(steps)
    per_step = (time.perf_counter() - t0) / steps
    rows = {}
    for e, ns in want.items():
        for n in ns:
            # libcosimpy 0.0.6 returns one sample fewer than asked when reading from step 0:
            # read step 0 (asking for two), then the rest.
            _, s0, v0 = obs.time_series_real_samples(index[e], vr[e][n], 0, 2)
            _, got, values = obs.time_series_real_samples(index[e], vr[e][n], 1, steps)
            assert list(s0) + list(got) == list(range(steps + 1)), (e, n, len(got))
            rows[(e, n)] = np.array(list(v0) + list(values))
    return rows, per_step


def fmu_alone(fmi, model, inputs, outputs, steps, start_values=None):
    """The FMU fmu/dist/fmi<fmi>/<model>.fmu run alone in FMPy on the columns `inputs` ({name:
    samples 0..steps}): sample 0 with row 0, the step from t_k with row k (FMPy's zero-order
    hold), i.e. a one-step delay. Returns FMPy's result rows 0..steps."""
    names = ["time"] + list(inputs)
    table = np.column_stack([np.arange(steps + 1) * H] + [inputs[n] for n in inputs])
    signals = np.array([tuple(r) for r in table], dtype=[(n, np.float64) for n in names])
    return fmpy.simulate_fmu(
        str(DIST / f"fmi{fmi}" / f"{model}.fmu"),
        start_time=0.0,
        stop_time=steps * H,
        output_interval=H,
        input=signals,
        output=outputs,
        start_values=start_values or {},
    )


def fmpy_ssp(ssp, want, steps, parameter_set):
    """The FMI 2.0 system in FMPy's SSP master (`simulate_ssp`), which applies no SSD parameter
    bindings itself (pass them as `parameter_set`). Returns the rows, row 0 (t = 0, which FMPy
    does not record) NaN, and the wall time per system step. FMPy advances `time += step_size`,
    whose rounding (2000 x 1e-3 sums to 1.99999999999989) can give one step more than
    stop_time / step_size: the first `steps` are kept."""
    from fmpy.ssp.simulation import simulate_ssp

    t0 = time.perf_counter()
    result = simulate_ssp(str(ssp), stop_time=steps * H, step_size=H, parameter_set=parameter_set)
    per_step = (time.perf_counter() - t0) / steps
    assert len(result) in (steps, steps + 1), len(result)
    result = result[:steps]
    rows = {(e, n): np.concatenate([[np.nan], result[f"{e}.{n}"]]) for e, ns in want.items() for n in ns}
    return rows, per_step
