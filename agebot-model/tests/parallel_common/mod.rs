//! Shared helpers of the parallel-part tests: the mechanisms under test, seeded random poses,
//! finite differences, and the AGEBOT wrist geometry written out by hand from AGEBOT.md (so
//! expected values do not come from the code under test).

#![allow(dead_code, reason = "each test file uses a subset of the helpers")]

use agebot_model::model::{Body, ParallelModel, PlatformMotion, Robot};
use agebot_model::runtime::parallel::{ParallelData, compute_igm};
use agebot_model::runtime::{SerialData, forward_kinematics};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use proptest::test_runner::{Config, RngSeed};

/// A parallel mechanism under test and the box of poses it is exercised on.
pub struct Mechanism {
    /// For messages.
    pub label: &'static str,
    /// The robot file, relative to the workspace root.
    pub file: &'static str,
    /// The part.
    pub part: &'static str,
    /// Random poses are `home + span * u` with `u` in `[-1, 1]^m`.
    pub span: &'static [f64],
    /// Random actuator positions are `q(home) + q_span * u`.
    pub q_span: f64,
}

/// The AGEBOT wrist with the paper's values (constant gravity forces).
pub const PAPER_WRIST: Mechanism = Mechanism {
    label: "agebot wrist (paper values)",
    file: "robots/agebot.yaml",
    part: "wrist",
    span: &[0.35, 0.35, 0.5],
    q_span: 0.01,
};

/// The AGEBOT wrist with off-centre centres of gravity and tilted gravity.
pub const OFFCENTRE_WRIST: Mechanism = Mechanism {
    label: "agebot wrist (off-centre)",
    file: "tests/fixtures/agebot-wrist-offcentre.yaml",
    part: "wrist",
    span: &[0.35, 0.35, 0.5],
    q_span: 0.01,
};

/// A 3-RUS spherical wrist with numeric chain IGMs.
pub const RUS_WRIST: Mechanism = Mechanism {
    label: "3-RUS wrist",
    file: "robots/rus-wrist.yaml",
    part: "wrist",
    span: &[0.25, 0.25, 0.3],
    q_span: 0.08,
};

/// A planar five-bar with closed-form R R chains.
pub const FIVE_BAR: Mechanism = Mechanism {
    label: "five-bar",
    file: "robots/five-bar.yaml",
    part: "five_bar",
    span: &[0.08, 0.06],
    q_span: 0.08,
};

/// The 6-P U S hexaglide of `robots/hexaglide.yaml` (a spatial platform).
pub const HEXAGLIDE: Mechanism = Mechanism {
    label: "hexaglide",
    file: "robots/hexaglide.yaml",
    part: "platform",
    span: &[0.06, 0.06, 0.05, 0.15, 0.15, 0.25],
    q_span: 0.02,
};

/// The five-bar of the 2SCARA design (`robots/agebot-2scara.yaml`), over the region its arm
/// scenario uses.
pub const SCARA_FIVE_BAR: Mechanism = Mechanism {
    label: "2SCARA five-bar",
    file: "robots/agebot-2scara.yaml",
    part: "scara",
    span: &[0.15, 0.15],
    q_span: 0.05,
};

/// The rotary Delta of `robots/delta.yaml` (a translational platform, closed-form R U S
/// arms), over most of its working cylinder.
pub const DELTA: Mechanism = Mechanism {
    label: "rotary Delta",
    file: "robots/delta.yaml",
    part: "delta",
    span: &[0.30, 0.30, 0.10],
    q_span: 0.08,
};

/// The linear Delta of `robots/linear-delta.yaml` (a translational platform, P U S arms).
pub const LINEAR_DELTA: Mechanism = Mechanism {
    label: "linear Delta",
    file: "robots/linear-delta.yaml",
    part: "delta",
    span: &[0.15, 0.15, 0.10],
    q_span: 0.02,
};

/// The 3-RRR of `robots/3rrr.yaml` (a rotating planar platform, closed-form R R legs).
pub const THREE_RRR: Mechanism = Mechanism {
    label: "3-RRR",
    file: "robots/3rrr.yaml",
    part: "platform",
    span: &[0.03, 0.03, 0.5],
    q_span: 0.05,
};

/// A 3-RRR with off-centre centres of gravity (the platform's off its origin, so gravity
/// loads the turn) and gravity tilted in and out of the plane.
pub const THREE_RRR_OFFCENTRE: Mechanism = Mechanism {
    label: "3-RRR (off-centre)",
    file: "tests/fixtures/3rrr-offcentre.yaml",
    part: "platform",
    span: &[0.03, 0.03, 0.5],
    q_span: 0.05,
};

/// The mechanisms every oracle runs on.
pub const ORACLE_MECHANISMS: [&Mechanism; 10] = [
    &OFFCENTRE_WRIST,
    &PAPER_WRIST,
    &RUS_WRIST,
    &FIVE_BAR,
    &HEXAGLIDE,
    &SCARA_FIVE_BAR,
    &DELTA,
    &LINEAR_DELTA,
    &THREE_RRR,
    &THREE_RRR_OFFCENTRE,
];

/// The most platform coordinates of a mechanism under test: random `u` have this many.
pub const MAX_DIM: usize = 6;

/// A path relative to the workspace root.
pub fn workspace_path(file: &str) -> String {
    format!("{}/../{file}", env!("CARGO_MANIFEST_DIR"))
}

/// Loads a robot file or fails the test with the rendered diagnostics.
pub fn robot(file: &str) -> Robot {
    Robot::from_path(workspace_path(file)).unwrap_or_else(|e| panic!("{e}"))
}

/// The mechanism's parallel part.
pub fn model(m: &Mechanism) -> ParallelModel {
    robot(m.file)
        .parallel_part(m.part)
        .unwrap_or_else(|| panic!("{}: no part `{}`", m.file, m.part))
        .clone()
}

/// `home + span * u` (u has at least m entries in `[-1, 1]`).
pub fn pose(m: &Mechanism, model: &ParallelModel, u: &[f64]) -> Vec<f64> {
    model
        .home
        .iter()
        .zip(m.span)
        .zip(u)
        .map(|((h, s), u)| h + s * u)
        .collect()
}

/// The proptest configuration: fixed seed, no regression files.
pub fn config(cases: u32) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(0x00A6_EB07),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A small deterministic generator for loops that are not property tests.
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed | 1)
    }
    /// Uniform in `[-1, 1)`.
    pub fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    /// `n` values uniform in `[-1, 1)`.
    pub fn units(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.unit()).collect()
    }
}

/// The actuated coordinates of the IGM at `x`.
pub fn igm(model: &ParallelModel, data: &mut ParallelData<f64>, x: &[f64]) -> DVector<f64> {
    compute_igm(model, data, x)
        .unwrap_or_else(|e| panic!("IGM at {x:?}: {e}"))
        .clone()
}

/// `x + t * a + t² / 2 * b`.
pub fn along(x: &[f64], a: &[f64], b: &[f64], t: f64) -> Vec<f64> {
    x.iter()
        .zip(a)
        .zip(b)
        .map(|((x, a), b)| x + t * a + 0.5 * t * t * b)
        .collect()
}

/// Central-difference Jacobian (rows: outputs of `f`, columns: inputs) with step `h`.
pub fn fd_jacobian(x: &[f64], h: f64, mut f: impl FnMut(&[f64]) -> DVector<f64>) -> DMatrix<f64> {
    let n = x.len();
    let columns: Vec<DVector<f64>> = (0..n)
        .map(|k| {
            let mut xp = x.to_vec();
            let mut xm = x.to_vec();
            xp[k] += h;
            xm[k] -= h;
            (f(&xp) - f(&xm)) / (2.0 * h)
        })
        .collect();
    DMatrix::from_columns(&columns)
}

/// `max |a - b| / max(|b|_inf, floor)`.
pub fn relative_error(a: &DVector<f64>, b: &DVector<f64>, floor: f64) -> f64 {
    (a - b).amax() / b.amax().max(floor)
}

/// `Rx(alpha) Ry(beta) Rz(gamma)`, written out (AGEBOT.md).
pub fn rotation_xyz(x: &[f64]) -> Matrix3<f64> {
    let rot = |axis: &nalgebra::Unit<Vector3<f64>>, a: f64| {
        *nalgebra::Rotation3::from_axis_angle(axis, a).matrix()
    };
    rot(&Vector3::x_axis(), x[0]) * rot(&Vector3::y_axis(), x[1]) * rot(&Vector3::z_axis(), x[2])
}

/// The Euler kinematic matrix of AGEBOT.md, `omega = E Xd`.
pub fn euler_matrix(x: &[f64]) -> Matrix3<f64> {
    let (sa, ca) = x[0].sin_cos();
    let (sb, cb) = x[1].sin_cos();
    Matrix3::new(1.0, 0.0, sb, 0.0, ca, -sa * cb, 0.0, sa, ca * cb)
}

/// The AGEBOT wrist geometry of AGEBOT.md, independent of the YAML and the code.
pub mod agebot {
    use super::rotation_xyz;
    use nalgebra::Vector3;

    /// Side of the base triangle.
    pub const A1: f64 = 0.1298;
    /// Side of the platform triangle.
    pub const A2: f64 = 0.10108;
    /// Rod length.
    pub const L: f64 = 0.1465;
    /// Height of the spherical centre.
    pub const V: f64 = 0.278;
    /// The twist of the platform triangle.
    pub const TWIST_DEG: f64 = 60.0;

    fn psi(i: usize) -> f64 {
        (120.0 * i as f64).to_radians()
    }

    /// `B_i = a1/sqrt3 (cos psi_i, sin psi_i, 0)` (0-based i).
    pub fn base(i: usize) -> Vector3<f64> {
        A1 / 3f64.sqrt() * Vector3::new(psi(i).cos(), psi(i).sin(), 0.0)
    }

    /// `D_i^e = a2/sqrt3 (cos(psi_i + twist), sin(psi_i + twist), 0)`.
    pub fn attach(i: usize) -> Vector3<f64> {
        let a = psi(i) + TWIST_DEG.to_radians();
        A2 / 3f64.sqrt() * Vector3::new(a.cos(), a.sin(), 0.0)
    }

    /// `BD = O_e - B_i + R D_i^e` (eq. 11).
    pub fn bd(i: usize, x: &[f64]) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, V) - base(i) + rotation_xyz(x) * attach(i)
    }

    /// `l^2 - BD_x^2 - BD_y^2`: negative when chain i cannot reach.
    pub fn radicand(i: usize, x: &[f64]) -> f64 {
        radicand_with_rod(L, i, x)
    }

    /// The radicand for a rod of length `l`.
    pub fn radicand_with_rod(l: f64, i: usize, x: &[f64]) -> f64 {
        let bd = bd(i, x);
        l * l - bd.x * bd.x - bd.y * bd.y
    }

    /// Eq. 11, slider below: `l_i1 = BD_z - sqrt(l^2 - BD_x^2 - BD_y^2)`.
    pub fn slider(i: usize, x: &[f64]) -> f64 {
        bd(i, x).z - radicand(i, x).sqrt()
    }
}

/// The bodies of a part with their mass properties (in the frame of the link that carries
/// them), in the order of [`body_poses`]: per chain its links and its payload, then the
/// platform.
pub fn bodies(model: &ParallelModel) -> Vec<&Body> {
    let mut out = Vec::new();
    for chain in &model.chains {
        out.extend(&chain.serial.links);
        out.push(&chain.serial.payload);
    }
    out.push(&model.platform);
    out
}

/// Every body's centre of gravity and orientation in F_b at the platform pose `x`: the chain
/// links from the IGM's joint coordinates and each chain's forward kinematics in F_i0 (moved
/// by `t_b_i0`), the platform from its coordinates as AGEBOT.md defines them.
pub fn body_poses(
    model: &ParallelModel,
    data: &mut ParallelData<f64>,
    x: &[f64],
) -> Vec<(Vector3<f64>, Matrix3<f64>)> {
    compute_igm(model, data, x).unwrap_or_else(|e| panic!("IGM at {x:?}: {e}"));
    let mut out = Vec::new();
    for (i, chain) in model.chains.iter().enumerate() {
        let mut serial = SerialData::new(&chain.serial);
        forward_kinematics(&chain.serial, &mut serial, data.chain_q(i));
        let n = chain.nq();
        for k in 0..=n {
            // Link k is carried by frame k + 1, the payload by the flange frame n.
            let rot = serial.frame((k + 1).min(n)).rot;
            let cg = serial.centre_of_gravity(k);
            out.push((chain.base.pos + chain.base.rot * cg, chain.base.rot * rot));
        }
    }
    let (origin, rot) = match &model.motion {
        PlatformMotion::Spherical { centre } => (*centre, rotation_xyz(x)),
        PlatformMotion::Planar => (Vector3::new(x[0], x[1], 0.0), Matrix3::identity()),
        PlatformMotion::Spatial => (Vector3::new(x[0], x[1], x[2]), rotation_xyz(&x[3..])),
        PlatformMotion::Translational { rotation } => (Vector3::new(x[0], x[1], x[2]), *rotation),
        PlatformMotion::PlanarRotating => (
            Vector3::new(x[0], x[1], 0.0),
            rotation_xyz(&[0.0, 0.0, x[2]]),
        ),
        // `PlatformMotion` is `#[non_exhaustive]`: a motion added later fails here until
        // this oracle states it.
        other => panic!("no oracle for platform motion {other:?}: add its poses here"),
    };
    out.push((origin + rot * model.platform.cg, rot));
    out
}

/// An angle difference wrapped to `[-pi, pi)`.
pub fn wrapped(d: f64) -> f64 {
    (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

/// A number drawn uniformly from `[lo, hi]`.
pub fn draw(rng: &mut Rng, (lo, hi): (f64, f64)) -> f64 {
    lo + (hi - lo) * 0.5 * (rng.unit() + 1.0)
}

/// The potential energy `V = -sum m g . p_cg` at `x`, from the body poses (independent of the
/// statics).
pub fn potential(model: &ParallelModel, data: &mut ParallelData<f64>, x: &[f64]) -> f64 {
    let poses = body_poses(model, data, x);
    bodies(model)
        .iter()
        .zip(&poses)
        .map(|(b, (p, _))| -b.mass * model.gravity.dot(p))
        .sum()
}

/// The kinetic energy `T = sum 1/2 m |v_cg|² + 1/2 w . I w` at `x` moving with rates `xd`,
/// with `v_cg` and `w` from central differences of the body poses along `xd` (no inverse
/// dynamics or mass matrix code).
pub fn kinetic(model: &ParallelModel, data: &mut ParallelData<f64>, x: &[f64], xd: &[f64]) -> f64 {
    let h = 1e-5;
    let shifted = |s: f64| -> Vec<f64> { x.iter().zip(xd).map(|(a, v)| a + s * h * v).collect() };
    let plus = body_poses(model, data, &shifted(1.0));
    let minus = body_poses(model, data, &shifted(-1.0));
    let now = body_poses(model, data, x);
    let mut t = 0.0;
    for (k, body) in bodies(model).into_iter().enumerate() {
        let v = (plus[k].0 - minus[k].0) / (2.0 * h);
        let s = (plus[k].1 - minus[k].1) / (2.0 * h) * now[k].1.transpose();
        let w = Vector3::new(
            s[(2, 1)] - s[(1, 2)],
            s[(0, 2)] - s[(2, 0)],
            s[(1, 0)] - s[(0, 1)],
        ) * 0.5;
        let inertia = now[k].1 * body.inertia * now[k].1.transpose();
        t += 0.5 * body.mass * v.norm_squared() + 0.5 * w.dot(&(inertia * w));
    }
    t
}
