"""The shipped FMUs as a new user chains them: MotionSource -> TremorImu -> TremorImuEstimator
-> Manipulator (the connections of fmu/dist/ssp/TremorCancel_fmi2.ssp), FMI 2.0 in FMPy, stepped
in that order every 1 ms, each FMU handed its predecessor's outputs of the same step (a
Gauss-Seidel schedule: no delay between the readings and the command, so the estimator's default
cancel.lead, the manipulator's group delay alone, is right). Default parameters except those
named below. Two tables, printed as Markdown (run `cargo xtask fmu` first):

1. Cancellation: the attenuation of the tip's 6-16 Hz motion (3-D RMS by Welch, Hann, 4096
   samples, 50 % overlap, after `SETTLE_S`), with cancellation (truth.tip_tremor_w plus the
   manipulator's actuator.displacement_w) against without (truth.tip_tremor_w), per tremor
   (MotionSource scenario 5, stochastic, at several seeds; 7, the shipped recording; 1, tonal)
   and sensor (noise-free; ADXL355 white noise, 22.5 ug/sqrt(Hz) at the sample rate; the paper's
   ADXL-202E, TremorImu's default). Beside it the causal linear bound on the same run: per axis
   of {B}, the least-squares FIR of `TAPS` taps from estimate.tremor_tip_displacement_b to the
   true tip tremor in {B} `AHEAD` samples later, fitted on the first half of the analysed window
   and scored on the second, as R-CANCEL's bound is (verification's requirements::cancel::bound,
   done here in numpy): fitted on both records through the 6-16 Hz band-pass run forward and
   backward (zero phase), its taps applied to the unfiltered estimate, the residual scored in
   6-16 Hz. The band-pass and the FIR commute, so the fit minimises the in-band error the
   attenuation is scored on, and the FIR stays causal in the estimate.
2. Bias at rest: scenario 0 (level, Z_B up), the paper's white noise plus a constant residual
   bias per channel drawn once in +-B (numpy seed 7), 60 s, figures after 10 s: tilt error max
   and RMS, body-rate estimate RMS per axis, and the 8-12 Hz RMS of the tremor output in {B}.

`python chain_study.py [--seconds S] [--seeds N]`.
"""

import argparse
import sys

import numpy as np
import fmpy
import fmpy.fmi2 as f2
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssd

from masters import DIST, H

G0 = 9.80665
XYZ = "xyz"
CHANNELS = ["a1x", "a1z", "a2y", "a2z", "a3x", "a3y"]
SETTLE_S = 10.0
TAPS = 300
AHEAD = 3
ADXL355_DENSITY = 22.5e-6 * G0
ORDER = ["motion", "imu", "estimator", "manipulator"]


class Stepped:
    """One FMI 2.0 FMU of fmu/dist/fmi2, instantiated, parameters set, initialised."""

    def __init__(self, model, name, params):
        path = str(DIST / "fmi2" / f"{model}.fmu")
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.kind = {v.name: v.type for v in md.modelVariables}
        self.fmu = f2.FMU2Slave(
            guid=md.guid,
            unzipDirectory=fmpy.extract(path),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for n, x in params.items():
            self.set(n, x)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, n, x):
        k = self.kind[n]
        if k == "Real":
            self.fmu.setReal([self.vr[n]], [float(x)])
        elif k == "Boolean":
            self.fmu.setBoolean([self.vr[n]], [bool(x)])
        elif k == "String":
            self.fmu.setString([self.vr[n]], [x])
        else:
            self.fmu.setInteger([self.vr[n]], [int(x)])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def connections():
    """{element: [(input, source element, source output)]} of the cancel system's SSD."""
    ssd = read_ssd(str(DIST / "ssp" / "TremorCancel_fmi2.ssp")).system
    out = {e: [] for e in ORDER}
    for c in ssd.connections:
        out[c.endElement].append((c.endConnector, c.startElement, c.startConnector))
    return out


def chain(params, record, seconds):
    """Step the four FMUs in order for `seconds`; returns {(element, output): samples after
    each step}."""
    models = {"motion": "MotionSource", "imu": "TremorImu", "estimator": "TremorImuEstimator", "manipulator": "Manipulator"}
    fmus = {e: Stepped(models[e], e, params.get(e, {})) for e in ORDER}
    wires = connections()
    rows = {(e, n): [] for e, ns in record.items() for n in ns}
    try:
        for k in range(round(seconds / H)):
            t = k * H
            for e in ORDER:
                w = wires[e]
                if w:
                    values = [fmus[s].get([o])[0] for _, s, o in w]
                    fmus[e].fmu.setReal([fmus[e].vr[i] for i, _, _ in w], values)
                fmus[e].fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            for e, ns in record.items():
                for n, x in zip(ns, fmus[e].get(ns)):
                    rows[(e, n)].append(x)
    finally:
        for f in fmus.values():
            f.free()
    return {k: np.array(v) for k, v in rows.items()}


def band_power(x, f1, f2, nfft=4096):
    """Welch (Hann, `nfft`, 50 % overlap) power of `x` in [f1, f2] Hz, one-sided, summed."""
    x = np.asarray(x, float)
    nfft = min(nfft, len(x))
    w = np.hanning(nfft)
    step = nfft // 2
    segs = [x[i : i + nfft] for i in range(0, len(x) - nfft + 1, step)]
    f = np.fft.rfftfreq(nfft, H)
    band = (f >= f1) & (f <= f2)
    p = np.mean([np.abs(np.fft.rfft(w * (s - s.mean()))) ** 2 for s in segs], axis=0)
    return float(np.sum(p[band]) * 2.0 / (np.sum(w**2)) / nfft)


def rotate_w_to_b(q, v):
    """v in {W} into {B} by the attitude quaternion q_WB (w, x, y, z per row): R^T v."""
    w, x, y, z = q.T
    r = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )  # r[i, j, k]: R_WB(k)[i, j]
    return np.einsum("jik,kj->ki", r, v)


def biquad(f_hz, q, highpass):
    """A Butterworth-type section of quality factor q, corner prewarped to f_hz (bilinear
    transform; tremor_imu::filter::Biquad::design): (b0, b1, b2), (a1, a2)."""
    k = np.tan(np.pi * f_hz * H)
    norm = 1.0 / (1.0 + k / q + k * k)
    a = (2.0 * (k * k - 1.0) * norm, (1.0 - k / q + k * k) * norm)
    b = (norm, -2.0 * norm, norm) if highpass else (k * k * norm, 2.0 * k * k * norm, k * k * norm)
    return b, a


# The scoring band's band-pass (tremor_imu::filter::BandPass, 6-16 Hz): a 4th-order
# Butterworth high-pass (Q = 1 / (2 cos(k pi / 8)), k = 1, 3) then a 2nd-order low-pass.
BAND = [
    biquad(6.0, 1.0 / (2.0 * np.cos(np.pi / 8.0)), True),
    biquad(6.0, 1.0 / (2.0 * np.cos(3.0 * np.pi / 8.0)), True),
    biquad(16.0, 1.0 / np.sqrt(2.0), False),
]


def band_pass(x):
    """`x` through BAND from zero state (transposed direct form II, as the Rust sections)."""
    y = np.array(x, float)
    for (b0, b1, b2), (a1, a2) in BAND:
        s0 = s1 = 0.0
        out = np.empty_like(y)
        for i, v in enumerate(y):
            o = b0 * v + s0
            s0 = b1 * v - a1 * o + s1
            s1 = b2 * v - a2 * o
            out[i] = o
        y = out
    return y


def zero_phase(x):
    """`x` through BAND forward and backward."""
    return band_pass(band_pass(x)[::-1])[::-1]


def causal_bound(u, x):
    """The least-squares FIR from u(k - i), i < TAPS, to x(k + AHEAD), fitted on the first
    half on the zero-phase band-limited pair; returns the prediction error x - F u of the
    second half on the unfiltered records."""
    bu, bx = zero_phase(u), zero_phase(x)
    n = len(u)
    half = n // 2
    rows = np.arange(TAPS - 1, half - AHEAD)
    a = np.stack([bu[rows - i] for i in range(TAPS)], axis=1)
    w, *_ = np.linalg.lstsq(a, bx[rows + AHEAD], rcond=None)
    k = np.arange(half, n) - AHEAD
    b = np.stack([u[k - i] for i in range(TAPS)], axis=1)
    return x[half:] - b @ w


TREMOR = [f"truth.tip_tremor_w.{a}" for a in XYZ]
ATTITUDE = [f"body.attitude_wb.{c}" for c in "wxyz"]
ESTIMATE = [f"estimate.tremor_tip_displacement_b.{a}" for a in XYZ]
ACTUATOR = [f"actuator.displacement_w.{a}" for a in XYZ]
ENGAGED = [f"tremor.cancel_gain_b.{a}" for a in XYZ]


def sensor_params(sensor):
    if sensor == "noise-free":
        return {"imu": {"sensor.noise_enabled": False}, "estimator": {"cancel.noise_scale": 0.0}}
    if sensor == "ADXL355":
        var = ADXL355_DENSITY**2 / H
        return {
            "imu": {"sensor.noise_density": ADXL355_DENSITY},
            "estimator": {f"estimator.channel_noise_variance.{c}": var for c in CHANNELS},
        }
    return {}


def cancellation(scenario, seed, sensor, seconds):
    p = sensor_params(sensor)
    p.setdefault("estimator", {})
    p["motion"] = {"scenario": scenario, "seed": seed}
    if scenario == 7:
        p["motion"]["replay.file"] = "recordings/synthetic_physiological_tremor.csv"
    # Start the estimator from MotionSource's initial state, as the SSD's inline set does.
    init = read_ssd(str(DIST / "ssp" / "TremorCancel_fmi2.ssp")).system
    for e in init.elements:
        if e.name == "estimator":
            for b in e.parameterBindings:
                for s in b.parameterValues:
                    for q in s.parameters:
                        if q.name.startswith("estimator.initial."):
                            p["estimator"][q.name] = float(q.value)
    rec = {"motion": TREMOR + ATTITUDE, "estimator": ESTIMATE + ENGAGED, "manipulator": ACTUATOR}
    r = chain(p, rec, seconds)
    keep = slice(round(SETTLE_S / H), None)
    tremor = np.stack([r[("motion", n)] for n in TREMOR], axis=1)[keep]
    act = np.stack([r[("manipulator", n)] for n in ACTUATOR], axis=1)[keep]
    before = sum(band_power(tremor[:, i], 6.0, 16.0) for i in range(3))
    after = sum(band_power(tremor[:, i] + act[:, i], 6.0, 16.0) for i in range(3))
    q = np.stack([r[("motion", n)] for n in ATTITUDE], axis=1)[keep]
    est = np.stack([r[("estimator", n)] for n in ESTIMATE], axis=1)[keep]
    tb = rotate_w_to_b(q, tremor)
    half = len(tb) // 2
    target = sum(band_power(tb[half:, i], 6.0, 16.0) for i in range(3))
    resid = sum(band_power(causal_bound(est[:, i], tb[:, i]), 6.0, 16.0) for i in range(3))
    gain = np.stack([r[("estimator", n)] for n in ENGAGED], axis=1)[keep].mean(axis=0)
    return 10 * np.log10(before / after), 10 * np.log10(target / resid), np.sqrt(before), gain


def tilt_deg(q_est, q_true):
    """Angle between the estimated and true Z_B directions (the attitude's tilt part)."""
    def zb(q):
        w, x, y, z = q.T
        return np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)], axis=1)

    c = np.clip(np.sum(zb(q_est) * zb(q_true), axis=1), -1.0, 1.0)
    return np.degrees(np.arccos(c))


def bias_at_rest(b_g, seconds):
    rng = np.random.default_rng(7)
    bias = rng.uniform(-b_g, b_g, size=6) * G0
    p = {"motion": {"scenario": 0}, "imu": {f"sensor.constant_bias.{c}": x for c, x in zip(CHANNELS, bias)}}
    if b_g > 0:
        p["imu"]["sensor.effects.constant_bias"] = True
    rate = [f"estimate.angular_velocity_b.{a}" for a in XYZ]
    att = [f"estimate.attitude_wb.{c}" for c in "wxyz"]
    rec = {"motion": ATTITUDE, "estimator": rate + att + ESTIMATE}
    r = chain(p, rec, seconds)
    keep = slice(round(SETTLE_S / H), None)
    q_true = np.stack([r[("motion", n)] for n in ATTITUDE], axis=1)[keep]
    q_est = np.stack([r[("estimator", n)] for n in att], axis=1)[keep]
    tilt = tilt_deg(q_est, q_true)
    w = np.stack([r[("estimator", n)] for n in rate], axis=1)[keep]
    est = np.stack([r[("estimator", n)] for n in ESTIMATE], axis=1)[keep]
    band = [np.sqrt(band_power(est[:, i], 8.0, 12.0)) for i in range(3)]
    return tilt.max(), np.sqrt(np.mean(tilt**2)), np.sqrt(np.mean(w**2, axis=0)), band


def main(argv=None):
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("--seconds", type=float, default=40.0)
    a.add_argument("--seeds", type=int, default=4)
    a.add_argument("--bias-seconds", type=float, default=60.0)
    args = a.parse_args(argv)
    print(f"## Cancellation, FMI 2.0 in FMPy, stepped in order, {args.seconds:.0f} s, figures after {SETTLE_S:.0f} s\n")
    print("| tremor | sensor | tip 6-16 Hz RMS without (um) | attenuation (dB) | causal bound (dB) | shortfall (dB) | mean gain x/y/z |")
    print("|---|---|---|---|---|---|---|")
    cases = [(5, s + 1, f"stochastic (scenario 5), seed {s + 1}") for s in range(args.seeds)]
    cases += [(7, 0, "replayed recording (scenario 7)"), (1, 0, "tonal (scenario 1)")]
    for scenario, seed, name in cases:
        for sensor in ["noise-free", "ADXL355", "paper ADXL-202E"]:
            att, bound, rms, gain = cancellation(scenario, seed, sensor, args.seconds)
            g = " / ".join(f"{x:.2f}" for x in gain)
            print(f"| {name} | {sensor} | {rms * 1e6:.2f} | {att:.2f} | {bound:.2f} | {bound - att:.2f} | {g} |")
            sys.stdout.flush()
    print(f"\n## Bias at rest, paper white noise plus +-B per channel, {args.bias_seconds:.0f} s, figures after {SETTLE_S:.0f} s\n")
    print("| B | tilt max / RMS (deg) | body-rate RMS x / y / z (rad/s) | 8-12 Hz output in {B} x / y / z (um) |")
    print("|---|---|---|---|")
    for b_mg in [0, 5, 10, 20]:
        tmax, trms, w, band = bias_at_rest(b_mg * 1e-3, args.bias_seconds)
        print(
            f"| {b_mg} mg | {tmax:.2f} / {trms:.2f} | {' / '.join(f'{x:.3f}' for x in w)} | "
            f"{' / '.join(f'{x * 1e6:.2f}' for x in band)} |"
        )
        sys.stdout.flush()


if __name__ == "__main__":
    main()
