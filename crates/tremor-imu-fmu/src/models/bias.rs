//! The bias handling of the drift-bounded estimator as variables: its parameters
//! (`estimator.bias.*`) and its outputs (`bias.*`: the learnt biases and the stationary flag).
//! What the detector and the learning do is [`tremor_imu::estimator::bias`]'s.

use super::set_vec3;
use crate::variables::{Causality::*, Scalar, TableBuilder};
use tremor_imu::estimator::EstimatorConfig;
use tremor_imu::estimator::bias::{BiasLearning, BiasState};

const HOLD: &str = "; value of the last internal sample at or before the communication point";

/// Value references of the bias parameters and outputs.
#[derive(Clone, Copy, Debug)]
pub struct BiasVrs {
    pub enabled: usize,
    pub gravity_tolerance: usize,
    pub highpass_threshold: usize,
    pub hold: usize,
    pub zero_rate_time_constant: usize,
    pub learning_time_constant: usize,
    pub force_learning_time_constant: usize,
    pub turn_on: usize,
    pub angular_acceleration_bias: [usize; 3],
    pub specific_force_bias: [usize; 3],
    pub stationary: usize,
}

/// Declare the parameters and outputs (at the end of the table: existing value references
/// keep theirs).
pub fn declare(b: &mut TableBuilder) -> BiasVrs {
    let d = BiasLearning::default();
    let only = "(drift_bounded only)";
    let enabled = b.boolean(
        "estimator.bias.learning",
        d.enabled,
        &format!(
            "Learn the channel biases at rest and shorten the yaw-rate leak to estimator.bias.zero_rate_time_constant \
             there {only}; false: the drift bounding alone"
        ),
    );
    let mut real = |name: &str, start: f64, unit: &'static str, min: f64, max: f64, desc: &str| {
        let vr = b.real(
            &format!("estimator.bias.{name}"),
            Parameter,
            start,
            unit,
            &format!("{desc} {only}"),
        );
        b.range(vr, min, max);
        vr
    };
    let gravity_tolerance = real(
        "gravity_tolerance",
        d.gravity_tolerance_mps2,
        "m/s2",
        1e-6,
        1e3,
        "Stationary detector: the magnitude of the low-passed fused readings within this of its gravity-magnitude reference (the magnitude this unit reads at rest, within 155 mg of G0)",
    );
    let highpass_threshold = real(
        "highpass_threshold",
        d.highpass_threshold_mps2,
        "m/s2",
        1e-6,
        1e3,
        "Stationary detector: RMS high-pass content (above about 0.3 Hz) of the low-passed fused readings below this",
    );
    let hold = real(
        "hold_time",
        d.hold_s,
        "s",
        0.0,
        3600.0,
        "Stationary detector: both conditions held this long declare rest",
    );
    let zero_rate_time_constant = real(
        "zero_rate_time_constant",
        d.zero_rate_time_constant_s,
        "s",
        1e-6,
        1e6,
        "Time constant of the leak of the vertical rate at rest (zero-rate update)",
    );
    let learning_time_constant = real(
        "learning_time_constant",
        d.learning_time_constant_s,
        "s",
        1e-6,
        1e9,
        "Fading memory of the angular-acceleration bias learnt at rest (a running mean until this much rest is learnt)",
    );
    let force_learning_time_constant = real(
        "force_learning_time_constant",
        d.force_learning_time_constant_s,
        "s",
        1e-6,
        1e9,
        "Fading memory of the specific-force bias along gravity learnt at rest",
    );
    let turn_on = real(
        "turn_on_calibration",
        d.turn_on_s,
        "s",
        0.0,
        3600.0,
        "Turn-on calibration: the first this many seconds are taken as rest whatever the detector says (0: none)",
    );
    let angular_acceleration_bias = b.vec3(
        "bias.angular_acceleration_b",
        Output,
        [0.0; 3],
        "rad/s2",
        &format!("Learnt angular-acceleration bias in {{B}}, subtracted from eq. (2) (0 unless drift_bounded){HOLD}"),
    );
    let specific_force_bias = b.vec3(
        "bias.specific_force_b",
        Output,
        [0.0; 3],
        "m/s2",
        &format!(
            "Learnt bias of the fused specific force of eq. (14) in {{B}}: its components along the gravity \
             directions seen at rest (the rest is indistinguishable from tilt){HOLD}"
        ),
    );
    let stationary = b.boolean_output(
        "bias.stationary",
        false,
        &format!("True while the stationary detector declares rest (drift_bounded only){HOLD}"),
    );
    BiasVrs {
        enabled,
        gravity_tolerance,
        highpass_threshold,
        hold,
        zero_rate_time_constant,
        learning_time_constant,
        force_learning_time_constant,
        turn_on,
        angular_acceleration_bias,
        specific_force_bias,
        stationary,
    }
}

/// The bias handling of `config` from the parameters (nothing for an open-loop variant); the
/// error names the parameters.
pub fn apply(v: &[Scalar], o: &BiasVrs, config: &mut EstimatorConfig) -> Result<(), String> {
    let Some(d) = config.drift.as_mut() else {
        return Ok(());
    };
    d.bias = BiasLearning {
        enabled: v[o.enabled].boolean(),
        gravity_tolerance_mps2: v[o.gravity_tolerance].real(),
        highpass_threshold_mps2: v[o.highpass_threshold].real(),
        hold_s: v[o.hold].real(),
        zero_rate_time_constant_s: v[o.zero_rate_time_constant].real(),
        learning_time_constant_s: v[o.learning_time_constant].real(),
        force_learning_time_constant_s: v[o.force_learning_time_constant].real(),
        turn_on_s: v[o.turn_on].real(),
    };
    d.bias
        .validate(config.sample_period_s)
        .map_err(|e| format!("invalid parameters (estimator.bias.*): {e}"))
}

/// Write the learnt biases and the flag (zeros and false for an open-loop variant).
pub fn write(v: &mut [Scalar], o: &BiasVrs, s: Option<&BiasState>) {
    let s = s.copied().unwrap_or_else(BiasState::initial);
    set_vec3(v, &o.angular_acceleration_bias, &s.angular_acceleration_bias_b_radps2);
    set_vec3(v, &o.specific_force_bias, &s.specific_force_bias_b_mps2);
    v[o.stationary] = Scalar::Bool(s.stationary == 1.0);
}
