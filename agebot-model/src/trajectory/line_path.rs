//! Straight lines through a list of points, stopping at each.

use super::{BangBang, Limits, TrajectoryError};

/// The coordinates, rates and accelerations of a motion at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct PathSample {
    /// Time from the start, s.
    pub t: f64,
    /// The index of the segment being travelled (from point `segment` to `segment + 1`).
    pub segment: usize,
    /// Coordinates.
    pub x: Vec<f64>,
    /// Their rates; for a path with an orientation ([`LinePath::with_orientation`]) the
    /// orientation's three slots hold the angular velocity in F_0 instead (the IIGM's input).
    pub xd: Vec<f64>,
    /// Their second derivatives; the orientation's slots: the angular acceleration in F_0.
    pub xdd: Vec<f64>,
}

/// A line motion through points `P_0 .. P_n`: segment k goes from `P_k` to `P_(k+1)` along the
/// straight line with the [`BangBang`] profile over its Euclidean length, starting and ending
/// at rest (paper §III: "line motion among the points A–F with bang-bang profile of an
/// acceleration"). Every coordinate's rate and acceleration are then bounded by the limits.
///
/// With an orientation ([`LinePath::with_orientation`]), three of the coordinates are the
/// roll-pitch-yaw chart of a rotation, and the segment moves the rotation along the geodesic of
/// SO(3) instead of the chart's straight line: `R(s) = exp((s / L) theta [k]x) R_k`, where
/// `theta k = log(R_(k+1) R_k^T)` (in F_0) and L the segment's length, which counts `theta` as
/// the rotation's length. The angular velocity is then exactly `(s' / L) theta k` and the
/// angular acceleration `(s'' / L) theta k` (the axis is constant along a segment).
#[derive(Clone, Debug, PartialEq)]
pub struct LinePath {
    points: Vec<Vec<f64>>,
    /// The slots of the roll-pitch-yaw chart, when the path has an orientation.
    orientation: Option<[usize; 3]>,
    /// Per segment: the rotation vector `theta k` from one point's rotation to the next (F_0).
    rotations: Vec<nalgebra::Vector3<f64>>,
    profiles: Vec<BangBang>,
    /// The start time of each segment, s.
    starts: Vec<f64>,
    duration: f64,
}

impl LinePath {
    /// The motion through `points` under `limits`.
    ///
    /// # Errors
    /// Fewer than two points, points of different dimensions, non-finite coordinates.
    pub fn new(points: Vec<Vec<f64>>, limits: Limits) -> Result<Self, TrajectoryError> {
        Self::with_orientation(points, limits, None)
    }

    /// The motion through `points` under `limits`, the slots `orientation` (roll, pitch, yaw of
    /// `R = Rz(yaw) Ry(pitch) Rx(roll)`) moving on SO(3) along the geodesic.
    ///
    /// # Errors
    /// As [`LinePath::new`]; a slot outside the points' dimension is a
    /// [`TrajectoryError::Dimension`].
    pub fn with_orientation(
        points: Vec<Vec<f64>>,
        limits: Limits,
        orientation: Option<[usize; 3]>,
    ) -> Result<Self, TrajectoryError> {
        if points.len() < 2 {
            return Err(TrajectoryError::TooFewPoints(points.len()));
        }
        let dim = points[0].len();
        for (index, p) in points.iter().enumerate() {
            if p.len() != dim {
                return Err(TrajectoryError::Dimension {
                    index,
                    expected: dim,
                    found: p.len(),
                });
            }
            if p.iter().any(|c| !c.is_finite()) {
                return Err(TrajectoryError::NotFinite { index });
            }
        }
        if let Some(slots) = orientation
            && let Some(&bad) = slots.iter().find(|&&k| k >= dim)
        {
            return Err(TrajectoryError::Dimension {
                index: 0,
                expected: bad + 1,
                found: dim,
            });
        }
        let rotations: Vec<_> = points
            .windows(2)
            .map(|w| {
                orientation.map_or_else(nalgebra::Vector3::zeros, |o| {
                    let (r0, r1) = (rotation_of(&w[0], o), rotation_of(&w[1], o));
                    crate::runtime::so3_log(&(r1 * r0.transpose()))
                })
            })
            .collect();
        let profiles: Vec<_> = points
            .windows(2)
            .zip(&rotations)
            .map(|(w, r)| BangBang::new(segment_length(&w[0], &w[1], orientation, r), limits))
            .collect();
        let mut starts = Vec::with_capacity(profiles.len());
        let mut t = 0.0;
        for p in &profiles {
            starts.push(t);
            t += p.duration();
        }
        Ok(Self {
            points,
            orientation,
            rotations,
            profiles,
            starts,
            duration: t,
        })
    }

    /// The points, as given.
    #[must_use]
    pub fn points(&self) -> &[Vec<f64>] {
        &self.points
    }

    /// The slots (roll, pitch, yaw) of the orientation chart whose rates the samples give as the
    /// angular velocity and acceleration, when the path has an orientation.
    #[must_use]
    pub fn orientation(&self) -> Option<[usize; 3]> {
        self.orientation
    }

    /// The number of coordinates.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.points[0].len()
    }

    /// The total time, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Every time in `(0, duration)` where the path's acceleration can jump, sorted: each
    /// segment's switches of its bang-bang profile ([`BangBang::switching_times`]) and each
    /// stop point between segments. Between two of them (and 0 and the duration) the motion
    /// is smooth, which a fixed-step integrator needs to keep its order
    /// ([`crate::simulation::simulate_tracking`] puts a step boundary on each).
    #[must_use]
    pub fn switching_times(&self) -> Vec<f64> {
        let mut times: Vec<f64> = self
            .profiles
            .iter()
            .zip(&self.starts)
            .flat_map(|(p, &start)| {
                let [a, b] = p.switching_times();
                [start, start + a, start + b]
            })
            .filter(|&t| t > 0.0 && t < self.duration)
            .collect();
        times.sort_by(f64::total_cmp);
        times.dedup();
        times
    }

    /// The time at which the motion arrives at point `k` (0 for the first), s.
    #[must_use]
    pub fn arrival(&self, k: usize) -> f64 {
        match k {
            0 => 0.0,
            // The same sums as the start times, so that a segment's arrival is bitwise the
            // next one's start.
            k if k < self.starts.len() => self.starts[k],
            _ => self.duration,
        }
    }

    /// The motion at time `t` (clamped to `[0, duration]`: at rest on the first or last point).
    #[must_use]
    pub fn sample(&self, t: f64) -> PathSample {
        let t = t.clamp(0.0, self.duration);
        // The last segment whose start is at or before t; a stop point belongs to the segment
        // that arrives there, except the start of the motion.
        let segment = self
            .starts
            .iter()
            .rposition(|&s| s < t)
            .unwrap_or(0)
            .min(self.profiles.len() - 1);
        let (from, to) = (&self.points[segment], &self.points[segment + 1]);
        let rotation = &self.rotations[segment];
        let length = segment_length(from, to, self.orientation, rotation);
        let (s, sd, sdd) = self.profiles[segment].at(t - self.starts[segment]);
        let direction = |k: usize| {
            if length == 0.0 {
                0.0
            } else {
                (to[k] - from[k]) / length
            }
        };
        let dim = self.dim();
        // On arrival the point is the given one exactly, not `from + direction * length`.
        let arrived = t >= self.arrival(segment + 1);
        let mut sample = PathSample {
            t,
            segment,
            x: if arrived {
                to.clone()
            } else {
                (0..dim).map(|k| from[k] + direction(k) * s).collect()
            },
            xd: (0..dim).map(|k| direction(k) * sd).collect(),
            xdd: (0..dim).map(|k| direction(k) * sdd).collect(),
        };
        if let Some(slots) = self.orientation {
            let per_length = if length == 0.0 { 0.0 } else { 1.0 / length };
            if !arrived {
                let r = crate::runtime::so3_exp(&(rotation * (s * per_length)))
                    * rotation_of(from, slots);
                let rpy = crate::runtime::rotation_to_rpy(&r);
                for (c, &k) in slots.iter().enumerate() {
                    sample.x[k] = rpy[c];
                }
            }
            for (c, &k) in slots.iter().enumerate() {
                sample.xd[k] = rotation[c] * sd * per_length;
                sample.xdd[k] = rotation[c] * sdd * per_length;
            }
        }
        sample
    }

    /// The number of samples [`LinePath::samples`] gives at `rate` Hz (both ends included).
    #[must_use]
    pub fn sample_count(&self, rate: f64) -> usize {
        self.steps(rate) + 1
    }

    fn steps(&self, rate: f64) -> usize {
        if rate.is_finite() && rate > 0.0 {
            // Bounded by the caller's checks (duration and rate are finite); the cast saturates.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let n = (self.duration * rate).ceil() as usize;
            n.max(1)
        } else {
            1
        }
    }

    /// The motion sampled at `rate` Hz from 0 to the end, the last sample exactly at the end
    /// (on the last point); a non-positive or non-finite rate gives the two end samples.
    pub fn samples(&self, rate: f64) -> impl ExactSizeIterator<Item = PathSample> + '_ {
        let steps = self.steps(rate);
        let dt = self.duration / steps as f64;
        (0..steps + 1).map(move |i| self.sample(i as f64 * dt))
    }
}

/// The rotation of a point's roll-pitch-yaw slots.
fn rotation_of(p: &[f64], slots: [usize; 3]) -> nalgebra::Matrix3<f64> {
    crate::runtime::rpy_to_rotation([p[slots[0]], p[slots[1]], p[slots[2]]])
}

/// A segment's length: Euclidean in the coordinates as written, except that an orientation
/// counts with its geodesic angle `theta` (rad) instead of the chart's three differences.
fn segment_length(
    a: &[f64],
    b: &[f64],
    orientation: Option<[usize; 3]>,
    rotation: &nalgebra::Vector3<f64>,
) -> f64 {
    let Some(slots) = orientation else {
        return distance(a, b);
    };
    let others: f64 = (0..a.len())
        .filter(|k| !slots.contains(k))
        .map(|k| (b[k] - a[k]) * (b[k] - a[k]))
        .sum();
    (others + rotation.norm_squared()).sqrt()
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (y - x) * (y - x))
        .sum::<f64>()
        .sqrt()
}
