//! The Jacobian Lens: Reach at q with its velocity ellipse (the image of the unit circle of joint speeds under J),
//! the two columns of J at the tip, the force map τ = Jᵀ f, and a torus chart with the singular lines θ2 = 0 and
//! θ2 = ±180°. [`LensModel`] is plain Rust over `cspace::jacobian` (tested natively); [`Lens`] is the
//! `#[wasm_bindgen]` handle that forwards events in CSS pixels and paints through web-sys.
use cspace::jacobian::{det, is_singular, jacobian2, singular_values, torques, velocity_ellipse};
use cspace::math::{atan2, cos, deg, norm, rad, round, sin, unit, FRAC_PI_2, PI, TAU};
use cspace::{presets, v2, Arm, Vec2, T2};
use nalgebra::{Matrix2, Vector2};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d as Ctx;

use crate::colors::{GRID_CSS, INK_CSS, ROBOT_CSS};
use crate::js_err;
use crate::view::{Chart, View};

/// Above this σ1/σ2 the readout calls the arm nearly singular (for L1 = L2 = 1: |θ2| below about 11.5°).
pub const NEAR_RATIO: f64 = 20.0;
/// Largest accepted |angle| in degrees and |joint speed| in rad/s.
const ANGLE_MAX: f64 = 1e6;
const QDOT_MAX: f64 = 1e3;
const LENGTH_MAX: f64 = 1e3;

/// Degrees for display without rounding noise (whole degrees stay whole).
fn deg9(x: f64) -> f64 {
    (deg(x) * 1e9).round() / 1e9
}

fn parse_num(s: &str) -> Option<f64> {
    let t = s.trim();
    if t.is_empty() {
        return None;
    }
    t.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// A JSON pair of numbers, `[a, b]`.
fn parse_pair(s: &str) -> Option<[f64; 2]> {
    let inner = s.trim().strip_prefix('[')?.strip_suffix(']')?;
    let mut it = inner.split(',');
    let a = parse_num(it.next()?)?;
    let b = parse_num(it.next()?)?;
    if it.next().is_some() {
        return None;
    }
    Some([a, b])
}

/// What a pointer holds on the workspace or the chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LensGrab {
    None,
    /// The tip, moved by inverse kinematics on the current elbow branch.
    Tip,
    /// The elbow (or link 1): θ1 follows the pointer's angle about the base, θ2 is kept.
    Elbow,
    /// Link 2: θ2 turns so link 2 points at the pointer, θ1 is kept.
    Link2,
    /// The head of the unit tip force (Jᵀ mode): its direction follows the pointer.
    Force,
    /// The torus chart: q follows the pointer in whole degrees.
    Chart,
}

impl LensGrab {
    pub fn name(self) -> &'static str {
        match self {
            LensGrab::None => "none",
            LensGrab::Tip => "tip",
            LensGrab::Elbow => "elbow",
            LensGrab::Link2 => "link2",
            LensGrab::Force => "force",
            LensGrab::Chart => "chart",
        }
    }
}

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

/// The Lens's numbers (camelCase on the JS side).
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
    /// σ1/σ2; `None` (null) when σ2 = 0.
    pub ratio: Option<f64>,
    /// Yoshikawa's manipulability |det J| = σ1 σ2.
    pub manipulability: f64,
    /// Direction of the velocity ellipse's long axis, degrees.
    pub ellipse_angle_deg: f64,
    /// |det J| ≤ 1e−12 L1 L2: sin θ2 = 0 up to rounding.
    pub singular: bool,
    /// "straight" (θ2 = 0) or "folded" (θ2 = ±180°) when singular.
    pub singular_kind: Option<String>,
    /// Not singular, but σ1/σ2 above [`NEAR_RATIO`].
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
}

/// The Lens's state.
#[derive(Debug, Clone)]
pub struct LensModel {
    arm: Arm,
    q: T2,
    pub elbow_up: bool,
    pub transpose: bool,
    force_angle: f64,
    qdot: [f64; 2],
    pub grab: LensGrab,
}

impl Default for LensModel {
    fn default() -> Self {
        Self::new()
    }
}

impl LensModel {
    /// The `jacobian` preset: L1 = L2 = 1, q = (45°, 90°), q̇ = (1, 0), a unit force along +x.
    pub fn new() -> Self {
        let (l, q, qd, _) = presets::jacobian();
        let mut m = LensModel {
            arm: Arm::choset(),
            q: T2::from_deg(q[0], q[1]),
            elbow_up: true,
            transpose: false,
            force_angle: 0.0,
            qdot: qd,
            grab: LensGrab::None,
        };
        m.set_lengths(l[0], l[1])
            .expect("the preset's lengths are valid");
        m
    }

    pub fn arm(&self) -> &Arm {
        &self.arm
    }
    pub fn q(&self) -> T2 {
        self.q
    }
    pub fn lengths(&self) -> [f64; 2] {
        let l = self.arm.lengths();
        [l[0], l[1]]
    }
    pub fn qdot(&self) -> [f64; 2] {
        self.qdot
    }
    pub fn force_angle(&self) -> f64 {
        self.force_angle
    }

    /// Two positive link lengths (metres, at most 1000); q is kept.
    ///
    /// # Errors
    /// A message naming what is accepted; the previous arm stays.
    pub fn set_lengths(&mut self, l1: f64, l2: f64) -> Result<(), String> {
        let ok = |l: f64| l.is_finite() && l > 0.0 && l <= LENGTH_MAX;
        if !(ok(l1) && ok(l2)) {
            return Err(format!(
                "lengths [{l1}, {l2}] are not accepted; give two positive link lengths in metres (at most {LENGTH_MAX}), such as [1, 1]"
            ));
        }
        self.arm = Arm::try_new(vec![l1, l2], 0.0).map_err(|e| e.to_string())?;
        Ok(())
    }

    /// The `lengths` attribute: a JSON pair such as `[1, 0.8]`.
    ///
    /// # Errors
    /// Anything else, with the accepted form.
    pub fn set_lengths_text(&mut self, s: &str) -> Result<(), String> {
        match parse_pair(s) {
            Some([a, b]) => self.set_lengths(a, b).map_err(|_| lengths_msg(s)),
            None => Err(lengths_msg(s)),
        }
    }

    /// Set q (radians). The elbow branch follows the sign of θ2 (kept when the arm is straight or folded).
    pub fn set_q(&mut self, q: T2) {
        self.q = q;
        let s = sin(q.th2());
        if s.abs() > 1e-12 {
            self.elbow_up = s > 0.0;
        }
    }

    /// Set q in degrees.
    ///
    /// # Errors
    /// When an angle is not finite or beyond ±10⁶ degrees.
    pub fn set_q_deg(&mut self, a: f64, b: f64) -> Result<(), String> {
        let ok = |x: f64| x.is_finite() && x.abs() <= ANGLE_MAX;
        if !(ok(a) && ok(b)) {
            return Err(format!(
                "q = ({a}, {b}) is not accepted; give two finite angles in degrees, such as 45 and 90"
            ));
        }
        self.set_q(T2::from_deg(a, b));
        Ok(())
    }

    /// The `theta1` (which = 0) or `theta2` (which = 1) attribute: an angle in degrees.
    ///
    /// # Errors
    /// When the text is not a finite number of degrees; the previous q stays.
    pub fn set_theta_text(&mut self, which: usize, s: &str) -> Result<(), String> {
        let name = if which == 0 { "theta1" } else { "theta2" };
        let v = parse_num(s).filter(|x| x.abs() <= ANGLE_MAX).ok_or_else(|| {
            format!("{name} \"{s}\" is not accepted; give an angle in degrees, a finite number such as 45")
        })?;
        let q = if which == 0 {
            T2::new(rad(v), self.q.th2())
        } else {
            T2::new(self.q.th1(), rad(v))
        };
        self.set_q(q);
        Ok(())
    }

    /// Step q by (d1, d2) degrees and land on whole degrees (arrow keys: 1°, with shift 10°).
    pub fn nudge_deg(&mut self, d1: f64, d2: f64) {
        if !(d1.is_finite() && d2.is_finite()) {
            return;
        }
        let a = round(deg(self.q.th1()) + d1);
        let b = round(deg(self.q.th2()) + d2);
        self.set_q(T2::from_deg(a, b));
    }

    /// The `transpose` attribute: absent or "false" is off; present (empty), "true" or "transpose" is on.
    ///
    /// # Errors
    /// Any other value.
    pub fn set_transpose_text(&mut self, v: Option<&str>) -> Result<(), String> {
        self.transpose = match v.map(|s| s.trim().to_ascii_lowercase()) {
            None => false,
            Some(s) if s.is_empty() || s == "true" || s == "transpose" => true,
            Some(s) if s == "false" => false,
            Some(_) => {
                return Err(format!(
                    "transpose \"{}\" is not accepted; it is a boolean attribute: write transpose (or transpose=\"true\" / \"false\")",
                    v.unwrap_or_default()
                ))
            }
        };
        Ok(())
    }

    /// The joint velocity q̇ (rad/s) whose tip velocity the readout shows.
    ///
    /// # Errors
    /// Non-finite values or speeds beyond 1000 rad/s.
    pub fn set_qdot(&mut self, a: f64, b: f64) -> Result<(), String> {
        let ok = |x: f64| x.is_finite() && x.abs() <= QDOT_MAX;
        if !(ok(a) && ok(b)) {
            return Err(format!(
                "q̇ = ({a}, {b}) is not accepted; give two joint speeds in rad/s between −{QDOT_MAX} and {QDOT_MAX}, such as [1, 0]"
            ));
        }
        self.qdot = [a, b];
        Ok(())
    }

    /// The `qdot` attribute: a JSON pair of joint speeds such as `[1, 0]`.
    ///
    /// # Errors
    /// Anything else.
    pub fn set_qdot_text(&mut self, s: &str) -> Result<(), String> {
        let msg = || {
            format!("qdot \"{s}\" is not accepted; give a JSON pair of joint speeds in rad/s, such as [1, 0]")
        };
        let [a, b] = parse_pair(s).ok_or_else(msg)?;
        self.set_qdot(a, b).map_err(|_| msg())
    }

    /// The direction of the unit tip force (radians); non-finite input is ignored.
    pub fn set_force_angle(&mut self, a: f64) -> bool {
        if !a.is_finite() {
            return false;
        }
        self.force_angle = cspace::math::wrap_pi(a);
        true
    }

    /// The unit tip force f = (cos φ, sin φ).
    pub fn force(&self) -> Vector2<f64> {
        unit(self.force_angle)
    }

    /// J(q), from the core.
    pub fn jacobian(&self) -> Matrix2<f64> {
        jacobian2(&self.arm, self.q.angles())
    }

    /// The tolerance of the singular test: |det J| ≤ 1e−12 L1 L2 (the `cspace jacobian` command uses the same).
    pub fn singular_tol(&self) -> f64 {
        let [l1, l2] = self.lengths();
        1e-12 * l1 * l2
    }

    /// Base, elbow, tip.
    pub fn joints(&self) -> [Vec2; 3] {
        let j = self.arm.joints(&self.q.angles());
        [j[0], j[1], j[2]]
    }

    /// Metres on the canvas per m/s of tip speed: the largest σ1 any q gives (at θ2 = 0, ‖J‖_F) draws as 0.42 reach.
    pub fn velocity_scale(&self) -> f64 {
        let (s_max, _) = singular_values(&jacobian2(&self.arm, [0.0, 0.0]));
        0.42 * self.arm.reach() / s_max
    }

    /// Metres on the canvas per newton: at θ2 = 90° the force ellipse's long semi-axis 1/σ2 draws as 0.45 reach.
    pub fn force_scale(&self) -> f64 {
        let (_, s2) = singular_values(&jacobian2(&self.arm, [0.0, FRAC_PI_2]));
        0.45 * self.arm.reach() * s2
    }

    /// Where the head of the unit force arrow is drawn (and grabbed).
    pub fn force_head(&self) -> Vec2 {
        let f = self.force();
        self.joints()[2] + v2(f.x, f.y) * self.force_scale()
    }

    /// Move the tip to p by inverse kinematics on the current branch. Beyond the reach the arm stretches straight
    /// toward p (θ2 = 0 exactly); inside the inner radius |L1 − L2| it folds (θ2 = 180°).
    pub fn move_tip_to(&mut self, p: Vec2) -> bool {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return false;
        }
        let [l1, l2] = self.lengths();
        let d = norm(p);
        if d >= l1 + l2 {
            self.q = T2::new(atan2(p.y, p.x), 0.0);
            return true;
        }
        if d <= (l1 - l2).abs() {
            let th1 = if d < 1e-12 {
                self.q.th1()
            } else if l1 >= l2 {
                atan2(p.y, p.x)
            } else {
                atan2(p.y, p.x) + PI
            };
            self.q = T2::new(th1, PI);
            return true;
        }
        match self.arm.ik2(p) {
            Some([up, down]) => {
                self.q = if self.elbow_up { up } else { down };
                true
            }
            None => false,
        }
    }

    /// Switch to the other inverse-kinematics branch, keeping the tip (straight and folded arms have only one).
    pub fn toggle_elbow(&mut self) {
        self.elbow_up = !self.elbow_up;
        if is_singular(&self.jacobian(), self.singular_tol()) {
            return;
        }
        let tip = self.joints()[2];
        if let Some([up, down]) = self.arm.ik2(tip) {
            self.q = if self.elbow_up { up } else { down };
        }
    }

    /// What is under world point p (slack: a few pixels in metres).
    pub fn hit(&self, p: Vec2, slack: f64) -> LensGrab {
        let [base, elbow, tip] = self.joints();
        if self.transpose && norm(p - self.force_head()) <= 1.6 * slack {
            return LensGrab::Force;
        }
        if norm(p - tip) <= 1.6 * slack {
            return LensGrab::Tip;
        }
        if norm(p - elbow) <= 1.6 * slack {
            return LensGrab::Elbow;
        }
        let near = |a: Vec2, b: Vec2| cspace::math::point_segment_dist_sq(p, a, b) <= slack * slack;
        if near(elbow, tip) {
            LensGrab::Link2
        } else if near(base, elbow) && norm(p - base) > slack {
            LensGrab::Elbow
        } else {
            LensGrab::None
        }
    }

    /// A pointer went down on the workspace.
    pub fn down(&mut self, p: Vec2, slack: f64) -> LensGrab {
        self.grab = self.hit(p, slack);
        self.grab
    }

    /// The pointer moved while holding something on the workspace. True when q or the force changed.
    pub fn drag(&mut self, p: Vec2) -> bool {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return false;
        }
        let [base, elbow, tip] = self.joints();
        match self.grab {
            LensGrab::Tip => self.move_tip_to(p),
            LensGrab::Elbow => {
                let d = p - base;
                if norm(d) < 1e-9 {
                    return false;
                }
                self.set_q(T2::new(atan2(d.y, d.x), self.q.th2()));
                true
            }
            LensGrab::Link2 => {
                let d = p - elbow;
                if norm(d) < 1e-9 {
                    return false;
                }
                self.set_q(T2::new(self.q.th1(), atan2(d.y, d.x) - self.q.th1()));
                true
            }
            LensGrab::Force => {
                let d = p - tip;
                if norm(d) < 1e-9 {
                    return false;
                }
                self.set_force_angle(atan2(d.y, d.x))
            }
            LensGrab::Chart | LensGrab::None => false,
        }
    }

    pub fn release(&mut self) {
        self.grab = LensGrab::None;
    }

    /// n points of the velocity ellipse around the tip: tip + k J (cos t, sin t), k = [`Self::velocity_scale`].
    pub fn velocity_ellipse_points(&self, n: usize) -> Vec<Vec2> {
        let j = self.jacobian();
        let tip = self.joints()[2];
        let k = self.velocity_scale();
        (0..n)
            .map(|i| {
                let t = TAU * i as f64 / n as f64;
                tip + j * Vector2::new(cos(t), sin(t)) * k
            })
            .collect()
    }

    /// The readout.
    pub fn readout(&self) -> LensReadout {
        let j = self.jacobian();
        let [l1, l2] = self.lengths();
        let [_, elbow, tip] = self.joints();
        let d = det(&j);
        let (s1, s2) = singular_values(&j);
        let (_, _, angle) = velocity_ellipse(&j);
        let singular = is_singular(&j, self.singular_tol());
        let kind = singular.then(|| {
            if cos(self.q.th2()) > 0.0 {
                "straight".to_string()
            } else {
                "folded".to_string()
            }
        });
        let ratio = (s2 > 0.0).then(|| s1 / s2);
        let near = !singular && ratio.is_none_or(|r| r > NEAR_RATIO);
        let straightish = cos(self.q.th2()) > 0.0;
        let status = match (&kind, near) {
            (Some(k), _) => {
                format!("singular: the arm is {k}, motion along the arm is impossible")
            }
            (None, true) => format!(
                "nearly singular: the arm is almost {}, the tip can hardly move along the arm (σ2 is {:.1} % of σ1)",
                if straightish { "straight" } else { "folded" },
                100.0 * s2 / s1
            ),
            (None, false) => "not singular: the tip can move in every direction".to_string(),
        };
        let qd = Vector2::new(self.qdot[0], self.qdot[1]);
        let v = j * qd;
        let f = self.force();
        let tau = torques(&j, f);
        LensReadout {
            q: [deg9(self.q.th1()), deg9(self.q.th2())],
            lengths: [l1, l2],
            elbow_up: self.elbow_up,
            elbow: [elbow.x, elbow.y],
            tip: [tip.x, tip.y],
            j: [[j[(0, 0)], j[(0, 1)]], [j[(1, 0)], j[(1, 1)]]],
            columns: [[j[(0, 0)], j[(1, 0)]], [j[(0, 1)], j[(1, 1)]]],
            det: d,
            l1l2_sin_theta2: l1 * l2 * sin(self.q.th2()),
            sigma1: s1,
            sigma2: s2,
            ratio,
            manipulability: d.abs(),
            ellipse_angle_deg: deg(angle),
            singular,
            singular_kind: kind,
            near_singular: near,
            status,
            qdot: self.qdot,
            tip_velocity: [v.x, v.y],
            transpose: self.transpose,
            force: [f.x, f.y],
            force_angle_deg: deg9(self.force_angle),
            torques: [tau.x, tau.y],
            power: [tau.dot(&qd), f.dot(&v)],
            force_ellipse: ForceEllipse {
                long: (s2 > 0.0).then(|| 1.0 / s2),
                short: 1.0 / s1,
                angle_deg: deg(angle + FRAC_PI_2),
            },
            velocity_scale: self.velocity_scale(),
            force_scale: self.force_scale(),
        }
    }
}

fn lengths_msg(s: &str) -> String {
    format!(
        "lengths \"{s}\" is not accepted; give a JSON pair of two positive link lengths in metres (at most {LENGTH_MAX}), such as [1, 1]"
    )
}

// ---------------------------------------------------------------------------------------------------------------
// The handle.

const TEAL_CSS: &str = "#0f766e";
const TEAL_FILL: &str = "rgba(15, 118, 110, 0.12)";
const COL1_CSS: &str = "#c2410c";
const COL2_CSS: &str = "#a21caf";
const FORCE_CSS: &str = "#6d28d9";
const SINGULAR_CSS: &str = "#b91c1c";
const MUTED_CSS: &str = "#6b7280";

/// The Jacobian Lens handle.
#[wasm_bindgen]
pub struct Lens {
    model: LensModel,
    ws: View,
    chart: Chart,
    dpr: f64,
}

impl Default for Lens {
    fn default() -> Self {
        Self::new()
    }
}

impl Lens {
    /// The model (native tests use it).
    pub fn model(&self) -> &LensModel {
        &self.model
    }
    fn fit_view(&mut self, w: f64, h: f64) {
        let reach = self.model.arm().reach();
        self.ws = View::new(w, h, 0.0, 0.0, reach * 1.25);
    }
    fn slack(&self) -> f64 {
        8.0 / self.ws.scale()
    }
}

#[wasm_bindgen]
impl Lens {
    /// A Lens on the `jacobian` preset: L1 = L2 = 1 at q = (45°, 90°).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Lens {
        let mut l = Lens {
            model: LensModel::new(),
            ws: View::new(300.0, 300.0, 0.0, 0.0, 2.0),
            chart: Chart::new(200.0, 200.0),
            dpr: 1.0,
        };
        l.fit_view(300.0, 300.0);
        l
    }

    /// The `lengths` attribute (a JSON pair); on error the previous arm stays.
    #[wasm_bindgen(js_name = setLengths)]
    pub fn set_lengths(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_lengths_text(text).map_err(js_err)?;
        let (w, h) = (self.ws.w, self.ws.h);
        self.fit_view(w, h);
        Ok(())
    }

    /// The `theta1` attribute (degrees, as text).
    #[wasm_bindgen(js_name = setTheta1)]
    pub fn set_theta1(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_theta_text(0, text).map_err(js_err)
    }

    /// The `theta2` attribute (degrees, as text).
    #[wasm_bindgen(js_name = setTheta2)]
    pub fn set_theta2(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_theta_text(1, text).map_err(js_err)
    }

    /// Set q in degrees.
    #[wasm_bindgen(js_name = setQDeg)]
    pub fn set_q_deg(&mut self, a: f64, b: f64) -> Result<(), JsError> {
        self.model.set_q_deg(a, b).map_err(js_err)
    }

    /// The `transpose` attribute's value (`undefined`/`null` when absent).
    #[wasm_bindgen(js_name = setTranspose)]
    pub fn set_transpose(&mut self, value: Option<String>) -> Result<(), JsError> {
        self.model
            .set_transpose_text(value.as_deref())
            .map_err(js_err)
    }

    /// The `qdot` attribute (a JSON pair, rad/s).
    #[wasm_bindgen(js_name = setQdotText)]
    pub fn set_qdot_text(&mut self, text: &str) -> Result<(), JsError> {
        self.model.set_qdot_text(text).map_err(js_err)
    }

    /// q̇ from the two number inputs (rad/s).
    #[wasm_bindgen(js_name = setQdot)]
    pub fn set_qdot(&mut self, a: f64, b: f64) -> Result<(), JsError> {
        self.model.set_qdot(a, b).map_err(js_err)
    }

    /// The direction of the unit tip force, degrees.
    #[wasm_bindgen(js_name = setForceAngleDeg)]
    pub fn set_force_angle_deg(&mut self, d: f64) -> bool {
        self.model.set_force_angle(rad(d))
    }

    /// Step q by whole degrees (arrow keys).
    #[wasm_bindgen(js_name = nudgeDeg)]
    pub fn nudge_deg(&mut self, d1: f64, d2: f64) {
        self.model.nudge_deg(d1, d2);
    }

    #[wasm_bindgen(js_name = toggleElbow)]
    pub fn toggle_elbow(&mut self) {
        self.model.toggle_elbow();
    }

    /// The readout as a plain object (camelCase keys; missing values are null).
    pub fn readout(&self) -> Result<JsValue, JsError> {
        let ser = serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true);
        self.model.readout().serialize(&ser).map_err(js_err)
    }

    /// Canvas sizes in CSS pixels and the device pixel ratio.
    pub fn resize(&mut self, ws_w: f64, ws_h: f64, chart_w: f64, chart_h: f64, dpr: f64) {
        self.fit_view(ws_w.max(1.0), ws_h.max(1.0));
        self.chart = Chart::new(chart_w.max(1.0), chart_h.max(1.0));
        self.dpr = crate::canvas::sane_dpr(dpr);
    }

    /// What a workspace point (CSS px) would grab: "tip", "elbow", "link2", "force" or "none" (for the cursor).
    #[wasm_bindgen(js_name = hitTest)]
    pub fn hit_test(&self, x: f64, y: f64) -> String {
        let (wx, wy) = self.ws.to_world(x, y);
        self.model.hit(v2(wx, wy), self.slack()).name().into()
    }

    /// Pointer down on the workspace; returns what it grabbed.
    #[wasm_bindgen(js_name = workspaceDown)]
    pub fn workspace_down(&mut self, x: f64, y: f64) -> String {
        let (wx, wy) = self.ws.to_world(x, y);
        let slack = self.slack();
        self.model.down(v2(wx, wy), slack).name().into()
    }

    /// Pointer moved while dragging on the workspace. True when the widget must repaint.
    #[wasm_bindgen(js_name = workspaceMove)]
    pub fn workspace_move(&mut self, x: f64, y: f64) -> bool {
        let (wx, wy) = self.ws.to_world(x, y);
        self.model.drag(v2(wx, wy))
    }

    /// Pointer down on the chart: q jumps there (whole degrees). False outside the square.
    #[wasm_bindgen(js_name = chartDown)]
    pub fn chart_down(&mut self, x: f64, y: f64) -> bool {
        match self.chart.to_deg(x, y) {
            Some((a, b)) => {
                self.model.grab = LensGrab::Chart;
                self.model.set_q(chart_q(a, b));
                true
            }
            None => false,
        }
    }

    /// Pointer moved while dragging on the chart (clamped to the square).
    #[wasm_bindgen(js_name = chartMove)]
    pub fn chart_move(&mut self, x: f64, y: f64) -> bool {
        if self.model.grab != LensGrab::Chart {
            return false;
        }
        let c = self.chart;
        let px = x.clamp(c.left, c.left + c.size);
        let py = y.clamp(c.top, c.top + c.size);
        match c.to_deg(px, py) {
            Some((a, b)) => {
                self.model.set_q(chart_q(a, b));
                true
            }
            None => false,
        }
    }

    /// Pointer released (anywhere).
    pub fn release(&mut self) {
        self.model.release();
    }

    /// A world point (metres) in workspace CSS pixels: [x, y].
    #[wasm_bindgen(js_name = worldToScreen)]
    pub fn world_to_screen(&self, x: f64, y: f64) -> Vec<f64> {
        let (a, b) = self.ws.to_screen(x, y);
        vec![a, b]
    }

    /// A configuration (degrees) in chart CSS pixels: [x, y].
    #[wasm_bindgen(js_name = chartToScreen)]
    pub fn chart_to_screen(&self, d1: f64, d2: f64) -> Vec<f64> {
        let (a, b) = self.chart.to_screen(d1, d2);
        vec![a, b]
    }

    /// Where the head of the force arrow is, in workspace CSS pixels.
    #[wasm_bindgen(js_name = forceHeadScreen)]
    pub fn force_head_screen(&self) -> Vec<f64> {
        let p = self.model.force_head();
        self.world_to_screen(p.x, p.y)
    }

    /// Paint both canvases.
    pub fn paint(&self, ws: &Ctx, chart: &Ctx) -> Result<(), JsError> {
        self.paint_workspace(ws)
            .map_err(|e| JsError::new(&format!("{e:?}")))?;
        self.paint_chart(chart)
            .map_err(|e| JsError::new(&format!("{e:?}")))
    }
}

/// The configuration a chart point picks: whole degrees, with θ2 pulled onto a singular line within 1.5° of it
/// (a chart pixel is more than a degree, so the lines would otherwise be hard to hit; the arrow keys reach ±1°).
pub fn chart_q(d1: f64, d2: f64) -> T2 {
    let b = if d2.abs() < 1.5 {
        0.0
    } else if d2.abs() > 178.5 {
        -180.0
    } else {
        round(d2)
    };
    T2::from_deg(round(d1), b)
}

type R = Result<(), JsValue>;

fn dash(ctx: &Ctx, on: f64, off: f64) -> R {
    ctx.set_line_dash(&js_sys::Array::of2(&on.into(), &off.into()))
}
fn no_dash(ctx: &Ctx) -> R {
    ctx.set_line_dash(&js_sys::Array::new())
}

/// An arrow between two screen points with a head of `head` pixels.
fn arrow(ctx: &Ctx, a: (f64, f64), b: (f64, f64), color: &str, width: f64, head: f64) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt();
    ctx.set_stroke_style_str(color);
    ctx.set_fill_style_str(color);
    ctx.set_line_width(width);
    ctx.begin_path();
    ctx.move_to(a.0, a.1);
    ctx.line_to(b.0, b.1);
    ctx.stroke();
    if len < 1.0 {
        return;
    }
    let (ux, uy) = (dx / len, dy / len);
    let h = head.min(len * 0.6);
    ctx.begin_path();
    ctx.move_to(b.0, b.1);
    ctx.line_to(b.0 - h * ux + 0.45 * h * uy, b.1 - h * uy - 0.45 * h * ux);
    ctx.line_to(b.0 - h * ux - 0.45 * h * uy, b.1 - h * uy + 0.45 * h * ux);
    ctx.close_path();
    ctx.fill();
}

/// A label with a white halo so it stays legible over the drawing.
/// Kept inside a canvas `w` CSS pixels wide, whatever the current text alignment.
fn label(ctx: &Ctx, text: &str, x: f64, y: f64, color: &str, w: f64) -> R {
    let tw = ctx.measure_text(text)?.width();
    let align = ctx.text_align();
    let left = match align.as_str() {
        "center" => x - tw / 2.0,
        "right" | "end" => x - tw,
        _ => x,
    };
    let left = left.clamp(3.0, (w - 3.0 - tw).max(3.0));
    ctx.set_text_align("left");
    ctx.set_line_width(3.5);
    ctx.set_stroke_style_str("rgba(255, 255, 255, 0.9)");
    ctx.set_line_join("round");
    ctx.stroke_text(text, left, y)?;
    ctx.set_fill_style_str(color);
    ctx.fill_text(text, left, y)?;
    ctx.set_text_align(&align);
    Ok(())
}

impl Lens {
    fn s(&self, p: Vec2) -> (f64, f64) {
        self.ws.to_screen(p.x, p.y)
    }

    fn polyline(&self, ctx: &Ctx, pts: &[Vec2], close: bool) {
        ctx.begin_path();
        for (k, p) in pts.iter().enumerate() {
            let (x, y) = self.s(*p);
            if k == 0 {
                ctx.move_to(x, y);
            } else {
                ctx.line_to(x, y);
            }
        }
        if close {
            ctx.close_path();
        }
    }

    /// A torque arc about joint c starting at world heading a0: its sweep is proportional to τ (counterclockwise
    /// positive), with an arrowhead at the end and the value beside it.
    fn torque_arc(&self, ctx: &Ctx, c: Vec2, a0: f64, tau: f64, r: f64, name: &str) -> R {
        let reach = self.model.arm().reach();
        let sweep = (tau / reach).clamp(-1.0, 1.0) * 1.6 * PI;
        let (cx, cy) = self.s(c);
        let at = |a: f64| (cx + r * cos(a), cy - r * sin(a));
        ctx.set_stroke_style_str(FORCE_CSS);
        ctx.set_line_width(3.0);
        ctx.begin_path();
        let n = 40;
        for i in 0..=n {
            let (x, y) = at(a0 + sweep * i as f64 / n as f64);
            if i == 0 {
                ctx.move_to(x, y);
            } else {
                ctx.line_to(x, y);
            }
        }
        ctx.stroke();
        let a1 = a0 + sweep;
        if sweep.abs() > 0.05 {
            let (ex, ey) = at(a1);
            let sg = sweep.signum();
            // Screen tangent of a counterclockwise (world) turn at angle a: (−sin a, −cos a).
            let (tx, ty) = (-sg * sin(a1), -sg * cos(a1));
            arrow(
                ctx,
                (ex - 9.0 * tx, ey - 9.0 * ty),
                (ex, ey),
                FORCE_CSS,
                3.0,
                10.0,
            );
        }
        let (lx, ly) = at(a0 + sweep / 2.0 + PI);
        let (lx, ly) = (cx + 1.9 * (lx - cx), cy + 1.9 * (ly - cy));
        ctx.set_text_align("center");
        label(
            ctx,
            &format!("{name} = {tau:.3}"),
            lx,
            ly + 4.0,
            FORCE_CSS,
            self.ws.w,
        )
    }

    fn paint_workspace(&self, ctx: &Ctx) -> R {
        let (w, h, dpr) = (self.ws.w, self.ws.h, self.dpr);
        let m = &self.model;
        let r = m.readout();
        ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
        ctx.set_global_alpha(1.0);
        ctx.set_fill_style_str("#ffffff");
        ctx.fill_rect(0.0, 0.0, w, h);
        let s = self.ws.scale();
        // Half-metre grid.
        ctx.set_stroke_style_str(GRID_CSS);
        ctx.set_line_width(1.0);
        let half = self.ws.half;
        let step = if half > 6.0 { (half / 6.0).ceil() } else { 0.5 };
        let mut g = -(half / step).floor() * step;
        while g <= half + 1e-9 {
            let (x, _) = self.ws.to_screen(g, 0.0);
            let (_, y) = self.ws.to_screen(0.0, g);
            ctx.begin_path();
            ctx.move_to(x, 0.0);
            ctx.line_to(x, h);
            ctx.move_to(0.0, y);
            ctx.line_to(w, y);
            ctx.stroke();
            g += step;
        }
        // The workspace annulus: where the tip can be.
        let [l1, l2] = m.lengths();
        let (cx, cy) = self.ws.to_screen(0.0, 0.0);
        ctx.set_stroke_style_str("rgba(37, 99, 235, 0.4)");
        dash(ctx, 3.0, 4.0)?;
        for rad_ in [l1 + l2, (l1 - l2).abs()] {
            if rad_ * s > 1.0 {
                ctx.begin_path();
                ctx.arc(cx, cy, rad_ * s, 0.0, TAU)?;
                ctx.stroke();
            }
        }
        no_dash(ctx)?;
        let [base, elbow, tip] = m.joints();
        let (tx, ty) = self.s(tip);
        let j = m.jacobian();
        let (s1, s2, ang) = velocity_ellipse(&j);
        let (u1, u2) = (unit(ang), unit(ang + FRAC_PI_2));
        ctx.set_font("12px system-ui, sans-serif");
        // The force ellipse (Jᵀ mode): {f : ‖Jᵀ f‖ = 1}, long axis 1/σ2 along u2, capped off-canvas.
        if m.transpose {
            let kf = m.force_scale();
            let cap = 3.0 * half;
            let a = (kf / s1).min(cap);
            let b = if s2 > 0.0 { (kf / s2).min(cap) } else { cap };
            let pts: Vec<Vec2> = (0..120)
                .map(|i| {
                    let t = TAU * i as f64 / 120.0;
                    tip + u1 * (a * cos(t)) + u2 * (b * sin(t))
                })
                .collect();
            self.polyline(ctx, &pts, true);
            ctx.set_fill_style_str("rgba(109, 40, 217, 0.06)");
            ctx.fill();
            ctx.set_stroke_style_str(FORCE_CSS);
            ctx.set_line_width(1.5);
            dash(ctx, 7.0, 5.0)?;
            ctx.stroke();
            no_dash(ctx)?;
        }
        // The velocity ellipse: the image of the unit circle of joint speeds under J.
        let k = m.velocity_scale();
        let pts = m.velocity_ellipse_points(120);
        self.polyline(ctx, &pts, true);
        ctx.set_fill_style_str(TEAL_FILL);
        ctx.fill();
        ctx.set_stroke_style_str(TEAL_CSS);
        ctx.set_line_width(2.0);
        ctx.stroke();
        // Its semi-axes σ1 (solid) and σ2 (dashed), labelled.
        ctx.set_line_width(1.5);
        // A σ2 axis too short to carry its own label (near a singularity) shares σ1's.
        let thin = s2 * k * s < 10.0;
        // Each σ label goes at the end of its axis farther from what else is drawn there: the column arrow heads,
        // link 2 arriving at the tip, the force head, and the label placed before it.
        let mut avoid: Vec<(f64, f64)> = vec![
            self.s(tip + Vector2::new(j[(0, 0)], j[(1, 0)]) * k),
            self.s(tip + Vector2::new(j[(0, 1)], j[(1, 1)]) * k),
        ];
        let l2 = elbow - tip;
        if norm(l2) > 1e-12 {
            avoid.push(self.s(tip + l2 * (30.0 / s / norm(l2)).min(1.0)));
        }
        if m.transpose {
            avoid.push(self.s(m.force_head()));
        }
        let clear = |p: (f64, f64), avoid: &[(f64, f64)]| {
            avoid
                .iter()
                .map(|a| (a.0 - p.0).hypot(a.1 - p.1))
                .fold(f64::INFINITY, f64::min)
        };
        for (u, sg, name, dashed) in [(u1, s1, "σ1", false), (u2, s2, "σ2", true)] {
            let text = match (dashed, thin) {
                (false, true) => format!("σ1 = {s1:.3}, σ2 = {s2:.3}"),
                (true, true) => String::new(),
                _ => format!("{name} = {sg:.3}"),
            };
            let (ax, ay) = self.s(tip - u * (sg * k));
            let (bx, by) = self.s(tip + u * (sg * k));
            if dashed {
                dash(ctx, 4.0, 3.0)?;
            }
            ctx.set_stroke_style_str(TEAL_CSS);
            ctx.begin_path();
            ctx.move_to(ax, ay);
            ctx.line_to(bx, by);
            ctx.stroke();
            no_dash(ctx)?;
            // Pushed out along the axis and aligned away from the ellipse.
            let plus = clear((bx, by), &avoid) >= clear((ax, ay), &avoid) - 1e-9;
            let (ex, ey, dir) = if plus { (bx, by, u) } else { (ax, ay, -u) };
            avoid.push((ex, ey));
            ctx.set_text_align(if dir.x > 0.3 {
                "left"
            } else if dir.x < -0.3 {
                "right"
            } else {
                "center"
            });
            let off = if dir.x.abs() > 0.3 { 8.0 } else { 14.0 };
            let (ox, oy) = (dir.x * off, -dir.y * off + 4.0);
            if !text.is_empty() {
                label(ctx, &text, ex + ox, ey + oy, TEAL_CSS, w)?;
            }
        }
        // The arm.
        ctx.set_line_cap("round");
        ctx.set_line_join("round");
        ctx.set_stroke_style_str(if r.singular { SINGULAR_CSS } else { ROBOT_CSS });
        ctx.set_line_width(6.0);
        self.polyline(ctx, &[base, elbow, tip], false);
        ctx.stroke();
        for (p, rr) in [(elbow, 6.0), (tip, 7.0)] {
            let (x, y) = self.s(p);
            ctx.begin_path();
            ctx.arc(x, y, rr, 0.0, TAU)?;
            ctx.set_fill_style_str("#ffffff");
            ctx.fill();
            ctx.set_stroke_style_str(INK_CSS);
            ctx.set_line_width(2.0);
            ctx.stroke();
        }
        ctx.set_fill_style_str(INK_CSS);
        ctx.fill_rect(cx - 6.0, cy - 6.0, 12.0, 12.0);
        // The columns of J at the tip: what each joint alone does at 1 rad/s. The tip velocity J q̇ for the
        // chosen q̇ is drawn too; when it coincides with a column, that column's label says so.
        let v = Vector2::new(r.tip_velocity[0], r.tip_velocity[1]);
        let cols = [
            (Vector2::new(j[(0, 0)], j[(1, 0)]), COL1_CSS, "J·e1"),
            (Vector2::new(j[(0, 1)], j[(1, 1)]), COL2_CSS, "J·e2"),
        ];
        let mut v_named = false;
        let (c1, c2) = (cols[0].0, cols[1].0);
        // Nearly parallel columns (close to a singularity) would put both labels in one place.
        let parallel = (c1.x * c2.y - c1.y * c2.x).abs() < 0.4 * c1.norm() * c2.norm();
        for (idx, (c, color, name)) in cols.into_iter().enumerate() {
            let (ex, ey) = self.s(tip + c * k);
            arrow(ctx, (tx, ty), (ex, ey), color, 2.5, 11.0);
            let same = (v - c).norm() * k * s < 1.0;
            v_named |= same;
            let n = c.norm();
            if n * k * s < 2.0 {
                continue;
            }
            // Just beyond the arrow head, along the arrow; column 2 steps aside when the columns are parallel.
            let (ax, ay) = (c.x / n, -c.y / n);
            ctx.set_text_align(if ax > 0.3 {
                "left"
            } else if ax < -0.3 {
                "right"
            } else {
                "center"
            });
            let lift = if ax.abs() <= 0.3 { 6.0 * ay } else { 0.0 };
            let (mut lx, mut ly) = (ex + 8.0 * ax, ey + 8.0 * ay + 4.0 + lift);
            if parallel && idx == 1 {
                lx += 16.0 * ay;
                ly -= 16.0 * ax;
            }
            let text = if same {
                format!("{name} = ẋ")
            } else {
                name.to_string()
            };
            label(ctx, &text, lx, ly, color, w)?;
        }
        if v.norm() * k * s > 2.0 {
            let (ex, ey) = self.s(tip + v * k);
            dash(ctx, 5.0, 3.0)?;
            arrow(ctx, (tx, ty), (ex, ey), INK_CSS, 1.5, 9.0);
            no_dash(ctx)?;
            if !v_named {
                let n = v.norm();
                ctx.set_text_align(if v.x >= 0.0 { "left" } else { "right" });
                label(
                    ctx,
                    "ẋ = J q̇",
                    ex + 7.0 * v.x / n,
                    ey - 7.0 * v.y / n + 4.0,
                    INK_CSS,
                    w,
                )?;
            }
        }
        // Jᵀ mode: the unit force and the torques that balance it.
        if m.transpose {
            let head = m.force_head();
            let (hx, hy) = self.s(head);
            arrow(ctx, (tx, ty), (hx, hy), FORCE_CSS, 3.0, 12.0);
            ctx.begin_path();
            ctx.arc(hx, hy, 7.0, 0.0, TAU)?;
            ctx.set_fill_style_str("#ffffff");
            ctx.fill();
            ctx.set_stroke_style_str(FORCE_CSS);
            ctx.set_line_width(2.0);
            ctx.stroke();
            let f = m.force();
            ctx.set_text_align(if f.x >= 0.0 { "left" } else { "right" });
            label(
                ctx,
                "f (1 N)",
                hx + 10.0 * f.x,
                hy - 10.0 * f.y - 8.0,
                FORCE_CSS,
                w,
            )?;
            let th = m.q();
            self.torque_arc(ctx, base, th.th1(), r.torques[0], 26.0, "τ1")?;
            self.torque_arc(ctx, elbow, th.th1() + th.th2(), r.torques[1], 20.0, "τ2")?;
        }
        // Status line and scale.
        ctx.set_text_align("left");
        ctx.set_font("600 13px system-ui, sans-serif");
        let (text, color) = match (r.singular, r.near_singular) {
            (true, _) => (
                format!(
                    "singular: the arm is {}",
                    r.singular_kind.as_deref().unwrap_or("")
                ),
                SINGULAR_CSS,
            ),
            (false, true) => ("nearly singular".to_string(), SINGULAR_CSS),
            _ => (format!("det J = {:.3}", r.det), INK_CSS),
        };
        label(ctx, &text, 10.0, 20.0, color, w)?;
        ctx.set_font("12px system-ui, sans-serif");
        let mut legend = format!("grid {step} m · ellipse: 1 m/s drawn as {:.2} m", k);
        if m.transpose {
            legend.push_str(&format!(" · force: 1 N drawn as {:.2} m", m.force_scale()));
        }
        label(ctx, &legend, 10.0, h - 10.0, MUTED_CSS, w)?;
        Ok(())
    }

    fn paint_chart(&self, ctx: &Ctx) -> R {
        let (w, h, dpr) = (self.chart.w, self.chart.h, self.dpr);
        let ch = self.chart;
        let m = &self.model;
        ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
        ctx.set_global_alpha(1.0);
        ctx.set_fill_style_str("#ffffff");
        ctx.fill_rect(0.0, 0.0, w, h);
        // Bands shaded by how far from singular each θ2 is: 1 − |det J| / max |det J| (det J depends on θ2 only).
        let [l1, l2] = m.lengths();
        let bands = 90;
        for b in 0..bands {
            let d0 = -180.0 + 360.0 * b as f64 / bands as f64;
            let d1 = d0 + 360.0 / bands as f64;
            let mid = rad(0.5 * (d0 + d1));
            let man = det(&jacobian2(m.arm(), [0.0, mid])).abs() / (l1 * l2);
            let a = 0.4 * (1.0 - man).powi(3);
            let (_, y0) = ch.to_screen(0.0, d1);
            let (_, y1) = ch.to_screen(0.0, d0);
            ctx.set_fill_style_str(&format!("rgba(185, 28, 28, {a:.3})"));
            ctx.fill_rect(ch.left, y0, ch.size, y1 - y0);
        }
        // Frame and ticks.
        ctx.set_stroke_style_str(INK_CSS);
        ctx.set_line_width(1.0);
        ctx.stroke_rect(ch.left, ch.top, ch.size, ch.size);
        ctx.set_font("11px system-ui, sans-serif");
        ctx.set_fill_style_str(INK_CSS);
        for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
            let (x, _) = ch.to_screen(d, 0.0);
            ctx.set_text_align("center");
            ctx.fill_text(&format!("{d}°"), x, ch.top + ch.size + 14.0)?;
            let (_, y) = ch.to_screen(0.0, d);
            ctx.set_text_align("right");
            ctx.fill_text(&format!("{d}"), ch.left - 4.0, y + 4.0)?;
        }
        ctx.set_text_align("center");
        ctx.fill_text("θ1 →", ch.left + ch.size / 2.0, ch.top + ch.size + 26.0)?;
        ctx.save();
        ctx.translate(9.0, ch.top + ch.size / 2.0)?;
        ctx.rotate(-PI / 2.0)?;
        ctx.fill_text("θ2 →", 0.0, 0.0)?;
        ctx.restore();
        // The singular lines: θ2 = 0 (straight) and θ2 = ±180° (folded, the top and bottom edges, glued).
        ctx.set_stroke_style_str(SINGULAR_CSS);
        ctx.set_line_width(2.5);
        for d in [0.0, 180.0, -180.0] {
            let (_, y) = ch.to_screen(0.0, d);
            ctx.begin_path();
            ctx.move_to(ch.left, y);
            ctx.line_to(ch.left + ch.size, y);
            ctx.stroke();
        }
        ctx.set_text_align("left");
        let (_, y0) = ch.to_screen(0.0, 0.0);
        label(
            ctx,
            "θ2 = 0: straight",
            ch.left + 4.0,
            y0 - 5.0,
            SINGULAR_CSS,
            w,
        )?;
        label(
            ctx,
            "θ2 = ±180°: folded",
            ch.left + 4.0,
            ch.top + 14.0,
            SINGULAR_CSS,
            w,
        )?;
        // q.
        let r = m.readout();
        let (x, y) = ch.to_screen(r.q[0], r.q[1]);
        ctx.set_stroke_style_str(ROBOT_CSS);
        ctx.set_line_width(1.0);
        ctx.begin_path();
        ctx.move_to(x - 9.0, y);
        ctx.line_to(x + 9.0, y);
        ctx.move_to(x, y - 9.0);
        ctx.line_to(x, y + 9.0);
        ctx.stroke();
        ctx.begin_path();
        ctx.arc(x, y, 5.0, 0.0, TAU)?;
        ctx.set_fill_style_str(if r.singular { SINGULAR_CSS } else { ROBOT_CSS });
        ctx.fill();
        ctx.set_stroke_style_str("#ffffff");
        ctx.set_line_width(1.5);
        ctx.stroke();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cspace::rng::SplitMix64;

    fn close(a: f64, b: f64, tol: f64, what: &str) {
        assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
    }

    #[test]
    fn choset_example_at_45_90() {
        let m = LensModel::new();
        let r = m.readout();
        assert_eq!(r.q, [45.0, 90.0]);
        let s = core::f64::consts::SQRT_2;
        let want = [[-s, -s / 2.0], [0.0, -s / 2.0]];
        for (row, want_row) in r.j.iter().zip(want) {
            for (x, w) in row.iter().zip(want_row) {
                close(*x, w, 1e-12, "J");
            }
        }
        close(r.det, 1.0, 1e-12, "det");
        close(r.l1l2_sin_theta2, 1.0, 1e-12, "L1 L2 sin θ2");
        assert_eq!(r.qdot, [1.0, 0.0]);
        close(r.tip_velocity[0], -s, 1e-12, "ẋ");
        close(r.tip_velocity[1], 0.0, 1e-12, "ẏ");
        assert!(!r.singular && !r.near_singular);
        assert!(r.status.starts_with("not singular"));
    }

    #[test]
    fn ten_degrees_gives_ratio_28_6_for_any_theta1() {
        let mut m = LensModel::new();
        for t1 in [-170.0, -90.0, 0.0, 33.0, 45.0, 120.0, 179.0] {
            m.set_q_deg(t1, 10.0).unwrap();
            let r = m.readout();
            assert_eq!(format!("{:.3}", r.sigma1), "2.228", "σ1 at θ1 = {t1}");
            assert_eq!(format!("{:.3}", r.sigma2), "0.078", "σ2 at θ1 = {t1}");
            assert_eq!(
                format!("{:.1}", r.ratio.unwrap()),
                "28.6",
                "ratio at θ1 = {t1}"
            );
            close(r.sigma1 * r.sigma2, rad(10.0).sin(), 1e-12, "σ1σ2");
            close(
                r.sigma1 * r.sigma1 + r.sigma2 * r.sigma2,
                4.9696,
                5e-5,
                "σ1²+σ2²",
            );
            assert!(r.near_singular && !r.singular);
        }
    }

    #[test]
    fn det_is_l1_l2_sin_theta2_on_seeded_arms() {
        let mut rng = SplitMix64::new(7);
        let mut m = LensModel::new();
        for _ in 0..500 {
            let (l1, l2) = (rng.range(0.1, 3.0), rng.range(0.1, 3.0));
            m.set_lengths(l1, l2).unwrap();
            m.set_q(T2::new(rng.range(-PI, PI), rng.range(-PI, PI)));
            let r = m.readout();
            close(
                r.det,
                l1 * l2 * sin(m.q().th2()),
                1e-12 * (1.0 + l1 * l2),
                "det",
            );
            close(r.det, r.l1l2_sin_theta2, 1e-12 * (1.0 + l1 * l2), "beside");
            close(r.sigma1 * r.sigma2, r.manipulability, 1e-9, "σ1σ2 = |det|");
            assert!(r.sigma1 >= r.sigma2);
        }
    }

    #[test]
    fn singular_exactly_when_sin_theta2_is_zero() {
        let mut m = LensModel::new();
        for (t2, kind) in [(0.0, "straight"), (180.0, "folded"), (-180.0, "folded")] {
            m.set_q_deg(37.0, t2).unwrap();
            let r = m.readout();
            assert!(r.singular, "θ2 = {t2}");
            assert_eq!(r.singular_kind.as_deref(), Some(kind));
            assert_eq!(
                r.status,
                format!("singular: the arm is {kind}, motion along the arm is impossible")
            );
            assert!(r.sigma2 < 1e-12);
        }
        let mut rng = SplitMix64::new(11);
        for _ in 0..2000 {
            let t2 = rng.range(-PI, PI);
            m.set_q(T2::new(rng.range(-PI, PI), t2));
            let r = m.readout();
            assert_eq!(r.singular, sin(m.q().th2()).abs() <= 1e-12, "θ2 = {t2}");
        }
        // A microradian off the line is not singular.
        m.set_q(T2::new(0.3, 1e-6));
        assert!(!m.readout().singular && m.readout().near_singular);
    }

    #[test]
    fn torques_obey_the_power_identity() {
        let mut rng = SplitMix64::new(3);
        let mut m = LensModel::new();
        m.transpose = true;
        for _ in 0..500 {
            m.set_lengths(rng.range(0.2, 2.0), rng.range(0.2, 2.0))
                .unwrap();
            m.set_q(T2::new(rng.range(-PI, PI), rng.range(-PI, PI)));
            m.set_qdot(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0))
                .unwrap();
            m.set_force_angle(rng.range(-PI, PI));
            let r = m.readout();
            let j = m.jacobian();
            let f = m.force();
            let want = j.transpose() * f;
            close(r.torques[0], want.x, 1e-12, "τ1");
            close(r.torques[1], want.y, 1e-12, "τ2");
            close(r.power[0], r.power[1], 1e-9, "τ·q̇ = f·(J q̇)");
            close(norm(v2(r.force[0], r.force[1])), 1.0, 1e-12, "unit force");
        }
    }

    #[test]
    fn force_ellipse_long_axis_is_velocity_short_axis() {
        let mut m = LensModel::new();
        m.set_q_deg(20.0, 50.0).unwrap();
        let r = m.readout();
        let j = m.jacobian();
        let u_long = unit(rad(r.force_ellipse.angle_deg));
        let u_short = unit(rad(r.ellipse_angle_deg));
        // A force along the long axis needs the least torque: ‖Jᵀ u‖ = σ2.
        close(
            (j.transpose() * u_long).norm(),
            r.sigma2,
            1e-12,
            "‖Jᵀ u_long‖",
        );
        close(
            (j.transpose() * u_short).norm(),
            r.sigma1,
            1e-12,
            "‖Jᵀ u_short‖",
        );
        close(r.force_ellipse.long.unwrap(), 1.0 / r.sigma2, 1e-12, "1/σ2");
        assert!(r.force_ellipse.long.unwrap() > r.force_ellipse.short);
        m.set_q_deg(20.0, 0.0).unwrap();
        assert_eq!(m.readout().force_ellipse.long, None);
    }

    #[test]
    fn ellipse_points_are_the_image_of_the_unit_circle() {
        let m = LensModel::new();
        let r = m.readout();
        let tip = v2(r.tip[0], r.tip[1]);
        let k = m.velocity_scale();
        let mut lo = f64::INFINITY;
        let mut hi: f64 = 0.0;
        for p in m.velocity_ellipse_points(3600) {
            let d = norm(p - tip) / k;
            lo = lo.min(d);
            hi = hi.max(d);
        }
        close(hi, r.sigma1, 1e-5, "max radius σ1");
        close(lo, r.sigma2, 1e-5, "min radius σ2");
    }

    #[test]
    fn dragging_the_tip_outward_ends_straight_and_singular() {
        let mut m = LensModel::new();
        let tip = m.joints()[2];
        assert_eq!(m.down(tip, 0.05), LensGrab::Tip);
        let dir = tip / norm(tip);
        let mut last = m.readout().sigma2;
        for k in 1..=20 {
            let p = tip + dir * (0.04 * k as f64);
            assert!(m.drag(p));
            let r = m.readout();
            assert!(
                r.sigma2 <= last + 1e-12,
                "σ2 decreases: {} then {}",
                last,
                r.sigma2
            );
            last = r.sigma2;
            if norm(p) < 2.0 {
                close(norm(m.joints()[2] - p), 0.0, 1e-9, "IK reaches the pointer");
            }
        }
        let r = m.readout();
        assert!(r.singular && r.sigma2 == 0.0 && r.q[1] == 0.0);
        assert_eq!(r.singular_kind.as_deref(), Some("straight"));
        m.release();
        // Pulled to the base the equal-length arm folds.
        m.grab = LensGrab::Tip;
        m.drag(v2(0.0, 0.0));
        assert_eq!(m.readout().singular_kind.as_deref(), Some("folded"));
    }

    #[test]
    fn joint_drags_and_elbow_flip() {
        let mut m = LensModel::new();
        let [_, elbow, tip] = m.joints();
        assert_eq!(m.down(elbow, 0.05), LensGrab::Elbow);
        m.drag(v2(0.0, 1.0));
        close(m.q().th1(), FRAC_PI_2, 1e-12, "θ1 follows the elbow");
        close(m.q().th2(), FRAC_PI_2, 1e-12, "θ2 kept");
        m.release();
        let mid = (m.joints()[1] + m.joints()[2]) / 2.0;
        assert_eq!(m.down(mid, 0.05), LensGrab::Link2);
        let e = m.joints()[1];
        m.drag(e + v2(1.0, 0.0));
        close(
            m.q().th2(),
            -FRAC_PI_2,
            1e-12,
            "link 2 points at the pointer",
        );
        assert!(!m.elbow_up);
        m.release();
        m.set_q_deg(45.0, 90.0).unwrap();
        let before = m.joints()[2];
        assert!((before - tip).norm() < 1e-12);
        m.toggle_elbow();
        close(
            norm(m.joints()[2] - before),
            0.0,
            1e-12,
            "flip keeps the tip",
        );
        close(m.q().th2(), -FRAC_PI_2, 1e-12, "flip negates θ2");
        m.transpose = true;
        let head = m.force_head();
        assert_eq!(m.down(head, 0.05), LensGrab::Force);
        m.drag(m.joints()[2] + v2(0.0, 1.0));
        close(m.force_angle(), FRAC_PI_2, 1e-12, "force direction");
    }

    #[test]
    fn chart_points_snap_to_whole_degrees_and_the_singular_lines() {
        let d = |q: T2| [deg9(q.th1()), deg9(q.th2())];
        assert_eq!(d(chart_q(10.4, 33.6)), [10.0, 34.0]);
        assert_eq!(d(chart_q(-60.2, 1.2)), [-60.0, 0.0]);
        assert_eq!(d(chart_q(30.0, -179.0)), [30.0, -180.0]);
        assert_eq!(d(chart_q(30.0, 179.9)), [30.0, -180.0]);
        assert_eq!(d(chart_q(180.0, 2.0)), [-180.0, 2.0]);
    }

    #[test]
    fn keys_step_whole_degrees() {
        let mut m = LensModel::new();
        m.nudge_deg(1.0, 0.0);
        assert_eq!(m.readout().q, [46.0, 90.0]);
        m.nudge_deg(0.0, -10.0);
        assert_eq!(m.readout().q, [46.0, 80.0]);
        m.set_q(T2::new(0.1234, 0.0051));
        m.nudge_deg(0.0, -1.0);
        assert_eq!(m.readout().q, [7.0, -1.0]);
        m.set_q_deg(179.0, 179.0).unwrap();
        m.nudge_deg(1.0, 1.0);
        assert_eq!(m.readout().q, [-180.0, -180.0]);
        assert!(m.readout().singular);
    }

    #[test]
    fn bad_attributes_name_what_is_accepted_and_keep_state() {
        let mut m = LensModel::new();
        let before = m.readout();
        for (which, s) in [(0, "abc"), (1, ""), (0, "NaN"), (1, "1e9")] {
            let e = m.set_theta_text(which, s).unwrap_err();
            assert!(e.contains("angle in degrees"), "{e}");
        }
        for s in [
            "[1]",
            "[1, -1]",
            "1, 1",
            "[1, 1, 1]",
            "[0, 1]",
            "[\"a\", 1]",
        ] {
            let e = m.set_lengths_text(s).unwrap_err();
            assert!(e.contains("two positive link lengths"), "{s}: {e}");
        }
        let e = m.set_transpose_text(Some("maybe")).unwrap_err();
        assert!(e.contains("boolean attribute"), "{e}");
        let e = m.set_qdot_text("[1]").unwrap_err();
        assert!(e.contains("joint speeds"), "{e}");
        assert_eq!(m.readout(), before);
        m.set_lengths_text(" [1.5, 0.5] ").unwrap();
        m.set_theta_text(1, " 30 ").unwrap();
        m.set_transpose_text(Some("")).unwrap();
        let r = m.readout();
        assert_eq!(
            (r.lengths, r.q, r.transpose),
            ([1.5, 0.5], [45.0, 30.0], true)
        );
        m.set_transpose_text(None).unwrap();
        assert!(!m.readout().transpose);
    }
}
