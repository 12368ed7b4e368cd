//! Parameter sets shared by the FMU tests and the benchmark (`mod params;` with
//! `#[path = "common/params.rs"]`, or through `common`).

#![allow(dead_code)]

use tremor_imu::sensor::{AccelParams, Effects};

/// A parameter value set before initialisation.
#[derive(Clone, Copy, Debug)]
pub enum Param {
    Real(f64),
    Enum(i64),
}

/// The datasheet sensor preset with a 10 K temperature offset (every effect in force), as
/// TremorImu parameters.
pub fn all_effects() -> Vec<(String, Param)> {
    let mut p = AccelParams::adxl202e_datasheet();
    p.temperature_offset_k = 10.0;
    assert_eq!(p.active_effects(), Effects::all());
    tremor_imu_fmu::models::tremor_imu::sensor_parameters(&p)
        .into_iter()
        .map(|(n, x)| (n, Param::Real(x)))
        .collect()
}
