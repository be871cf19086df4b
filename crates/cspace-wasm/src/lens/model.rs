//! The Jacobian Lens's state: the arm Reach at q, its elbow branch, the joint speeds q̇, the unit tip force and what
//! the pointer holds (Choset §3.8). Every number comes from `cspace::jacobian`; this is plain Rust, tested natively.
use cspace::jacobian::{is_singular, jacobian2, singular_values, SINGULAR_REL};
use cspace::math::{atan2, cos, deg, norm, rad, round, sin, unit, FRAC_PI_2, TAU};
use cspace::robot::elbow_up_at;
use cspace::{presets, v2, Arm, Vec2, T2};
use nalgebra::{Matrix2, Vector2};

use crate::input;

/// Largest accepted |angle| in degrees, |joint speed| in rad/s and link length in metres.
const ANGLE_MAX: f64 = 1e6;
const QDOT_MAX: f64 = 1e3;
const LENGTH_MAX: f64 = 1e3;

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
    /// What lies under the pointer (for the cursor).
    pub hover: LensGrab,
}

impl Default for LensModel {
    fn default() -> Self {
        Self::new()
    }
}

fn lengths_msg(s: &str) -> String {
    format!(
        "lengths \"{s}\" is not accepted; give a JSON pair of two positive link lengths in metres (at most {LENGTH_MAX}), such as [1, 1]"
    )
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
            hover: LensGrab::None,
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
        match input::pair(s) {
            Some([a, b]) => self.set_lengths(a, b).map_err(|_| lengths_msg(s)),
            None => Err(lengths_msg(s)),
        }
    }

    /// Set q (radians). The elbow branch follows the sign of θ2 (kept when the arm is straight or folded).
    pub fn set_q(&mut self, q: T2) {
        self.q = q;
        self.elbow_up = elbow_up_at(q, self.elbow_up);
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
        let v = input::number(s).filter(|x| x.abs() <= ANGLE_MAX).ok_or_else(|| {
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

    /// The `transpose` attribute (see [`input::flag`]).
    ///
    /// # Errors
    /// Any value other than a boolean attribute's.
    pub fn set_transpose_text(&mut self, v: Option<&str>) -> Result<(), String> {
        self.transpose = input::flag("transpose", v)?;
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
        let [a, b] = input::pair(s).ok_or_else(msg)?;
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

    /// The core's numbers at the current state (`cspace::jacobian::readout`).
    pub fn numbers(&self) -> cspace::jacobian::JacobianReadout {
        let f = self.force();
        cspace::jacobian::readout(&self.arm, self.q.angles(), self.qdot, [f.x, f.y])
    }

    /// Whether J is singular by the core's tolerance.
    pub fn singular(&self) -> bool {
        let [l1, l2] = self.lengths();
        is_singular(&self.jacobian(), SINGULAR_REL * l1 * l2)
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

    /// Move the tip toward p by the core's clamped inverse kinematics on the current branch: beyond the reach the
    /// arm stretches straight toward p (θ2 = 0 exactly); inside the inner radius |L1 − L2| it folds (θ2 = 180°).
    pub fn move_tip_to(&mut self, p: Vec2) -> bool {
        let reached = self.arm.reach_toward(p, self.elbow_up, self.q.th1());
        reached.map(|q| self.q = q).is_some()
    }

    /// Switch to the other inverse-kinematics branch, keeping the tip (straight and folded arms have only one).
    pub fn toggle_elbow(&mut self) {
        self.elbow_up = !self.elbow_up;
        if self.singular() {
            return;
        }
        self.q = self.arm.other_elbow(self.q);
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
        let toward = |from: Vec2| {
            let d = p - from;
            (norm(d) >= 1e-9).then(|| atan2(d.y, d.x))
        };
        match self.grab {
            LensGrab::Tip => self.move_tip_to(p),
            LensGrab::Elbow => toward(base)
                .map(|a| self.set_q(T2::new(a, self.q.th2())))
                .is_some(),
            LensGrab::Link2 => toward(elbow)
                .map(|a| self.set_q(T2::new(self.q.th1(), a - self.q.th1())))
                .is_some(),
            LensGrab::Force => toward(tip).is_some_and(|a| self.set_force_angle(a)),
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
