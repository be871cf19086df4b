//! The Jacobian of the planar arm and of a point on a rigid body (Choset §3.8, Examples 3.8.1–3.8.2).
use alloc::vec::Vec;

use nalgebra::{Matrix2, Matrix2x3, Vector2};

use crate::math::{cos, sin, sqrt};
use crate::robot::Arm;

/// J(q) = ∂φ/∂q, a 2 × N matrix as N columns: column i = Σ_{k ≥ i} L_k · (heading of link k turned by 90°) (§3.8).
pub fn jacobian_columns(arm: &Arm, q: &[f64]) -> Vec<Vector2<f64>> {
    let n = arm.links();
    let mut headings = Vec::with_capacity(n);
    let mut h = 0.0;
    for k in 0..n {
        h += q.get(k).copied().unwrap_or(0.0);
        headings.push(h);
    }
    let mut cols = alloc::vec![Vector2::zeros(); n];
    let mut acc = Vector2::zeros();
    for k in (0..n).rev() {
        let l = arm.lengths()[k];
        acc += Vector2::new(-l * sin(headings[k]), l * cos(headings[k]));
        cols[k] = acc;
    }
    cols
}

/// J(q) of the first two joints as a 2 × 2 matrix (Example 3.8.1 for Reach).
pub fn jacobian2(arm: &Arm, q: [f64; 2]) -> Matrix2<f64> {
    let c = jacobian_columns(arm, &q);
    let c1 = c.first().copied().unwrap_or_else(Vector2::zeros);
    let c2 = c.get(1).copied().unwrap_or_else(Vector2::zeros);
    Matrix2::from_columns(&[c1, c2])
}

/// det J, computed from the matrix (the identity det J = L1 L2 sin θ2 is a test, not an assumption).
pub fn det(j: &Matrix2<f64>) -> f64 {
    j[(0, 0)] * j[(1, 1)] - j[(0, 1)] * j[(1, 0)]
}

/// Singular values σ1 ≥ σ2 ≥ 0 of a 2 × 2 matrix in closed form:
/// σ1² + σ2² = ‖J‖_F², σ1 σ2 = |det J|.
pub fn singular_values(j: &Matrix2<f64>) -> (f64, f64) {
    let f2 = j.iter().map(|x| x * x).sum::<f64>();
    let d = det(j).abs();
    let disc = sqrt((f2 * f2 - 4.0 * d * d).max(0.0));
    let s1 = sqrt(0.5 * (f2 + disc));
    let s2 = if s1 > 0.0 { d / s1 } else { 0.0 };
    (s1, s2)
}

/// The velocity ellipse: semi-axes σ1 ≥ σ2 and the direction angle of the major axis (radians).
/// The image of the unit circle of joint speeds under J (Yoshikawa 1985).
pub fn velocity_ellipse(j: &Matrix2<f64>) -> (f64, f64, f64) {
    let (s1, s2) = singular_values(j);
    // Major axis = eigenvector of J Jᵀ for σ1².
    let m = j * j.transpose();
    let (a, b, c) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
    let angle = 0.5 * crate::math::atan2(2.0 * b, a - c);
    (s1, s2, angle)
}

/// τ = Jᵀ f: the joint torques that balance a tip force f (power: τ·q̇ = f·(J q̇)).
pub fn torques(j: &Matrix2<f64>, f: Vector2<f64>) -> Vector2<f64> {
    j.transpose() * f
}

/// Singular iff J loses rank. For two links det J = L1 L2 sin θ2 and this is `|det J| ≤ tol`.
pub fn is_singular(j: &Matrix2<f64>, tol: f64) -> bool {
    det(j).abs() <= tol
}

/// Example 3.8.2: the point r fixed on a body at q = (x, y, θ) has J = [[1, 0, −r1 sin θ − r2 cos θ], [0, 1, r1 cos θ − r2 sin θ]].
/// Rank 2 for every q: a planar rigid body has no singular configurations.
pub fn body_point_jacobian(r: Vector2<f64>, theta: f64) -> Matrix2x3<f64> {
    let (s, c) = (sin(theta), cos(theta));
    Matrix2x3::new(1.0, 0.0, -r.x * s - r.y * c, 0.0, 1.0, r.x * c - r.y * s)
}

/// The position of that point: x = (q1, q2) + R(q3) r.
pub fn body_point_fk(r: Vector2<f64>, q: [f64; 3]) -> Vector2<f64> {
    let (s, c) = (sin(q[2]), cos(q[2]));
    Vector2::new(q[0] + c * r.x - s * r.y, q[1] + s * r.x + c * r.y)
}

/// The singular test's tolerance relative to L1 L2: singular iff |det J| ≤ 1e−12 L1 L2, sin θ2 = 0 up to rounding.
pub const SINGULAR_REL: f64 = 1e-12;
/// Above this σ1/σ2 the arm is called nearly singular (for L1 = L2 = 1: |θ2| below about 11.5°).
pub const NEAR_RATIO: f64 = 20.0;

/// Which way a two-link arm is singular (sin θ2 = 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize),
    serde(rename_all = "lowercase")
)]
pub enum SingularKind {
    /// θ2 = 0.
    Straight,
    /// θ2 = ±180°.
    Folded,
}

/// The force ellipse {f : ‖Jᵀ f‖ = 1}: semi-axes 1/σ2 (long, along the velocity ellipse's short axis) and 1/σ1.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ForceEllipse {
    /// 1/σ2; `None` at a singular configuration, where it is unbounded.
    pub long: Option<f64>,
    pub short: f64,
    /// Direction of the long axis, radians.
    pub angle: f64,
}

/// The force ellipse of J (the dual of the velocity ellipse, §3.8).
pub fn force_ellipse(j: &Matrix2<f64>) -> ForceEllipse {
    let (s1, s2, angle) = velocity_ellipse(j);
    ForceEllipse {
        long: (s2 > 0.0).then(|| 1.0 / s2),
        short: 1.0 / s1,
        angle: angle + crate::math::FRAC_PI_2,
    }
}

/// Everything the Lens and `cspace jacobian` print about J at one configuration of the first two links.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct JacobianReadout {
    /// J(q), row-major: [[∂x/∂θ1, ∂x/∂θ2], [∂y/∂θ1, ∂y/∂θ2]].
    pub j: [[f64; 2]; 2],
    pub det: f64,
    /// L1 L2 sin θ2, printed beside det J (they must agree).
    pub l1_l2_sin_theta2: f64,
    /// σ1 ≥ σ2.
    pub sigma: [f64; 2],
    /// σ1/σ2; `None` when σ2 = 0.
    pub ratio: Option<f64>,
    /// Yoshikawa's manipulability |det J| = σ1 σ2.
    pub manipulability: f64,
    /// Direction of the velocity ellipse's long axis, radians.
    pub ellipse_angle: f64,
    /// |det J| ≤ [`SINGULAR_REL`] · L1 L2.
    pub singular: bool,
    pub singular_kind: Option<SingularKind>,
    /// Not singular, but σ1/σ2 above [`NEAR_RATIO`].
    pub near_singular: bool,
    /// The joint velocity (rad/s) and the tip velocity J q̇ (m/s).
    pub qdot: [f64; 2],
    pub tip_velocity: [f64; 2],
    /// The tip force f (N) and the torques τ = Jᵀ f that balance it (N·m).
    pub force: [f64; 2],
    pub torques: [f64; 2],
    /// τ·q̇ and f·(J q̇): equal, by the power identity.
    pub power: [f64; 2],
    pub force_ellipse: ForceEllipse,
}

/// The readout at joint angles q (radians) for joint speeds q̇ and a tip force f.
pub fn readout(arm: &Arm, q: [f64; 2], qdot: [f64; 2], force: [f64; 2]) -> JacobianReadout {
    let j = jacobian2(arm, q);
    let l = arm.lengths();
    let (l1, l2) = (
        l.first().copied().unwrap_or(0.0),
        l.get(1).copied().unwrap_or(0.0),
    );
    let d = det(&j);
    let (s1, s2, angle) = velocity_ellipse(&j);
    let singular = is_singular(&j, SINGULAR_REL * l1 * l2);
    // Unbounded at a singular configuration: σ2 is zero there, up to rounding (5e16 is not a ratio to print).
    let ratio = (!singular && s2 > 0.0).then(|| s1 / s2);
    let (qd, f) = (
        Vector2::new(qdot[0], qdot[1]),
        Vector2::new(force[0], force[1]),
    );
    let (v, tau) = (j * qd, torques(&j, f));
    JacobianReadout {
        j: [[j[(0, 0)], j[(0, 1)]], [j[(1, 0)], j[(1, 1)]]],
        det: d,
        l1_l2_sin_theta2: l1 * l2 * sin(q[1]),
        sigma: [s1, s2],
        ratio,
        manipulability: d.abs(),
        ellipse_angle: angle,
        singular,
        singular_kind: singular.then(|| {
            if cos(q[1]) > 0.0 {
                SingularKind::Straight
            } else {
                SingularKind::Folded
            }
        }),
        near_singular: !singular && ratio.is_none_or(|r| r > NEAR_RATIO),
        qdot,
        tip_velocity: [v.x, v.y],
        force,
        torques: [tau.x, tau.y],
        power: [tau.dot(&qd), f.dot(&v)],
        force_ellipse: force_ellipse(&j),
    }
}
