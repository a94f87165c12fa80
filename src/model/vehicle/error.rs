//! Errors of a step, and their descriptions on another clock.

/// Errors while advancing.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The requested end time is not finite or lies before the model time.
    BadTime { now_s: f64, requested_s: f64 },
    /// An input is NaN, infinite or out of its declared range
    /// ([`INPUTS`](super::inputs::INPUTS)): names it by its field of [`Inputs`](super::Inputs).
    BadInput { input: &'static str, value: f64 },
    /// The state became non-finite (the model diverged): the state is left
    /// as it was before the step.
    Diverged { time_s: f64 },
    /// A serialized state is not acceptable.
    BadState(&'static str),
    /// A serialized state's ground (the road inputs of its last step) has
    /// a value the step's input check would have refused: names the input
    /// it came from.
    BadStateGround { input: &'static str, value: f64 },
    /// The whole vehicle's centre of gravity crossed the line of its
    /// outer contact points, moving outwards, over a step: the weight's
    /// moment about that line now turns it further, the vehicle turns over,
    /// and the simulation ends. The state is left at the start of that step.
    RolledOver {
        time_s: f64,
        roll_rad: f64,
        pitch_rad: f64,
        /// Over which edge: roll, or pitch nose down / up.
        axis: TipAxis,
        /// The gravity lever about that edge at the end of the step, m
        /// (<= 0: the centre of gravity is past it).
        lever_m: f64,
    },
}

/// The edge of the support the vehicle tipped over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TipAxis {
    Roll,
    PitchNoseDown,
    PitchNoseUp,
}

impl TipAxis {
    pub fn name(self) -> &'static str {
        match self {
            TipAxis::Roll => "roll",
            TipAxis::PitchNoseDown => "pitch (nose down)",
            TipAxis::PitchNoseUp => "pitch (nose up)",
        }
    }
}

/// A model time for a message: the clock adds up internal steps, so 2.97 s
/// arrives as 2.9699999999999998; rounded to a nanosecond (far below any
/// step) it prints as the time the user asked for.
fn shown_time_s(t_s: f64) -> f64 {
    let rounded = (t_s * 1e9).round() / 1e9;
    if rounded.is_finite() {
        rounded
    } else {
        t_s
    }
}

impl StepError {
    /// The reason told with times on another clock: `time_offset_s` is
    /// added to every model time (the FMI layer's start time).
    pub fn describe(&self, time_offset_s: f64) -> String {
        let deg = |a: f64| a.to_degrees();
        match self {
            StepError::RolledOver {
                time_s,
                roll_rad,
                pitch_rad,
                axis,
                lever_m,
            } => {
                format!(
                    "the centre of gravity has crossed the line of the outer contact points in {} ({:.3} m past it, moving out) at t = {} s: the vehicle turns over, so the simulation ends there (roll {:.3} rad = {:.1} deg, pitch {:.3} rad = {:.1} deg)",
                    axis.name(),
                    -lever_m,
                    shown_time_s(time_s + time_offset_s),
                    roll_rad,
                    deg(*roll_rad),
                    pitch_rad,
                    deg(*pitch_rad),
                )
            }
            StepError::Diverged { time_s } => format!(
                "the model state became non-finite at t = {} s",
                shown_time_s(time_s + time_offset_s)
            ),
            other => other.to_string(),
        }
    }
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::BadTime { now_s, requested_s } => write!(
                f,
                "cannot advance from t = {now_s} s to t = {requested_s} s"
            ),
            StepError::BadInput { input, value } => {
                write!(f, "input {input} = {value} is out of its range")
            }
            StepError::Diverged { time_s } => {
                write!(f, "the model state became non-finite at t = {time_s} s")
            }
            StepError::BadState(why) => write!(f, "invalid model state: {why}"),
            StepError::BadStateGround { input, value } => write!(
                f,
                "invalid model state: the ground it stands on has {input} = {value}, outside the input's range"
            ),
            StepError::RolledOver { .. } => f.write_str(&self.describe(0.0)),
        }
    }
}

impl std::error::Error for StepError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_time_summed_from_steps_is_told_as_the_time_it_stands_for() {
        let t_s = (0..2970).fold(0.0, |t: f64, _| t + 1e-3);
        assert_ne!(
            t_s, 2.97,
            "the sum must carry float noise for this test to mean anything"
        );
        let told = StepError::Diverged { time_s: t_s }.describe(0.0);
        assert!(told.ends_with("at t = 2.97 s"), "{told}");
        // Beyond a nanosecond the time is told as it is.
        let told = StepError::Diverged {
            time_s: 2.970_000_01,
        }
        .describe(0.0);
        assert!(told.ends_with("at t = 2.97000001 s"), "{told}");
    }
}
