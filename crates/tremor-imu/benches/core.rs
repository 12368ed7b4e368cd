//! Criterion benchmarks of the core library's per-sample costs (issue 5).
//!
//! Ids (`target/criterion/core/<id>`, summarised by `cargo xtask bench`):
//! - `estimator_6a_step`, `estimator_6a_compensated_step`: one sample of the 6A estimator
//!   (printed eqs. 3-4, centripetal-compensated) on readings of a moving state;
//! - `estimator_6a_x4_step`: four lanes of the 6A estimator (`AllAccelerometerEstimator<F64x4>`,
//!   `step_simd`, as the Monte Carlo runs it); `Elements(4)`, so the summary gives the time
//!   per lane-step;
//! - `estimator_3g3a_step`: the conventional 3G-3A estimator, for comparison;
//! - `sensor_paper_step`: the six accelerometer channels, paper preset (white noise only);
//! - `sensor_all_effects_step`: the six channels with every effect of the signal chain in
//!   force (datasheet preset plus a temperature offset, checked with `active_effects()`);
//! - `sensor_gyro_paper_step`: the gyro triad of the 3G-3A baseline;
//! - `sample_sensor_and_estimator_{paper,all_effects}`: one internal sample of the TremorImu
//!   model done natively: true specific forces, six channels, 6A estimator step.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra::{UnitQuaternion, Vector3};
use std::hint::black_box;
use std::time::Duration;
use tremor_imu::Geometry;
use tremor_imu::estimator::{AllAccelerometerEstimator, ConventionalConfig, ConventionalEstimator, EstimatorConfig, OmegaVariant};
use tremor_imu::kinematics::{BodyState, ideal_readings, specific_forces};
use tremor_imu::lanes::{F64x4, pack_readings};
use tremor_imu::sensor::{AccelParams, AccelerometerArray, Effects, GyroParams, GyroTriad};

fn moving_state() -> BodyState {
    let mut s = BodyState::at_rest(UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3));
    s.acceleration_w_mps2 = Vector3::new(0.1, -0.05, 0.02);
    s.angular_velocity_b_radps = Vector3::new(0.02, -0.01, 0.03);
    s.angular_acceleration_b_radps2 = Vector3::new(0.5, 0.2, -0.1);
    s
}

/// The datasheet preset with a temperature offset, so that every effect is in force.
fn all_effects() -> AccelParams {
    let mut p = AccelParams::adxl202e_datasheet();
    p.temperature_offset_k = 10.0;
    assert_eq!(p.active_effects(), Effects::all(), "not every effect is in force");
    p
}

fn estimators(c: &mut Criterion) {
    let mut g = c.benchmark_group("core");
    let geo = Geometry::paper_default();
    let r = ideal_readings(&geo, &moving_state());
    for (name, variant) in [
        ("estimator_6a_step", OmegaVariant::Paper),
        ("estimator_6a_compensated_step", OmegaVariant::CentripetalCompensated),
    ] {
        let mut cfg = EstimatorConfig::paper_default();
        cfg.omega_variant = variant;
        let mut est = AllAccelerometerEstimator::new(cfg).unwrap();
        g.bench_function(name, |b| b.iter(|| black_box(est.step(black_box(&r)).tip_displacement_w_m)));
    }
    let mut x4 = AllAccelerometerEstimator::<F64x4>::new_lanes(EstimatorConfig::paper_default()).unwrap();
    let r4 = pack_readings(&[r; 4]);
    g.throughput(Throughput::Elements(4));
    g.bench_function("estimator_6a_x4_step", |b| b.iter(|| black_box(x4.step_simd(black_box(&r4)).tip_displacement_w_m)));
    g.throughput(Throughput::Elements(1));
    let mut conv = ConventionalEstimator::new(ConventionalConfig::paper_default()).unwrap();
    let st = moving_state();
    let (w, f) = (st.angular_velocity_b_radps, st.specific_force_b(&Vector3::zeros()));
    g.bench_function("estimator_3g3a_step", |b| {
        b.iter(|| black_box(conv.step(black_box(&w), black_box(&f)).tip_displacement_w_m))
    });
    g.finish();
}

fn sensors(c: &mut Criterion) {
    let mut g = c.benchmark_group("core");
    let geo = Geometry::paper_default();
    let f = specific_forces(&geo, &moving_state());
    let mut paper = AccelerometerArray::new(AccelParams::adxl202e_paper(), 1e-3, 7).unwrap();
    g.bench_function("sensor_paper_step", |b| b.iter(|| paper.sample(black_box(&f))));
    let mut full = AccelerometerArray::new(all_effects(), 1e-3, 7).unwrap();
    g.bench_function("sensor_all_effects_step", |b| b.iter(|| full.sample(black_box(&f))));
    let mut gyro = GyroTriad::new(GyroParams::tokin_cg16d_paper(), 1e-3, 7).unwrap();
    let w = moving_state().angular_velocity_b_radps;
    g.bench_function("sensor_gyro_paper_step", |b| b.iter(|| gyro.sample(black_box(&w))));
    for (name, params) in [
        ("sample_sensor_and_estimator_paper", AccelParams::adxl202e_paper()),
        ("sample_sensor_and_estimator_all_effects", all_effects()),
    ] {
        let mut sensor = AccelerometerArray::new(params, 1e-3, 7).unwrap();
        let mut est = AllAccelerometerEstimator::new(EstimatorConfig::paper_default()).unwrap();
        let state = moving_state();
        g.bench_function(name, |b| {
            b.iter(|| {
                let f = specific_forces(&geo, black_box(&state));
                black_box(est.step(&sensor.sample(&f)).tip_displacement_w_m)
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    // Modest times: `cargo xtask bench` runs every group on a shared 2-core machine.
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = estimators, sensors
}
criterion_main!(benches);
