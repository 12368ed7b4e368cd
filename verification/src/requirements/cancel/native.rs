//! R-CANCEL: attenuation of the tip's 6-16 Hz motion by the product canceller (the supervised
//! adaptive Wiener predictor) driven by the drift-bounded estimator's instrument-frame tremor
//! output, per sensor preset, against the causal bound: on the stochastic ensemble
//! ([`crate::requirements::cancel::ensemble`]) and on the tonal scenario, natively
//! ([`crate::requirements::cancel::chain`]) and through the FMUs (`fmu_cancel`); the band-pass
//! output used directly as the command beside it; the frequency estimate; the causes of a
//! shortfall in numbers; robustness (tremor stops, 8 -> 12 Hz jump, rest).

use crate::evidence::verdict::{Acceptance, Bound};
use crate::evidence::{Method, fmt};
use crate::numerics::signal::{Welch, sine_fit};
use crate::numerics::stats::nan_max;
use crate::requirements::cancel::chain::{self as cancel, ChainConfig, ChainOutput, Input, Sensor};
use crate::requirements::cancel::{bound, ensemble};
use crate::requirements::{AXES, Ctx};
use crate::run::scenario::*;
use nalgebra::{Complex, UnitQuaternion, Vector3};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use tremor_imu::estimator::EstimatorConfig;
use tremor_imu::filter::BandPass;
use tremor_imu::kinematics::Trajectory;
use tremor_imu::kinematics::{BodyState, Tremor};

pub(crate) const ID: &str = "R-CANCEL";
/// Dominant tremor frequency per axis of the scenario (X 10 Hz, Y 9 Hz, Z 11.5 Hz).
pub(crate) const TONE_HZ: [f64; 3] = [10.0, 9.0, 11.5];
/// Time of the event (tremor stops, frequency jumps) in the robustness runs, s.
pub(crate) const EVENT_S: f64 = 15.0;
/// Zero-to-peak amplitude of the jump scenario's tremor (50 um peak-to-peak), m.
pub(crate) const JUMP_AMPLITUDE_M: f64 = 25e-6;

pub(crate) fn from() -> usize {
    (cancel::SETTLE_S / T_S).round() as usize
}

/// Tremor along X_W at 8 Hz, jumping to 12 Hz at [`EVENT_S`] with a continuous phase; no
/// rotation, no voluntary motion.
pub(crate) fn jump_motion(t: f64) -> (BodyState, Vector3<f64>) {
    let w = |t: f64| if t < EVENT_S { 2.0 * PI * 8.0 } else { 2.0 * PI * 12.0 };
    let phi = if t < EVENT_S {
        2.0 * PI * 8.0 * t
    } else {
        2.0 * PI * (8.0 * EVENT_S + 12.0 * (t - EVENT_S))
    };
    let (a, wt) = (JUMP_AMPLITUDE_M, w(t));
    let x = Vector3::new(a * phi.sin(), 0.0, 0.0);
    let mut s = BodyState::at_rest(UnitQuaternion::identity());
    s.position_w_m = x;
    s.velocity_w_mps = Vector3::new(a * wt * phi.cos(), 0.0, 0.0);
    s.acceleration_w_mps2 = Vector3::new(-a * wt * wt * phi.sin(), 0.0, 0.0);
    (s, x)
}

/// The tremor scenario with voluntary motion, its tremor stopping at [`EVENT_S`].
pub(crate) fn stop_motion(t: f64) -> (BodyState, Vector3<f64>) {
    if t < EVENT_S {
        cancel::tremor_motion(t)
    } else {
        (Tremor::paper_default().voluntary_only().state(t), Vector3::zeros())
    }
}

pub(crate) fn rest_motion(_t: f64) -> (BodyState, Vector3<f64>) {
    (BodyState::at_rest(UnitQuaternion::identity()), Vector3::zeros())
}

pub(crate) fn tremor_only_motion(t: f64) -> (BodyState, Vector3<f64>) {
    let traj = Tremor::tremor_only();
    let tip = EstimatorConfig::paper_default().geometry.tip();
    (traj.state(t), traj.tip_tremor_w_m(&tip, t))
}

/// Largest |command| component over rows `range`, m (NaN if any is not finite).
pub(crate) fn max_command(o: &ChainOutput, range: std::ops::Range<usize>) -> f64 {
    let mut m = 0.0;
    for c in &o.command_b[range] {
        m = nan_max([
            m,
            if c.iter().all(|x| x.is_finite()) {
                c.amax()
            } else {
                f64::NAN
            },
        ]);
    }
    m
}

/// RMS of the 3-D command over rows `range`, m.
pub(crate) fn rms_command(o: &ChainOutput, range: std::ops::Range<usize>) -> f64 {
    let n = range.len() as f64;
    (o.command_b[range].iter().map(|c| c.norm_squared()).sum::<f64>() / n).sqrt()
}

/// Residual of the band-pass used directly as the command, predicted tone by tone from the
/// responses: `|1 - H(f) A(f) D(f)|` per tone (H the band-pass, A the actuator, D the
/// zero-order hold and the sample of the schedule, `sinc(pi f T) exp(-j pi f T)`), applied to
/// the true tone amplitudes of each axis (least-squares fits over the window), m RMS.
pub(crate) fn direct_predicted(o: &ChainOutput, start: usize) -> f64 {
    let ecfg = EstimatorConfig::drift_bounded_default();
    let bp = BandPass::new(&ecfg.band_pass, T_S);
    let man = cancel::manipulator();
    let wn = 2.0 * PI * man.natural_frequency_hz;
    let t: Vec<f64> = (start..o.tremor_w.len()).map(|j| j as f64 * T_S).collect();
    let mut p = 0.0;
    for f in [8.5, 9.0, 10.0, 11.5] {
        let w = 2.0 * PI * f;
        let a = Complex::new(wn * wn, 0.0) / Complex::new(wn * wn - w * w, 2.0 * man.damping * wn * w);
        let x = PI * f * T_S;
        let d = Complex::from_polar(x.sin() / x, -x);
        let g = (Complex::new(1.0, 0.0) - bp.response(f, T_S) * a * d).norm();
        for ax in 0..3 {
            let y: Vec<f64> = o.tremor_w[start..].iter().map(|v| v[ax]).collect();
            let c = sine_fit(&t, &y, f);
            p += 0.5 * (g * c.norm()).powi(2);
        }
    }
    p.sqrt()
}

/// Amplitude spectral density of the 3-D motion (sqrt of the summed PSD), um/sqrt(Hz), up to 40 Hz.
pub(crate) fn asd_um(x: &[Vector3<f64>], start: usize) -> (Vec<f64>, Vec<f64>) {
    let (_, total) = cancel::psd3(x, start);
    let w = Welch {
        segment: cancel::SEGMENT,
        t_s: T_S,
    };
    (1..total.len())
        .map(|k| (w.freq(k), total[k].sqrt() * 1e6))
        .filter(|(f, _)| (1.0..=40.0).contains(f))
        .unzip()
}

pub(crate) fn cancel(cx: &mut Ctx) {
    let man = cancel::manipulator();
    let text = cx.reg.configuration(
        "cancel.native",
        &[
            ("duration_s", cancel::DURATION_S.to_string()),
            ("settle_s", cancel::SETTLE_S.to_string()),
            ("group_delay_ms", format!("{:.3}", man.group_delay_s() * 1e3)),
            ("segment", cancel::SEGMENT.to_string()),
            ("seed", format!("{:#x}", cancel::SEED_CANCEL)),
        ],
    );
    cx.b.config("cancel.native", &text);
    let spec = |key: &str, sensor: Sensor, input: Input, motion: cancel::Motion<'static>| {
        (key.to_string(), ChainConfig::native(sensor, input), motion)
    };
    let specs = vec![
        spec("paper", Sensor::Paper, Input::Estimator, &cancel::tremor_motion),
        spec("adxl355", Sensor::Adxl355, Input::Estimator, &cancel::tremor_motion),
        spec("ideal", Sensor::Ideal, Input::Estimator, &cancel::tremor_motion),
        spec("truth", Sensor::Ideal, Input::Truth, &cancel::tremor_motion),
        spec("truth_tremor_only", Sensor::Ideal, Input::Truth, &tremor_only_motion),
        spec("rest_paper", Sensor::Paper, Input::Estimator, &rest_motion),
        spec("rest_adxl355", Sensor::Adxl355, Input::Estimator, &rest_motion),
        spec("stop_paper", Sensor::Paper, Input::Estimator, &stop_motion),
        spec("jump_paper", Sensor::Paper, Input::Estimator, &jump_motion),
    ];
    let runs: BTreeMap<String, ChainOutput> = specs
        .par_iter()
        .map(|(k, c, m)| (k.clone(), cancel::run(c, m)))
        .collect();
    let s = from();
    let n = runs["paper"].tremor_w.len();
    let tremor_rms = cancel::band_rms3(&runs["paper"].tremor_w, s);
    cx.b.fig(
        "cancel.tremor_rms",
        ID,
        "tip tremor without cancellation, 6-16 Hz RMS (3-D)",
        Method::Simulation,
        tremor_rms * 1e6,
        "um",
        None,
        "cancel.native",
    );

    // Evidence: the band-pass used directly on a perfect estimate, as its responses predict.
    let tonly = &runs["truth_tremor_only"];
    let measured = cancel::attenuation_db(
        cancel::band_rms3(&tonly.tremor_w, s),
        cancel::band_rms3(&tonly.direct_residual_w(), s),
    );
    let predicted = cancel::attenuation_db(cancel::band_rms3(&tonly.tremor_w, s), direct_predicted(tonly, s));
    cx.b.check(
        "chk.cancel.direct_matches_responses",
        ID,
        "Tremor alone, band-passed truth used directly as the command: the simulated attenuation equals |1 - H A D| applied to the fitted tones within 0.1 dB (the chain's schedule and the attenuation metric are right)",
        (measured - predicted).abs() < 0.1,
        format!("simulated {measured:.3} dB, predicted {predicted:.3} dB"),
    );
    // Evidence: every command of every run finite and inside the stroke.
    let worst = nan_max(runs.values().map(|o| max_command(o, 0..o.command_b.len())));
    cx.b.check(
        "chk.cancel.command_bounded",
        ID,
        "Every command of every run (tremor, rest, tremor stopping, 8 -> 12 Hz jump) finite and within the half stroke 200 um",
        worst.is_finite() && worst <= 0.5 * man.range_m,
        format!("largest |command| component {} um", fmt(worst * 1e6)),
    );

    let mut acc = Acceptance::new();
    let mut findings = Vec::new();
    let mut att = BTreeMap::new();
    for key in ["paper", "adxl355", "ideal", "truth"] {
        att.insert(key, sensor_figures(cx, key, &runs, s, n, tremor_rms, &mut findings));
    }
    tonal_verdict(cx, &runs, &mut acc, &mut findings);
    ensemble::evaluate(cx, &mut acc, &mut findings);

    // The causes of the residual, per sensor: the noise the canceller passes at rest, the
    // estimator's in-band noise, the noise-free residual.
    for (key, rest) in [("paper", "rest_paper"), ("adxl355", "rest_adxl355")] {
        let o = &runs[rest];
        let passed = cancel::band_rms3(&o.actuator_w, s);
        let band = cancel::band_rms3(&o.band_b, s);
        cx.b.fig(
            &format!("cancel.{key}.rest_noise_passed_rms"),
            ID,
            "at rest: 6-16 Hz RMS of the tip motion the canceller commands from sensor noise (3-D)",
            Method::MonteCarlo,
            passed * 1e6,
            "um",
            None,
            "cancel.native",
        );
        cx.b.fig(
            &format!("cancel.{key}.rest_estimator_noise_rms"),
            ID,
            "at rest: 6-16 Hz RMS of the estimator's instrument-frame tremor output (3-D), the noise floor the canceller sees",
            Method::MonteCarlo,
            band * 1e6,
            "um",
            None,
            "cancel.native",
        );
        let (_, r) = att[key];
        let (_, r0) = att["ideal"];
        findings.push(format!(
            "{key}: cause of the residual in numbers: estimator noise floor 6-16 Hz {} um RMS at rest against the \
                tremor's {} um (a ratio of {} dB); the canceller passes {} um of it ({} % of the floor, with the \
                1/|H| of undoing the band-pass); noise-free residual {} um (estimator systematic error and the \
                predictor's own error); quadrature sum {} um against the measured {} um",
            fmt(band * 1e6),
            fmt(tremor_rms * 1e6),
            fmt(cancel::attenuation_db(tremor_rms, band)),
            fmt(passed * 1e6),
            fmt(passed / band * 100.0),
            fmt(r0 * 1e6),
            fmt((passed * passed + r0 * r0).sqrt() * 1e6),
            fmt(r * 1e6)
        ));
    }

    robustness(cx, &runs, (s, n), worst, &mut acc, &mut findings);

    // Through the FMUs (fmu_cancel): the same chain stage by stage, scored as natively over the
    // second half against the bound of the same FMU run.
    if let Some(f) = cx.fmu {
        for (fig, run, att, bound) in bound::scored_runs(&f.figures, ID, "cancel.fmu.") {
            let Some(k) = Sensor::position_in_id(&fig.id) else {
                acc.fmu(format!("{}: sensor preset", fig.id), None, Bound::Above(0.0));
                continue;
            };
            acc.fmu(
                format!("{run}: tonal scenario, attenuation over the second half, dB"),
                att,
                Bound::Above(tonal_floor_db(Sensor::ALL[k])),
            );
            acc.fmu(
                format!("{run}: tonal scenario, shortfall from the causal bound of the same run, dB"),
                bound - att,
                Bound::Below(2.0),
            );
        }
    }

    // The residual spectrum.
    for (label, x) in [
        ("without cancellation", runs["paper"].tremor_w.clone()),
        ("ADXL-202E (paper)", runs["paper"].residual_w()),
        ("ADXL355", runs["adxl355"].residual_w()),
        ("band-pass as command, ADXL-202E", runs["paper"].direct_residual_w()),
    ] {
        let (f, a) = asd_um(&x, s);
        cx.plots.cancel.push((label.to_string(), f, a));
    }
    cx.verdict(ID, acc, findings);
}

/// The figures of one run (a sensor preset, the noise-free sensor or the perfect estimate):
/// attenuation with the canceller and with the band-pass as command, frequency tracking.
/// Returns the attenuation, dB, and the residual 6-16 Hz RMS, m.
fn sensor_figures(
    cx: &mut Ctx,
    key: &str,
    runs: &BTreeMap<String, ChainOutput>,
    s: usize,
    n: usize,
    tremor_rms: f64,
    findings: &mut Vec<String>,
) -> (f64, f64) {
    let o = &runs[key];
    let label = match key {
        "paper" => Sensor::Paper.label(),
        "adxl355" => Sensor::Adxl355.label(),
        "ideal" => "noise-free sensor",
        _ => "perfect estimate (band-passed truth)",
    };
    let r = cancel::band_rms3(&o.residual_w(), s);
    let d = cancel::band_rms3(&o.direct_residual_w(), s);
    let a = cancel::attenuation_db(tremor_rms, r);
    let ad = cancel::attenuation_db(tremor_rms, d);
    cx.b.fig(
        &format!("cancel.{key}.attenuation"),
        ID,
        &format!("tonal scenario: attenuation of the tip's 6-16 Hz motion by the product canceller from 10 s, {label}"),
        Method::Simulation,
        a,
        "dB",
        None,
        "cancel.native",
    );
    cx.b.fig(
        &format!("cancel.{key}.residual_rms"),
        ID,
        &format!("tip tremor with cancellation, 6-16 Hz RMS (3-D), {label}"),
        Method::Simulation,
        r * 1e6,
        "um",
        None,
        "cancel.native",
    );
    cx.b.fig(
        &format!("cancel.{key}.direct_attenuation"),
        ID,
        &format!("attenuation with the band-pass output used directly as the command, {label}"),
        Method::Simulation,
        ad,
        "dB",
        None,
        "cancel.native",
    );
    // Frequency tracking per axis of {B}: RMS error after the settling, settling time.
    let mut ferr = [0.0; 3];
    let mut tset = [0.0; 3];
    for a in 0..3 {
        let e: Vec<f64> = o.frequency_hz[s..].iter().map(|f| f[a] - TONE_HZ[a]).collect();
        ferr[a] = (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt();
        tset[a] = cancel::settling_time_s(&o.frequency_hz, 0, a, TONE_HZ[a]);
        if a < 2 {
            cx.b.fig(
                &format!("cancel.{key}.frequency_error_rms_{}", AXES[a]),
                ID,
                &format!(
                    "tracked tremor frequency on {}_B against the axis's dominant {} Hz, RMS error after {} s, {label}",
                    AXES[a].to_uppercase(),
                    TONE_HZ[a],
                    cancel::SETTLE_S
                ),
                Method::Simulation,
                ferr[a],
                "Hz",
                None,
                "cancel.native",
            );
            cx.b.fig(
                &format!("cancel.{key}.convergence_{}", AXES[a]),
                ID,
                &format!(
                    "convergence time of the frequency estimate on {}_B (start 10 Hz) to within 5 % of {} Hz for good, {label}",
                    AXES[a].to_uppercase(),
                    TONE_HZ[a]
                ),
                Method::Simulation,
                tset[a],
                "s",
                None,
                "cancel.native",
            );
        }
    }
    // Phase and gain of the zero-phase estimate on X_B at 10 Hz.
    let t: Vec<f64> = (s..n).map(|j| j as f64 * T_S).collect();
    let ce = sine_fit(&t, &o.estimate_b[s..].iter().map(|v| v.x).collect::<Vec<_>>(), 10.0);
    let ct = sine_fit(&t, &o.truth_b[s..].iter().map(|v| v.x).collect::<Vec<_>>(), 10.0);
    let ratio = ce / ct;
    let phase = ratio.arg().to_degrees();
    cx.b.fig(
        &format!("cancel.{key}.phase_error_x"),
        ID,
        &format!("phase of the zero-phase estimate against the true tremor on X_B at 10 Hz, {label}"),
        Method::Simulation,
        phase,
        "deg",
        None,
        "cancel.native",
    );
    findings.push(format!(
        "{label}: residual {} um of {} um, {} dB (band-pass used directly: {} dB); frequency error RMS X_B {} Hz, Y_B {} Hz, Z_B {} Hz; settling to 5 % X_B {} s, Y_B {} s, Z_B {} s; estimate on X_B at 10 Hz: gain {}, phase {} deg (a residual of |1 - g e^(j phase)| = {} % from gain and phase alone)",
        fmt(r * 1e6),
        fmt(tremor_rms * 1e6),
        fmt(a),
        fmt(ad),
        fmt(ferr[0]),
        fmt(ferr[1]),
        fmt(ferr[2]),
        fmt(tset[0]),
        fmt(tset[1]),
        fmt(tset[2]),
        fmt(ratio.norm()),
        fmt(phase),
        fmt((Complex::new(1.0, 0.0) - ratio).norm() * 100.0)
    ));
    (a, r)
}

/// The tonal scenario's least attenuation: 2 dB with the paper sensor, else 0 dB.
fn tonal_floor_db(sensor: Sensor) -> f64 {
    if sensor == Sensor::Paper { 2.0 } else { 0.0 }
}

/// The tonal scenario's verdict per preset: the attenuation over the second half beside the
/// causal bound of the same run ([`ensemble::score`]).
fn tonal_verdict(cx: &mut Ctx, runs: &BTreeMap<String, ChainOutput>, acc: &mut Acceptance, findings: &mut Vec<String>) {
    for sensor in Sensor::ALL {
        let (key, label) = (sensor.key(), sensor.label());
        let sc = ensemble::score(&runs[key]);
        cx.b.fig(
            &format!("cancel.tonal.{key}.attenuation_second_half"),
            ID,
            &format!("tonal scenario: attenuation by the product canceller over the second half, {label}"),
            Method::Simulation,
            sc.attenuation_db,
            "dB",
            None,
            "cancel.native",
        );
        cx.b.fig(
            &format!("cancel.tonal.{key}.bound"),
            ID,
            &format!("tonal scenario: causal bound over the second half, {label}"),
            Method::Simulation,
            sc.bound_db,
            "dB",
            None,
            "cancel.native",
        );
        let short = sc.bound_db - sc.attenuation_db;
        acc.native(
            format!("{label}, tonal: shortfall from the bound, dB"),
            short,
            Bound::Below(2.0),
        );
        acc.native(
            format!("{label}, tonal: attenuation, dB"),
            sc.attenuation_db,
            Bound::Above(tonal_floor_db(sensor)),
        );
        findings.push(format!(
            "tonal scenario, {label}: {} dB over the second half against the bound {} dB (shortfall {} dB), mean supervisor gain {}",
            fmt(sc.attenuation_db),
            fmt(sc.bound_db),
            fmt(short),
            fmt(sc.mean_gain)
        ));
    }
}

/// Robustness: the tremor stops, the tremor jumps from 8 to 12 Hz, the hand at rest.
fn robustness(
    cx: &mut Ctx,
    runs: &BTreeMap<String, ChainOutput>,
    (s, n): (usize, usize),
    worst: f64,
    _acc: &mut Acceptance,
    findings: &mut Vec<String>,
) {
    let e = (EVENT_S / T_S).round() as usize;
    let w5 = (5.0 / T_S).round() as usize;
    let stop = &runs["stop_paper"];
    let (before, after) = (rms_command(stop, e - w5..e), rms_command(stop, n - w5..n));
    cx.b.fig(
        "cancel.robust.stop.command_rms_ratio",
        ID,
        "tremor stops at 15 s (paper sensor): RMS of the command over the last 5 s over that of the 5 s before the stop",
        Method::MonteCarlo,
        after / before,
        "1",
        None,
        "cancel.native",
    );
    cx.b.check(
        "chk.cancel.stop_decays",
        ID,
        "When the tremor stops the command decays: its RMS over the last 5 s is below half that of the 5 s before the stop",
        after < 0.5 * before,
        format!("{} um before, {} um after", fmt(before * 1e6), fmt(after * 1e6)),
    );
    let jump = &runs["jump_paper"];
    let tj = cancel::settling_time_s(&jump.frequency_hz, e, 0, 12.0);
    cx.b.fig(
        "cancel.robust.jump.convergence_x",
        ID,
        "8 -> 12 Hz jump at 15 s (X_W, 50 um p-p, paper sensor): time after the jump for the frequency on X_B to settle within 5 % of 12 Hz",
        Method::MonteCarlo,
        tj,
        "s",
        None,
        "cancel.native",
    );
    let jump_att = cancel::attenuation_db(
        cancel::band_rms_axis(&jump.tremor_w, e + w5, 0),
        cancel::band_rms_axis(&jump.residual_w(), e + w5, 0),
    );
    cx.b.fig(
        "cancel.robust.jump.attenuation_after",
        ID,
        "8 -> 12 Hz jump: attenuation on X_W from 5 s after the jump",
        Method::MonteCarlo,
        jump_att,
        "dB",
        None,
        "cancel.native",
    );
    let (rest_max, rest_rms) = (
        max_command(&runs["rest_paper"], s..n),
        rms_command(&runs["rest_paper"], s..n),
    );
    cx.b.fig(
        "cancel.robust.rest.command_max",
        ID,
        "at rest (paper sensor): largest |command| component after 10 s",
        Method::MonteCarlo,
        rest_max * 1e6,
        "um",
        None,
        "cancel.native",
    );
    findings.push(format!(
        "robustness (paper sensor): tremor stopping at 15 s, command RMS {} um before, {} um over the last 5 \
            s; 8 -> 12 Hz jump, frequency settled within 5 % after {} s, {} dB on X_W from 5 s after the jump; \
            at rest the command stays below {} um ({} um RMS); the largest command component of any run {} um",
        fmt(before * 1e6),
        fmt(after * 1e6),
        fmt(tj),
        fmt(jump_att),
        fmt(rest_max * 1e6),
        fmt(rest_rms * 1e6),
        fmt(worst * 1e6)
    ));
}
