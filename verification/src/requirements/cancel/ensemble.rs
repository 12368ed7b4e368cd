//! R-CANCEL on the stochastic tremor ensemble: the product canceller of
//! [`crate::requirements::cancel::chain`] on every member of
//! `TremorEnsemble::standard` (seeds x Q {3, 5, 10} x f0 {7, 9, 11} Hz) per sensor preset,
//! its attenuation over the second half of each run beside the causal bound of the same run
//! ([`crate::requirements::cancel::bound`]: the FIR from the estimator's output to the true tip
//! tremor in {B} [`BOUND_AHEAD`] samples ahead, fitted in the scoring band on the first half,
//! scored on the second). Members
//! run in parallel; each result depends on its member and sensor only, not on the thread count.

use crate::evidence::verdict::{Acceptance, Bound};
use crate::evidence::{Method, fmt};
use crate::fmu::results::FmuEnsembleMember;
use crate::numerics::stats::{Interval, mean_interval};
use crate::requirements::Ctx;
use crate::requirements::cancel::bound;
pub use crate::requirements::cancel::bound::BOUND_TAPS;
use crate::requirements::cancel::chain::{self as cancel, ChainConfig, ChainOutput, Input, Motion, Sensor};
use crate::requirements::cancel::native::ID;
use rayon::prelude::*;
use tremor_imu::estimator::EstimatorConfig;
use tremor_imu::kinematics::{EnsembleMember, NarrowbandComponent, StochasticTremorConfig, Trajectory, TremorEnsemble};

/// X_W RMS of the members' tremor, m (0.7x on Y_W, 0.2x on Z_W).
pub const RMS_X_M: f64 = 12e-6;
/// The bound predicts the tremor this many samples after the input (the canceller's horizon
/// `round((T + lead) / T)` for the manipulator's 2.23 ms).
pub const BOUND_AHEAD: usize = 3;
/// The families: (Q, centre frequency in Hz).
pub const FAMILIES: [(f64, f64); 9] = [
    (3.0, 7.0),
    (3.0, 9.0),
    (3.0, 11.0),
    (5.0, 7.0),
    (5.0, 9.0),
    (5.0, 11.0),
    (10.0, 7.0),
    (10.0, 9.0),
    (10.0, 11.0),
];

/// The ensemble of `seeds` seeds: one narrowband component on the paper's voluntary motion.
pub fn ensemble(seeds: u64) -> TremorEnsemble {
    let tip = EstimatorConfig::paper_default().geometry.tip();
    let mut base = StochasticTremorConfig::physiological(tip.z, 0);
    base.components = vec![
        NarrowbandComponent::new(9.0, 5.0)
            .with_translation(0, RMS_X_M)
            .with_translation(1, 0.7 * RMS_X_M)
            .with_translation(2, 0.2 * RMS_X_M),
    ];
    TremorEnsemble::standard(base, seeds)
}

/// One run of the product canceller and the bound on it.
#[derive(Clone, Copy, Debug)]
pub struct Scored {
    /// Attenuation of the tip's 6-16 Hz motion over the second half, dB.
    pub attenuation_db: f64,
    /// The causal bound of the run, dB.
    pub bound_db: f64,
    /// The mean supervisor gain over the second half.
    pub mean_gain: f64,
}

/// Score a chain run on the native schedule: the canceller's attenuation and the causal bound
/// [`BOUND_AHEAD`] samples ahead, over the second half.
pub fn score(o: &ChainOutput) -> Scored {
    score_ahead(o, BOUND_AHEAD)
}

/// The bound's horizon on a chain's schedule: [`BOUND_AHEAD`] plus the samples of delay the
/// schedule adds before the estimator, which its canceller's lead makes up for
/// ([`ChainConfig::fmu`]), so that it is the canceller's own horizon `round((T + lead) / T)`.
pub fn bound_ahead(cfg: &ChainConfig) -> usize {
    BOUND_AHEAD + cfg.delay
}

/// [`score`] with the bound `ahead` samples ahead of the estimator's input.
pub fn score_ahead(o: &ChainOutput, ahead: usize) -> Scored {
    let n = o.tremor_w.len();
    let from = n / 2;
    let attenuation_db = cancel::attenuation_db(
        cancel::band_rms3(&o.tremor_w, from),
        cancel::band_rms3(&o.residual_w(), from),
    );
    let bound_db = bound::bound_db(o, ahead);
    let mean_gain = o.gain[from..].iter().map(|g| g.mean()).sum::<f64>() / (n - from) as f64;
    Scored {
        attenuation_db,
        bound_db,
        mean_gain,
    }
}

/// One member's result.
#[derive(Clone, Copy, Debug)]
pub struct MemberResult {
    pub sensor: Sensor,
    pub seed: u64,
    pub q: f64,
    pub centre_frequency_hz: f64,
    pub scored: Scored,
}

impl MemberResult {
    pub fn new(sensor: Sensor, m: &EnsembleMember, scored: Scored) -> Self {
        MemberResult {
            sensor,
            seed: m.seed,
            q: m.q,
            centre_frequency_hz: m.centre_frequency_hz,
            scored,
        }
    }

    /// "Q 5, 9 Hz".
    pub fn family(&self) -> String {
        format!("Q {}, {} Hz", self.q, self.centre_frequency_hz)
    }

    /// The member in a figure id ([`member_key`]).
    pub fn key(&self) -> String {
        member_key(self.seed, self.q, self.centre_frequency_hz)
    }
}

/// A member in a figure or check id: `q5_f9_seed1`.
pub fn member_key(seed: u64, q: f64, centre_frequency_hz: f64) -> String {
    format!("q{q}_f{centre_frequency_hz}_seed{seed}")
}

/// Member `i` of `ens` through the chain `base` (its sensor, schedule and duration), sensor
/// noise seed the chain's plus the member's index.
pub fn member_run(ens: &TremorEnsemble, i: usize, base: &ChainConfig) -> (EnsembleMember, ChainConfig, ChainOutput) {
    let tip = EstimatorConfig::paper_default().geometry.tip();
    let m = ens.member(i).expect("member");
    let tr = m.tremor().expect("valid ensemble member");
    let motion = |t: f64| (tr.state(t), tr.tip_tremor_w_m(&tip, t));
    let cfg = ChainConfig {
        seed: cancel::SEED_CANCEL + i as u64,
        ..*base
    };
    let o = cancel::run(&cfg, &motion as Motion);
    (m, cfg, o)
}

/// Run every member of [`ensemble`]`(seeds)` for every preset, `duration_s` each.
pub fn run(seeds: u64, duration_s: f64) -> Vec<MemberResult> {
    let ens = ensemble(seeds);
    let jobs: Vec<(Sensor, usize)> = Sensor::ALL
        .iter()
        .flat_map(|&s| (0..ens.len()).map(move |i| (s, i)))
        .collect();
    jobs.par_iter()
        .map(|&(sensor, i)| {
            let base = ChainConfig {
                duration_s,
                ..ChainConfig::native(sensor, Input::Estimator)
            };
            let (m, _, o) = member_run(&ens, i, &base);
            MemberResult::new(sensor, &m, score(&o))
        })
        .collect()
}

/// The members run through the FMUs, per sensor: the first seed of each family of
/// `families` (indices into [`FAMILIES`]), as indices into [`ensemble`]`(seeds)`.
pub fn fmu_members(seeds: u64, families: &[usize]) -> Vec<usize> {
    let ens = ensemble(seeds);
    families
        .iter()
        .filter_map(|&k| {
            let (q, f0) = FAMILIES.get(k).copied()?;
            ens.members()
                .find(|m| m.seed == ens.seeds[0] && m.q == q && m.centre_frequency_hz == f0)
                .map(|m| m.index)
        })
        .collect()
}

/// The family whose FMU member FMPy also runs, per sensor: the ensemble's base, Q 5, 9 Hz.
pub const FMPY_FAMILY: (f64, f64) = (5.0, 9.0);

/// Statistics of a set of members: mean and 95 % t interval of the attenuation, its worst
/// member, the mean bound and the shortfall (bound minus attenuation: mean and worst).
#[derive(Clone, Copy, Debug)]
pub struct Summary {
    pub members: usize,
    pub mean_db: f64,
    pub ci95_db: [f64; 2],
    pub worst_db: f64,
    pub bound_mean_db: f64,
    pub shortfall_mean_db: f64,
    pub shortfall_worst_db: f64,
    pub mean_gain: f64,
}

pub fn summary<'a>(rows: impl IntoIterator<Item = &'a MemberResult>) -> Summary {
    let rows: Vec<&MemberResult> = rows.into_iter().collect();
    let a: Vec<f64> = rows.iter().map(|r| r.scored.attenuation_db).collect();
    let b: Vec<f64> = rows.iter().map(|r| r.scored.bound_db).collect();
    let short: Vec<f64> = rows
        .iter()
        .map(|r| r.scored.bound_db - r.scored.attenuation_db)
        .collect();
    let n = rows.len().max(1) as f64;
    let (mean_db, ci) = mean_interval(&a, 0.95);
    Summary {
        members: rows.len(),
        mean_db,
        ci95_db: [ci.lo, ci.hi],
        worst_db: a.iter().copied().fold(f64::INFINITY, f64::min),
        bound_mean_db: b.iter().sum::<f64>() / n,
        shortfall_mean_db: short.iter().sum::<f64>() / n,
        shortfall_worst_db: short.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        mean_gain: rows.iter().map(|r| r.scored.mean_gain).sum::<f64>() / n,
    }
}

/// The ensemble's figures and acceptance criteria (the targets of R-CANCEL's register entry):
/// per preset and per family the mean with its 95 % interval, the worst member, the bound and
/// the shortfall.
pub(crate) fn evaluate(cx: &mut Ctx, acc: &mut Acceptance, findings: &mut Vec<String>) {
    let (seeds, duration) = (cx.cfg.cancel_ensemble_seeds, cx.cfg.cancel_ensemble_duration_s);
    let text = cx.reg.configuration(
        "cancel.ensemble",
        &[
            ("seeds", seeds.to_string()),
            ("duration_s", duration.to_string()),
            ("rms_um", fmt(RMS_X_M * 1e6)),
            ("taps", BOUND_TAPS.to_string()),
            ("ahead", BOUND_AHEAD.to_string()),
            ("fmu_families", fmu_families_text(&cx.cfg.cancel_ensemble_fmu_families)),
        ],
    );
    cx.b.config("cancel.ensemble", &text);
    let rows = run(seeds, duration);
    through_fmus(cx, acc, findings, &rows);
    for sensor in Sensor::ALL {
        let key = sensor.key();
        let label = sensor.label();
        let all = summary(rows.iter().filter(|r| r.sensor == sensor));
        figures(
            cx,
            &format!("cancel.ensemble.{key}"),
            &format!("{label}, whole ensemble"),
            &all,
        );
        if sensor == Sensor::Adxl355 {
            acc.native(
                format!("{label}: ensemble mean attenuation, dB"),
                all.mean_db,
                Bound::Above(9.0),
            );
        }
        let mut worst_family = (f64::INFINITY, String::new());
        for (q, f0) in FAMILIES {
            let s = summary(
                rows.iter()
                    .filter(|r| r.sensor == sensor && r.q == q && r.centre_frequency_hz == f0),
            );
            let fam = format!("Q {q}, {f0} Hz");
            figures(
                cx,
                &format!("cancel.ensemble.{key}.q{q}_f{f0}"),
                &format!("{label}, {fam}"),
                &s,
            );
            acc.native(
                format!("{label}, {fam}: shortfall from the bound (mean), dB"),
                s.shortfall_mean_db,
                Bound::Below(2.0),
            );
            acc.native(
                format!("{label}, {fam}: worst member, dB"),
                s.worst_db,
                Bound::Above(0.0),
            );
            if sensor == Sensor::Paper {
                acc.native(
                    format!("{label}, {fam}: mean attenuation, dB"),
                    s.mean_db,
                    Bound::Above(2.0),
                );
            }
            if s.mean_db < worst_family.0 {
                worst_family = (s.mean_db, fam);
            }
        }
        let worst = rows
            .iter()
            .filter(|r| r.sensor == sensor)
            .min_by(|a, b| a.scored.attenuation_db.total_cmp(&b.scored.attenuation_db));
        if let Some(w) = worst {
            findings.push(format!(
                "ensemble, {label} ({} members): {} dB mean ({} to {}), bound {} dB, shortfall {} dB mean and {} dB worst; \
                 lowest family {} at {} dB; worst member seed {}, Q {}, {} Hz: {} dB against its bound {} dB, mean \
                 supervisor gain {}",
                all.members,
                fmt(all.mean_db),
                fmt(all.ci95_db[0]),
                fmt(all.ci95_db[1]),
                fmt(all.bound_mean_db),
                fmt(all.shortfall_mean_db),
                fmt(all.shortfall_worst_db),
                worst_family.1,
                fmt(worst_family.0),
                w.seed,
                w.q,
                w.centre_frequency_hz,
                fmt(w.scored.attenuation_db),
                fmt(w.scored.bound_db),
                fmt(w.scored.mean_gain)
            ));
        }
    }
}

/// The families of `families` (indices into [`FAMILIES`]): "Q 5, 9 Hz; ...".
fn fmu_families_text(families: &[usize]) -> String {
    let v: Vec<String> = families
        .iter()
        .filter_map(|&k| FAMILIES.get(k))
        .map(|(q, f0)| format!("Q {q}, {f0} Hz"))
        .collect();
    v.join("; ")
}

/// The ensemble through the FMUs ([`crate::requirements::cancel::fmu`]): per member and FMI
/// version the attenuation and the bound of the FMU run with their criteria (never below 0 dB,
/// within 2 dB of the bound), the mean of the FMU members, and the native runs of the same
/// members beside it (`rows`).
fn through_fmus(cx: &mut Ctx, acc: &mut Acceptance, findings: &mut Vec<String>, rows: &[MemberResult]) {
    let ens = ensemble(cx.cfg.cancel_ensemble_seeds);
    let keys: Vec<String> = fmu_members(cx.cfg.cancel_ensemble_seeds, &cx.cfg.cancel_ensemble_fmu_families)
        .into_iter()
        .filter_map(|i| ens.member(i))
        .map(|m| member_key(m.seed, m.q, m.centre_frequency_hz))
        .collect();
    let fmu: &[FmuEnsembleMember] = cx.fmu.map_or(&[], |f| &f.cancel_ensemble);
    for sensor in Sensor::ALL {
        let (key, label) = (sensor.key(), sensor.label());
        let native = summary(rows.iter().filter(|r| r.sensor == sensor && keys.contains(&r.key())));
        figures(
            cx,
            &format!("cancel.ensemble.{key}.fmu_members"),
            &format!("{label}, the members run through the FMUs, natively"),
            &native,
        );
        let mut text = format!(
            "ensemble through the FMUs, {label}: natively the same {} members {} dB mean{}, bound {} dB",
            native.members,
            fmt(native.mean_db),
            interval_text(&native),
            fmt(native.bound_mean_db)
        );
        let mut fmis: Vec<&str> = fmu.iter().map(|m| m.fmi.as_str()).collect();
        fmis.sort_unstable();
        fmis.dedup();
        for fmi in fmis {
            let members: Vec<(MemberResult, bool)> = fmu
                .iter()
                .filter(|m| m.fmi == fmi && m.sensor == key)
                .filter_map(|m| {
                    let sc = Scored {
                        attenuation_db: m.attenuation_db,
                        bound_db: m.bound_db,
                        mean_gain: m.mean_gain,
                    };
                    Some((MemberResult::new(sensor, &ens.member(m.member)?, sc), m.fmpy))
                })
                .collect();
            for (m, fmpy) in &members {
                let id = format!("cancel.ensemble.fmu.{fmi}.{key}.{}", m.key());
                let what = format!(
                    "stochastic ensemble member seed {}, {}, {label}, through the {fmi} TremorImuEstimator and Manipulator FMUs{}",
                    m.seed,
                    m.family(),
                    if *fmpy { " (FMPy too)" } else { "" }
                );
                for (k, q, v) in [
                    (
                        "attenuation",
                        "attenuation of the tip's 6-16 Hz motion",
                        m.scored.attenuation_db,
                    ),
                    ("bound", "causal bound of the FMU run", m.scored.bound_db),
                ] {
                    cx.b.fig(
                        &format!("{id}.{k}"),
                        ID,
                        &format!("{what}: {q}"),
                        Method::Fmu,
                        v,
                        "dB",
                        None,
                        "fmu",
                    );
                }
                acc.fmu(
                    format!("{what}: attenuation, dB"),
                    m.scored.attenuation_db,
                    Bound::Above(0.0),
                );
                acc.fmu(
                    format!("{what}: shortfall from the bound of the same run, dB"),
                    m.scored.bound_db - m.scored.attenuation_db,
                    Bound::Below(2.0),
                );
            }
            let s = summary(members.iter().map(|m| &m.0));
            summary_figures(
                cx,
                &format!("cancel.ensemble.fmu.{fmi}.{key}"),
                &format!("{label}, the members run through the {fmi} TremorImuEstimator and Manipulator FMUs"),
                &s,
                Method::Fmu,
                "fmu",
            );
            text.push_str(&format!(
                "; through the {fmi} FMUs {} dB mean{}, bound {} dB, shortfall {} dB mean and {} dB worst",
                fmt(s.mean_db),
                interval_text(&s),
                fmt(s.bound_mean_db),
                fmt(s.shortfall_mean_db),
                fmt(s.shortfall_worst_db)
            ));
        }
        findings.push(text);
    }
}

/// " (lo to hi)", the 95 % interval of a summary; empty for a single member.
fn interval_text(s: &Summary) -> String {
    if s.ci95_db.iter().all(|x| x.is_finite()) {
        format!(" ({} to {})", fmt(s.ci95_db[0]), fmt(s.ci95_db[1]))
    } else {
        String::new()
    }
}

/// The figures of one summary of native runs under `id`.
fn figures(cx: &mut Ctx, id: &str, what: &str, s: &Summary) {
    summary_figures(cx, id, what, s, Method::MonteCarlo, "cancel.ensemble");
}

/// The figures of one summary under `id`, by `method`, in the run configuration `config`.
fn summary_figures(cx: &mut Ctx, id: &str, what: &str, s: &Summary, method: Method, config: &str) {
    // One member (the test configuration's families) has no interval.
    let ci = s
        .ci95_db
        .iter()
        .all(|x| x.is_finite())
        .then(|| Interval::new(s.ci95_db[0], s.ci95_db[1]));
    let rows: [(&str, String, f64, Option<Interval>); 4] = [
        (
            "mean",
            format!(
                "stochastic ensemble ({} members), {what}: mean attenuation of the tip's 6-16 Hz motion by the product canceller",
                s.members
            ),
            s.mean_db,
            ci,
        ),
        (
            "worst",
            format!("stochastic ensemble, {what}: attenuation of the worst member"),
            s.worst_db,
            None,
        ),
        (
            "bound",
            format!("stochastic ensemble, {what}: causal bound (mean over the members)"),
            s.bound_mean_db,
            None,
        ),
        (
            "shortfall",
            format!("stochastic ensemble, {what}: shortfall of the canceller from the causal bound (mean)"),
            s.shortfall_mean_db,
            None,
        ),
    ];
    for (k, q, v, c) in rows {
        cx.b.fig(&format!("{id}.{k}"), ID, &q, method, v, "dB", c, config);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bound's horizon is the Wiener predictor's `round((T + lead) / T)` (`tremor::wiener`)
    /// on the native schedule and on the FMU's, whose lead is one sample longer.
    #[test]
    fn bound_horizon_is_the_canceller_horizon() {
        let t = crate::run::scenario::T_S;
        for c in [
            ChainConfig::native(Sensor::Paper, Input::Estimator),
            ChainConfig::fmu(Sensor::Paper),
        ] {
            assert_eq!(bound_ahead(&c), ((t + c.lead_s) / t).round() as usize, "{c:?}");
        }
    }

    /// The FMU members: the first seed of each family asked for, in that order.
    #[test]
    fn fmu_members_are_the_first_seed_of_each_family() {
        let ens = ensemble(3);
        let got: Vec<_> = fmu_members(3, &[4, 0, 8])
            .into_iter()
            .map(|i| ens.member(i).unwrap())
            .map(|m| (m.seed, m.q, m.centre_frequency_hz))
            .collect();
        assert_eq!(got, [(1, 5.0, 9.0), (1, 3.0, 7.0), (1, 10.0, 11.0)]);
    }

    /// The ensemble's summaries, printed, with the time it took (`ENSEMBLE_SEEDS`, default
    /// 32: the full configuration): `cargo test --release -p verification --lib
    /// cancel::ensemble::tests::print -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn print() {
        let seeds = std::env::var("ENSEMBLE_SEEDS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(32);
        let t0 = std::time::Instant::now();
        let rows = run(seeds, 30.0);
        eprintln!("{} runs in {:.1} s", rows.len(), t0.elapsed().as_secs_f64());
        for sensor in Sensor::ALL {
            let p = |what: &str, s: &Summary| {
                eprintln!(
                    "{:18} {what:16}: {:6.2} dB [{:6.2}, {:6.2}], worst {:6.2}, bound {:6.2}, shortfall {:5.2} (worst {:5.2}), gain {:.2}",
                    sensor.label(),
                    s.mean_db,
                    s.ci95_db[0],
                    s.ci95_db[1],
                    s.worst_db,
                    s.bound_mean_db,
                    s.shortfall_mean_db,
                    s.shortfall_worst_db,
                    s.mean_gain
                )
            };
            p("all", &summary(rows.iter().filter(|r| r.sensor == sensor)));
            for (q, f0) in FAMILIES {
                let s = summary(
                    rows.iter()
                        .filter(|r| r.sensor == sensor && r.q == q && r.centre_frequency_hz == f0),
                );
                p(&format!("Q {q} f0 {f0}"), &s);
            }
        }
    }
}
