//! Parameters and outputs of the tremor canceller (`tremor_imu::tremor::Canceller`, the
//! WFLC-FLC of Riviere, Rader and Thakor 1998) on the estimator's instrument-frame tremor
//! output: frequency, amplitude, zero-phase estimate in {B} and {W}, and the displacement
//! command for a tip manipulator (minus the estimate, with a lead for the actuator's delay).

use super::set_vec3;
use crate::variables::{Causality::*, Scalar, TableBuilder};
use nalgebra::{UnitQuaternion, Vector3};
use tremor_imu::filter::BandPassConfig;
use tremor_imu::manipulator::ManipulatorConfig;
use tremor_imu::tremor::{Canceller, CancellerConfig, CancellerOutput, WflcConfig};

/// Default of `cancel.amplitude_floor`: a fiftieth of the smallest tremor to track
/// ([`WflcConfig::tremor_default`]).
pub const DEFAULT_AMPLITUDE_FLOOR_M: f64 = 0.5e-6;
/// Default of `cancel.time_constant` ([`WflcConfig::tremor_default`]).
pub const DEFAULT_TIME_CONSTANT_S: f64 = 0.5;

/// Default of `cancel.lead`: the group delay of the default manipulator (Micron's stage,
/// 100 Hz, damping 0.7), `2 zeta / w_n`.
pub fn default_lead_s() -> f64 {
    ManipulatorConfig::micron_default(tremor_imu::DEFAULT_SAMPLE_PERIOD_S).group_delay_s()
}

/// Value references of the canceller's parameters and outputs.
#[derive(Clone, Copy, Debug)]
pub struct CancelVrs {
    pub lead: usize,
    pub amplitude_floor: usize,
    pub time_constant: usize,
    pub initial_frequency: usize,
    pub frequency_min: usize,
    pub frequency_max: usize,
    pub frequency: [usize; 3],
    pub amplitude: [usize; 3],
    pub estimate_b: [usize; 3],
    pub estimate_w: [usize; 3],
    pub command_b: [usize; 3],
}

const HOLD: &str = "; value of the last internal sample at or before the communication point";

/// Declare the parameters and outputs.
pub fn declare(b: &mut TableBuilder) -> CancelVrs {
    let d = WflcConfig::tremor_default(tremor_imu::DEFAULT_SAMPLE_PERIOD_S, DEFAULT_AMPLITUDE_FLOOR_M);
    let lead = b.real(
        "cancel.lead",
        Parameter,
        default_lead_s(),
        "s",
        "How far beyond the next sample tremor.cancel_command_b predicts the tremor: the delay of what \
         follows (the manipulator's group delay 2 zeta / w_n, 2.23 ms for 100 Hz and damping 0.7, plus one \
         sample T per step of delay a co-simulation master adds between the readings and the manipulator)",
    );
    b.range(lead, 0.0, 1.0);
    let amplitude_floor = b.real(
        "cancel.amplitude_floor",
        Parameter,
        DEFAULT_AMPLITUDE_FLOOR_M,
        "m",
        "Tremor amplitude (of the band-passed displacement) below which the WFLC's frequency update is \
         attenuated, so that with no tremor the frequency holds (about a fiftieth of the smallest tremor to track)",
    );
    b.range(amplitude_floor, 1e-12, 1.0);
    let time_constant = b.real(
        "cancel.time_constant",
        Parameter,
        DEFAULT_TIME_CONSTANT_S,
        "s",
        "Envelope time constant tau of the WFLC-FLC adaptation: weight gain mu = 2 T / tau, frequency gain \
         mu^2 / 2 (damping 1/sqrt(2)), bias gain mu / 10 (tremor_imu::tremor::WflcConfig::with_time_constant)",
    );
    b.range(time_constant, 1e-3, 1e3);
    let initial_frequency = b.real(
        "cancel.initial_frequency",
        Parameter,
        d.initial_frequency_hz,
        "Hz",
        "Tremor frequency of the WFLC at the first sample",
    );
    b.range(initial_frequency, 0.1, 1e3);
    let frequency_min = b.real(
        "cancel.frequency_min",
        Parameter,
        d.frequency_min_hz,
        "Hz",
        "Lower end of the band the tracked frequency is clamped to",
    );
    b.range(frequency_min, 0.1, 1e3);
    let frequency_max = b.real(
        "cancel.frequency_max",
        Parameter,
        d.frequency_max_hz,
        "Hz",
        "Upper end of the band the tracked frequency is clamped to (below Nyquist)",
    );
    b.range(frequency_max, 0.1, 1e3);
    let z = [0.0; 3];
    let mut o = |name: &str, unit: &'static str, desc: &str| {
        b.vec3(&format!("tremor.{name}"), Output, z, unit, &format!("{desc}{HOLD}"))
    };
    let frequency = o(
        "frequency_b",
        "Hz",
        "Tremor frequency tracked by the WFLC on each axis of {B} (on estimate.tremor_tip_displacement_b)",
    );
    let amplitude = o(
        "amplitude_b",
        "m",
        "Tremor amplitude (zero to peak of the fundamental, before the band-pass) on each axis of {B}",
    );
    let estimate_b = o(
        "estimate_b",
        "m",
        "Zero-phase tremor displacement of the tool tip in {B} at this sample: the FLC fit of the band-passed \
         output mapped back through the band-pass's response at the tracked frequency (no phase lead)",
    );
    let estimate_w = o(
        "estimate_w",
        "m",
        "tremor.estimate_b rotated into {W} by the estimated attitude estimate.attitude_wb",
    );
    let command_b = o(
        "cancel_command_b",
        "m",
        "Displacement command in {B} for a tip manipulator: minus the zero-phase tremor estimate cancel.lead \
         after the next sample; never NaN (a bad input adapts nothing and the command continues from the fit)",
    );
    CancelVrs {
        lead,
        amplitude_floor,
        time_constant,
        initial_frequency,
        frequency_min,
        frequency_max,
        frequency,
        amplitude,
        estimate_b,
        estimate_w,
        command_b,
    }
}

/// The canceller configuration from the parameters, at sample period `t_s`.
pub fn config(v: &[Scalar], c: &CancelVrs, t_s: f64) -> CancellerConfig {
    let mut tracker = WflcConfig::with_time_constant(t_s, v[c.amplitude_floor].real(), v[c.time_constant].real());
    tracker.initial_frequency_hz = v[c.initial_frequency].real();
    tracker.frequency_min_hz = v[c.frequency_min].real();
    tracker.frequency_max_hz = v[c.frequency_max].real();
    CancellerConfig {
        tracker,
        lead_s: v[c.lead].real(),
    }
}

/// Build the canceller for the estimator's band-pass; errors name the parameters.
pub fn build(v: &[Scalar], c: &CancelVrs, t_s: f64, band: &BandPassConfig) -> Result<Canceller, String> {
    Canceller::new(config(v, c, t_s), band).map_err(|e| format!("invalid parameters (cancel.*): {e}"))
}

/// Write the outputs of the last sample; `attitude_wb` is the estimated attitude.
pub fn write(v: &mut [Scalar], c: &CancelVrs, out: &CancellerOutput, attitude_wb: &UnitQuaternion<f64>) {
    set_vec3(v, &c.frequency, &out.frequency_hz);
    set_vec3(v, &c.amplitude, &out.amplitude_m);
    set_vec3(v, &c.estimate_b, &out.tremor_now_m);
    let w: Vector3<f64> = attitude_wb * out.tremor_now_m;
    set_vec3(v, &c.estimate_w, &w);
    set_vec3(v, &c.command_b, &out.command_m);
}
