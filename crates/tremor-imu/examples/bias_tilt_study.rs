//! Tilt at rest of a design with a datasheet preset unit, natively: R-DRIFT-REST-REC's metric
//! (angle between the estimated and the true vertical, max after 10 s and RMS) with the
//! stationary detector's flag over time, the departure of the fused specific-force magnitude
//! from G0 the detector sees, the learnt biases, and the two shares of the tilt the readings
//! predict: the common mode across gravity (unobservable at rest, `atan(|f_h| / f_z)` of the
//! noise-free fused readings of eq. 14) and the differential bias (`b_alpha = P_D^-1` of the
//! noise-free pair differences of eq. 2, which the loop holds with the standing tilt
//! `b_alpha / Ki` when it is not learnt, module `tremor_imu::drift`).
//!
//! Cases: the checked-in recommended design (`verification/recommended_design.json`) and the
//! one before it (axial baseline 80 mm, tip 110 mm), each with the part's unit as delivered
//! (`Part::datasheet_params`) and calibrated at turn-on (constant reading errors off) with a
//! warm-up of `dT` K, bias learning on and off. At rest, Z_B up, noise seed 1, as
//! `crates/tremor-imu-fmu/python/preset_tilt_study.py` runs the TremorImu FMU.
//!
//! `cargo run --release -p tremor-imu --example bias_tilt_study -- [seconds] [unit] [dT_K]`
//! (defaults 120, 1, 5).

use nalgebra::{UnitQuaternion, Vector3};
use tremor_imu::G0;
use tremor_imu::analysis::known_state;
use tremor_imu::design::{DesignPoint, DesignSpec};
use tremor_imu::drift::{DriftCorrection, rate_random_walk_intensity};
use tremor_imu::estimator::bias::BiasLearning;
use tremor_imu::estimator::{AllAccelerometerEstimator, differential_accelerations};
use tremor_imu::kinematics::{BodyState, specific_forces};
use tremor_imu::sensor::{AccelParams, AccelerometerArray};

const SETTLE_S: f64 = 10.0;
const SEED: u64 = 1;

fn designs() -> Vec<(&'static str, DesignPoint)> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../verification/recommended_design.json"
    );
    let spec: DesignSpec =
        serde_json::from_str(&std::fs::read_to_string(path).expect("the checked-in design")).expect("a design spec");
    let mut previous = spec.clone();
    previous.id = "d80-l110 (previous)".into();
    previous.positions_m[2][2] = 0.08;
    previous.tip_m[2] = 0.11;
    vec![
        ("recommended", spec.point().expect("a valid design")),
        ("previous d80-l110", previous.point().expect("a valid design")),
    ]
}

/// Noise-free readings of `p` at rest, Z_B up: the common-mode tilt (deg) and the standing
/// tilt of the unlearnt differential bias (deg), with `b_alpha` (rad/s^2).
fn predicted(d: &DesignPoint, p: &AccelParams) -> (f64, f64, Vector3<f64>, f64) {
    let cfg = d.estimator_config();
    let st = BodyState::at_rest(UnitQuaternion::identity());
    let f = specific_forces(&d.geometry, &st);
    let mut arr = AccelerometerArray::new(p.without_noise(), cfg.sample_period_s, SEED).unwrap();
    let ideal = AccelerometerArray::new(AccelParams::ideal(), cfg.sample_period_s, SEED)
        .unwrap()
        .sample(&f);
    let r = arr.sample(&f);
    // Equal channel variances: the fused force of eq. (14) is the pair mean.
    let fused = Vector3::new(0.5 * (r[0] + r[4]), 0.5 * (r[2] + r[5]), 0.5 * (r[1] + r[3]));
    let common = fused.xy().norm().atan2(fused.z).to_degrees();
    let b_alpha = d.geometry.p_d_inv() * differential_accelerations(&(r - ideal));
    let c = cfg.drift.unwrap();
    let q = rate_random_walk_intensity(&d.geometry, &cfg.channel_noise_variance_mps2_sq, cfg.sample_period_s);
    let s = DriftCorrection::axis_scales(&q);
    let ki = |k: usize| c.gains(s[k]).1;
    let standing = (b_alpha.x / ki(0)).hypot(b_alpha.y / ki(1)).to_degrees();
    (common, standing, b_alpha, fused.norm() - G0)
}

struct Run {
    max_deg: f64,
    rms_deg: f64,
    first_rest_s: Option<f64>,
    /// Stationary fraction in 0-10, 10-30, 30-60, 60-end s.
    fractions: [f64; 4],
    b_alpha: Vector3<f64>,
    b_f: Vector3<f64>,
}

fn run(d: &DesignPoint, p: &AccelParams, learning: bool, seconds: f64) -> Run {
    let mut cfg = d.estimator_config();
    if !learning {
        cfg.drift.as_mut().unwrap().bias = BiasLearning::off();
    }
    let st = BodyState::at_rest(UnitQuaternion::identity());
    let cfg = known_state(&cfg, &st);
    let t = cfg.sample_period_s;
    let f = specific_forces(&d.geometry, &st);
    let mut arr = AccelerometerArray::new(*p, t, SEED).unwrap();
    let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
    let n = (seconds / t).round() as usize;
    let edges = [0.0, 10.0, 30.0, 60.0, seconds];
    let (mut counts, mut totals) = ([0.0f64; 4], [0.0f64; 4]);
    let (mut max, mut sq, mut m) = (0.0f64, 0.0, 0.0);
    let mut first = None;
    for k in 0..n {
        let e = *est.step(&arr.sample(&f));
        let time = k as f64 * t;
        let rest = est.bias().unwrap().stationary == 1.0;
        if rest && first.is_none() {
            first = Some(time);
        }
        let w = (0..4).find(|&w| time < edges[w + 1]).unwrap_or(3);
        totals[w] += 1.0;
        counts[w] += f64::from(u8::from(rest));
        if time >= SETTLE_S {
            let a = e
                .attitude_wb
                .inverse_transform_vector(&Vector3::z())
                .angle(&Vector3::z())
                .to_degrees();
            max = max.max(a);
            sq += a * a;
            m += 1.0;
        }
    }
    let b = est.bias().unwrap();
    Run {
        max_deg: max,
        rms_deg: (sq / m).sqrt(),
        first_rest_s: first,
        fractions: std::array::from_fn(|w| counts[w] / totals[w].max(1.0)),
        b_alpha: b.angular_acceleration_bias_b_radps2,
        b_f: b.specific_force_bias_b_mps2,
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let seconds: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(120.0);
    let unit: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    let warm_k: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(5.0);
    println!("{seconds:.0} s at rest, Z_B up, noise seed {SEED}, unit {unit}; tilt max / RMS after {SETTLE_S:.0} s");
    for (name, d) in designs() {
        let delivered = d.part.datasheet_params(unit);
        let mut calibrated = delivered;
        calibrated.effects.constant_bias = false;
        calibrated.effects.scale_factor = false;
        calibrated.effects.misalignment = false;
        calibrated.effects.cross_axis = false;
        calibrated.temperature_offset_k = warm_k;
        let label = format!("calibrated, {warm_k} K");
        for (sensor, p) in [("as delivered", delivered), (label.as_str(), calibrated)] {
            let (common, standing, b_alpha, dmag) = predicted(&d, &p);
            println!(
                "{name}, {sensor}: |f| - G0 = {dmag:+.3} m/s^2; common mode {common:.3} deg; b_alpha = [{:.3}, {:.3}, {:.3}] rad/s^2, standing tilt unlearnt {standing:.3} deg",
                b_alpha.x, b_alpha.y, b_alpha.z
            );
            for learning in [true, false] {
                let r = run(&d, &p, learning, seconds);
                println!(
                    "  learning {:3}: tilt {:.3} / {:.3} deg; first rest {}; stationary 0-10/10-30/30-60/60- s: {:.2} {:.2} {:.2} {:.2}; learnt b_alpha [{:.3}, {:.3}, {:.3}] rad/s^2, b_f [{:.3}, {:.3}, {:.3}] m/s^2",
                    if learning { "on" } else { "off" },
                    r.max_deg,
                    r.rms_deg,
                    r.first_rest_s.map_or("never".into(), |t| format!("{t:.2} s")),
                    r.fractions[0],
                    r.fractions[1],
                    r.fractions[2],
                    r.fractions[3],
                    r.b_alpha.x,
                    r.b_alpha.y,
                    r.b_alpha.z,
                    r.b_f.x,
                    r.b_f.y,
                    r.b_f.z
                );
            }
        }
    }
}
