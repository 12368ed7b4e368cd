//! The drift-bounded 6A estimator (issue 11): R-DRIFT-REST, R-DRIFT-MOTION, R-SOAK,
//! R-TREMOR-DB and R-RES-E2E-DB, natively, each beside the paper's open-loop variant.
//! A child module of `evaluate`, so it uses the evaluation context and helpers as they are.

use super::*;
use tremor_imu::drift::DriftCorrection;
use tremor_imu::kinematics::{Trajectory, specific_forces};
use tremor_imu::sensor::AccelerometerArray;

/// The four orientations at rest: (name, roll, pitch, yaw), rad.
pub(crate) const ORIENTATIONS: [(&str, f64, f64, f64); 4] = [
    ("Z_B up", 0.0, 0.0, 0.0),
    ("Z_B horizontal", std::f64::consts::FRAC_PI_2, 0.0, 0.0),
    ("Z_B at 45 deg", 0.0, std::f64::consts::FRAC_PI_4, 0.3),
    ("Z_B down", std::f64::consts::PI, 0.0, 0.0),
];

pub(crate) const SEED_DRIFT: u64 = 0x0D41_F7A0;
pub(crate) const SETTLE_S: f64 = 10.0;
/// Samples between the points of the tilt plot.
const PLOT_EVERY: usize = 500;

/// Tilt error: the angle between the estimated and the true vertical Z_W in {B}, deg. The
/// issue's wording (the angle between estimated and true Z_B in {W}) is the same thing when
/// Z_B is vertical; in any other orientation it includes the heading of Z_B, i.e. yaw, which
/// no accelerometer measures.
pub fn tilt_deg(est: &UnitQuaternion<f64>, truth: &UnitQuaternion<f64>) -> f64 {
    let up = |q: &UnitQuaternion<f64>| q.inverse_transform_vector(&Vector3::z());
    let a = up(est).angle(&up(truth)).to_degrees();
    if a.is_finite() { a } else { f64::NAN }
}

/// What one run gives: tilt max and RMS after the settling, the Z_B-angle max (the issue's
/// wording), the tilt series for the plot, and whether every output stayed finite.
struct TiltRun {
    max_deg: f64,
    rms_deg: f64,
    zb_max_deg: f64,
    t_s: Vec<f64>,
    tilt: Vec<f64>,
    finite: bool,
}

fn run_tilt(cfg: &EstimatorConfig, state: &(dyn Fn(f64) -> BodyState + Sync), seed: u64, duration_s: f64) -> TiltRun {
    let s0 = state(0.0);
    let cfg = known(cfg, &s0);
    let mut est = AllAccelerometerEstimator::new(cfg).expect("valid config");
    let mut sensors = AccelerometerArray::new(AccelParams::adxl202e_paper(), T_S, seed).expect("valid sensor");
    let n = (duration_s / T_S).round() as usize;
    let settle = (SETTLE_S / T_S).round() as usize;
    let (mut max, mut zb_max, mut sq, mut cnt) = (f64::NEG_INFINITY, f64::NEG_INFINITY, 0.0, 0.0);
    let (mut t_s, mut tilt) = (Vec::new(), Vec::new());
    let mut finite = true;
    for k in 0..n {
        let st = state(k as f64 * T_S);
        let e = est.step(&sensors.sample(&specific_forces(&cfg.geometry, &st)));
        let a = tilt_deg(&e.attitude_wb, &st.attitude_wb);
        finite &= e.tremor_tip_displacement_w_m.iter().all(|x| x.is_finite()) && a.is_finite();
        if k % PLOT_EVERY == 0 {
            t_s.push(k as f64 * T_S);
            tilt.push(a);
        }
        if k >= settle {
            max = nan_max([max, a]);
            let zb = (e.attitude_wb * Vector3::z())
                .angle(&(st.attitude_wb * Vector3::z()))
                .to_degrees();
            zb_max = nan_max([zb_max, zb]);
            sq += a * a;
            cnt += 1.0;
        }
    }
    TiltRun {
        max_deg: max,
        rms_deg: (sq / cnt).sqrt(),
        zb_max_deg: zb_max,
        t_s,
        tilt,
        finite,
    }
}

/// `cfg` started from the true state `s`.
fn known(cfg: &EstimatorConfig, s: &BodyState) -> EstimatorConfig {
    tremor_imu::analysis::known_state(cfg, s)
}

fn variants() -> [(&'static str, &'static str, EstimatorConfig); 2] {
    [
        ("db", "drift-bounded", EstimatorConfig::drift_bounded_default()),
        ("paper", "paper (open loop)", EstimatorConfig::paper_default()),
    ]
}

pub(super) fn drift(cx: &mut Ctx) {
    let d = DriftCorrection::default();
    cx.b.config(
        "drift.native",
        &format!(
            "EstimatorConfig::drift_bounded_default() (centripetal-compensated rate; tilt loop {} Hz, damping {:.3}, per-axis scale (q_d/q_min)^(1/3); output filter 5th-order Butterworth {} Hz; yaw-rate leak {} s; leak of the unfiltered integrals {} s) beside EstimatorConfig::paper_default(); AccelParams::adxl202e_paper(), T = 1 ms, started from the true state; tilt error = angle between estimated and true Z_W in {{B}}, deg, from {SETTLE_S} s",
            d.loop_frequency_hz, d.loop_damping, d.output_corner_hz, d.yaw_rate_time_constant_s, d.output_leak_time_constant_s
        ),
    );
    drift_rest(cx);
    drift_motion(cx);
    soak(cx);
    tremor_db(cx);
    e2e_db(cx);
}

fn drift_rest(cx: &mut Ctx) {
    let id = "R-DRIFT-REST";
    let dur = cx.cfg.drift_duration_s;
    let jobs: Vec<(usize, usize)> = (0..ORIENTATIONS.len())
        .flat_map(|o| (0..2).map(move |v| (o, v)))
        .collect();
    let runs: Vec<TiltRun> = jobs
        .par_iter()
        .map(|&(o, v)| {
            let (_, r, p, y) = ORIENTATIONS[o];
            let q = UnitQuaternion::from_euler_angles(r, p, y);
            let rest = move |_t: f64| BodyState::at_rest(q);
            run_tilt(&variants()[v].2, &rest, SEED_DRIFT + o as u64, dur)
        })
        .collect();
    // Evidence: the metric reads zero on a noise-free run at rest (tilted start).
    let noise_free = {
        let q = UnitQuaternion::from_euler_angles(0.3, -0.4, 1.0);
        let cfg = known(&EstimatorConfig::drift_bounded_default(), &BodyState::at_rest(q));
        let mut est = AllAccelerometerEstimator::new(cfg).expect("valid");
        let r = ideal_readings(&cfg.geometry, &BodyState::at_rest(q));
        let mut worst = 0.0;
        for _ in 0..20_000 {
            worst = nan_max([worst, tilt_deg(&est.step(&r).attitude_wb, &q)]);
        }
        worst
    };
    cx.b.check(
        "chk.drift.rest.noise_free",
        id,
        "Drift-bounded estimator, ideal readings at rest in a tilted orientation, 20 s: tilt error below 1e-9 deg (the loop adds no error of its own)",
        noise_free < 1e-9,
        format!("max {noise_free:.2e} deg"),
    );
    let mut acc = Acceptance::new();
    let mut acc_paper = Acceptance::new();
    let mut findings = Vec::new();
    for (j, &(o, v)) in jobs.iter().enumerate() {
        let r = &runs[j];
        let (key, label, _) = variants()[v];
        let oname = ORIENTATIONS[o].0;
        let okey = ["up", "horizontal", "45deg", "down"][o];
        cx.b.fig(
            &format!("drift.rest.{key}.{okey}.tilt_max"),
            id,
            &format!("tilt error at rest, max {SETTLE_S}-{dur} s, {oname} ({label})"),
            Method::MonteCarlo,
            r.max_deg,
            "deg",
            None,
            "drift.native",
        );
        cx.b.fig(
            &format!("drift.rest.{key}.{okey}.tilt_rms"),
            id,
            &format!("tilt error at rest, RMS {SETTLE_S}-{dur} s, {oname} ({label})"),
            Method::MonteCarlo,
            r.rms_deg,
            "deg",
            None,
            "drift.native",
        );
        if key == "db" {
            acc.native(
                format!("{oname}: drift-bounded max tilt error, deg"),
                r.max_deg,
                Bound::Below(1.0),
            );
            acc.native(
                format!("{oname}: drift-bounded RMS tilt error, deg"),
                r.rms_deg,
                Bound::Below(0.25),
            );
        } else {
            acc_paper.native(format!("{oname}: max tilt error, deg"), r.max_deg, Bound::Below(1.0));
            acc_paper.native(format!("{oname}: RMS tilt error, deg"), r.rms_deg, Bound::Below(0.25));
        }
        findings.push(format!(
            "{oname}, {label}: tilt max {} deg, RMS {} deg; angle between estimated and true Z_B in {{W}} (includes yaw when Z_B is not vertical) max {} deg",
            fmt(r.max_deg),
            fmt(r.rms_deg),
            fmt(r.zb_max_deg)
        ));
        if o == 0 {
            let lbl = format!("{label}, Z_B up");
            cx.plots.tilt.push((lbl, r.t_s.clone(), r.tilt.clone()));
        }
    }
    for f in cx.fmu.map(|f| f.drift.rest.as_slice()).unwrap_or_default() {
        let (oname, okey) = (
            ORIENTATIONS[f.orientation].0,
            ["up", "horizontal", "45deg", "down"][f.orientation],
        );
        for (what, x, bound) in [("max", f.max_deg, 1.0), ("RMS", f.rms_deg, 0.25)] {
            cx.b.fig(
                &format!("drift.rest.db.{okey}.fmu.{}.tilt_{}", f.fmi, what.to_lowercase()),
                id,
                &format!("tilt error at rest, {what} {SETTLE_S}-{dur} s, {oname}, TremorImu {} FMU, default parameters (drift-bounded)", f.fmi),
                Method::Fmu,
                x,
                "deg",
                None,
                "fmu",
            );
            acc.fmu(
                format!("{oname}: {what} tilt error through the TremorImu {} FMU, deg", f.fmi),
                x,
                Bound::Below(bound),
            );
        }
        findings.push(format!(
            "through the TremorImu {} FMU (default parameters: drift-bounded; {} samples, the native run's seed): {oname} tilt max {} deg, RMS {} deg",
            f.fmi,
            f.samples,
            fmt(f.max_deg),
            fmt(f.rms_deg)
        ));
    }
    cx.variants.push((id.into(), variants()[1].1.into(), acc_paper));
    cx.verdict(id, acc, findings);
}

fn drift_motion(cx: &mut Ctx) {
    let id = "R-DRIFT-MOTION";
    let dur = cx.cfg.drift_duration_s;
    let tremor = Tremor::paper_default();
    let runs: Vec<TiltRun> = (0..2)
        .into_par_iter()
        .map(|v| run_tilt(&variants()[v].2, &|t| tremor.state(t), SEED_DRIFT + 10, dur))
        .collect();
    cx.b.check(
        "chk.drift.motion.finite",
        id,
        "Drift-bounded estimator on the tremor scenario with noise: every tremor output and the tilt error finite at every sample",
        runs[0].finite,
        format!("finite: {}", runs[0].finite),
    );
    let mut acc = Acceptance::new();
    let mut findings = Vec::new();
    for (v, r) in runs.iter().enumerate() {
        let (key, label, _) = variants()[v];
        for (what, x) in [("tilt_max", r.max_deg), ("tilt_rms", r.rms_deg)] {
            cx.b.fig(
                &format!("drift.motion.{key}.{what}"),
                id,
                &format!(
                    "tilt error, tremor scenario with voluntary motion, {} {SETTLE_S}-{dur} s ({label})",
                    if what == "tilt_max" { "max" } else { "RMS" }
                ),
                Method::MonteCarlo,
                x,
                "deg",
                None,
                "drift.native",
            );
        }
        if key == "db" {
            acc.native(
                "drift-bounded max tilt error in motion, deg",
                r.max_deg,
                Bound::Below(1.0),
            );
            acc.native(
                "drift-bounded RMS tilt error in motion, deg",
                r.rms_deg,
                Bound::Below(0.25),
            );
        } else {
            let mut a = Acceptance::new();
            a.native("max tilt error in motion, deg", r.max_deg, Bound::Below(1.0));
            a.native("RMS tilt error in motion, deg", r.rms_deg, Bound::Below(0.25));
            cx.variants.push((id.into(), label.into(), a));
        }
        findings.push(format!(
            "{label}: tilt max {} deg, RMS {} deg; Z_B angle in {{W}} max {} deg (yaw, unobservable, times the voluntary tilt)",
            fmt(r.max_deg),
            fmt(r.rms_deg),
            fmt(r.zb_max_deg)
        ));
    }
    cx.verdict(id, acc, findings);
}

/// 8-12 Hz RMS of `x` (Welch, Hann), m.
fn band_rms(x: &[f64], segment: usize) -> f64 {
    let w = Welch { segment, t_s: T_S };
    let [lo, hi] = TREMOR_BAND_HZ;
    sqrt_floor0(w.band_power(&w.psd(x), lo, hi))
}

fn soak(cx: &mut Ctx) {
    let id = "R-SOAK";
    let dur = cx.cfg.soak_duration_s;
    let win = cx.cfg.soak_window_s;
    let seg = cx.cfg.welch_segment;
    let n = (dur / T_S).round() as usize;
    let nw = (win / T_S).round() as usize;
    let settle = (SETTLE_S / T_S).round() as usize;
    let q = UnitQuaternion::identity();
    let cfg = known(&EstimatorConfig::drift_bounded_default(), &BodyState::at_rest(q));
    let f = specific_forces(&cfg.geometry, &BodyState::at_rest(q));
    let mut est = AllAccelerometerEstimator::new(cfg).expect("valid");
    let mut sensors = AccelerometerArray::new(AccelParams::adxl202e_paper(), T_S, SEED_DRIFT + 20).expect("valid");
    // Per frame ({W}, {B}) and axis.
    let (mut first, mut last): ([[Vec<f64>; 3]; 2], [[Vec<f64>; 3]; 2]) = Default::default();
    let (mut finite, mut max, mut sq, mut cnt) = (true, f64::NEG_INFINITY, 0.0, 0.0);
    let mut bound = 0.0f64;
    // Every consecutive window after the settling (for the scatter of a window's RMS).
    let mut cur: [[Vec<f64>; 3]; 2] = Default::default();
    let mut windows: Vec<[[f64; 3]; 2]> = Vec::new();
    for k in 0..n {
        let e = est.step(&sensors.sample(&f));
        let v = e.vectors();
        finite &= v.iter().all(|x| x.iter().all(|c| c.is_finite()));
        bound = nan_max([
            bound,
            e.origin_displacement_w_m.amax(),
            e.angular_displacement_b_rad.amax(),
        ]);
        let a = tilt_deg(&e.attitude_wb, &q);
        if k >= settle {
            max = nan_max([max, a]);
            sq += a * a;
            cnt += 1.0;
        }
        for (f, tr) in [e.tremor_tip_displacement_w_m, e.tremor_tip_displacement_b_m]
            .iter()
            .enumerate()
        {
            for d in 0..3 {
                if (settle..settle + nw).contains(&k) {
                    first[f][d].push(tr[d]);
                }
                if k >= n - nw {
                    last[f][d].push(tr[d]);
                }
                if k >= settle {
                    cur[f][d].push(tr[d]);
                }
            }
        }
        if cur[0][0].len() == nw {
            windows.push(std::array::from_fn(|f| {
                std::array::from_fn(|d| band_rms(&cur[f][d], seg))
            }));
            cur.iter_mut().flatten().for_each(Vec::clear);
        }
    }
    let rms = (sq / cnt).sqrt();
    cx.b.check(
        "chk.soak.finite",
        id,
        "Every output of the drift-bounded estimator finite at every sample of the soak",
        finite,
        format!("finite: {finite}"),
    );
    let mut acc = Acceptance::new();
    let mut findings = vec![format!(
        "{dur} s at rest ({n} samples), Z_B up: tilt max {} deg, RMS {} deg; largest |origin displacement| or |angular displacement| component {} (m or rad: leaky, bounded)",
        fmt(max),
        fmt(rms),
        fmt(bound)
    )];
    cx.b.fig(
        "soak.tilt_max",
        id,
        "soak: tilt error max after 10 s",
        Method::MonteCarlo,
        max,
        "deg",
        None,
        "drift.native",
    );
    cx.b.fig(
        "soak.tilt_rms",
        id,
        "soak: tilt error RMS after 10 s",
        Method::MonteCarlo,
        rms,
        "deg",
        None,
        "drift.native",
    );
    acc.native("soak: max tilt error, deg", max, Bound::Below(1.0));
    acc.native("soak: RMS tilt error, deg", rms, Bound::Below(0.25));
    // The noise of the tip is fixed in {B} (x and y correlated through alpha_z); in {W} its
    // split between X_W and Y_W turns with the yaw, which random-walks: the verdict is on the
    // {B} axes and on the horizontal total X_W^2 + Y_W^2 and Z_W; the {W} axes are reported.
    let ms = |x: &[Vec<f64>; 3], d: usize| band_rms(&x[d], seg).powi(2);
    for f in 0..2 {
        let mut cells: Vec<(String, f64, f64, bool)> = (0..3)
            .map(|d| {
                (
                    format!("{}_{}", AXES[d], FRAMES[f]),
                    ms(&first[f], d).sqrt(),
                    ms(&last[f], d).sqrt(),
                    f == 1 || d == 2,
                )
            })
            .collect();
        if f == 0 {
            let h = |x: &[Vec<f64>; 3]| (ms(x, 0) + ms(x, 1)).sqrt();
            cells.push(("horizontal_W".into(), h(&first[0]), h(&last[0]), true));
        }
        for (name, a, b, decides) in cells {
            let ratio = b / a;
            cx.b.fig(
                &format!("soak.band_rms_ratio_{}", name.to_lowercase()),
                id,
                &format!(
                    "soak: 8-12 Hz RMS of the tremor output {name}, last {win} s over the first {win} s after settling"
                ),
                Method::MonteCarlo,
                ratio,
                "1",
                None,
                "drift.native",
            );
            if decides {
                acc.native(
                    format!("soak: 8-12 Hz RMS ratio last/first window, {name}"),
                    ratio,
                    Bound::Within { target: 1.0, tol: 0.1 },
                );
            }
            findings.push(format!(
                "{name}: 8-12 Hz RMS first {win} s {} um, last {win} s {} um (ratio {}){}",
                fmt(a * 1e6),
                fmt(b * 1e6),
                fmt(ratio),
                if decides { "" } else { ", reported" }
            ));
        }
    }
    soak_scatter(cx, [&first, &last], &windows, win, seg, &mut findings);
    cx.verdict(id, acc, findings);
}

/// Degrees of freedom of a band-power estimate over `duration_s` of a Gaussian process with
/// one-sided PSD `psd` (Welch bins): `nu = 2 T (int S df)^2 / int S^2 df` over 8-12 Hz (2 B T
/// for white noise); the relative standard deviation of the window's RMS is then
/// `sqrt(2 / nu) / 2`, and of the ratio of two independent windows' RMS `sqrt(2)` times that.
/// The Welch estimate's own variance (Hann, 50 % overlap) is a few per cent larger.
pub(crate) fn band_dof(psd: &[f64], segment: usize, duration_s: f64) -> f64 {
    let w = Welch { segment, t_s: T_S };
    let [lo, hi] = TREMOR_BAND_HZ;
    let (s1, s2) = psd
        .iter()
        .enumerate()
        .filter(|(k, _)| (lo..=hi).contains(&w.freq(*k)))
        .fold((0.0, 0.0), |(a, b), (_, p)| (a + p, b + p * p));
    2.0 * duration_s * s1 * s1 * w.freq(1) / s2
}

/// R-SOAK's scatter finding: the statistical scatter expected of the last/first ratio of two
/// windows of `win` s, against the ratios measured.
fn soak_scatter(
    cx: &mut Ctx,
    [first, last]: [&[[Vec<f64>; 3]; 2]; 2],
    windows: &[[[f64; 3]; 2]],
    win: f64,
    seg: usize,
    findings: &mut Vec<String>,
) {
    let id = "R-SOAK";
    let w = Welch { segment: seg, t_s: T_S };
    let mut cells = Vec::new();
    for f in 0..2 {
        for d in 0..3 {
            let nu = band_dof(&w.psd(&first[f][d]), seg, win);
            let sigma = std::f64::consts::SQRT_2 * (2.0 / nu).sqrt() / 2.0;
            let name = format!("{}_{}", AXES[d], FRAMES[f]);
            cx.b.fig(
                &format!("soak.ratio_sigma_{}", name.to_lowercase()),
                id,
                &format!(
                    "soak: expected standard deviation of the last/first 8-12 Hz RMS ratio of two independent {win} s windows, {name} (chi-square, nu = 2 T (int S)^2 / int S^2 from the first window's PSD)"
                ),
                Method::Covariance,
                sigma,
                "1",
                None,
                "drift.native",
            );
            // Measured scatter of the window RMS over every window of the soak.
            let x: Vec<f64> = windows.iter().map(|v| v[f][d]).collect();
            let m = crate::stats::mean(x.iter().copied());
            let cv = if x.len() > 1 {
                (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (x.len() - 1) as f64).sqrt() / m
            } else {
                f64::NAN
            };
            let ratio = band_rms(&last[f][d], seg) / band_rms(&first[f][d], seg);
            cells.push(format!(
                "{name}: nu = {}, sigma(ratio) = {} (a 10 % deviation is {} sigma; the measured ratio {} is {} sigma); window RMS over the {} windows: mean {} um, relative std {} (sigma(ratio) from it {})",
                fmt(nu),
                fmt(sigma),
                fmt(0.1 / sigma),
                fmt(ratio),
                fmt((ratio - 1.0) / sigma),
                x.len(),
                fmt(m * 1e6),
                fmt(cv),
                fmt(std::f64::consts::SQRT_2 * cv)
            ));
        }
    }
    findings.push(format!(
        "scatter of the ratio: the 8-12 Hz RMS of one {win} s window is a random variable with nu = 2 T (int S df)^2 / int S^2 df degrees of freedom (2 B T = {} for white noise; the tip noise falls across the band, BP / w^2), so the last/first ratio of two independent windows scatters by sigma = sqrt(2) sqrt(2 / nu) / 2 (the Welch estimate's own variance is a few per cent larger): {}",
        fmt(2.0 * (TREMOR_BAND_HZ[1] - TREMOR_BAND_HZ[0]) * win),
        cells.join("; ")
    ));
}

/// Tremor outputs ({W}, {B}) and the band-passed truth of one run of the tremor scenario (or
/// at rest), from `discard` on.
struct TremorRun {
    est: [Vec<Vector3<f64>>; 2],
    truth: [Vec<Vector3<f64>>; 2],
    /// Published (loop) attitude and the true one, per sample.
    att: Vec<(UnitQuaternion<f64>, UnitQuaternion<f64>)>,
}

fn tremor_run(
    cfg: &EstimatorConfig,
    traj: &Tremor,
    accel: AccelParams,
    seed: u64,
    n: usize,
    discard: usize,
) -> TremorRun {
    let s0 = traj.state(0.0);
    let cfg = known(cfg, &s0);
    let mut est = AllAccelerometerEstimator::new(cfg).expect("valid");
    let mut sensors = AccelerometerArray::new(accel, T_S, seed).expect("valid");
    let bp = BandPass::new(&cfg.band_pass, T_S);
    let mut bs = [tremor_imu::filter::BandPassState::default(); 3];
    let tip = cfg.geometry.tip();
    let tip0 = s0.point_position_w(&tip);
    let mut out = TremorRun {
        est: [Vec::new(), Vec::new()],
        truth: [Vec::new(), Vec::new()],
        att: Vec::new(),
    };
    for k in 0..n {
        let st = traj.state(k as f64 * T_S);
        let e = est.step(&sensors.sample(&specific_forces(&cfg.geometry, &st)));
        let d = st.point_position_w(&tip) - tip0;
        let tw = Vector3::from_fn(|i, _| bp.run(&mut bs[i], d[i]));
        if k >= discard {
            out.est[0].push(e.tremor_tip_displacement_w_m);
            out.est[1].push(e.tremor_tip_displacement_b_m);
            out.truth[0].push(tw);
            out.truth[1].push(st.attitude_wb.inverse_transform_vector(&tw));
            out.att.push((e.attitude_wb, st.attitude_wb));
        }
    }
    out
}

pub(crate) fn rms_axis(x: &[Vector3<f64>], y: Option<&[Vector3<f64>]>, d: usize) -> f64 {
    let ss: f64 = x
        .iter()
        .enumerate()
        .map(|(k, v)| (v[d] - y.map_or(0.0, |y| y[k][d])).powi(2))
        .sum();
    (ss / x.len() as f64).sqrt()
}

pub(crate) fn ptp(x: &[Vector3<f64>], d: usize) -> f64 {
    nan_max(x.iter().map(|v| v[d])) - nan_min(x.iter().map(|v| v[d]))
}

const FRAMES: [&str; 2] = ["W", "B"];

/// R-TREMOR for the drift-bounded estimator, both frames.
fn tremor_db(cx: &mut Ctx) {
    let id = "R-TREMOR-DB";
    let n = (cx.cfg.tremor_duration_s / T_S).round() as usize;
    let discard = (cx.cfg.e2e_discard_s / T_S).round() as usize;
    let cfg = EstimatorConfig::drift_bounded_default();
    let scen = Tremor::paper_default();
    let rest = Tremor::paper_default().without_voluntary().voluntary_only();
    let jobs: [(&Tremor, AccelParams); 3] = [
        (&scen, AccelParams::ideal()),
        (&scen, AccelParams::adxl202e_paper()),
        (&rest, AccelParams::adxl202e_paper()),
    ];
    let runs: Vec<TremorRun> = jobs
        .par_iter()
        .map(|(t, a)| tremor_run(&cfg, t, *a, SEED_DRIFT + 30, n, discard))
        .collect();
    let (clean, noisy, at_rest) = (&runs[0], &runs[1], &runs[2]);
    let tremor_only = tremor_run(
        &cfg,
        &Tremor::paper_default().without_voluntary(),
        AccelParams::ideal(),
        0,
        n,
        discard,
    );
    let worst_only = nan_max(
        (0..2)
            .flat_map(|f| (0..3).map(move |d| (f, d)))
            .map(|(f, d)| rms_axis(&tremor_only.est[f], Some(&tremor_only.truth[f]), d)),
    );
    cx.b.check(
        "chk.tremor_db.tremor_only",
        id,
        "Tremor without voluntary motion, noise off: the drift-bounded tremor output (both frames) equals the band-passed truth within 0.1 um RMS (the output filter keeps the loop out of the band)",
        worst_only < 0.1e-6,
        format!("worst axis {} um", fmt(worst_only * 1e6)),
    );
    let mut acc = Acceptance::new();
    let mut findings = vec![format!(
        "cause of the noise-free error: with the tremor alone it is {} um RMS (worst axis, both frames); the rest comes from the voluntary motion. The tilt reference cannot tell the voluntary horizontal acceleration a_h from tilt (a_h / g, up to 2e-3 rad at 0.5 Hz), the output filter X is ~1 there, so the estimate loses that part of the voluntary translation, and the 4 Hz 4th-order high-pass passes (0.5 / 4)^4 = 2.4e-4 of the 2 mm Y_W voluntary translation at 0.5 Hz: 0.5 um. Physical, not a defect of this loop: any accelerometer-only tilt reference has it below its bandwidth",
        fmt(worst_only * 1e6)
    )];
    for (f, frame) in FRAMES.iter().enumerate() {
        for d in 0..3 {
            let a = AXES[d];
            let e0 = rms_axis(&clean.est[f], Some(&clean.truth[f]), d) * 1e6;
            let e1 = rms_axis(&noisy.est[f], Some(&noisy.truth[f]), d) * 1e6;
            let r0 = rms_axis(&at_rest.est[f], None, d) * 1e6;
            let ratio = e1 / r0;
            let key = format!("tremor_db.{}.{a}", frame.to_lowercase());
            cx.b.fig(
                &format!("{key}.noise_free_err_rms"),
                id,
                &format!("noise-free RMS error against the band-passed truth, {a}_{frame}"),
                Method::Simulation,
                e0,
                "um",
                None,
                "drift.native",
            );
            cx.b.fig(
                &format!("{key}.err_rms"),
                id,
                &format!("RMS error against the band-passed truth with noise, {a}_{frame}"),
                Method::MonteCarlo,
                e1,
                "um",
                None,
                "drift.native",
            );
            cx.b.fig(
                &format!("{key}.rest_rms"),
                id,
                &format!("RMS of the output at rest with noise (its noise alone), {a}_{frame}"),
                Method::MonteCarlo,
                r0,
                "um",
                None,
                "drift.native",
            );
            acc.native(format!("noise-free RMS error {a}_{frame}, um"), e0, Bound::Below(0.1));
            acc.native(
                format!("noisy RMS error over the at-rest RMS, {a}_{frame}"),
                ratio,
                Bound::Below(1.2),
            );
            findings.push(format!(
                "{a}_{frame}: noise-free error {} um RMS; with noise {} um RMS against {} um at rest (ratio {})",
                fmt(e0),
                fmt(e1),
                fmt(r0),
                fmt(ratio)
            ));
        }
        let (pe, pt) = (ptp(&noisy.est[f], 0) * 1e6, ptp(&noisy.truth[f], 0) * 1e6);
        cx.b.fig(
            &format!("tremor_db.{}.x.ptp", frame.to_lowercase()),
            id,
            &format!("estimated peak-to-peak X_{frame} with noise"),
            Method::MonteCarlo,
            pe,
            "um",
            None,
            "drift.native",
        );
        acc.native(
            format!("peak-to-peak X_{frame} over the true"),
            pe / pt,
            Bound::Within { target: 1.0, tol: 0.1 },
        );
        findings.push(format!(
            "X_{frame}: estimated peak-to-peak {} um, true {} um",
            fmt(pe),
            fmt(pt)
        ));
    }
    let t0 = cx.cfg.e2e_discard_s;
    let (yaw_findings, _) = yaw_rotation(cx, noisy, at_rest, t0);
    findings.extend(yaw_findings);
    for m in cx.fmu.map(|f| f.drift.tremor.as_slice()).unwrap_or_default() {
        let mut cells = Vec::new();
        for (f, frame) in FRAMES.iter().enumerate() {
            for d in 0..3 {
                let a = AXES[d];
                let key = format!("tremor_db.fmu.{}.{}.{a}", m.fmi, frame.to_lowercase());
                let ratio = m.err_um[f][d] / m.rest_um[f][d];
                for (what, x, q) in [
                    (
                        "noise_free_err_rms",
                        m.noise_free_err_um[f][d],
                        "noise-free RMS error against the band-passed truth",
                    ),
                    (
                        "err_rms",
                        m.err_um[f][d],
                        "RMS error against the band-passed truth with noise",
                    ),
                    ("rest_rms", m.rest_um[f][d], "RMS of the output at rest with noise"),
                ] {
                    cx.b.fig(
                        &format!("{key}.{what}"),
                        id,
                        &format!(
                            "{q}, {a}_{frame}, TremorImu {} FMU (output k against the truth at (k - 1) T)",
                            m.fmi
                        ),
                        Method::Fmu,
                        x,
                        "um",
                        None,
                        "fmu",
                    );
                }
                acc.fmu(
                    format!("noise-free RMS error {a}_{frame} through the {} FMU, um", m.fmi),
                    m.noise_free_err_um[f][d],
                    Bound::Below(0.1),
                );
                acc.fmu(
                    format!(
                        "noisy RMS error over the at-rest RMS, {a}_{frame}, through the {} FMU",
                        m.fmi
                    ),
                    ratio,
                    Bound::Below(1.2),
                );
                cells.push(format!(
                    "{a}_{frame} {} / {} / {} um ({})",
                    fmt(m.noise_free_err_um[f][d]),
                    fmt(m.err_um[f][d]),
                    fmt(m.rest_um[f][d]),
                    fmt(ratio)
                ));
            }
            acc.fmu(
                format!("peak-to-peak X_{frame} over the true, through the {} FMU", m.fmi),
                m.ptp_ratio[f],
                Bound::Within { target: 1.0, tol: 0.1 },
            );
        }
        findings.push(format!(
            "through the TremorImu {} FMU (default parameters: drift-bounded; {} samples; output k against the truth at (k - 1) T), noise-free error / error with noise / at-rest RMS (ratio): {}; peak-to-peak X over the true {} ({{W}}), {} ({{B}})",
            m.fmi,
            m.samples,
            cells.join(", "),
            fmt(m.ptp_ratio[0]),
            fmt(m.ptp_ratio[1])
        ));
    }
    cx.verdict(id, acc, findings);
}

/// Why the {W} ratios of R-TREMOR-DB exceed those of {B}: the {W} output is the {B} one
/// rotated by the estimated attitude, so its error against the truth is
/// `q_c (b - b_true) + (R_err - I) truth_W` (`R_err = R_c R_true^-1`; the second term the true
/// signal rotated by the attitude error). Tilt is bounded; the yaw error random-walks
/// (nothing measures it) with intensity `q_z tau_yaw^2` ([`crate::drift`]), so `R_err` is
/// mostly `R_z(psi)` and the 50 um peak-to-peak X_W tremor leaks into Y_W (and back into X_W
/// as `1 - cos psi`). Returns the findings and the predicted {W} ratios
/// `sqrt(rms(q_c (b - b_true))^2 + rms((R_z(psi) - I) truth_W)^2) / rest RMS`.
fn yaw_rotation(cx: &mut Ctx, noisy: &TremorRun, at_rest: &TremorRun, t0_s: f64) -> (Vec<String>, [f64; 3]) {
    let id = "R-TREMOR-DB";
    let n = noisy.att.len();
    let (mut noise, mut rot, mut yaw_part) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let (mut psi_sq, mut psi_max) = (0.0, 0.0f64);
    for k in 0..n {
        let (qc, qt) = noisy.att[k];
        let err = qc * qt.inverse();
        let psi = 2.0 * err.quaternion().k.atan2(err.quaternion().w);
        let psi = (psi + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
        psi_sq += psi * psi;
        psi_max = psi_max.max(psi.abs());
        let tw = noisy.truth[0][k];
        let en = qc * (noisy.est[1][k] - noisy.truth[1][k]);
        let er = err * tw - tw;
        let ey = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), psi) * tw - tw;
        for d in 0..3 {
            noise[d] += en[d] * en[d];
            rot[d] += er[d] * er[d];
            yaw_part[d] += ey[d] * ey[d];
        }
    }
    let rms = |x: f64| (x / n as f64).sqrt() * 1e6;
    let cfg = EstimatorConfig::drift_bounded_default();
    let q = tremor_imu::drift::rate_random_walk_intensity(&cfg.geometry, &cfg.channel_noise_variance_mps2_sq, T_S);
    let tau = cfg.drift.map_or(f64::NAN, |d| d.yaw_rate_time_constant_s);
    let t_end = t0_s + n as f64 * T_S;
    // Yaw angle random walk: variance q_z tau^2 t (Z_B vertical), RMS over [t0, t_end].
    let psi_rms_model = (q.z * tau * tau * 0.5 * (t0_s + t_end)).sqrt();
    let mut pred = [0.0; 3];
    let mut cells = Vec::new();
    for d in 0..3 {
        let r0 = rms_axis(&at_rest.est[0], None, d) * 1e6;
        let measured = rms_axis(&noisy.est[0], Some(&noisy.truth[0]), d) * 1e6 / r0;
        pred[d] = (rms(noise[d]).powi(2) + rms(yaw_part[d]).powi(2)).sqrt() / r0;
        let yaw_free = rms(noise[d]) / r0;
        cx.b.fig(
            &format!("tremor_db.w.{}.ratio_predicted_by_yaw", AXES[d]),
            id,
            &format!(
                "{}_W: ratio predicted from the yaw error alone, sqrt(rms(q_c (b - b_true))^2 + rms((R_z(psi) - I) truth_W)^2) / at-rest RMS",
                AXES[d]
            ),
            Method::Simulation,
            pred[d],
            "1",
            None,
            "drift.native",
        );
        cx.b.fig(
            &format!("tremor_db.w.{}.ratio_yaw_removed", AXES[d]),
            id,
            &format!("{}_W: the ratio with the signal's rotation by the attitude error removed, rms(q_c (b - b_true)) / at-rest RMS", AXES[d]),
            Method::Simulation,
            yaw_free,
            "1",
            None,
            "drift.native",
        );
        cells.push(format!(
            "{}_W measured {} = predicted {} (noise part {} um, yaw-rotated signal {} um, whole attitude-error rotation {} um; {} with the rotation removed)",
            AXES[d],
            fmt(measured),
            fmt(pred[d]),
            fmt(rms(noise[d])),
            fmt(rms(yaw_part[d])),
            fmt(rms(rot[d])),
            fmt(yaw_free)
        ));
    }
    let psi_rms = (psi_sq / n as f64).sqrt().to_degrees();
    cx.b.fig(
        "tremor_db.yaw_error_rms",
        id,
        "yaw error (rotation about Z_W of q_c q_true^-1) RMS over the analysis window, noisy run",
        Method::MonteCarlo,
        psi_rms,
        "deg",
        None,
        "drift.native",
    );
    let findings = vec![format!(
        "why the {{W}} ratios exceed the {{B}} ones: the {{W}} output is the {{B}} one rotated by the estimated attitude, whose yaw nobody measures; over the window the yaw error is {} deg RMS, max {} deg (the random walk of the leaked yaw rate, intensity q_z tau_yaw^2 = {} rad^2/s, has an expected RMS of {} deg over {}-{} s; one realisation), and it turns the {} um RMS X_W tremor into Y_W. The signal rotated by the yaw error alone, added in quadrature to the {{B}} noise part, predicts the {{W}} ratios: {}. Not a defect of the loop: accelerometers do not observe heading; the {{B}} output is the yaw-free one",
        fmt(psi_rms),
        fmt(psi_max.to_degrees()),
        fmt(q.z * tau * tau),
        fmt(psi_rms_model.to_degrees()),
        fmt(t0_s),
        fmt(t_end),
        fmt(rms_axis(&noisy.truth[0], None, 0) * 1e6),
        cells.join("; ")
    )];
    (findings, pred)
}

/// The in-band floor of the linearised error model, per axis, m RMS (the register's formula):
/// at rest, Z_B up, with `X` ~ 0 in 8-12 Hz the output attitude error is the open-loop
/// double integral of the angular-acceleration noise `alpha_n = P_D^-1 D nu`, so the tremor
/// output's noise is `BP(w) / (j w)^2` of the tip acceleration noise
/// `J_f nu + (l1 - G0 / w^2) [alpha_n,y, -alpha_n,x, 0]` (`J_f` the fused specific force of
/// eq. 14 per channel, the second term the lever `alpha x l` with the gravity leaked through
/// the attitude error): `floor_d^2 = int_8^12 2 s^2 T |BP|^2 / w^4 sum_c |J_dc(w)|^2 df`.
pub fn in_band_floor(accel: &AccelParams) -> [f64; 3] {
    let cfg = EstimatorConfig::paper_default();
    let jf = fused_force_jacobian();
    let mut dm = nalgebra::Matrix3x6::<f64>::zeros();
    // eq. (18) order a1x a1z a2y a2z a3x a3y; eqs. (2a-c).
    for (row, (m, p)) in [(0, 4), (2, 5), (1, 3)].into_iter().enumerate() {
        dm[(row, m)] = -1.0;
        dm[(row, p)] = 1.0;
    }
    let a = cfg.geometry.p_d_inv() * dm;
    let l1 = cfg.geometry.tip_distance_m();
    let s2t = accel.noise_density_mps2_per_rthz.powi(2);
    let bp = BandPass::new(&cfg.band_pass, T_S);
    let [lo, hi] = TREMOR_BAND_HZ;
    let m = 400;
    std::array::from_fn(|d| {
        let mut sum = 0.0;
        for i in 0..m {
            let f = lo + (hi - lo) * (i as f64 + 0.5) / m as f64;
            let w = 2.0 * std::f64::consts::PI * f;
            let k = l1 - tremor_imu::G0 / (w * w);
            let gain: f64 = (0..6)
                .map(|c| {
                    let lever = match d {
                        0 => k * a[(1, c)],
                        1 => -k * a[(0, c)],
                        _ => 0.0,
                    };
                    (jf[d][c] + lever).powi(2)
                })
                .sum();
            sum += 2.0 * s2t * bp.response(f, T_S).norm_sqr() / w.powi(4) * gain * (hi - lo) / m as f64;
        }
        sum.sqrt()
    })
}

/// R-RES-E2E for the drift-bounded estimator: in-band noise at rest against the floor.
fn e2e_db(cx: &mut Ctx) {
    let id = "R-RES-E2E-DB";
    let n = (cx.cfg.e2e_duration_s / T_S).round() as usize;
    let discard = (cx.cfg.e2e_discard_s / T_S).round() as usize;
    let seg = cx.cfg.welch_segment;
    let rest = Tremor::paper_default().without_voluntary().voluntary_only();
    let mut variants: Vec<(&str, EstimatorConfig)> = vec![
        ("drift-bounded", EstimatorConfig::drift_bounded_default()),
        ("paper", EstimatorConfig::paper_default()),
    ];
    let floor = in_band_floor(&AccelParams::adxl202e_paper());
    let mut acc = Acceptance::new();
    let mut acc_paper = Acceptance::new();
    let mut findings = vec![format!(
        "floor of the linearised error model, 8-12 Hz: {} / {} / {} um (x / y / z)",
        fmt(floor[0] * 1e6),
        fmt(floor[1] * 1e6),
        fmt(floor[2] * 1e6)
    )];
    for (vi, (label, cfg)) in variants.drain(..).enumerate() {
        let bands: Vec<[f64; 3]> = (0..cx.cfg.e2e_runs)
            .into_par_iter()
            .map(|r| {
                let run = tremor_run(
                    &cfg,
                    &rest,
                    AccelParams::adxl202e_paper(),
                    SEED_DRIFT + 40 + r as u64,
                    n,
                    0,
                );
                rest_statistics(&run.est[0], discard, seg).1
            })
            .collect();
        for d in 0..3 {
            let ms: Vec<f64> = bands.iter().map(|b| b[d]).collect();
            let (m, ci) = mean_interval(&ms, 0.95);
            let um = |x: f64| sqrt_floor0(x) * 1e6;
            let key = if vi == 0 { "db" } else { "paper" };
            cx.b.fig(
                &format!("res.e2e_db.{key}.band_rms_{}", AXES[d]),
                id,
                &format!("tip noise at rest, RMS in 8-12 Hz, {} ({label})", AXES[d]),
                Method::MonteCarlo,
                um(m),
                "um",
                Some(ci.map(um)),
                "drift.native",
            );
            let ratio = um(m) / (floor[d] * 1e6);
            if vi == 1 {
                acc_paper.native(
                    format!("8-12 Hz RMS over the floor, {}", AXES[d]),
                    ratio,
                    Bound::Within { target: 1.0, tol: 0.1 },
                );
            }
            if vi == 0 {
                cx.b.fig(
                    &format!("res.e2e_db.floor_{}", AXES[d]),
                    id,
                    &format!("in-band floor of the linearised error model, {}", AXES[d]),
                    Method::Covariance,
                    floor[d] * 1e6,
                    "um",
                    None,
                    "drift.native",
                );
                acc.native(
                    format!("drift-bounded 8-12 Hz RMS over the floor, {}", AXES[d]),
                    ratio,
                    Bound::Within { target: 1.0, tol: 0.1 },
                );
            }
            findings.push(format!(
                "{label} {}: 8-12 Hz RMS {} um {} ({} of the floor)",
                AXES[d],
                fmt(um(m)),
                fmt_ci(&ci.map(um)),
                fmt(ratio)
            ));
        }
    }
    for fb in cx.fmu.map(|f| f.drift.e2e.as_slice()).unwrap_or_default() {
        for d in 0..3 {
            let ms: Vec<f64> = fb.band_ms_m2.iter().map(|b| b[d]).collect();
            let (m, ci) = mean_interval(&ms, 0.95);
            let um = |x: f64| sqrt_floor0(x) * 1e6;
            cx.b.fig(
                &format!("res.e2e_db.fmu.{}.band_rms_{}", fb.fmi, AXES[d]),
                id,
                &format!(
                    "tip noise at rest, RMS in 8-12 Hz, {}, TremorImu {} FMU, default parameters (drift-bounded)",
                    AXES[d], fb.fmi
                ),
                Method::Fmu,
                um(m),
                "um",
                Some(ci.map(um)),
                "fmu",
            );
            let ratio = um(m) / (floor[d] * 1e6);
            acc.fmu(
                format!(
                    "drift-bounded 8-12 Hz RMS over the floor through the {} FMU, {}",
                    fb.fmi, AXES[d]
                ),
                ratio,
                Bound::Within { target: 1.0, tol: 0.1 },
            );
            findings.push(format!(
                "TremorImu {} FMU ({} runs of {} samples, the native seeds) {}: 8-12 Hz RMS {} um {} ({} of the floor)",
                fb.fmi,
                fb.band_ms_m2.len(),
                fb.samples,
                AXES[d],
                fmt(um(m)),
                fmt_ci(&ci.map(um)),
                fmt(ratio)
            ));
        }
    }
    cx.b.check(
        "chk.e2e_db.floor_positive",
        id,
        "The in-band floor is finite and positive on every axis",
        floor.iter().all(|f| f.is_finite() && *f > 0.0),
        format!("{floor:?}"),
    );
    cx.variants.push((id.into(), "paper (open loop)".into(), acc_paper));
    cx.verdict(id, acc, findings);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The yaw explanation of R-TREMOR-DB in the full configuration (30 s; the test
    /// configuration's 15 s is in the report snapshot): the {W} ratio predicted from the yaw
    /// error alone is within 3 % of the measured one on every {W} axis.
    #[test]
    fn yaw_error_predicts_the_world_frame_ratios_full_configuration() {
        let cfg = RunConfig::full();
        let reg = Register::load().unwrap();
        let progress = Progress { enabled: false };
        let mut cx = Ctx::new(&cfg, &reg, Err("not run in this test"), &progress);
        tremor_db(&mut cx);
        let fig = |id: &str| cx.b.figures.iter().find(|f| f.id == id).map(|f| f.value).expect(id);
        for a in AXES {
            let measured = fig(&format!("tremor_db.w.{a}.err_rms")) / fig(&format!("tremor_db.w.{a}.rest_rms"));
            let predicted = fig(&format!("tremor_db.w.{a}.ratio_predicted_by_yaw"));
            let removed = fig(&format!("tremor_db.w.{a}.ratio_yaw_removed"));
            println!(
                "{a}_W: measured {measured:.4}, predicted from the yaw error {predicted:.4}, rotation removed {removed:.4}"
            );
            assert!(
                (predicted / measured - 1.0).abs() < 0.03,
                "{a}_W: {predicted} vs {measured}"
            );
        }
        println!("yaw error RMS {:.2} deg", fig("tremor_db.yaw_error_rms"));
        for f in &cx.results["R-TREMOR-DB"].1 {
            println!("{f}");
        }
    }
}

#[cfg(test)]
mod soak_trend {
    use super::*;

    /// Diagnostic for R-SOAK (run with `-- --ignored --nocapture`): the 8-12 Hz RMS of the {B}
    /// tremor output in 120 s windows from 10 s to 610 s at rest, Z_B up, over 8 seeds: the mean
    /// over seeds of each window's RMS relative to the first window's.
    #[test]
    #[ignore]
    fn soak_window_rms_over_seeds() {
        let seeds = 8;
        let nw = (120.0 / T_S) as usize;
        let settle = (SETTLE_S / T_S) as usize;
        let windows = 5;
        let q = UnitQuaternion::identity();
        let rows: Vec<[[f64; 3]; 5]> = (0..seeds)
            .into_par_iter()
            .map(|s| {
                let cfg = known(&EstimatorConfig::drift_bounded_default(), &BodyState::at_rest(q));
                let f = specific_forces(&cfg.geometry, &BodyState::at_rest(q));
                let mut est = AllAccelerometerEstimator::new(cfg).expect("valid");
                let mut sensors =
                    AccelerometerArray::new(AccelParams::adxl202e_paper(), T_S, SEED_DRIFT + 100 + s).expect("valid");
                let mut cur: [Vec<f64>; 3] = Default::default();
                let mut out = [[0.0; 3]; 5];
                let mut w = 0;
                for k in 0..settle + windows * nw {
                    let e = est.step(&sensors.sample(&f));
                    if k >= settle {
                        for d in 0..3 {
                            cur[d].push(e.tremor_tip_displacement_b_m[d]);
                        }
                        if cur[0].len() == nw {
                            for d in 0..3 {
                                out[w][d] = band_rms(&cur[d], 4096);
                                cur[d].clear();
                            }
                            w += 1;
                        }
                    }
                }
                out
            })
            .collect();
        for w in 0..windows {
            let rel: Vec<String> = (0..3)
                .map(|d| {
                    let r: Vec<f64> = rows.iter().map(|x| x[w][d] / x[0][d]).collect();
                    let m = crate::stats::mean(r.iter().copied());
                    let sd = (r.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (r.len() - 1) as f64).sqrt();
                    format!("{} {m:.4} +- {:.4}", AXES[d], sd / (r.len() as f64).sqrt())
                })
                .collect();
            println!("window {w}: {}", rel.join(", "));
        }
    }
}
