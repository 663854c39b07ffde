//! The controller tick allocates nothing and never panics, over a long seeded random sequence
//! of joint states that includes singular, out-of-workspace and non-finite ones; and it keeps
//! running: a good state after bad ones is answered again.
//!
//! The allocations are counted by a global allocator that counts, per thread, every
//! `alloc`/`realloc` of the thread it runs on (the test harness runs tests on other threads
//! at the same time: a global count would see their allocations).

// A `GlobalAlloc` impl is unsafe by definition; it only forwards to the system allocator.
#![allow(unsafe_code)]

use agebot_controller_example::{Controller, Measurement, Reference, Status, TickOutput};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};

struct Counting;

thread_local! {
    // `const` and without a destructor: reading it never allocates, even from the allocator.
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: a thread being torn down has no counter any more, and needs none.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every method forwards to `System` with the caller's arguments unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract is `System::alloc`'s.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: as `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: as `alloc`; `ptr` came from this allocator, that is from `System`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from this allocator, that is from `System`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The allocations this thread makes while `f` runs.
fn allocations_during<T>(f: impl FnOnce() -> T) -> (T, u64) {
    let before = ALLOCATIONS.with(Cell::get);
    let out = f();
    (out, ALLOCATIONS.with(Cell::get) - before)
}

/// The counter sees an allocation: without this the main test could pass with a counter that
/// counts nothing.
#[test]
fn the_counter_counts_an_allocation() {
    let (v, n) = allocations_during(|| std::hint::black_box(vec![1.0_f64; 16]));
    assert_eq!(v.len(), 16);
    assert!(
        n >= 1,
        "a Vec was allocated but {n} allocations were counted"
    );
    let (_, n) = allocations_during(|| std::hint::black_box([1.0_f64; 16]).iter().sum::<f64>());
    assert_eq!(n, 0, "an array on the stack was counted as an allocation");
}

/// xorshift64*: a seeded, dependency-free PRNG, so a failing sequence can be replayed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in `[lo, hi)`.
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        #[allow(clippy::cast_precision_loss, reason = "53 random bits are plenty")]
        let unit = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }
    fn pick<T: Copy>(&mut self, values: &[T]) -> T {
        #[allow(
            clippy::cast_possible_truncation,
            reason = "the modulus is a small index"
        )]
        let k = (self.next() % values.len() as u64) as usize;
        values[k]
    }
}

/// Values a broken sensor or a bug could deliver.
const HOSTILE: [f64; 7] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    -f64::MAX,
    1e300,
    f64::MIN_POSITIVE,
];

/// One measurement of a given kind: near the working configuration (a smooth motion from the
/// previous one), at a singularity, out of the workspace, or hostile.
fn measurement(rng: &mut Rng, previous: &Measurement, home: [f64; 3]) -> Measurement {
    let mut m = *previous;
    match rng.next() % 10 {
        // A smooth step of the motion: what a real loop sees most of the time.
        0..=4 => {
            for v in &mut m.arm_q {
                *v += rng.uniform(-0.02, 0.02);
            }
            for (v, h) in m.wrist_q.iter_mut().zip(home) {
                *v = (*v + rng.uniform(-0.002, 0.002)).clamp(h - 0.03, h + 0.03);
            }
            m.arm_qd = [(); 4].map(|()| rng.uniform(-1.0, 1.0));
            m.wrist_qd = [(); 3].map(|()| rng.uniform(-0.05, 0.05));
        }
        // The arm's elbow stretched (theta2 = 0) or folded (pi): the task Jacobian is singular.
        5 => m.arm_q[2] = rng.pick(&[0.0, 1e-12, -1e-9, std::f64::consts::PI]),
        // Wrist legs at extreme lengths: equal and long or short (platform near a singular or
        // unreachable pose), one leg far off, or all retracted.
        6 => {
            m.wrist_q = rng.pick(&[
                [0.2765, 0.2765, 0.2765],
                [0.0, 0.0, 0.0],
                [home[0] + 0.12, home[1], home[2]],
                [home[0], home[1] - 0.1, home[2] + 0.1],
                [-1.0, 5.0, 0.1],
            ]);
        }
        // Far outside the workspace, finite.
        7 => {
            m.arm_q = [(); 4].map(|()| rng.uniform(-1e6, 1e6));
            m.wrist_q = [(); 3].map(|()| rng.uniform(-100.0, 100.0));
        }
        // Hostile values in one coordinate of any input.
        8 => {
            let bad = rng.pick(&HOSTILE);
            #[allow(clippy::cast_possible_truncation, reason = "an index below 14")]
            match (rng.next() % 14) as usize {
                k @ 0..4 => m.arm_q[k] = bad,
                k @ 4..8 => m.arm_qd[k - 4] = bad,
                k @ 8..11 => m.wrist_q[k - 8] = bad,
                k => m.wrist_qd[k - 11] = bad,
            }
        }
        // Back to the working configuration: the loop must resume.
        _ => {
            m = Measurement {
                arm_q: [0.1, 0.3, -0.5, 0.4],
                wrist_q: home,
                ..Measurement::default()
            };
        }
    }
    m
}

fn is_finite(out: &TickOutput) -> bool {
    let a = &out.arm;
    let w = &out.wrist;
    a.gravity
        .iter()
        .chain(&a.feed_forward)
        .chain(&a.computed_torque)
        .chain(a.pose.iter().flatten())
        .chain(&w.x)
        .chain(w.chain_q.iter().flatten())
        .chain(&w.omega)
        .chain(&w.gravity)
        .chain(&w.feed_forward)
        .all(|v| v.is_finite())
}

/// Tally of the statuses seen, so the test can show it reached every kind of state.
#[derive(Debug, Default)]
struct Seen {
    ok: usize,
    near_singular: usize,
    non_finite: usize,
    held: usize,
}

impl Seen {
    fn add(&mut self, s: Status) {
        match s {
            Status::Ok => self.ok += 1,
            Status::NearSingular { .. } => self.near_singular += 1,
            Status::NonFinite => self.non_finite += 1,
            Status::Held(_) => self.held += 1,
        }
    }
}

#[test]
fn the_tick_allocates_nothing_and_never_panics_over_random_states() {
    const TICKS: usize = 20_000;
    let mut controller = Controller::new();
    let home = controller.wrist().actuated;
    let mut rng = Rng(0x5eed_a6eb_0700_0001);
    let mut m = Measurement {
        wrist_q: home,
        ..Measurement::default()
    };
    let (mut arm, mut wrist) = (Seen::default(), Seen::default());
    let mut resumed_after_bad = 0;
    let mut previous_bad = false;
    for tick in 0..TICKS {
        m = measurement(&mut rng, &m, home);
        let reference = Reference {
            arm_q: core::array::from_fn(|i| m.arm_q[i] + rng.uniform(-0.05, 0.05)),
            arm_qd: [(); 4].map(|()| rng.uniform(-1.0, 1.0)),
            arm_qdd: [(); 4].map(|()| rng.uniform(-2.0, 2.0)),
            wrist_xd: [(); 3].map(|()| rng.uniform(-0.5, 0.5)),
            wrist_xdd: [(); 3].map(|()| rng.uniform(-1.0, 1.0)),
        };
        let (result, allocations) = allocations_during(|| {
            catch_unwind(AssertUnwindSafe(|| controller.tick(&m, &reference)))
        });
        let Ok(out) = result else {
            panic!("tick {tick} panicked on {m:?}");
        };
        assert_eq!(allocations, 0, "tick {tick} allocated on {m:?}");
        assert!(
            is_finite(&out),
            "tick {tick}: non-finite output {out:?} for {m:?}"
        );
        arm.add(out.arm.status);
        wrist.add(out.wrist.status);
        let bad = out.wrist.status != Status::Ok;
        if previous_bad && !bad {
            resumed_after_bad += 1;
        }
        previous_bad = bad;
    }
    // The sequence reached every kind of state, and the loop came back from bad ones.
    assert!(arm.ok > TICKS / 4, "arm {arm:?}");
    assert!(arm.near_singular > 100, "arm {arm:?}");
    assert!(arm.non_finite > 100, "arm {arm:?}");
    assert!(wrist.ok > TICKS / 4, "wrist {wrist:?}");
    assert!(wrist.held > 100, "wrist {wrist:?}");
    assert!(wrist.non_finite > 100, "wrist {wrist:?}");
    assert!(resumed_after_bad > 100, "resumed {resumed_after_bad} times");
}

/// A held output is the last good tick's, not a mixture: after a NaN, the wrist reports the
/// pose it had.
#[test]
fn a_bad_measurement_holds_the_last_good_outputs() {
    let mut controller = Controller::new();
    let home = controller.wrist().actuated;
    let good = Measurement {
        arm_q: [0.1, 0.3, -0.5, 0.4],
        wrist_q: [home[0] + 0.005, home[1], home[2] - 0.004],
        ..Measurement::default()
    };
    let before = controller.tick(&good, &Reference::default());
    assert_eq!(before.wrist.status, Status::Ok);
    assert!(before.wrist.x.iter().any(|v| v.abs() > 1e-3), "{before:?}");
    let mut bad = good;
    bad.wrist_q[1] = f64::NAN;
    bad.arm_qd[0] = f64::INFINITY;
    let held = controller.tick(&bad, &Reference::default());
    assert_eq!(held.wrist.status, Status::NonFinite);
    assert_eq!(held.arm.status, Status::NonFinite);
    assert_eq!(held.wrist.x, before.wrist.x);
    assert_eq!(held.arm.gravity, before.arm.gravity);
    let out_of_reach = Measurement {
        wrist_q: [-1.0, 5.0, 0.1],
        ..good
    };
    let held = controller.tick(&out_of_reach, &Reference::default());
    assert!(matches!(held.wrist.status, Status::Held(_)), "{held:?}");
    assert_eq!(held.wrist.x, before.wrist.x);
    let again = controller.tick(&good, &Reference::default());
    assert_eq!(again.wrist.status, Status::Ok);
    assert!((again.wrist.x[0] - before.wrist.x[0]).abs() < 1e-9);
}

/// The `no_std` code (`libm` maths) computes the models: the arm's gravity is the gradient of
/// its potential energy (central differences), and the wrist's DGM returns the pose whose IGM
/// is its input.
#[test]
fn the_no_std_models_are_the_models() {
    use agebot_controller_example::{Arm, Wrist};
    let q = [0.3, 0.4, -0.7, 0.2];
    let g = Arm::gravity(&q);
    let h = 1e-6;
    for k in 0..4 {
        let (mut up, mut down) = (q, q);
        up[k] += h;
        down[k] -= h;
        let dv = (Arm::potential_energy(&up) - Arm::potential_energy(&down)) / (2.0 * h);
        assert!(
            (g[k] - dv).abs() < 1e-6 * (1.0 + dv.abs()),
            "joint {k}: {} vs {dv}",
            g[k]
        );
    }
    assert!(g.iter().any(|t| t.abs() > 1.0), "{g:?}");
    let x = [0.1, -0.15, 0.2];
    let igm = Wrist::igm(&x).expect("in reach");
    let dgm = Wrist::dgm(&igm.q, &Wrist::HOME).expect("converges");
    for (a, b) in dgm.x.iter().zip(x) {
        assert!((a - b).abs() < 1e-9, "{:?} vs {x:?}", dgm.x);
    }
}

/// The generated `no_std` numeric IGM warm-started from the previous tick, and the forward
/// dynamics, of a 6R arm (the UR5) allocate nothing either, over random reachable poses and
/// hostile inputs. The poses come from its forward kinematics, so a solution is checked by
/// the task coordinates it gives back, and forward dynamics by the inverse dynamics it undoes.
#[test]
fn the_generated_arm_igm_and_forward_dynamics_allocate_nothing() {
    use agebot_controller_example::other_robots::Ur5;
    let mut rng = Rng(0x0ec5_5eed_u64);
    let (mut solved, mut refused, mut worst) = (0, 0, 0.0f64);
    for k in 0..2_000 {
        let q: [f64; 6] = [(); 6].map(|()| rng.uniform(-3.0, 3.0));
        let x = Ur5::task_coordinates(&q);
        let seed = q.map(|v| v + rng.uniform(-1e-3, 1e-3));
        let hostile = k % 10 == 9;
        let target = if hostile {
            let mut t = x;
            t[k % 6] = rng.pick(&HOSTILE);
            t
        } else {
            x
        };
        let (result, n) = allocations_during(|| Ur5::igm_from(&target, &seed, 20));
        assert_eq!(n, 0, "igm_from allocated at {q:?}");
        match result {
            Ok(ik) => {
                // A hostile value may still be a reachable target (`f64::MIN_POSITIVE`).
                assert!(target.iter().all(|v| v.is_finite()), "{target:?} solved");
                let back = Ur5::task_coordinates(&ik.q);
                let position = (0..3).fold(0.0f64, |m, i| m.max((back[i] - target[i]).abs()));
                worst = worst.max(position);
                solved += 1;
            }
            Err(_) => refused += 1,
        }
        let qd: [f64; 6] = [(); 6].map(|()| rng.uniform(-1.0, 1.0));
        let qdd: [f64; 6] = [(); 6].map(|()| rng.uniform(-2.0, 2.0));
        let tau = Ur5::inverse_dynamics(&q, &qd, &qdd);
        let (back, n) = allocations_during(|| Ur5::forward_dynamics(&q, &qd, &tau));
        assert_eq!(n, 0, "forward_dynamics allocated at {q:?}");
        let back = back.expect("the UR5's mass matrix is positive definite");
        for i in 0..6 {
            assert!((back[i] - qdd[i]).abs() < 1e-8, "qdd {back:?} vs {qdd:?}");
        }
    }
    // Most warm starts 1 mrad away converge; near singular poses some may not within 20 steps.
    assert!(
        solved >= 1_700,
        "only {solved} of 2000 solved ({refused} refused)"
    );
    assert!(worst < 1e-9, "a solution is {worst} m from its target");
}
