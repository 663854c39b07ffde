//! The torque-driven simulation: the forward dynamics integrated by RK4 while a controller
//! tracks a reference motion.
//!
//! The state is `y = (q, qd)` in the actuated coordinates; `y' = (qd, qdd)` with
//! `qdd = M(q)^-1 (tau - h(q, qd))` ([`Plant::forward_dynamics`]) and `tau` the control law at
//! `(t, q, qd)` ([`control_law`]). It starts at `q(0) = q_ref(0) - e_0`, `qd(0) = qd_ref(0)`.
//!
//! The step grid. The scenario's reference has jumps in its acceleration (the bang-bang
//! profile's switches, the stop points); RK4 across one loses its order (a jump `D` inside a
//! step leaves an error of about `h D` in `qd`). So the grid has a step boundary on every
//! output sample and every switching time ([`LinePath::switching_times`]), each interval
//! between two is cut into equal steps of at most `max_step`, and within an interval the
//! reference is evaluated at times clamped into it by `1e-9` of its length, i.e. on the
//! interval's side of a jump. The reference is then smooth within every step.

use super::controller::{Controller, Gains, ModelTerms, ReferenceState, control_law};
use super::plant::Plant;
use super::rk4::rk4_step;
use crate::runtime::{KinematicsError, wrap};
use crate::trajectory::LinePath;
use nalgebra::DVector;

/// How to run a torque-driven simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackingOptions {
    /// The control law.
    pub controller: Controller,
    /// Its gains.
    pub gains: Gains,
    /// The largest integration step, s.
    pub max_step: f64,
    /// The error at t = 0, `e_0 = q_ref(0) - q(0)`, per actuator (m or rad).
    pub initial_error: Vec<f64>,
    /// How long to go on after the motion ends, s, with the reference at rest on its last
    /// point (a set point: the errors' decay is then visible).
    pub hold: f64,
}

/// The simulated state at one output sample.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackingSample {
    /// Time, s.
    pub t: f64,
    /// The simulated actuated coordinates (m or rad).
    pub q: Vec<f64>,
    /// Their rates.
    pub qd: Vec<f64>,
    /// `e = q_ref - q` (revolute: wrapped to `(-pi, pi]`).
    pub error: Vec<f64>,
    /// `e_d = qd_ref - qd`.
    pub error_rate: Vec<f64>,
    /// The forces the controller applies (N or N m).
    pub torque: Vec<f64>,
}

/// The result of a torque-driven simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct Tracking {
    /// What was run.
    pub options: TrackingOptions,
    /// The number of RK4 steps taken.
    pub steps: usize,
    /// The largest step taken, s.
    pub largest_step: f64,
    /// PD with gravity: the stiffness scale `M_ii(q_0)` per actuator (kg or kg m²); computed
    /// torque: empty.
    pub gain_scale: Vec<f64>,
    /// The output samples, at the scenario's sample times and then at the same spacing over
    /// the hold.
    pub samples: Vec<TrackingSample>,
}

/// Why a torque-driven simulation stopped: the output sample whose interval failed and the
/// model's reason.
#[derive(Debug)]
pub struct TrackingFailure {
    /// The index of the output sample the failing interval ends at.
    pub sample: usize,
    /// The time the failing evaluation was at, s.
    pub t: f64,
    /// What the model said.
    pub source: KinematicsError,
}

/// The output times: the path's samples at `rate` Hz, then at the same spacing up to `hold`
/// seconds after the end.
#[must_use]
pub fn output_times(path: &LinePath, rate: f64, hold: f64) -> Vec<f64> {
    let mut times: Vec<f64> = path.samples(rate).map(|s| s.t).collect();
    let duration = path.duration();
    let dt = if times.len() > 1 {
        duration / (times.len() - 1) as f64
    } else {
        0.0
    };
    if hold > 0.0 && dt > 0.0 {
        // Bounded by the caller's checks (hold and the rate are finite); the cast saturates.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let extra = (hold / dt - 1e-9).ceil() as usize;
        times.extend((1..=extra).map(|j| duration + j as f64 * dt));
    }
    times
}

/// The reference of a simulation at a time (s).
pub type ReferenceFn<'a> = &'a mut dyn FnMut(f64) -> Result<ReferenceState, KinematicsError>;

/// Runs the simulation along `path` (see the module documentation), with output samples at
/// [`output_times`].
///
/// # Errors
/// The first evaluation that fails (the reference's IGM, the plant's DGM or dynamics), with
/// the output sample whose interval it was in.
pub fn simulate_tracking(
    plant: &mut dyn Plant,
    reference: ReferenceFn<'_>,
    path: &LinePath,
    rate: f64,
    options: &TrackingOptions,
    progress: super::Progress<'_>,
) -> Result<Tracking, TrackingFailure> {
    let n = plant.dim();
    let revolute = plant.revolute();
    let times = output_times(path, rate, options.hold);
    let fail = |sample: usize, t: f64| move |source| TrackingFailure { sample, t, source };
    let start = reference(0.0).map_err(fail(0, 0.0))?;
    let mut y: Vec<f64> = (0..n)
        .map(|i| start.q[i] - options.initial_error[i])
        .chain(start.qd.iter().copied())
        .collect();
    plant.accept(&y[..n]).map_err(fail(0, 0.0))?;
    let gain_scale = match options.controller {
        Controller::ComputedTorque => Vec::new(),
        Controller::PdGravity => {
            let (m, _) = plant
                .dynamics(&y[..n], &vec![0.0; n])
                .map_err(fail(0, 0.0))?;
            m.diagonal().iter().copied().collect()
        }
    };
    let law = Law {
        controller: options.controller,
        gains: options.gains,
        revolute: &revolute,
        gain_scale: &gain_scale,
    };
    let switches = path.switching_times();
    let mut samples = Vec::with_capacity(times.len());
    let (mut steps, mut largest_step) = (0, 0.0_f64);
    let mut cache: Option<(f64, ReferenceState)> = None;
    for (index, &t_out) in times.iter().enumerate() {
        if index > 0 {
            let a0 = times[index - 1];
            // The knots of this output interval: its ends and the switches inside it.
            let mut knots = vec![a0];
            knots.extend(
                switches
                    .iter()
                    .copied()
                    .filter(|&s| s > a0 + 1e-9 && s < t_out - 1e-9),
            );
            knots.push(t_out);
            for w in knots.windows(2) {
                let (a, b) = (w[0], w[1]);
                // Bounded: b - a and max_step are positive and finite; the cast saturates.
                #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
                let count = ((b - a) / options.max_step - 1e-9).ceil().max(1.0) as usize;
                let h = (b - a) / count as f64;
                largest_step = largest_step.max(h);
                let margin = 1e-9 * (b - a);
                for k in 0..count {
                    let t0 = a + k as f64 * h;
                    let h_k = if k + 1 == count { b - t0 } else { h };
                    let mut rhs = |t: f64, y: &[f64]| -> Result<Vec<f64>, TrackingFailure> {
                        let tr = t.clamp(a + margin, b - margin);
                        let r = cached(&mut cache, reference, tr).map_err(fail(index, tr))?;
                        let tau = law
                            .torque(plant, &r, &y[..n], &y[n..])
                            .map_err(fail(index, t))?;
                        let qdd = plant
                            .forward_dynamics(&y[..n], &y[n..], tau.as_slice())
                            .map_err(fail(index, t))?;
                        Ok(y[n..].iter().copied().chain(qdd.iter().copied()).collect())
                    };
                    y = rk4_step(t0, h_k, &y, &mut rhs)?;
                    plant.accept(&y[..n]).map_err(fail(index, t0 + h_k))?;
                    steps += 1;
                }
            }
        }
        let r = cached(&mut cache, reference, t_out).map_err(fail(index, t_out))?;
        let (q, qd) = (&y[..n], &y[n..]);
        let (error, error_rate) = law.errors(&r, q, qd);
        let torque = law.torque(plant, &r, q, qd).map_err(fail(index, t_out))?;
        samples.push(TrackingSample {
            t: t_out,
            q: q.to_vec(),
            qd: qd.to_vec(),
            error,
            error_rate,
            torque: torque.iter().copied().collect(),
        });
        progress(index + 1, times.len());
    }
    Ok(Tracking {
        options: options.clone(),
        steps,
        largest_step,
        gain_scale,
        samples,
    })
}

/// The reference at `t`, from the cache when the last evaluation was at the same time (RK4's
/// two middle stages, and a step's end and the next one's start).
fn cached(
    cache: &mut Option<(f64, ReferenceState)>,
    reference: &mut dyn FnMut(f64) -> Result<ReferenceState, KinematicsError>,
    t: f64,
) -> Result<ReferenceState, KinematicsError> {
    if let Some((tc, r)) = cache
        && *tc == t
    {
        return Ok(r.clone());
    }
    let r = reference(t)?;
    *cache = Some((t, r.clone()));
    Ok(r)
}

/// The control law with what it needs besides the state.
struct Law<'a> {
    controller: Controller,
    gains: Gains,
    revolute: &'a [bool],
    gain_scale: &'a [f64],
}

impl Law<'_> {
    /// `e = q_ref - q` (wrapped for a revolute joint) and `e_d = qd_ref - qd`.
    fn errors(&self, r: &ReferenceState, q: &[f64], qd: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let e = (0..q.len())
            .map(|i| {
                let d = r.q[i] - q[i];
                if self.revolute[i] { wrap(d) } else { d }
            })
            .collect();
        let e_d = (0..q.len()).map(|i| r.qd[i] - qd[i]).collect();
        (e, e_d)
    }

    fn torque(
        &self,
        plant: &mut dyn Plant,
        r: &ReferenceState,
        q: &[f64],
        qd: &[f64],
    ) -> Result<DVector<f64>, KinematicsError> {
        let (e, e_d) = self.errors(r, q, qd);
        match self.controller {
            Controller::ComputedTorque => {
                let (m, h) = plant.dynamics(q, qd)?;
                let terms = ModelTerms::Dynamics {
                    mass_matrix: &m,
                    nonlinear_effects: &h,
                };
                Ok(control_law(self.gains, &terms, r, &e, &e_d))
            }
            Controller::PdGravity => {
                let g = plant.gravity(q)?;
                let terms = ModelTerms::Gravity {
                    gravity: &g,
                    scale: self.gain_scale,
                };
                Ok(control_law(self.gains, &terms, r, &e, &e_d))
            }
        }
    }
}
