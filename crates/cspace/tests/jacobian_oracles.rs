//! Oracles for `cspace::jacobian` (Choset §3.8, Examples 3.8.1–3.8.2): central differences of the forward
//! kinematics, the closed-form identities of the two-link arm (det J = L1 L2 sin θ2, σ1 σ2 = |det J|,
//! σ1² + σ2² = ‖J‖_F², τ·q̇ = f·(J q̇)), and the `k` kinematics crate loading a URDF of Reach.
//!
//! Every test prints its largest error with `eprintln!` (see them with `-- --nocapture`), and every test also
//! checks a *negative control*: the same measurement applied to a deliberately wrong candidate (a flipped sign,
//! a transpose, a rotated axis) must exceed the tolerance, so the tolerance is known to be able to fail.
use cspace::jacobian::{
    body_point_fk, body_point_jacobian, det, is_singular, jacobian2, jacobian_columns,
    singular_values, torques, velocity_ellipse,
};
use cspace::math::{acos_clamped, cos, rad, sin, FRAC_PI_2, PI};
use cspace::rng::SplitMix64;
use cspace::{Arm, Vec2};
use nalgebra::{Matrix2, Matrix2x3, Vector2};

/// Central-difference step for every finite-difference oracle.
const H: f64 = 1e-6;

/// An arm of `n` links with lengths uniform in [0.3, 1.5) and zero radius.
fn random_arm(rng: &mut SplitMix64, n: usize) -> Arm {
    let lengths: Vec<f64> = (0..n).map(|_| rng.range(0.3, 1.5)).collect();
    Arm::try_new(lengths, 0.0).expect("valid lengths")
}

/// Joint angles uniform in [−π, π)ⁿ.
fn random_q(rng: &mut SplitMix64, n: usize) -> Vec<f64> {
    (0..n).map(|_| rng.range(-PI, PI)).collect()
}

/// ∂φ/∂q_k by central differences of `Arm::tip`.
fn fd_column(arm: &Arm, q: &[f64], k: usize) -> Vec2 {
    let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
    qp[k] += H;
    qm[k] -= H;
    (arm.tip(&qp) - arm.tip(&qm)) / (2.0 * H)
}

/// Largest absolute entry of a − b.
fn max_abs(a: Vec2, b: Vec2) -> f64 {
    (a.x - b.x).abs().max((a.y - b.y).abs())
}

fn frob2(j: &Matrix2<f64>) -> f64 {
    j.iter().map(|x| x * x).sum()
}

// ---------------------------------------------------------------------------------------------------------------
// 1. J(q) against central differences of φ(q)
// ---------------------------------------------------------------------------------------------------------------

#[test]
fn jacobian_vs_central_differences() {
    const TOL: f64 = 1e-7;
    let mut rng = SplitMix64::new(0x00A1_0001);
    let mut max_err = [0.0f64; 5]; // indexed by number of links (2, 3, 4)
    let mut count = [0usize; 5];
    let mut max_err_matrix2 = 0.0f64; // jacobian2 (the 2 × 2 matrix) for two-link arms
    let mut min_control = f64::INFINITY; // negative control: column with the sign of its x-entry flipped
    for i in 0..300 {
        let n = match i % 6 {
            4 => 3,
            5 => 4,
            _ => 2,
        };
        let arm = random_arm(&mut rng, n);
        let q = random_q(&mut rng, n);
        let cols = jacobian_columns(&arm, &q);
        assert_eq!(cols.len(), n);
        for (k, col) in cols.iter().enumerate() {
            let fd = fd_column(&arm, &q, k);
            let e = max_abs(*col, fd);
            assert!(
                e <= TOL,
                "arm {:?} q {q:?} column {k}: J = {col:?}, differences = {fd:?}, error {e:e}",
                arm.lengths()
            );
            max_err[n] = max_err[n].max(e);
            let flipped = Vec2::new(-col.x, col.y);
            // Only meaningful when the x-entry is not itself ~0.
            if col.x.abs() > 0.1 {
                min_control = min_control.min(max_abs(flipped, fd));
            }
        }
        count[n] += 1;
        if n == 2 {
            let j = jacobian2(&arm, [q[0], q[1]]);
            for k in 0..2 {
                let fd = fd_column(&arm, &q, k);
                let e = max_abs(j.column(k).into_owned(), fd);
                assert!(
                    e <= TOL,
                    "jacobian2 of {:?} at {q:?}, column {k}: error {e:e}",
                    arm.lengths()
                );
                max_err_matrix2 = max_err_matrix2.max(e);
            }
        }
    }
    assert!(count[2] > 0 && count[3] > 0 && count[4] > 0, "{count:?}");
    assert!(
        min_control > TOL,
        "a sign-flipped column must fail the oracle (min error {min_control:e})"
    );
    eprintln!(
        "jacobian_vs_central_differences: arms (2, 3, 4 links) = ({}, {}, {}); max |J − Δφ/2h| = {:.3e} / {:.3e} / {:.3e} \
         (jacobian2: {:.3e}); tol {TOL:e}; sign-flip control min error {:.3e}",
        count[2], count[3], count[4], max_err[2], max_err[3], max_err[4], max_err_matrix2, min_control
    );
}

// ---------------------------------------------------------------------------------------------------------------
// 2. det J = L1 L2 sin θ2
// ---------------------------------------------------------------------------------------------------------------

#[test]
fn det_is_l1_l2_sin_theta2() {
    const TOL: f64 = 1e-12;
    let mut rng = SplitMix64::new(0x00A1_0002);
    let mut max_err = 0.0f64;
    let mut max_control = 0.0f64; // negative control: L1 L2 cos θ2
    for _ in 0..1000 {
        let arm = random_arm(&mut rng, 2);
        let q = random_q(&mut rng, 2);
        let (l1, l2) = (arm.lengths()[0], arm.lengths()[1]);
        let d = det(&jacobian2(&arm, [q[0], q[1]]));
        let expect = l1 * l2 * sin(q[1]);
        let e = (d - expect).abs();
        assert!(
            e <= TOL,
            "L = ({l1}, {l2}), q = {q:?}: det J = {d}, L1 L2 sin θ2 = {expect}, error {e:e}"
        );
        max_err = max_err.max(e);
        max_control = max_control.max((d - l1 * l2 * cos(q[1])).abs());
    }
    assert!(max_control > TOL);
    eprintln!("det_is_l1_l2_sin_theta2: 1000 arms, max |det J − L1 L2 sin θ2| = {max_err:.3e}; tol {TOL:e}");
}

// ---------------------------------------------------------------------------------------------------------------
// 3. Singular exactly when sin θ2 = 0; singular values
// ---------------------------------------------------------------------------------------------------------------

/// The tolerance of §3 (singularity and the singular values).
const SINGULAR_TOL: f64 = 1e-12;

/// (a) The predicate at the chosen θ2: max |det| where singular, min |det| where not.
fn singular_predicate(rng: &mut SplitMix64) -> (f64, f64) {
    let singular_th2 = [0.0, PI, -PI];
    let regular_th2 = [1e-3, -1e-3, FRAC_PI_2, -FRAC_PI_2, rad(179.0), rad(-179.0)];
    let mut max_det_singular = 0.0f64;
    let mut min_det_regular = f64::INFINITY;
    for _ in 0..200 {
        let arm = random_arm(rng, 2);
        let th1 = rng.range(-PI, PI);
        for &t2 in &singular_th2 {
            let j = jacobian2(&arm, [th1, t2]);
            assert!(
                is_singular(&j, SINGULAR_TOL),
                "{:?} at θ = ({th1}, {t2}): det {:e}",
                arm.lengths(),
                det(&j)
            );
            max_det_singular = max_det_singular.max(det(&j).abs());
        }
        for &t2 in &regular_th2 {
            let j = jacobian2(&arm, [th1, t2]);
            assert!(
                !is_singular(&j, SINGULAR_TOL),
                "{:?} at θ = ({th1}, {t2}): det {:e}",
                arm.lengths(),
                det(&j)
            );
            min_det_regular = min_det_regular.min(det(&j).abs());
        }
    }
    (max_det_singular, min_det_regular)
}

/// (b) σ2 → 0 monotonically as θ2 → 0 (from both sides), σ1 stays away from 0: the smallest halving ratio and the
/// largest σ2 at θ2 = 0.
fn sigma2_halves_towards_zero(rng: &mut SplitMix64) -> (f64, f64) {
    let mut smallest_ratio = f64::INFINITY; // min over steps of σ2(θ) / σ2(θ/2): ≈ 2 for a clean halving
    let mut max_s2_at_zero = 0.0f64;
    for _ in 0..100 {
        let arm = random_arm(rng, 2);
        let th1 = rng.range(-PI, PI);
        for sign in [1.0, -1.0] {
            let mut prev = f64::INFINITY;
            for k in 0..=40 {
                let t2 = sign * 0.5f64.powi(k);
                let (s1, s2) = singular_values(&jacobian2(&arm, [th1, t2]));
                assert!(s1 >= s2 && s2 >= 0.0);
                assert!(s1 > 0.25, "σ1 = {s1} at θ2 = {t2}");
                assert!(
                    s2 < prev,
                    "σ2 not decreasing at θ2 = {t2}: {s2:e} ≥ {prev:e} ({:?}, θ1 = {th1})",
                    arm.lengths()
                );
                if prev.is_finite() {
                    smallest_ratio = smallest_ratio.min(prev / s2);
                }
                prev = s2;
            }
            assert!(prev < 1e-11, "σ2 at θ2 = ±2⁻⁴⁰ is {prev:e}");
            let (_, s2_zero) = singular_values(&jacobian2(&arm, [th1, 0.0]));
            assert!(
                s2_zero < prev && s2_zero <= SINGULAR_TOL,
                "σ2 at θ2 = 0 is {s2_zero:e}"
            );
            max_s2_at_zero = max_s2_at_zero.max(s2_zero);
        }
    }
    (smallest_ratio, max_s2_at_zero)
}

/// (c) σ1 σ2 = |det J| and σ1² + σ2² = ‖J‖_F² on seeded arms (including near-singular and near-isotropic ones): the
/// largest error of each.
fn sigma_identities(rng: &mut SplitMix64) -> (f64, f64) {
    let mut max_prod = 0.0f64;
    let mut max_sum = 0.0f64;
    let mut max_control = 0.0f64; // negative control: swapping σ2 for σ1 / 2
    for i in 0..1000 {
        let arm = random_arm(rng, 2);
        let mut q = random_q(rng, 2);
        if i % 10 == 0 {
            q[1] = [0.0, PI, -PI, 1e-9, -1e-9][i / 10 % 5];
        }
        let j = jacobian2(&arm, [q[0], q[1]]);
        let (s1, s2) = singular_values(&j);
        assert!(s1 >= s2 && s2 >= 0.0);
        let e_prod = (s1 * s2 - det(&j).abs()).abs();
        let e_sum = (s1 * s1 + s2 * s2 - frob2(&j)).abs();
        assert!(
            e_prod <= SINGULAR_TOL,
            "{:?} q {q:?}: σ1σ2 − |det| = {e_prod:e}",
            arm.lengths()
        );
        assert!(
            e_sum <= SINGULAR_TOL,
            "{:?} q {q:?}: σ1² + σ2² − ‖J‖_F² = {e_sum:e}",
            arm.lengths()
        );
        max_prod = max_prod.max(e_prod);
        max_sum = max_sum.max(e_sum);
        max_control = max_control.max((s1 * s1 + 0.25 * s1 * s1 - frob2(&j)).abs());
    }
    assert!(max_control > SINGULAR_TOL);
    (max_prod, max_sum)
}

#[test]
fn singular_exactly_when_sin_theta2_is_zero() {
    let mut rng = SplitMix64::new(0x00A1_0003);
    let (max_det_singular, min_det_regular) = singular_predicate(&mut rng);
    let (smallest_ratio, max_s2_at_zero) = sigma2_halves_towards_zero(&mut rng);
    let (max_prod, max_sum) = sigma_identities(&mut rng);
    eprintln!(
        "singular_exactly_when_sin_theta2_is_zero: max |det| at θ2 ∈ {{0, ±π}} = {max_det_singular:.3e}, \
         min |det| at θ2 ∈ {{±1e-3, ±π/2, ±179°}} = {min_det_regular:.3e} (tol {SINGULAR_TOL:e}); σ2 halving ratio min {smallest_ratio:.6}, \
         max σ2 at θ2 = 0: {max_s2_at_zero:.3e}; max |σ1σ2 − |det J|| = {max_prod:.3e}, max |σ1² + σ2² − ‖J‖_F²| = {max_sum:.3e}"
    );
}

// ---------------------------------------------------------------------------------------------------------------
// 4. τ = Jᵀ f and the power identity
// ---------------------------------------------------------------------------------------------------------------

#[test]
fn torques_satisfy_the_power_identity() {
    const TOL: f64 = 1e-12;
    let mut rng = SplitMix64::new(0x00A1_0004);
    let mut max_err = 0.0f64;
    let mut max_control = 0.0f64; // negative control: τ = J f (no transpose)
    for _ in 0..500 {
        let arm = random_arm(&mut rng, 2);
        let q = random_q(&mut rng, 2);
        let f = Vector2::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
        let qd = Vector2::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
        let j = jacobian2(&arm, [q[0], q[1]]);
        let tau = torques(&j, f);
        let power_joint = tau.dot(&qd);
        let power_tip = f.dot(&(j * qd));
        let e = (power_joint - power_tip).abs();
        assert!(
            e <= TOL,
            "{:?} q {q:?} f {f:?} q̇ {qd:?}: τ·q̇ = {power_joint}, f·(J q̇) = {power_tip}",
            arm.lengths()
        );
        max_err = max_err.max(e);
        max_control = max_control.max(((j * f).dot(&qd) - power_tip).abs());
    }
    assert!(max_control > TOL);
    eprintln!("torques_satisfy_the_power_identity: 500 samples, max |τ·q̇ − f·(J q̇)| = {max_err:.3e}; tol {TOL:e}");
}

// ---------------------------------------------------------------------------------------------------------------
// 5. The velocity ellipse's major axis
// ---------------------------------------------------------------------------------------------------------------

#[test]
fn velocity_ellipse_axis() {
    const TOL: f64 = 1e-9;
    const SAMPLES: usize = 720;
    let mut rng = SplitMix64::new(0x00A1_0005);
    let mut max_err_major = 0.0f64;
    let mut max_err_minor = 0.0f64;
    let mut max_err_circle = 0.0f64;
    let mut max_control = 0.0f64; // negative control: the axis turned by 90°
    for _ in 0..1000 {
        let arm = random_arm(&mut rng, 2);
        let q = random_q(&mut rng, 2);
        let j = jacobian2(&arm, [q[0], q[1]]);
        let (s1, s2, angle) = velocity_ellipse(&j);
        let (t1, t2) = singular_values(&j);
        assert_eq!(
            (s1, s2),
            (t1, t2),
            "the ellipse's semi-axes are the singular values"
        );
        let u = Vector2::new(cos(angle), sin(angle));
        let u_perp = Vector2::new(-u.y, u.x);
        let e = ((j.transpose() * u).norm() - s1).abs();
        assert!(
            e <= TOL,
            "{:?} q {q:?}: ‖Jᵀu‖ = {}, σ1 = {s1}",
            arm.lengths(),
            (j.transpose() * u).norm()
        );
        max_err_major = max_err_major.max(e);
        let e_minor = ((j.transpose() * u_perp).norm() - s2).abs();
        assert!(
            e_minor <= TOL,
            "{:?} q {q:?}: ‖Jᵀu⊥‖ = {}, σ2 = {s2}",
            arm.lengths(),
            (j.transpose() * u_perp).norm()
        );
        max_err_minor = max_err_minor.max(e_minor);
        max_control = max_control.max(((j.transpose() * u_perp).norm() - s1).abs());

        // The image of the unit circle of joint speeds: never longer than σ1, and its longest sampled point is
        // within the sampling error of σ1 and points along ±u.
        let (mut best, mut best_dir) = (0.0f64, Vector2::zeros());
        for s in 0..SAMPLES {
            let t = PI * s as f64 / SAMPLES as f64; // half the circle suffices: J(−v) = −J v
            let w = j * Vector2::new(cos(t), sin(t));
            let len = w.norm();
            assert!(len <= s1 * (1.0 + 1e-12), "‖J v‖ = {len} > σ1 = {s1}");
            if len > best {
                best = len;
                best_dir = w / len;
            }
        }
        let half_step = 0.5 * PI / SAMPLES as f64;
        assert!(
            best >= s1 * cos(half_step) - TOL,
            "sampled max ‖J v‖ = {best}, σ1 = {s1}"
        );
        max_err_circle = max_err_circle.max(s1 - best);
        // Direction: only well-defined when the ellipse is not nearly a circle.
        if s1 - s2 > 0.1 * s1 {
            let along = best_dir.dot(&u).abs();
            assert!(
                along >= cos(0.05),
                "longest image direction is {:.4} rad off u",
                acos_clamped(along)
            );
        }
    }
    assert!(max_control > TOL);
    eprintln!(
        "velocity_ellipse_axis: 1000 arms, max |‖Jᵀu‖ − σ1| = {max_err_major:.3e}, max |‖Jᵀu⊥‖ − σ2| = {max_err_minor:.3e} \
         (tol {TOL:e}); σ1 − max over {SAMPLES} sampled ‖J v‖ ≤ {max_err_circle:.3e}"
    );
}

// ---------------------------------------------------------------------------------------------------------------
// 6. A point on a rigid body (Example 3.8.2)
// ---------------------------------------------------------------------------------------------------------------

fn minors(j: &Matrix2x3<f64>) -> [f64; 3] {
    let m = |a: usize, b: usize| j[(0, a)] * j[(1, b)] - j[(0, b)] * j[(1, a)];
    [m(0, 1), m(0, 2), m(1, 2)]
}

#[test]
fn body_point_jacobian_vs_differences() {
    const TOL: f64 = 1e-7;
    let mut rng = SplitMix64::new(0x00A1_0006);
    let mut max_err = 0.0f64;
    let mut min_max_minor = f64::INFINITY;
    let mut min_control = f64::INFINITY; // negative control: the θ-column with its sign flipped
    for _ in 0..300 {
        let r = Vector2::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
        let q = [
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
            rng.range(-PI, PI),
        ];
        let j = body_point_jacobian(r, q[2]);
        for k in 0..3 {
            let (mut qp, mut qm) = (q, q);
            qp[k] += H;
            qm[k] -= H;
            let fd = (body_point_fk(r, qp) - body_point_fk(r, qm)) / (2.0 * H);
            let col = j.column(k).into_owned();
            let e = max_abs(col, fd);
            assert!(
                e <= TOL,
                "r {r:?} q {q:?} column {k}: J = {col:?}, differences {fd:?}"
            );
            max_err = max_err.max(e);
            if k == 2 && col.norm() > 0.1 {
                min_control = min_control.min(max_abs(-col, fd));
            }
        }
        let mx = minors(&j).iter().fold(0.0f64, |a, m| a.max(m.abs()));
        assert!(mx >= 1.0, "r {r:?} θ {}: max |2 × 2 minor| = {mx}", q[2]);
        min_max_minor = min_max_minor.min(mx);
    }
    assert!(min_control > TOL);
    eprintln!(
        "body_point_jacobian_vs_differences: 300 (r, q), max |J − Δx/2h| = {max_err:.3e} (tol {TOL:e}); \
         min over samples of max |2 × 2 minor| = {min_max_minor}"
    );
}

// ---------------------------------------------------------------------------------------------------------------
// 7. Against the `k` crate (URDF of Reach)
// ---------------------------------------------------------------------------------------------------------------

/// A planar N-link Reach in URDF: revolute joints about +z, joint k+1 at (L_k, 0, 0) in link k's frame, and a fixed
/// joint "tip" at (L_N, 0, 0) in the last link's frame.
fn reach_urdf(lengths: &[f64]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<robot name=\"reach_generated\">\n  <link name=\"base\"/>\n",
    );
    for k in 1..=lengths.len() {
        s += &format!("  <link name=\"link{k}\"/>\n");
    }
    s += "  <link name=\"tip_link\"/>\n";
    for k in 1..=lengths.len() {
        let parent = if k == 1 {
            "base".to_string()
        } else {
            format!("link{}", k - 1)
        };
        let x = if k == 1 { 0.0 } else { lengths[k - 2] };
        s += &format!(
            "  <joint name=\"joint{k}\" type=\"revolute\">\n    <parent link=\"{parent}\"/>\n    <child link=\"link{k}\"/>\n    \
             <origin xyz=\"{x:?} 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 0 1\"/>\n    \
             <limit lower=\"-3.141592653589793\" upper=\"3.141592653589793\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n"
        );
    }
    s += &format!(
        "  <joint name=\"tip\" type=\"fixed\">\n    <parent link=\"link{}\"/>\n    <child link=\"tip_link\"/>\n    \
         <origin xyz=\"{:?} 0 0\" rpy=\"0 0 0\"/>\n  </joint>\n</robot>\n",
        lengths.len(),
        lengths[lengths.len() - 1]
    );
    s
}

/// Loads a URDF written in the test. `k` 0.32 does not re-export `urdf_rs` (so `urdf_rs::read_from_string` would need
/// `urdf-rs` as a dev-dependency); the text goes to Cargo's per-target scratch directory and through
/// `k::Chain::from_urdf_file` instead.
fn chain_from_urdf_text(name: &str, text: &str) -> k::Chain<f64> {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("jacobian_oracles_{name}.urdf"));
    std::fs::write(&path, text).expect("write the generated URDF");
    k::Chain::<f64>::from_urdf_file(&path).expect("k parses the generated URDF")
}

fn chain_from_data_file(file: &str) -> k::Chain<f64> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("data")
        .join(file);
    k::Chain::<f64>::from_urdf_file(&path)
        .unwrap_or_else(|e| panic!("k parses {}: {e}", path.display()))
}

/// Max errors (position Jacobian x/y rows, tip position, the planar rows z/ωx/ωy/ωz) of `k` against ours.
struct KErrors {
    jac: f64,
    tip: f64,
    planar: f64,
    control: f64,
}

fn compare_with_k(
    label: &str,
    chain: &k::Chain<f64>,
    arm: &Arm,
    rng: &mut SplitMix64,
    samples: usize,
) -> KErrors {
    const TOL: f64 = 1e-9;
    let n = arm.links();
    let tip_node = chain.find("tip").expect("a joint named \"tip\"");
    let serial = k::SerialChain::from_end(tip_node);
    assert_eq!(serial.dof(), n, "{label}: k sees {} joints", serial.dof());
    let mut errs = KErrors {
        jac: 0.0,
        tip: 0.0,
        planar: 0.0,
        control: 0.0,
    };
    for _ in 0..samples {
        let q = random_q(rng, n);
        serial
            .set_joint_positions(&q)
            .expect("q within the URDF limits [−π, π]");
        serial.update_transforms();
        let jk = k::jacobian(&serial);
        assert_eq!((jk.nrows(), jk.ncols()), (6, n));
        let ours = jacobian_columns(arm, &q);
        for (i, col) in ours.iter().enumerate() {
            let e = (jk[(0, i)] - col.x).abs().max((jk[(1, i)] - col.y).abs());
            assert!(
                e <= TOL,
                "{label} q {q:?} column {i}: k ({}, {}), ours {col:?}",
                jk[(0, i)],
                jk[(1, i)]
            );
            errs.jac = errs.jac.max(e);
            // Planar arm: no z velocity, angular velocity (0, 0, 1) per joint.
            let planar = [jk[(2, i)], jk[(3, i)], jk[(4, i)], jk[(5, i)] - 1.0]
                .iter()
                .fold(0.0f64, |a, x| a.max(x.abs()));
            assert!(
                planar <= TOL,
                "{label} q {q:?} column {i}: k's z/angular rows {:?}",
                jk.column(i)
            );
            errs.planar = errs.planar.max(planar);
            errs.control = errs
                .control
                .max((jk[(0, i)] + col.x).abs().max((jk[(1, i)] + col.y).abs()));
        }
        let t = serial.end_transform().translation.vector;
        let p = arm.tip(&q);
        let e = (t[0] - p.x).abs().max((t[1] - p.y).abs()).max(t[2].abs());
        assert!(
            e <= TOL,
            "{label} q {q:?}: k's tip ({}, {}, {}), ours {p:?}",
            t[0],
            t[1],
            t[2]
        );
        errs.tip = errs.tip.max(e);
    }
    assert!(
        errs.control > TOL,
        "{label}: a sign-flipped Jacobian must fail against k"
    );
    errs
}

#[test]
fn jacobian_vs_k_crate() {
    let mut rng = SplitMix64::new(0x00A1_0007);
    let mut report = Vec::new();

    // Reach (L1 = L2 = 1) from the file in tests/data.
    let chain = chain_from_data_file("reach.urdf");
    let e = compare_with_k("reach.urdf", &chain, &Arm::choset(), &mut rng, 1000);
    report.push(("reach.urdf L = [1, 1]".to_string(), e));

    // A three-link Reach from tests/data (L = 0.7, 1.3, 0.5): jacobian_columns for N = 3.
    let chain = chain_from_data_file("reach3.urdf");
    let arm3 = Arm::try_new(vec![0.7, 1.3, 0.5], 0.0).unwrap();
    let e = compare_with_k("reach3.urdf", &chain, &arm3, &mut rng, 1000);
    report.push(("reach3.urdf L = [0.7, 1.3, 0.5]".to_string(), e));

    // Generated URDF text: first L = [1, 1] (the generator reproduces the file's arm), then other lengths.
    let generated_choset = chain_from_urdf_text("choset", &reach_urdf(&[1.0, 1.0]));
    let e = compare_with_k(
        "generated [1, 1]",
        &generated_choset,
        &Arm::choset(),
        &mut rng,
        200,
    );
    report.push(("generated L = [1, 1]".to_string(), e));
    let mut cases: Vec<Vec<f64>> = vec![vec![0.7, 1.3], vec![1.5, 0.3], vec![0.3, 0.3, 1.2, 0.9]];
    for _ in 0..3 {
        cases.push((0..2).map(|_| rng.range(0.3, 1.5)).collect());
    }
    for (c, lengths) in cases.iter().enumerate() {
        let text = reach_urdf(lengths);
        let chain = chain_from_urdf_text(&format!("case{c}"), &text);
        let arm = Arm::try_new(lengths.clone(), 0.0).unwrap();
        let e = compare_with_k(
            &format!("generated {lengths:?}"),
            &chain,
            &arm,
            &mut rng,
            1000,
        );
        report.push((format!("generated L = {lengths:?}"), e));
    }

    for (label, e) in &report {
        eprintln!(
            "jacobian_vs_k_crate: {label}: max |J_k − J| (x, y rows) = {:.3e}, max |tip_k − tip| = {:.3e}, \
             max |planar rows (z, ω − e_z)| = {:.3e}; tol 1e-9",
            e.jac, e.tip, e.planar
        );
    }
}
