use super::*;
use crate::Channel;
use crate::estimator::test_support::{drift_bounded_on, spin};
use crate::estimator::{AllAccelerometerEstimator, differential_accelerations};
use crate::geometry::AXIS_PAIRS;
use crate::kinematics::ideal_readings;
use crate::kinematics::{BodyState, specific_forces};
use crate::sensor::{AccelParams, AccelerometerArray};
use nalgebra::UnitQuaternion;

/// Per-channel biases of about 10 mg, fixed.
const BIAS_MPS2: [f64; 6] = [0.081, -0.052, 0.097, 0.033, -0.091, 0.064];

/// Ideal readings at rest in a tilted orientation plus [`BIAS_MPS2`], 40 s: rest is declared
/// after the hold, the angular-acceleration bias learnt is `P_D^-1` of the differential
/// biases, the specific-force bias learnt is the common-mode bias's component along gravity,
/// the body rate goes to zero and the tilt error to the perpendicular component over G0 (the
/// unobservable part).
#[test]
fn learns_the_observable_biases_at_rest() {
    let q = UnitQuaternion::from_euler_angles(0.3, -0.4, 1.0);
    let st = BodyState::at_rest(q);
    let cfg = drift_bounded_on(&st);
    let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
    let r = ideal_readings(&cfg.geometry, &st) + nalgebra::SVector::<f64, 6>::from(BIAS_MPS2);
    let mut declared = None;
    for k in 0..40_000 {
        est.step(&r);
        if declared.is_none() && est.bias().unwrap().stationary == 1.0 {
            declared = Some(k);
        }
    }
    let t_rest = declared.expect("rest declared") as f64 * 1e-3;
    assert!((1.5..1.6).contains(&t_rest), "{t_rest} s");
    let b = est.bias().unwrap();
    let b_alpha = cfg.geometry.p_d_inv() * differential_accelerations(&nalgebra::SVector::from(BIAS_MPS2));
    let err = (b.angular_acceleration_bias_b_radps2 - b_alpha).norm();
    assert!(
        err < 1e-3 * b_alpha.norm(),
        "{} vs {b_alpha}",
        b.angular_acceleration_bias_b_radps2
    );
    // Common-mode bias of eq. (14) with the equal weights of eq. (17).
    let b_f = Vector3::from_fn(|d, _| {
        let (i, j) = AXIS_PAIRS[d];
        let ch = |s| BIAS_MPS2[Channel::of(s, d).unwrap().index()];
        0.5 * (ch(i) + ch(j))
    });
    // The learning's fixed point: `|f - b| = G0` with `b` along the measured `f` (to first
    // order the component of `b_f` along gravity, which it is within |b_f,h|^2 / 2 G0).
    let up = q.inverse_transform_vector(&Vector3::z());
    let along = up * b_f.dot(&up);
    let f = up * crate::G0 + b_f;
    let want = f * ((f.norm() - crate::G0) / f.norm());
    let learnt = b.specific_force_bias_b_mps2;
    assert!((learnt - want).norm() < 1e-6, "{learnt} vs {want}");
    assert!(
        (learnt - along).norm() < b_f.norm_squared() / crate::G0,
        "{learnt} vs {along}"
    );
    let e = est.estimate();
    assert!(
        e.angular_velocity_b_radps.norm() < 1e-4,
        "{}",
        e.angular_velocity_b_radps
    );
    let tilt = e.attitude_wb.inverse_transform_vector(&Vector3::z()).angle(&up);
    let horizontal = (b_f - along).norm() / crate::G0;
    assert!(
        (tilt - horizontal).abs() < 0.02 * horizontal,
        "{tilt} vs {horizontal} rad"
    );
}

/// In motion nothing is learnt: a 0.3 rad/s spin about a horizontal body axis (gravity turns
/// in {B}) is never rest, the biases stay zero; switched off, the detector still runs and
/// nothing is learnt at rest either.
#[test]
fn motion_is_not_rest_and_off_learns_nothing() {
    let q0 = UnitQuaternion::identity();
    let w = Vector3::new(0.3, 0.0, 0.0);
    let cfg = drift_bounded_on(&spin(q0, w, 0.0));
    let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
    for k in 0..10_000 {
        est.step(&ideal_readings(&cfg.geometry, &spin(q0, w, k as f64 * 1e-3)));
        assert_eq!(est.bias().unwrap().stationary, 0.0, "sample {k}");
    }
    assert_eq!(est.bias().unwrap().angular_acceleration_bias_b_radps2, Vector3::zeros());
    let mut off = cfg;
    off.drift.as_mut().unwrap().bias = BiasLearning::off();
    let st = BodyState::at_rest(q0);
    let mut est = AllAccelerometerEstimator::new(off).unwrap();
    let r = ideal_readings(&off.geometry, &st) + nalgebra::SVector::<f64, 6>::from(BIAS_MPS2);
    for _ in 0..5_000 {
        est.step(&r);
    }
    let b = est.bias().unwrap();
    assert_eq!(b.stationary, 1.0);
    assert_eq!(b.angular_acceleration_bias_b_radps2, Vector3::zeros());
    assert_eq!(b.specific_force_bias_b_mps2, Vector3::zeros());
}

/// The turn-on calibration: with noise and a bias, the first 2 s are averaged whatever the
/// detector says; after them the angular-acceleration bias is within the running mean's
/// noise, `sigma_alpha sqrt(T / 2 s)` per axis (4 sigma).
#[test]
fn turn_on_calibration_is_the_running_mean() {
    let st = BodyState::at_rest(UnitQuaternion::identity());
    let mut cfg = drift_bounded_on(&st);
    let d = cfg.drift.as_mut().unwrap();
    d.bias.turn_on_s = 2.0;
    d.bias.hold_s = 3600.0;
    let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
    let mut p = AccelParams::adxl202e_paper();
    p.constant_bias_mps2 = BIAS_MPS2;
    let mut s = AccelerometerArray::new(p, 1e-3, 3).unwrap();
    let f = specific_forces(&cfg.geometry, &st);
    for k in 0..2_000 {
        est.step(&s.sample(&f));
        assert_eq!(est.bias().unwrap().stationary, 1.0, "{k}");
    }
    est.step(&s.sample(&f));
    assert_eq!(est.bias().unwrap().stationary, 0.0);
    let b_alpha = cfg.geometry.p_d_inv() * differential_accelerations(&nalgebra::SVector::from(BIAS_MPS2));
    let q = crate::drift::rate_random_walk_intensity(&cfg.geometry, &cfg.channel_noise_variance_mps2_sq, 1e-3);
    let b = est.bias().unwrap().angular_acceleration_bias_b_radps2;
    for k in 0..3 {
        // Per-sample alpha variance q / T; the mean over 2000 samples.
        let sigma = (q[k] / 1e-3 / 2000.0).sqrt();
        assert!(
            (b[k] - b_alpha[k]).abs() < 4.0 * sigma,
            "{k}: {} vs {} (sigma {sigma})",
            b[k],
            b_alpha[k]
        );
    }
}

/// A unit that reads gravity further from G0 than the detector's tolerance (as delivered: a
/// zero-g offset and a sensitivity error along gravity) is still at rest: the detector compares
/// `|f|` with its own gravity-magnitude reference. Ideal readings at rest, Z_B up, plus
/// [`BIAS_MPS2`] and 0.5 m/s^2 on both Z_B channels (`|f| - G0` = 0.49 m/s^2, beyond the 0.3
/// m/s^2 tolerance): rest is declared after the hold, the angular-acceleration bias is learnt,
/// the tilt is the direction of the fused common mode's gravity. A unit reading gravity beyond
/// [`GRAVITY_MAGNITUDE_BOUND_MPS2`] plus the tolerance is never at rest.
#[test]
fn a_magnitude_offset_beyond_the_tolerance_is_still_rest() {
    let st = BodyState::at_rest(UnitQuaternion::identity());
    let cfg = drift_bounded_on(&st);
    let run = |z_offset: f64| {
        let mut b = BIAS_MPS2;
        b[Channel::A1z.index()] += z_offset;
        b[Channel::A2z.index()] += z_offset;
        let r = ideal_readings(&cfg.geometry, &st) + nalgebra::SVector::<f64, 6>::from(b);
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        let mut declared = None;
        for k in 0..30_000 {
            est.step(&r);
            if declared.is_none() && est.bias().unwrap().stationary == 1.0 {
                declared = Some(k as f64 * 1e-3);
            }
        }
        (declared, est, b)
    };
    let (declared, est, b) = run(0.5);
    let t_rest = declared.expect("rest declared");
    assert!((1.5..1.6).contains(&t_rest), "{t_rest} s");
    let b_alpha = cfg.geometry.p_d_inv() * differential_accelerations(&nalgebra::SVector::from(b));
    let learnt = est.bias().unwrap().angular_acceleration_bias_b_radps2;
    assert!(
        (learnt - b_alpha).norm() < 1e-3 * b_alpha.norm(),
        "{learnt} vs {b_alpha}"
    );
    // The measured gravity's direction: atan(|b_h| / (G0 + b_z)) of the fused common mode.
    let fused = Vector3::new(
        0.5 * (b[0] + b[4]),
        0.5 * (b[2] + b[5]),
        crate::G0 + 0.5 * (b[1] + b[3]),
    );
    let horizontal = fused.xy().norm().atan2(fused.z);
    let tilt = est
        .estimate()
        .attitude_wb
        .inverse_transform_vector(&Vector3::z())
        .angle(&Vector3::z());
    assert!(
        (tilt - horizontal).abs() < 0.02 * horizontal,
        "{tilt} vs {horizontal} rad"
    );
    let (never, est, _) = run(GRAVITY_MAGNITUDE_BOUND_MPS2 + 0.5);
    assert_eq!(never, None);
    assert_eq!(est.bias().unwrap().angular_acceleration_bias_b_radps2, Vector3::zeros());
}
