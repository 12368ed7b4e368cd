//! R-CANCEL-REPLAY: the product canceller on the replayed recording shipped with MotionSource
//! (`fmu/resources/recordings/`, `kinematics::Replay` with the FMU's default replay
//! parameters), per sensor preset, beside the causal bound of the same run
//! ([`crate::requirements::cancel::ensemble::score`]). A recording has no separate tremor: the
//! truth is the tip's displacement, millimetres of voluntary motion included. The bound's target
//! is that truth as it is, with no pre-filter of its own: the bound is fitted on the
//! zero-phase 6-16 Hz band of input and target ([`crate::requirements::cancel::bound`]), so the
//! least squares spend nothing on the voluntary motion, and its residual is scored in 6-16 Hz as
//! the attenuation is, on the same unfiltered truth.

use crate::evidence::verdict::{Acceptance, Bound};
use crate::evidence::{Method, fmt};
use crate::requirements::Ctx;
use crate::requirements::cancel::chain::{self as cancel, ChainConfig, ChainOutput, Input, Sensor};
use crate::requirements::cancel::{bound, ensemble};
use crate::run::scenario::T_S;
use nalgebra::Vector3;
use rayon::prelude::*;
use std::path::PathBuf;
use std::sync::OnceLock;
use tremor_imu::estimator::EstimatorConfig;
use tremor_imu::kinematics::{BodyState, Replay, ReplayConfig, Trajectory};

pub(crate) const ID: &str = "R-CANCEL-REPLAY";
/// The recording, relative to the repository.
pub const RECORDING: &str = "fmu/resources/recordings/synthetic_physiological_tremor.csv";
pub fn recording_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join(RECORDING)
}

fn replay() -> &'static Result<Replay, String> {
    static R: OnceLock<Result<Replay, String>> = OnceLock::new();
    R.get_or_init(|| {
        let config = ReplayConfig {
            sample_period_s: T_S,
            tip_b_m: EstimatorConfig::paper_default().geometry.tip(),
            ..ReplayConfig::default()
        };
        Replay::from_csv_path(&recording_path(), config).map_err(|e| e.to_string())
    })
}

/// The replayed motion and the tip's displacement from its start, {W}.
pub(crate) fn replay_motion(t: f64) -> (BodyState, Vector3<f64>) {
    let r = replay().as_ref().expect("the recording loads");
    let tip = EstimatorConfig::paper_default().geometry.tip();
    let s = r.state(t);
    let p = s.point_position_w(&tip) - r.state(0.0).point_position_w(&tip);
    (s, p)
}

/// Score a replay run as an ensemble member is scored.
pub fn score(o: &ChainOutput) -> ensemble::Scored {
    ensemble::score(o)
}

pub(crate) fn replay_requirement(cx: &mut Ctx) {
    let duration = cx.cfg.cancel_ensemble_duration_s;
    let text = cx.reg.configuration(
        "cancel.replay",
        &[("file", RECORDING.to_string()), ("duration_s", duration.to_string())],
    );
    cx.b.config("cancel.replay", &text);
    let mut acc = Acceptance::new();
    let mut findings = Vec::new();
    if let Err(e) = replay() {
        findings.push(format!("the recording did not load: {e}"));
        acc.native("recording loads", None, Bound::Above(0.0));
        cx.verdict(ID, acc, findings);
        return;
    }
    let rows: Vec<(Sensor, ensemble::Scored)> = Sensor::ALL
        .par_iter()
        .map(|&s| {
            let cfg = ChainConfig {
                duration_s: duration,
                ..ChainConfig::native(s, Input::Estimator)
            };
            (s, score(&cancel::run(&cfg, &replay_motion)))
        })
        .collect();
    for (sensor, sc) in rows {
        let (key, label) = (sensor.key(), sensor.label());
        for (k, what, v) in [
            (
                "attenuation",
                "attenuation of the tip's 6-16 Hz motion by the product canceller",
                sc.attenuation_db,
            ),
            ("bound", "causal bound", sc.bound_db),
            (
                "shortfall",
                "shortfall from the causal bound",
                sc.bound_db - sc.attenuation_db,
            ),
        ] {
            cx.b.fig(
                &format!("cancel_replay.{key}.{k}"),
                ID,
                &format!("replayed recording, {label}: {what}"),
                Method::Simulation,
                v,
                "dB",
                None,
                "cancel.replay",
            );
        }
        let short = sc.bound_db - sc.attenuation_db;
        acc.native(
            format!("{label}: shortfall from the bound, dB"),
            short,
            Bound::Below(2.0),
        );
        acc.native(
            format!("{label}: attenuation, dB"),
            sc.attenuation_db,
            Bound::Above(0.0),
        );
        match sensor {
            Sensor::Adxl355 => {
                acc.native(
                    format!("{label}: attenuation (target), dB"),
                    sc.attenuation_db,
                    Bound::Above(12.0),
                );
            }
            Sensor::Paper => {
                acc.native(
                    format!("{label}: attenuation (target), dB"),
                    sc.attenuation_db,
                    Bound::Above(2.0),
                );
            }
            Sensor::Ideal => {}
        }
        findings.push(format!(
            "replayed recording, {label}: {} dB against the bound {} dB (shortfall {} dB), mean supervisor gain {}",
            fmt(sc.attenuation_db),
            fmt(sc.bound_db),
            fmt(short),
            fmt(sc.mean_gain)
        ));
    }
    // Through the FMUs: scored as natively over the second half against the bound of the same
    // FMU run.
    if let Some(f) = cx.fmu {
        for (fig, run, att, bound) in bound::scored_runs(&f.figures, ID, "cancel_replay.fmu.") {
            if Sensor::position_in_id(&fig.id).is_none() {
                acc.fmu(format!("{}: sensor preset", fig.id), None, Bound::Above(0.0));
                continue;
            }
            acc.fmu(
                format!("{run}: attenuation over the second half, dB"),
                att,
                Bound::Above(0.0),
            );
            acc.fmu(
                format!("{run}: shortfall from the causal bound of the same run, dB"),
                bound - att,
                Bound::Below(2.0),
            );
        }
    }
    cx.verdict(ID, acc, findings);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The replay's figures per preset, printed (`REPLAY_SECONDS`, default 30).
    #[test]
    #[ignore]
    fn print() {
        let d = std::env::var("REPLAY_SECONDS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(30.0);
        for s in Sensor::ALL {
            let cfg = ChainConfig {
                duration_s: d,
                ..ChainConfig::native(s, Input::Estimator)
            };
            let sc = score(&cancel::run(&cfg, &replay_motion));
            eprintln!(
                "{}: {:.2} dB, bound {:.2} dB, gain {:.2}",
                s.label(),
                sc.attenuation_db,
                sc.bound_db,
                sc.mean_gain
            );
        }
    }
}
