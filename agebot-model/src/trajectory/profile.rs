//! The rest-to-rest bang-bang profile along one line segment.

use super::TrajectoryError;

/// Velocity and acceleration limits of a motion, in the units of its coordinates per s and
/// per s² (mixed units for a task that mixes metres and radians, as the paper's footnote 5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// The largest path speed.
    pub velocity: f64,
    /// The largest path acceleration (and deceleration).
    pub acceleration: f64,
}

impl Limits {
    /// Checked limits.
    ///
    /// # Errors
    /// [`TrajectoryError::BadLimit`] when a limit is not a positive, finite number.
    pub fn new(velocity: f64, acceleration: f64) -> Result<Self, TrajectoryError> {
        for (which, value) in [("velocity", velocity), ("acceleration", acceleration)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(TrajectoryError::BadLimit { which, value });
            }
        }
        Ok(Self {
            velocity,
            acceleration,
        })
    }
}

/// The time-optimal rest-to-rest motion over a distance under [`Limits`]: full acceleration,
/// cruise at the velocity limit if the distance allows it, full deceleration. The acceleration
/// is bang-bang (`+a`, `0`, `-a`); the velocity is a trapezoid, or a triangle peaking below the
/// limit when the distance is shorter than `v² / a`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BangBang {
    distance: f64,
    acceleration: f64,
    /// The peak speed reached (the limit, or less on a short distance).
    peak: f64,
    /// The duration of the acceleration phase (and of the deceleration phase).
    ramp: f64,
    /// The duration of the cruise phase.
    cruise: f64,
}

impl BangBang {
    /// The profile over `distance` (≥ 0; a zero distance takes no time).
    #[must_use]
    pub fn new(distance: f64, limits: Limits) -> Self {
        let (v, a) = (limits.velocity, limits.acceleration);
        let distance = distance.max(0.0);
        let (peak, ramp, cruise) = if distance >= v * v / a {
            (v, v / a, (distance - v * v / a) / v)
        } else {
            let ramp = (distance / a).sqrt();
            (a * ramp, ramp, 0.0)
        };
        Self {
            distance,
            acceleration: a,
            peak,
            ramp,
            cruise,
        }
    }

    /// The time the motion takes, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        2.0 * self.ramp + self.cruise
    }

    /// The times (from the profile's start) where its acceleration jumps: the end of the
    /// acceleration phase and the start of the deceleration phase (equal without cruise).
    /// Between them, and from the start and to the end, `s(t)` is a polynomial of degree 2.
    #[must_use]
    pub fn switching_times(&self) -> [f64; 2] {
        [self.ramp, self.ramp + self.cruise]
    }

    /// The peak speed reached.
    #[must_use]
    pub fn peak_velocity(&self) -> f64 {
        self.peak
    }

    /// `(s, s_dot, s_ddot)` at time `t` (clamped to the motion: at rest before and after).
    #[must_use]
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let a = self.acceleration;
        let end = self.duration();
        if t <= 0.0 || end == 0.0 {
            return (0.0, 0.0, 0.0);
        }
        if t >= end {
            return (self.distance, 0.0, 0.0);
        }
        if t < self.ramp {
            (0.5 * a * t * t, a * t, a)
        } else if t < self.ramp + self.cruise {
            let s = 0.5 * a * self.ramp * self.ramp + self.peak * (t - self.ramp);
            (s, self.peak, 0.0)
        } else {
            let left = end - t;
            (self.distance - 0.5 * a * left * left, a * left, -a)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_distance_cruises_at_the_limit() {
        let p = BangBang::new(5.0, Limits::new(1.0, 2.0).unwrap());
        // 0.5 s up to speed (0.25 covered), 4.5 s cruise, 0.5 s down.
        assert!((p.duration() - 5.5).abs() < 1e-15);
        assert_eq!(p.at(0.25), (0.0625, 0.5, 2.0));
        assert_eq!(p.at(1.0), (0.75, 1.0, 0.0));
        assert_eq!(p.at(5.5), (5.0, 0.0, 0.0));
    }

    #[test]
    fn short_distance_is_a_triangle_below_the_limit() {
        let p = BangBang::new(0.25, Limits::new(1.0, 1.0).unwrap());
        assert!((p.duration() - 1.0).abs() < 1e-15);
        assert!((p.peak_velocity() - 0.5).abs() < 1e-15);
        let (s, sd, sdd) = p.at(0.75);
        assert!((s - (0.25 - 0.5 * 0.0625)).abs() < 1e-15 && (sd - 0.25).abs() < 1e-15);
        assert_eq!(sdd, -1.0);
    }

    #[test]
    fn bad_limits_are_refused() {
        assert!(Limits::new(0.0, 1.0).is_err());
        assert!(Limits::new(1.0, f64::NAN).is_err());
        assert!(Limits::new(-1.0, 1.0).is_err());
    }
}
