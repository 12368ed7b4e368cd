//! `Manipulator`: the instrument's tip actuator (`tremor_imu::manipulator`, a second-order
//! stage per axis of {B} with a hard stop at the stroke): a displacement command in {B} in,
//! the instrument tip displaced by the actuator out, i.e. what the surgeon's tip does.

use super::shared::{self, AttitudeHold};
use super::{Model, ModelInfo, Notice, set_vec3, vec3};
use crate::variables::{Causality::*, Scalar, TableBuilder, Variable};
use serde::{Deserialize, Serialize};
use tremor_imu::DEFAULT_SAMPLE_PERIOD_S;
use tremor_imu::manipulator::{Manipulator as Actuator, ManipulatorConfig, ManipulatorState};

pub const INFO: ModelInfo = ModelInfo {
    identifier: "Manipulator",
    description: "Tip manipulator of an actively stabilised instrument (Micron-type piezo stage): a \
                  displacement command in the instrument frame {B} in, second-order actuator with \
                  saturation at its stroke, the true instrument-tip displacement plus the actuator's \
                  displacement out",
    build,
};

#[derive(Clone, Copy, Debug)]
struct Vrs {
    sample_period: usize,
    natural_frequency: usize,
    damping: usize,
    range: usize,
    command: [usize; 3],
    tip_in: [usize; 3],
    attitude: [usize; 4],
    tip_out: [usize; 3],
    displacement_b: [usize; 3],
    displacement_w: [usize; 3],
    saturated: usize,
}

const ZOH: &str = "; held constant (zero-order hold) over each communication step";
const HOLD: &str = "; value at the last internal sample at or before the communication point";

fn build() -> (Vec<Variable>, Box<dyn Model>) {
    let d = ManipulatorConfig::micron_default(DEFAULT_SAMPLE_PERIOD_S);
    let mut b = TableBuilder::new();
    let sample_period = b.real(
        "sample_period",
        Parameter,
        DEFAULT_SAMPLE_PERIOD_S,
        "s",
        "Internal sample period T: the actuator is advanced by one exact zero-order-hold step per sample, at \
         t_k = startTime + k T (sample 0 is the actuator at rest in the middle of its stroke)",
    );
    b.range(sample_period, 1e-6, 1.0);
    let natural_frequency = b.real(
        "actuator.natural_frequency",
        Parameter,
        d.natural_frequency_hz,
        "Hz",
        "Natural frequency w_n / (2 pi) of the second-order actuator x'' + 2 zeta w_n x' + w_n^2 x = w_n^2 u \
         (default 100 Hz: Micron's stage, bandwidth above 100 Hz); below Nyquist",
    );
    b.range(natural_frequency, 1e-3, 1e6);
    let damping = b.real(
        "actuator.damping",
        Parameter,
        d.damping,
        "1",
        "Damping ratio zeta of the actuator",
    );
    b.range(damping, 1e-3, 100.0);
    let range = b.real(
        "actuator.range",
        Parameter,
        d.range_m,
        "m",
        "Full stroke per axis: command and position are clamped to +/- range / 2 (default 400 um)",
    );
    b.range(range, 1e-9, 1.0);
    let command = b.vec3(
        "command_b",
        Input,
        [0.0; 3],
        "m",
        &format!(
            "Displacement command in {{B}} (e.g. TremorImuEstimator's tremor.cancel_command_b); NaN is taken as 0 \
             (back to the middle) and reported in actuator.saturated{ZOH}"
        ),
    );
    for vr in command {
        b.range(vr, f64::NEG_INFINITY, f64::INFINITY);
        b.nan_is_missing(vr);
    }
    let tip_in = b.vec3(
        "instrument.tip_displacement_w",
        Input,
        [0.0; 3],
        "m",
        &format!(
            "True displacement of the instrument's tip without the actuator, in {{W}} (MotionSource's \
             truth.tip_displacement_w){ZOH}"
        ),
    );
    let attitude = b.quat(
        "instrument.attitude_wb",
        Input,
        [1.0, 0.0, 0.0, 0.0],
        &format!("True attitude q_WB of the instrument (MotionSource's body.attitude_wb), to carry the actuator's displacement from {{B}} into {{W}}; normalised by the FMU; the zero quaternion holds the last valid attitude through a step (Warning; an error at initialisation){ZOH}"),
    );
    let tip_out = b.vec3(
        "tip_displacement_w",
        Output,
        [0.0; 3],
        "m",
        &format!(
            "Displacement of the tool tip in {{W}}: instrument.tip_displacement_w plus the actuator's displacement \
             rotated into {{W}} by instrument.attitude_wb{HOLD}"
        ),
    );
    let displacement_b = b.vec3(
        "actuator.displacement_b",
        Output,
        [0.0; 3],
        "m",
        &format!("Displacement of the tip by the actuator, in {{B}}{HOLD}"),
    );
    let displacement_w = b.vec3(
        "actuator.displacement_w",
        Output,
        [0.0; 3],
        "m",
        &format!("actuator.displacement_b rotated into {{W}} by instrument.attitude_wb{HOLD}"),
    );
    let saturated = b.count(
        "actuator.saturated",
        Output,
        0,
        &format!(
            "Axes whose command or position was clamped at the stroke (or whose command was NaN) in the last \
             sample: bit 0 x, 1 y, 2 z{HOLD}"
        ),
    );
    let vrs = Vrs {
        sample_period,
        natural_frequency,
        damping,
        range,
        command,
        tip_in,
        attitude,
        tip_out,
        displacement_b,
        displacement_w,
        saturated,
    };
    (
        b.finish(),
        Box::new(ManipulatorModel {
            vrs,
            run: None,
            notes: Vec::new(),
        }),
    )
}

struct Running {
    actuator: Actuator,
    /// Samples taken (sample 0 is the initial state).
    samples: u64,
    /// The attitude input, held through a zero quaternion.
    hold: AttitudeHold,
}

pub struct ManipulatorModel {
    vrs: Vrs,
    run: Option<Running>,
    notes: Vec<Notice>,
}

#[derive(Serialize, Deserialize)]
struct Saved {
    config: ManipulatorConfig,
    state: ManipulatorState,
    samples: u64,
    hold: AttitudeHold,
}

/// The attitude input, as named in messages.
const ATTITUDE: &str = "input instrument.attitude_wb";

impl ManipulatorModel {
    fn config(&self, v: &[Scalar]) -> ManipulatorConfig {
        ManipulatorConfig {
            sample_period_s: v[self.vrs.sample_period].real(),
            natural_frequency_hz: v[self.vrs.natural_frequency].real(),
            damping: v[self.vrs.damping].real(),
            range_m: v[self.vrs.range].real(),
        }
    }
}

impl Model for ManipulatorModel {
    fn initialize(&mut self, v: &[Scalar]) -> Result<(), String> {
        let actuator = Actuator::new(self.config(v)).map_err(|e| format!("invalid parameters (actuator.*): {e}"))?;
        let hold = AttitudeHold::first(shared::read_quat(v, &self.vrs.attitude), ATTITUDE)?;
        self.run = Some(Running {
            actuator,
            samples: 0,
            hold,
        });
        Ok(())
    }

    fn step(&mut self, v: &mut [Scalar], n: u64) -> Result<(), String> {
        let raw = shared::read_quat(v, &self.vrs.attitude);
        let Some(run) = self.run.as_mut() else {
            return shared::unit_quaternion(raw, ATTITUDE).map(|_| ());
        };
        if n == 0 {
            return run.hold.peek(raw, ATTITUDE).map(|_| ());
        }
        let q = run.hold.step(raw, ATTITUDE, &mut self.notes)?;
        let command = vec3(v, &self.vrs.command);
        for _ in 0..n {
            // Sample k >= 1 is the actuator after the command held over [t_(k-1), t_k].
            if run.samples > 0 {
                run.actuator.step(&command);
            }
            run.samples = run.samples.saturating_add(1);
        }
        let s = run.actuator.state();
        let d_w = q * s.displacement_b_m;
        set_vec3(v, &self.vrs.tip_out, &(vec3(v, &self.vrs.tip_in) + d_w));
        set_vec3(v, &self.vrs.displacement_b, &s.displacement_b_m);
        set_vec3(v, &self.vrs.displacement_w, &d_w);
        let mask = s
            .saturated
            .iter()
            .enumerate()
            .map(|(k, &x)| (x as i64) << k)
            .sum::<i64>();
        v[self.vrs.saturated] = Scalar::Int(mask);
        Ok(())
    }

    fn save(&self) -> Result<Option<serde_json::Value>, String> {
        let Some(run) = self.run.as_ref() else { return Ok(None) };
        super::save_checked(&Saved {
            config: *run.actuator.config(),
            state: *run.actuator.state(),
            samples: run.samples,
            hold: run.hold,
        })
    }

    fn restore(&mut self, _v: &[Scalar], state: Option<&serde_json::Value>) -> Result<(), String> {
        let Some(state) = state else {
            self.run = None;
            return Ok(());
        };
        let saved: Saved = serde_json::from_value(state.clone()).map_err(|e| format!("model state: {e}"))?;
        let mut actuator = Actuator::new(saved.config).map_err(|e| format!("model state: {e}"))?;
        actuator.set_state(&saved.state);
        self.run = Some(Running {
            actuator,
            samples: saved.samples,
            hold: saved.hold,
        });
        Ok(())
    }

    fn reset(&mut self) {
        self.run = None;
        self.notes.clear();
    }

    fn notices(&mut self) -> Option<&mut Vec<Notice>> {
        Some(&mut self.notes)
    }
}
