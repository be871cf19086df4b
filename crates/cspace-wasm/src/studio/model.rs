//! The Minkowski Studio's state: a convex robot and a convex obstacle, the heading and the robot's pose, the mode and
//! its stepper, and everything the core derives from them: QO(θ) by the star algorithm with its brute-force twin
//! (App. F.3), the SE(2) slices (App. F.4), GJK with its trace (App. F.5) and the contact table (App. F.2).
use cspace::contact::{contact_table, Contact};
use cspace::gjk::{gjk_traced, GjkOutput, GjkStep, Rounded};
use cspace::math::{deg, rad};
use cspace::star::{minkowski_bruteforce, same_polygon, se2_slices, star, StarResult};
use cspace::{presets, v2, ConvexPolygon, Vec2};

/// The number of exact slices in the SE(2) stack (the chapter's 24).
pub const SLICES: usize = 24;
/// Star and brute-force hull count as the same polygon within this, per coordinate (as the `cspace star` command).
pub const AGREE_TOL: f64 = 1e-9;
/// Poses and vertices are kept within ±this many metres.
pub(super) const LIMIT: f64 = 1e3;
/// The most vertices a body may have: every merge step is listed and drawn, and the brute-force twin is n_R · n_W.
pub const MAX_VERTICES: usize = 64;
/// Headings are accepted in ±this many degrees (and wrapped into [−180°, 180°]).
pub const THETA_LIMIT_DEG: f64 = 3600.0;

/// A body from its vertex list, with the reason when it is not one.
fn body_polygon(what: &str, verts: &[[f64; 2]]) -> Result<ConvexPolygon, String> {
    if verts.len() > MAX_VERTICES {
        return Err(format!(
            "{what} has {} vertices; the studio takes at most {MAX_VERTICES}, so that every merge step can be shown",
            verts.len()
        ));
    }
    ConvexPolygon::try_new(verts.iter().map(|a| v2(a[0], a[1])).collect())
        .map_err(|e| format!("{what} {e}"))
}

/// The widget's three views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Star,
    Stack,
    Gjk,
}

impl Mode {
    /// `star`, `stack` or `gjk`.
    ///
    /// # Errors
    /// Any other name.
    pub fn parse(s: &str) -> Result<Mode, String> {
        match s.trim() {
            "star" => Ok(Mode::Star),
            "stack" => Ok(Mode::Stack),
            "gjk" => Ok(Mode::Gjk),
            other => Err(format!(
                "mode \"{other}\" is not a Minkowski Studio mode; use star, stack or gjk"
            )),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Mode::Star => "star",
            Mode::Stack => "stack",
            Mode::Gjk => "gjk",
        }
    }
}

/// The scenes the studio opens on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preset {
    /// The triangle and the unit square of the star algorithm's worked example.
    Star,
    /// Choset's figure F.7 with numbers, robot at qa.
    ContactsF7,
}

impl Preset {
    /// # Errors
    /// A name other than `star` or `contacts_f7`.
    pub fn parse(s: &str) -> Result<Preset, String> {
        match s.trim() {
            "star" => Ok(Preset::Star),
            "contacts_f7" => Ok(Preset::ContactsF7),
            other => Err(format!(
                "preset \"{other}\" is not a Minkowski Studio preset; use star or contacts_f7"
            )),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Preset::Star => "star",
            Preset::ContactsF7 => "contacts_f7",
        }
    }
}

/// Which body a vertex belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {
    Robot,
    Obstacle,
}

impl Body {
    pub fn word(self) -> &'static str {
        match self {
            Body::Robot => "robot",
            Body::Obstacle => "obstacle",
        }
    }
    pub fn letter(self) -> char {
        match self {
            Body::Robot => 'r',
            Body::Obstacle => 'o',
        }
    }
}

/// What the keyboard moves (the vertex picker): the robot's pose or one vertex.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pick {
    Pose,
    Vertex(Body, usize),
}

/// What a pointer holds on the plane canvas.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grab {
    None,
    Vertex(Body, usize),
    /// The robot's body, grabbed at this offset from its reference point.
    Pose(Vec2),
}

/// The Minkowski Studio's state; every number comes from the `cspace` core.
#[derive(Debug, Clone)]
pub struct StudioModel {
    pub(super) preset: Preset,
    pub(super) robot: ConvexPolygon,
    pub(super) obstacle: ConvexPolygon,
    pub(super) theta_deg: f64,
    pub(super) pose: Vec2,
    pub mode: Mode,
    pub(super) step: usize,
    pub(super) gjk_shown: usize,
    pub show_brute: bool,
    pub pick: Pick,
    pub grab: Grab,
    pub hover: Option<Pick>,
    /// Whether the plane canvas has keyboard focus (the picked handle is ringed then).
    pub keyboard: bool,
    pub(super) yaw_deg: f64,
    pub(super) elevation_deg: f64,
    /// How far the current star step has gone, 0 … 1: the robot copy slides from the step's first point to its
    /// last while the scan hand on the normal circle turns to its entry (1 at rest).
    pub tween: f64,
    /// The step (1-based) whose row of the step list is under the pointer: its edge, vertex and arrow light up.
    pub hover_step: Option<usize>,
    // Derived, refreshed by `recompute`.
    pub(super) star: StarResult,
    pub(super) brute: Option<ConvexPolygon>,
    pub(super) agrees: bool,
    pub(super) slices: Vec<(f64, ConvexPolygon)>,
    pub(super) placed: ConvexPolygon,
    pub(super) trace: Vec<GjkStep>,
    pub(super) gjk: GjkOutput,
    pub(super) z: Option<ConvexPolygon>,
    pub(super) contacts: Vec<Contact>,
}

impl StudioModel {
    /// The studio on a preset.
    pub fn new(preset: Preset) -> Self {
        let (robot, obstacle, theta_deg, pose) = match preset {
            Preset::Star => {
                let (r, o, th, _) = presets::star();
                (r, o, th[0], v2(0.5, 1.3))
            }
            Preset::ContactsF7 => {
                let (r, o, th, qa, _) = presets::contacts_f7();
                (r, o, deg(th), qa)
            }
        };
        let star0 = star(&robot, rad(theta_deg), &obstacle);
        let placed = robot.clone();
        let mut m = StudioModel {
            preset,
            robot,
            obstacle,
            theta_deg,
            pose,
            mode: Mode::Star,
            step: 0,
            gjk_shown: 1,
            show_brute: false,
            pick: Pick::Pose,
            grab: Grab::None,
            hover: None,
            keyboard: false,
            tween: 1.0,
            hover_step: None,
            yaw_deg: -35.0,
            elevation_deg: 24.0,
            star: star0,
            brute: None,
            agrees: false,
            slices: Vec::new(),
            placed,
            trace: Vec::new(),
            gjk: GjkOutput {
                distance: 0.0,
                intersecting: false,
                witness_a: Vec2::zeros(),
                witness_b: Vec2::zeros(),
                iterations: 0,
            },
            z: None,
            contacts: Vec::new(),
        };
        m.recompute(true);
        m.step = m.steps();
        m.gjk_shown = m.trace.len();
        m
    }

    /// A preset by name.
    ///
    /// # Errors
    /// An unknown name.
    pub fn from_preset(name: &str) -> Result<Self, String> {
        Preset::parse(name).map(Self::new)
    }

    /// Recompute everything derived; `slices` also rebuilds the SE(2) stack (it depends on the bodies only).
    /// A stepper that stood at its end stays at the end.
    pub(super) fn recompute(&mut self, slices: bool) {
        let (old_steps, old_iters) = (self.star.steps.len(), self.trace.len());
        let theta = rad(self.theta_deg);
        self.star = star(&self.robot, theta, &self.obstacle);
        self.brute = minkowski_bruteforce(&self.robot, theta, &self.obstacle).ok();
        self.agrees = self
            .brute
            .as_ref()
            .is_some_and(|b| same_polygon(&self.star.polygon, b, AGREE_TOL));
        if slices || self.slices.is_empty() {
            self.slices = se2_slices(&self.robot, &self.obstacle, SLICES);
        }
        self.placed = self.robot.transformed(self.pose.x, self.pose.y, theta);
        self.gjk = gjk_traced(
            &Rounded::polygon(&self.placed),
            &Rounded::polygon(&self.obstacle),
            &mut self.trace,
        );
        // Z = A ⊖ B = hull{a_i − b_j}: the brute-force hull with the roles of the two bodies swapped.
        self.z = minkowski_bruteforce(&self.obstacle, 0.0, &self.placed).ok();
        self.contacts = contact_table(
            &self.robot,
            (self.pose.x, self.pose.y, theta),
            &self.obstacle,
        );
        let steps = self.star.steps.len();
        self.step = if self.step >= old_steps {
            steps
        } else {
            self.step.min(steps)
        };
        let iters = self.trace.len();
        self.gjk_shown = if self.gjk_shown >= old_iters {
            iters
        } else {
            self.gjk_shown.clamp(1, iters.max(1))
        };
        let (nr, no) = (self.robot.len(), self.obstacle.len());
        self.pick = match self.pick {
            Pick::Vertex(Body::Robot, k) if k >= nr => Pick::Pose,
            Pick::Vertex(Body::Obstacle, k) if k >= no => Pick::Pose,
            p => p,
        };
    }

    pub fn preset(&self) -> Preset {
        self.preset
    }
    pub fn robot(&self) -> &ConvexPolygon {
        &self.robot
    }
    pub fn obstacle(&self) -> &ConvexPolygon {
        &self.obstacle
    }
    /// The robot at its pose (x, y, θ).
    pub fn placed(&self) -> &ConvexPolygon {
        &self.placed
    }
    pub fn star_result(&self) -> &StarResult {
        &self.star
    }
    pub fn brute(&self) -> Option<&ConvexPolygon> {
        self.brute.as_ref()
    }
    pub fn slices(&self) -> &[(f64, ConvexPolygon)] {
        &self.slices
    }
    pub fn gjk_output(&self) -> GjkOutput {
        self.gjk
    }
    pub fn gjk_trace(&self) -> &[GjkStep] {
        &self.trace
    }
    /// Z = A ⊖ B with A the placed robot and B the obstacle.
    pub fn minkowski_difference(&self) -> Option<&ConvexPolygon> {
        self.z.as_ref()
    }
    pub fn contacts(&self) -> &[Contact] {
        &self.contacts
    }
    pub fn theta(&self) -> f64 {
        rad(self.theta_deg)
    }
    pub fn theta_deg(&self) -> f64 {
        self.theta_deg
    }
    pub fn pose(&self) -> Vec2 {
        self.pose
    }
    pub fn step(&self) -> usize {
        self.step
    }
    pub fn steps(&self) -> usize {
        self.star.steps.len()
    }
    pub fn gjk_shown(&self) -> usize {
        self.gjk_shown
    }
    pub fn yaw(&self) -> f64 {
        rad(self.yaw_deg)
    }
    pub fn elevation(&self) -> f64 {
        rad(self.elevation_deg)
    }

    /// The robot's vertices in its own frame (reference point at the origin).
    ///
    /// # Errors
    /// The polygon's reason, prefixed "robot"; the previous robot stays.
    pub fn set_robot(&mut self, verts: &[[f64; 2]]) -> Result<(), String> {
        let p = body_polygon("robot", verts)?;
        self.robot = p;
        self.recompute(true);
        Ok(())
    }

    /// The obstacle's vertices in the world.
    ///
    /// # Errors
    /// The polygon's reason, prefixed "obstacle"; the previous obstacle stays.
    pub fn set_obstacle(&mut self, verts: &[[f64; 2]]) -> Result<(), String> {
        let p = body_polygon("obstacle", verts)?;
        self.obstacle = p;
        self.recompute(true);
        Ok(())
    }

    /// The heading in degrees; wrapped into [−180°, 180°] when outside.
    ///
    /// # Errors
    /// When not a number within ±3600°.
    pub fn set_theta_deg(&mut self, d: f64) -> Result<(), String> {
        if !d.is_finite() || d.abs() > THETA_LIMIT_DEG {
            return Err(format!(
                "theta {d} is not accepted; give the heading in degrees between −{THETA_LIMIT_DEG} and {THETA_LIMIT_DEG}, e.g. 30"
            ));
        }
        let d = if (-180.0..=180.0).contains(&d) {
            d
        } else {
            d - 360.0 * ((d + 180.0) / 360.0).floor()
        };
        if d != self.theta_deg {
            self.theta_deg = d;
            self.recompute(false);
        }
        Ok(())
    }

    /// The robot's reference point in the world (clamped to ±1 km). False when not finite or unchanged.
    pub fn set_pose(&mut self, x: f64, y: f64) -> bool {
        if !(x.is_finite() && y.is_finite()) {
            return false;
        }
        let p = v2(x.clamp(-LIMIT, LIMIT), y.clamp(-LIMIT, LIMIT));
        if p == self.pose {
            return false;
        }
        self.pose = p;
        self.recompute(false);
        true
    }

    /// Put the F.7 robot at qa or qb.
    ///
    /// # Errors
    /// Another name, or a preset other than `contacts_f7`.
    pub fn set_at(&mut self, at: &str) -> Result<(), String> {
        if self.preset != Preset::ContactsF7 {
            return Err(format!(
                "at=\"{at}\" places the robot of the contacts_f7 preset; this studio shows the {} preset",
                self.preset.name()
            ));
        }
        let (_, _, _, qa, qb) = presets::contacts_f7();
        let q = match at.trim() {
            "qa" => qa,
            "qb" => qb,
            other => {
                return Err(format!(
                    "at=\"{other}\" is not a pose of figure F.7; use qa or qb"
                ))
            }
        };
        self.set_pose(q.x, q.y);
        Ok(())
    }

    pub(super) fn at(&self) -> Option<&'static str> {
        if self.preset != Preset::ContactsF7 {
            return None;
        }
        let (_, _, _, qa, qb) = presets::contacts_f7();
        if self.pose == qa {
            Some("qa")
        } else if self.pose == qb {
            Some("qb")
        } else {
            None
        }
    }

    /// # Errors
    /// An unknown mode name; the mode stays.
    pub fn set_mode(&mut self, s: &str) -> Result<(), String> {
        self.mode = Mode::parse(s)?;
        Ok(())
    }

    /// A world window holding the obstacle, every SE(2) slice and the robot at its pose at any heading:
    /// (centre, half-size).
    pub fn fit(&self) -> (Vec2, f64) {
        let reach = self
            .robot
            .vertices()
            .iter()
            .fold(0.0f64, |m, v| m.max(v.norm()));
        let mut pts: Vec<Vec2> = self.obstacle.vertices().to_vec();
        pts.extend(
            self.slices
                .iter()
                .flat_map(|(_, s)| s.vertices().iter().copied()),
        );
        pts.push(self.pose + v2(reach, reach));
        pts.push(self.pose - v2(reach, reach));
        let (lo, hi) = cspace::polygon::aabb(&pts).unwrap_or((Vec2::zeros(), Vec2::zeros()));
        let c = (lo + hi) * 0.5;
        let half = ((hi.x - lo.x).max(hi.y - lo.y) * 0.5 * 1.12 + 0.18).max(0.2);
        (c, half)
    }
}
