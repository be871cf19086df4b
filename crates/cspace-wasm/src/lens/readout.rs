//! The Lens's readout: the core's Jacobian readout (`cspace::jacobian::readout`, the same function `cspace
//! jacobian` prints) with the arm, the force and the drawing scales around it. camelCase on the JS side.
use cspace::jacobian::SingularKind;
use cspace::math::{deg, deg_clean};
use serde::Serialize;

use super::model::LensModel;

/// The force ellipse {f : ‖Jᵀ f‖ = 1}: semi-axes 1/σ2 (long, along the velocity ellipse's short axis) and 1/σ1.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ForceEllipse {
    /// 1/σ2; `None` (null) at a singular configuration, where it is unbounded.
    pub long: Option<f64>,
    pub short: f64,
    /// Direction of the long axis, degrees.
    pub angle_deg: f64,
}

/// The Lens's numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LensReadout {
    /// (θ1, θ2) in degrees, θ2 in [−180, 180).
    pub q: [f64; 2],
    pub lengths: [f64; 2],
    pub elbow_up: bool,
    pub elbow: [f64; 2],
    pub tip: [f64; 2],
    /// J(q), row-major: [[∂x/∂θ1, ∂x/∂θ2], [∂y/∂θ1, ∂y/∂θ2]].
    pub j: [[f64; 2]; 2],
    /// The columns of J: the tip velocity when joint 1 alone, then joint 2 alone, turns at 1 rad/s.
    pub columns: [[f64; 2]; 2],
    pub det: f64,
    /// L1 L2 sin θ2, printed beside det J (they must agree).
    pub l1l2_sin_theta2: f64,
    pub sigma1: f64,
    pub sigma2: f64,
    /// ‖J‖², the sum of the squared entries: σ1² + σ2² (Exercise 4).
    pub norm_sq: f64,
    /// σ1/σ2; `None` (null) when σ2 = 0.
    pub ratio: Option<f64>,
    /// Yoshikawa's manipulability |det J| = σ1 σ2.
    pub manipulability: f64,
    /// Direction of the velocity ellipse's long axis, degrees.
    pub ellipse_angle_deg: f64,
    pub singular: bool,
    /// "straight" (θ2 = 0) or "folded" (θ2 = ±180°) when singular.
    pub singular_kind: Option<&'static str>,
    pub near_singular: bool,
    /// The sentence the readout prints about singularity.
    pub status: String,
    /// The chosen joint velocity (rad/s) and the tip velocity J q̇ (m/s).
    pub qdot: [f64; 2],
    pub tip_velocity: [f64; 2],
    pub transpose: bool,
    /// The unit tip force and its direction.
    pub force: [f64; 2],
    pub force_angle_deg: f64,
    /// τ = Jᵀ f (N·m for a 1 N force).
    pub torques: [f64; 2],
    /// τ·q̇ and f·(J q̇): equal, by the power identity.
    pub power: [f64; 2],
    pub force_ellipse: ForceEllipse,
    /// Drawing scales: metres on the canvas per m/s of tip speed, and per newton of force.
    pub velocity_scale: f64,
    pub force_scale: f64,
    /// What lies under the pointer on the workspace (for the cursor): "tip", "elbow", "link2", "force" or "none".
    pub hover: &'static str,
    /// Where the head of the force arrow is drawn (and grabbed), m.
    pub force_head: [f64; 2],
}

fn kind_name(k: SingularKind) -> &'static str {
    match k {
        SingularKind::Straight => "straight",
        SingularKind::Folded => "folded",
    }
}

/// A ratio as a percentage with one decimal, never a positive share printed as "0.0 %" (issue 18.10).
pub fn share(ratio: f64) -> String {
    let pct = 100.0 * ratio;
    if pct > 0.0 && pct < 0.05 {
        "< 0.1\u{a0}%".to_string()
    } else {
        format!("{}\u{a0}%", crate::draw::fmt_num(pct, 1))
    }
}

/// The sentence about singularity.
fn status(kind: Option<&str>, near: bool, straightish: bool, s1: f64, s2: f64) -> String {
    match (kind, near) {
        (Some(k), _) => format!("singular: the arm is {k}, motion along the arm is impossible"),
        (None, true) => format!(
            "nearly singular: the arm is almost {}, the tip can hardly move along the arm (σ2 is {} of σ1)",
            if straightish { "straight" } else { "folded" },
            share(s2 / s1)
        ),
        (None, false) => "not singular: the tip can move in every direction".to_string(),
    }
}

impl LensModel {
    /// The readout.
    pub fn readout(&self) -> LensReadout {
        let [l1, l2] = self.lengths();
        let [_, elbow, tip] = self.joints();
        let q = self.q();
        let core = self.numbers();
        let [s1, s2] = core.sigma;
        let kind = core.singular_kind.map(kind_name);
        let j = core.j;
        LensReadout {
            q: [deg_clean(q.th1()), deg_clean(q.th2())],
            lengths: [l1, l2],
            elbow_up: self.elbow_up,
            elbow: [elbow.x, elbow.y],
            tip: [tip.x, tip.y],
            j,
            columns: [[j[0][0], j[1][0]], [j[0][1], j[1][1]]],
            det: core.det,
            l1l2_sin_theta2: core.l1_l2_sin_theta2,
            sigma1: s1,
            sigma2: s2,
            norm_sq: j.iter().flatten().map(|x| x * x).sum(),
            ratio: core.ratio,
            manipulability: core.manipulability,
            ellipse_angle_deg: deg(core.ellipse_angle),
            singular: core.singular,
            singular_kind: kind,
            near_singular: core.near_singular,
            status: status(
                kind,
                core.near_singular,
                cspace::math::cos(q.th2()) > 0.0,
                s1,
                s2,
            ),
            qdot: core.qdot,
            tip_velocity: core.tip_velocity,
            transpose: self.transpose,
            force: core.force,
            force_angle_deg: deg_clean(self.force_angle()),
            torques: core.torques,
            power: core.power,
            force_ellipse: ForceEllipse {
                long: core.force_ellipse.long,
                short: core.force_ellipse.short,
                angle_deg: deg(core.force_ellipse.angle),
            },
            velocity_scale: self.velocity_scale(),
            force_scale: self.force_scale(),
            hover: self.hover.name(),
            force_head: [self.force_head().x, self.force_head().y],
        }
    }
}
