//! Per-actuator figures of a torque-driven simulation: how well the controller tracked.

use super::Tracking;

/// One actuator's tracking figures (units: its position unit, m or rad, and its force unit).
#[derive(Clone, Debug, PartialEq)]
pub struct TrackingSummary {
    /// The largest |e| over the output samples.
    pub peak_error: f64,
    /// Its time, s.
    pub peak_error_at: f64,
    /// `sqrt(mean e²)` over the output samples (they are evenly spaced in time).
    pub rms_error: f64,
    /// |e| at the last sample.
    pub final_error: f64,
    /// The largest |tau| the controller applied (N or N m).
    pub peak_torque: f64,
}

/// The figures of every actuator of `tracking`.
#[must_use]
pub fn summarize_tracking(tracking: &Tracking) -> Vec<TrackingSummary> {
    let m = tracking.samples.first().map_or(0, |s| s.error.len());
    (0..m)
        .map(|k| {
            let mut s = TrackingSummary {
                peak_error: 0.0,
                peak_error_at: 0.0,
                rms_error: 0.0,
                final_error: 0.0,
                peak_torque: 0.0,
            };
            let mut squares = 0.0;
            for sample in &tracking.samples {
                let e = sample.error[k].abs();
                if e > s.peak_error {
                    s.peak_error = e;
                    s.peak_error_at = sample.t;
                }
                squares += e * e;
                s.peak_torque = s.peak_torque.max(sample.torque[k].abs());
            }
            let count = tracking.samples.len().max(1) as f64;
            s.rms_error = (squares / count).sqrt();
            s.final_error = tracking.samples.last().map_or(0.0, |x| x.error[k].abs());
            s
        })
        .collect()
}
