//! The Minkowski Studio: a convex robot and a convex obstacle, QO(θ) = WO ⊖ R(0,0,θ) built by the star algorithm
//! one merge step at a time (Choset App. F.3), the exact SE(2) slices stacked along θ (App. F.4), GJK on the
//! Minkowski difference with its certificate (App. F.5) and the live Type A / Type B contact table (App. F.2).
//! [`StudioModel`] is plain Rust over the core (tested natively); [`Studio`] is the `#[wasm_bindgen]` handle that
//! forwards events in CSS pixels and paints both canvases through web-sys.
use cspace::contact::{contact_table, Contact, ContactKind};
use cspace::gjk::{gjk_traced, GjkOutput, GjkStep, Rounded};
use cspace::math::{cos, deg, rad, rotate, sin, PI, TAU};
use cspace::star::{minkowski_bruteforce, same_polygon, se2_slices, star, Source, StarResult};
use cspace::{presets, v2, ConvexPolygon, PolygonError, Vec2};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d as Ctx;

use crate::colors::*;
use crate::js_err;
use crate::view::View;

/// The number of exact slices in the SE(2) stack (the chapter's 24).
pub const SLICES: usize = 24;
/// Star and brute-force hull count as the same polygon within this, per coordinate (as the `cspace star` command).
pub const AGREE_TOL: f64 = 1e-9;
/// Poses and vertices are kept within ±this many metres.
const LIMIT: f64 = 1e3;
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
            "" | "star" => Ok(Preset::Star),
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
    fn word(self) -> &'static str {
        match self {
            Body::Robot => "robot",
            Body::Obstacle => "obstacle",
        }
    }
    fn letter(self) -> char {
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

/// One entry of the merged normal list.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MergedEntry {
    /// "robot" or "obstacle".
    pub source: &'static str,
    /// 0-based edge index.
    pub edge: usize,
    /// "−n3R" (a negated robot normal) or "n1W".
    pub label: String,
    pub angle_deg: f64,
}

/// The star step on display.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StepReadout {
    /// 1-based.
    pub index: usize,
    pub entry: String,
    pub angle_deg: f64,
    /// "A" or "B".
    pub kind: &'static str,
    /// The chapter's label, "E3R, o1".
    pub label: String,
    /// In words: which edge slid along which vertex.
    pub slid: String,
    pub from: [f64; 2],
    pub to: [f64; 2],
}

/// One row of the contact table.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ContactRow {
    /// "A" or "B".
    pub kind: &'static str,
    /// 0-based robot index (edge for A, vertex for B) and obstacle index (vertex for A, edge for B).
    pub robot: usize,
    pub obstacle: usize,
    pub label: String,
    /// The half-plane value f(q): ≤ 0 holds.
    pub value: f64,
    pub holds: bool,
}

/// GJK at the robot's pose, and the iteration on display.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct GjkReadout {
    pub distance: f64,
    pub iterations: u32,
    pub witness_a: [f64; 2],
    pub witness_b: [f64; 2],
    pub intersecting: bool,
    /// The iteration on display, 1-based.
    pub shown: usize,
    /// Whether the iteration on display is the last one (the answer, and its certificate).
    pub last: bool,
    pub simplex: Vec<[f64; 2]>,
    pub nearest: [f64; 2],
    pub support: [f64; 2],
    pub support_a: [f64; 2],
    pub support_b: [f64; 2],
    pub gap: f64,
    /// Vertex count of Z = A ⊖ B.
    pub z_vertex_count: usize,
}

/// Everything the element shows, camelCase on the JS side.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct StudioReadout {
    pub preset: &'static str,
    pub mode: &'static str,
    /// Heading in degrees.
    pub theta: f64,
    pub pose: [f64; 2],
    /// "qa" or "qb" when the F.7 robot sits exactly there.
    pub at: Option<&'static str>,
    pub robot: Vec<[f64; 2]>,
    pub obstacle: Vec<[f64; 2]>,
    /// QO(θ) after dropping collinear points.
    pub vertex_count: usize,
    pub vertices: Vec<[f64; 2]>,
    pub area: f64,
    pub brute_force_agrees: bool,
    pub brute_force_vertex_count: usize,
    pub brute_force_area: f64,
    pub show_brute_force: bool,
    /// Star steps done (0 = only the start point).
    pub step: usize,
    pub steps: usize,
    pub merged: Vec<MergedEntry>,
    pub emitted: Vec<[f64; 2]>,
    /// Every step of the scan, in merged order.
    pub scan: Vec<StepReadout>,
    /// The step on display (the last one done), if any.
    pub current: Option<StepReadout>,
    pub contacts: Vec<ContactRow>,
    /// Every applicable half-plane holds.
    pub collision: bool,
    /// The most violated row: the separating line drawn.
    pub separating: Option<String>,
    pub gjk: GjkReadout,
    pub slices: usize,
    /// The stack slice nearest the heading, and whether the heading is exactly on it.
    pub slice_index: usize,
    pub on_slice: bool,
    pub yaw: f64,
    pub elevation: f64,
    /// The vertex picker: "robot pose", "r1", …, "o1", …
    pub picks: Vec<String>,
    pub pick: usize,
    /// "vertex", "robot" or "" under the pointer (for the cursor).
    pub hover: &'static str,
}

fn pt(p: Vec2) -> [f64; 2] {
    [p.x, p.y]
}

fn label_entry(source: Source, edge: usize) -> String {
    match source {
        Source::Robot => format!("−n{}R", edge + 1),
        Source::Obstacle => format!("n{}W", edge + 1),
    }
}

/// The Minkowski Studio's state; every number comes from the `cspace` core.
#[derive(Debug, Clone)]
pub struct StudioModel {
    preset: Preset,
    robot: ConvexPolygon,
    obstacle: ConvexPolygon,
    theta_deg: f64,
    pose: Vec2,
    pub mode: Mode,
    step: usize,
    gjk_shown: usize,
    pub show_brute: bool,
    pub pick: Pick,
    pub grab: Grab,
    pub hover: Option<Pick>,
    yaw_deg: f64,
    elevation_deg: f64,
    // Derived, refreshed by `recompute`.
    star: StarResult,
    brute: Option<ConvexPolygon>,
    agrees: bool,
    slices: Vec<(f64, ConvexPolygon)>,
    placed: ConvexPolygon,
    trace: Vec<GjkStep>,
    gjk: GjkOutput,
    z: Option<ConvexPolygon>,
    contacts: Vec<Contact>,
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
    fn recompute(&mut self, slices: bool) {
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

    fn at(&self) -> Option<&'static str> {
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

    /// The stepper of the current mode: (value, min, max). Star: steps done 0…n_R+n_W; stack: slice 0…23;
    /// GJK: iteration 1…iterations.
    pub fn stepper(&self) -> (usize, usize, usize) {
        match self.mode {
            Mode::Star => (self.step, 0, self.steps()),
            Mode::Stack => (self.slice_index(), 0, SLICES - 1),
            Mode::Gjk => (self.gjk_shown, 1.min(self.trace.len()), self.trace.len()),
        }
    }

    /// Set the current mode's stepper (clamped). True when it changed.
    pub fn set_step(&mut self, k: usize) -> bool {
        let (now, lo, hi) = self.stepper();
        let k = k.clamp(lo, hi);
        if k == now && (self.mode != Mode::Stack || self.on_slice()) {
            return false;
        }
        match self.mode {
            Mode::Star => self.step = k,
            Mode::Gjk => self.gjk_shown = k,
            Mode::Stack => {
                let d = -180.0 + 360.0 * k as f64 / SLICES as f64;
                let _ = self.set_theta_deg(d);
            }
        }
        true
    }

    /// One step forward (the stack wraps around θ; the others stop at their end).
    pub fn step_forward(&mut self) -> bool {
        let (now, _, hi) = self.stepper();
        match self.mode {
            Mode::Stack => {
                let k = if self.on_slice() || self.above_slice(now) {
                    (now + 1) % SLICES
                } else {
                    now
                };
                self.set_step(k)
            }
            _ => now < hi && self.set_step(now + 1),
        }
    }

    /// One step back.
    pub fn step_back(&mut self) -> bool {
        let (now, lo, _) = self.stepper();
        match self.mode {
            Mode::Stack => {
                let k = if self.on_slice() || !self.above_slice(now) {
                    (now + SLICES - 1) % SLICES
                } else {
                    now
                };
                self.set_step(k)
            }
            _ => now > lo && self.set_step(now - 1),
        }
    }

    /// Whether the stepper stands at its end (the element's play loop restarts from the beginning).
    pub fn at_end(&self) -> bool {
        let (now, _, hi) = self.stepper();
        self.mode != Mode::Stack && now >= hi
    }

    fn slice_theta(&self, k: usize) -> f64 {
        -180.0 + 360.0 * k as f64 / SLICES as f64
    }

    /// Whether the heading lies above (counterclockwise of) slice k, the angles compared around the circle.
    fn above_slice(&self, k: usize) -> bool {
        let d = self.theta_deg - self.slice_theta(k);
        let d = d - 360.0 * ((d + 180.0) / 360.0).floor();
        d > 0.0
    }

    /// The stack slice nearest the heading.
    pub fn slice_index(&self) -> usize {
        let f = (self.theta_deg + 180.0) / (360.0 / SLICES as f64);
        (f.round() as i64).rem_euclid(SLICES as i64) as usize
    }

    fn on_slice(&self) -> bool {
        let k = self.slice_index();
        let d = self.theta_deg - self.slice_theta(k);
        d.abs() < 1e-9 || (d.abs() - 360.0).abs() < 1e-9
    }

    /// The stack view's rotation about the θ axis, degrees (wrapped).
    pub fn set_yaw_deg(&mut self, d: f64) -> bool {
        if !d.is_finite() {
            return false;
        }
        let d = d - 360.0 * ((d + 180.0) / 360.0).floor();
        let changed = d != self.yaw_deg;
        self.yaw_deg = d;
        changed
    }

    /// The stack view's elevation, degrees, 5…85.
    pub fn set_elevation_deg(&mut self, d: f64) -> bool {
        if !d.is_finite() {
            return false;
        }
        let d = d.clamp(5.0, 85.0);
        let changed = d != self.elevation_deg;
        self.elevation_deg = d;
        changed
    }

    pub fn yaw_deg(&self) -> f64 {
        self.yaw_deg
    }
    pub fn elevation_deg(&self) -> f64 {
        self.elevation_deg
    }

    /// Picker entries: the robot's pose, then r1…, then o1….
    pub fn picks(&self) -> Vec<String> {
        let mut v = vec!["robot pose (drag the body)".to_string()];
        v.extend((0..self.robot.len()).map(|i| format!("robot vertex r{}", i + 1)));
        v.extend((0..self.obstacle.len()).map(|j| format!("obstacle vertex o{}", j + 1)));
        v
    }

    pub fn pick_index(&self) -> usize {
        match self.pick {
            Pick::Pose => 0,
            Pick::Vertex(Body::Robot, i) => 1 + i,
            Pick::Vertex(Body::Obstacle, j) => 1 + self.robot.len() + j,
        }
    }

    /// Select a picker entry (out of range: the pose).
    pub fn set_pick_index(&mut self, k: usize) {
        let nr = self.robot.len();
        self.pick = if k == 0 {
            Pick::Pose
        } else if k <= nr {
            Pick::Vertex(Body::Robot, k - 1)
        } else if k <= nr + self.obstacle.len() {
            Pick::Vertex(Body::Obstacle, k - 1 - nr)
        } else {
            Pick::Pose
        };
    }

    /// The world position of a vertex (robot vertices at the robot's pose).
    pub fn vertex_world(&self, body: Body, k: usize) -> Vec2 {
        match body {
            Body::Robot => self.placed.vertex(k),
            Body::Obstacle => self.obstacle.vertex(k),
        }
    }

    /// Move vertex k of a body to the world point p. An edit that would leave the body non-convex, clockwise, or
    /// with a vertex merged into a neighbour is refused, and the previous body stays.
    ///
    /// # Errors
    /// The refusal, in words.
    pub fn move_vertex(&mut self, body: Body, k: usize, p: Vec2) -> Result<bool, String> {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Ok(false);
        }
        let p = v2(p.x.clamp(-LIMIT, LIMIT), p.y.clamp(-LIMIT, LIMIT));
        let poly = match body {
            Body::Robot => &self.robot,
            Body::Obstacle => &self.obstacle,
        };
        if k >= poly.len() {
            return Ok(false);
        }
        let local = match body {
            Body::Robot => rotate(p - self.pose, -self.theta()),
            Body::Obstacle => p,
        };
        if local == poly.vertex(k) {
            return Ok(false);
        }
        let mut vs = poly.vertices().to_vec();
        vs[k] = local;
        let n = vs.len();
        let name = format!("{}{}", body.letter(), k + 1);
        let refuse = |why: String| {
            Err(format!(
                "Edit refused: with {name} there, the {} {why}. The previous {} is kept.",
                body.word(),
                body.word()
            ))
        };
        match ConvexPolygon::try_new(vs) {
            Ok(q) if q.len() == n => {
                match body {
                    Body::Robot => self.robot = q,
                    Body::Obstacle => self.obstacle = q,
                }
                self.recompute(true);
                Ok(true)
            }
            Ok(_) | Err(PolygonError::TooFewVertices { .. }) => {
                refuse("would merge two vertices into one".into())
            }
            Err(PolygonError::NotConvex { vertex }) => refuse(format!(
                "would turn right at {}{} and so would not be convex",
                body.letter(),
                vertex + 1
            )),
            Err(PolygonError::Clockwise) => {
                refuse("would run clockwise (turned inside out)".into())
            }
            Err(PolygonError::ZeroArea) => {
                refuse("would have no area (every vertex on one line)".into())
            }
            Err(PolygonError::SelfIntersecting) => {
                refuse("would cross itself and so would not be convex".into())
            }
            Err(e) => refuse(format!("would be invalid: it {e}")),
        }
    }

    /// Move the picked vertex, or the pose, by (dx, dy) metres (the arrow keys).
    ///
    /// # Errors
    /// A refused vertex edit.
    pub fn nudge(&mut self, dx: f64, dy: f64) -> Result<bool, String> {
        match self.pick {
            Pick::Pose => Ok(self.set_pose(self.pose.x + dx, self.pose.y + dy)),
            Pick::Vertex(b, k) => {
                let p = self.vertex_world(b, k) + v2(dx, dy);
                self.move_vertex(b, k, p)
            }
        }
    }

    /// What lies under the world point p (within `slack` metres): a robot vertex, an obstacle vertex, the robot.
    pub fn hit(&self, p: Vec2, slack: f64) -> Option<Pick> {
        let s2 = slack * slack;
        let near = |q: Vec2| (q - p).norm_squared() <= s2;
        let best = |poly: &ConvexPolygon| {
            (0..poly.len())
                .filter(|&k| near(poly.vertex(k)))
                .min_by(|&a, &b| {
                    (poly.vertex(a) - p)
                        .norm_squared()
                        .total_cmp(&(poly.vertex(b) - p).norm_squared())
                })
        };
        if let Some(i) = best(&self.placed) {
            return Some(Pick::Vertex(Body::Robot, i));
        }
        if let Some(j) = best(&self.obstacle) {
            return Some(Pick::Vertex(Body::Obstacle, j));
        }
        if self.placed.dist_sq_to_point(p) <= s2 {
            return Some(Pick::Pose);
        }
        None
    }

    /// A pointer went down on the plane at p.
    pub fn plane_down(&mut self, p: Vec2, slack: f64) -> Grab {
        self.grab = match self.hit(p, slack) {
            Some(Pick::Vertex(b, k)) => {
                self.pick = Pick::Vertex(b, k);
                Grab::Vertex(b, k)
            }
            Some(Pick::Pose) => {
                self.pick = Pick::Pose;
                Grab::Pose(p - self.pose)
            }
            None => Grab::None,
        };
        self.grab
    }

    /// The pointer moved on the plane: drags what was grabbed, or updates the hover. True when something changed.
    ///
    /// # Errors
    /// A refused vertex edit (the body keeps its last valid shape).
    pub fn plane_move(&mut self, p: Vec2, slack: f64) -> Result<bool, String> {
        match self.grab {
            Grab::Vertex(b, k) => self.move_vertex(b, k, p),
            Grab::Pose(off) => Ok(self.set_pose(p.x - off.x, p.y - off.y)),
            Grab::None => {
                let h = self.hit(p, slack);
                let changed = h != self.hover;
                self.hover = h;
                Ok(changed)
            }
        }
    }

    pub fn release(&mut self) {
        self.grab = Grab::None;
    }

    /// The n_R · n_W differences o_j − r_i(θ) whose hull is the brute-force answer.
    pub fn brute_points(&self) -> Vec<Vec2> {
        let r = self.robot.transformed(0.0, 0.0, self.theta());
        let mut out = Vec::with_capacity(r.len() * self.obstacle.len());
        for &o in self.obstacle.vertices() {
            for &v in r.vertices() {
                out.push(o - v);
            }
        }
        out
    }

    /// The most violated contact (the separating line), if any row fails.
    pub fn separating(&self) -> Option<Contact> {
        self.contacts
            .iter()
            .filter(|c| c.value > 0.0)
            .max_by(|a, b| a.value.total_cmp(&b.value))
            .copied()
    }

    fn step_readout(&self, k: usize) -> Option<StepReadout> {
        let s = self.star.steps.get(k.checked_sub(1)?)?;
        let slid = match s.contact {
            ContactKind::A {
                robot_edge,
                obstacle_vertex,
            } => format!(
                "robot edge E{}R slides along obstacle vertex o{}",
                robot_edge + 1,
                obstacle_vertex + 1
            ),
            ContactKind::B {
                obstacle_edge,
                robot_vertex,
            } => format!(
                "obstacle edge E{}W slides along robot vertex r{}",
                obstacle_edge + 1,
                robot_vertex + 1
            ),
        };
        Some(StepReadout {
            index: k,
            entry: label_entry(s.entry.source, s.entry.edge),
            angle_deg: deg(s.entry.angle),
            kind: s.contact.letter(),
            label: s.contact.label(),
            slid,
            from: pt(s.from),
            to: pt(s.to),
        })
    }

    fn gjk_readout(&self) -> GjkReadout {
        let o = self.gjk;
        let st = self
            .gjk_shown
            .checked_sub(1)
            .and_then(|k| self.trace.get(k));
        GjkReadout {
            distance: o.distance,
            iterations: o.iterations,
            witness_a: pt(o.witness_a),
            witness_b: pt(o.witness_b),
            intersecting: o.intersecting,
            shown: self.gjk_shown,
            last: self.gjk_shown == self.trace.len(),
            simplex: st
                .map(|s| s.simplex.iter().map(|&p| pt(p)).collect())
                .unwrap_or_default(),
            nearest: st.map(|s| pt(s.nearest)).unwrap_or_default(),
            support: st.map(|s| pt(s.support)).unwrap_or_default(),
            support_a: st.map(|s| pt(s.support_a)).unwrap_or_default(),
            support_b: st.map(|s| pt(s.support_b)).unwrap_or_default(),
            gap: st.map(|s| s.gap).unwrap_or_default(),
            z_vertex_count: self.z.as_ref().map(|z| z.len()).unwrap_or(0),
        }
    }

    /// The readout.
    pub fn readout(&self) -> StudioReadout {
        let poly = &self.star.polygon;
        let sep = self.separating();
        StudioReadout {
            preset: self.preset.name(),
            mode: self.mode.name(),
            theta: self.theta_deg,
            pose: pt(self.pose),
            at: self.at(),
            robot: self.robot.vertices().iter().map(|&p| pt(p)).collect(),
            obstacle: self.obstacle.vertices().iter().map(|&p| pt(p)).collect(),
            vertex_count: poly.len(),
            vertices: poly.vertices().iter().map(|&p| pt(p)).collect(),
            area: poly.area(),
            brute_force_agrees: self.agrees,
            brute_force_vertex_count: self.brute.as_ref().map(|b| b.len()).unwrap_or(0),
            brute_force_area: self.brute.as_ref().map(|b| b.area()).unwrap_or(0.0),
            show_brute_force: self.show_brute,
            step: self.step,
            steps: self.steps(),
            merged: self
                .star
                .merged
                .iter()
                .map(|e| MergedEntry {
                    source: match e.source {
                        Source::Robot => "robot",
                        Source::Obstacle => "obstacle",
                    },
                    edge: e.edge,
                    label: label_entry(e.source, e.edge),
                    angle_deg: deg(e.angle),
                })
                .collect(),
            emitted: self.star.emitted.iter().map(|&p| pt(p)).collect(),
            scan: (1..=self.steps())
                .filter_map(|k| self.step_readout(k))
                .collect(),
            current: self.step_readout(self.step),
            contacts: self
                .contacts
                .iter()
                .map(|c| {
                    let (i, j) = c.kind.indices();
                    ContactRow {
                        kind: c.kind.letter(),
                        robot: i,
                        obstacle: j,
                        label: c.kind.label(),
                        value: c.value,
                        holds: c.value <= 0.0,
                    }
                })
                .collect(),
            collision: self.contacts.iter().all(|c| c.value <= 0.0),
            separating: sep.map(|c| c.kind.label()),
            gjk: self.gjk_readout(),
            slices: self.slices.len(),
            slice_index: self.slice_index(),
            on_slice: self.on_slice(),
            yaw: self.yaw_deg,
            elevation: self.elevation_deg,
            picks: self.picks(),
            pick: self.pick_index(),
            hover: match self.hover {
                Some(Pick::Vertex(..)) => "vertex",
                Some(Pick::Pose) => "robot",
                None => "",
            },
        }
    }

    /// A world window holding the obstacle, every SE(2) slice and the robot at its pose at any heading:
    /// (centre, half-size).
    pub fn fit(&self) -> (Vec2, f64) {
        let (mut lo, mut hi) = (
            v2(f64::INFINITY, f64::INFINITY),
            v2(-f64::INFINITY, -f64::INFINITY),
        );
        let mut take = |p: Vec2| {
            lo = v2(lo.x.min(p.x), lo.y.min(p.y));
            hi = v2(hi.x.max(p.x), hi.y.max(p.y));
        };
        self.obstacle.vertices().iter().for_each(|&p| take(p));
        for (_, s) in &self.slices {
            s.vertices().iter().for_each(|&p| take(p));
        }
        let reach = self
            .robot
            .vertices()
            .iter()
            .fold(0.0f64, |m, v| m.max(v.norm()));
        take(self.pose + v2(reach, reach));
        take(self.pose - v2(reach, reach));
        let c = (lo + hi) * 0.5;
        let half = ((hi.x - lo.x).max(hi.y - lo.y) * 0.5 * 1.12 + 0.18).max(0.2);
        (c, half)
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The handle.

const HOT_CSS: &str = "#b45309";
const CERT_CSS: &str = "#15803d";
const SEP_CSS: &str = "#be123c";
const Z_FILL: &str = "rgba(124, 58, 237, 0.13)";
const Z_STROKE: &str = "#7c3aed";
const QO_FILL: &str = "rgba(207, 122, 0, 0.30)";
const ROBOT_FILL: &str = "rgba(37, 99, 235, 0.22)";
const MUTED: &str = "#6b7280";

/// The stack's oblique projection: world (x, y, θ) → canvas CSS pixels.
#[derive(Debug, Clone, Copy)]
struct Oblique {
    c: Vec2,
    k: f64,
    scale: f64,
    ox: f64,
    oy: f64,
    sy: f64,
    cy: f64,
    se: f64,
    ce: f64,
}

impl Oblique {
    fn new(model: &StudioModel, w: f64, h: f64) -> Oblique {
        let (mut lo, mut hi) = (
            v2(f64::INFINITY, f64::INFINITY),
            v2(-f64::INFINITY, -f64::INFINITY),
        );
        for (_, s) in model.slices() {
            for &p in s.vertices() {
                lo = v2(lo.x.min(p.x), lo.y.min(p.y));
                hi = v2(hi.x.max(p.x), hi.y.max(p.y));
            }
        }
        if !lo.x.is_finite() {
            lo = Vec2::zeros();
            hi = v2(1.0, 1.0);
        }
        let c = (lo + hi) * 0.5;
        let r = model
            .slices()
            .iter()
            .flat_map(|(_, s)| s.vertices().iter())
            .fold(1e-3f64, |m, p| m.max((p - c).norm()));
        let k = 1.15 * r / PI;
        let (yaw, el) = (model.yaw(), model.elevation());
        let (se, ce) = (sin(el), cos(el));
        let half_w = r * 1.06;
        let half_h = r * se + PI * k * ce;
        let scale = ((w * 0.5 - 6.0) / half_w)
            .min((h * 0.5 - 22.0) / half_h)
            .max(1e-6);
        Oblique {
            c,
            k,
            scale,
            ox: w * 0.5,
            oy: h * 0.5 + 4.0,
            sy: sin(yaw),
            cy: cos(yaw),
            se,
            ce,
        }
    }
    fn project(&self, p: Vec2, theta: f64) -> (f64, f64) {
        let (u, v) = (p.x - self.c.x, p.y - self.c.y);
        let u2 = self.cy * u - self.sy * v;
        let v2_ = self.sy * u + self.cy * v;
        let w = theta * self.k;
        (
            self.ox + u2 * self.scale,
            self.oy - (w * self.ce + v2_ * self.se) * self.scale,
        )
    }
}

/// The Minkowski Studio handle.
#[wasm_bindgen]
pub struct Studio {
    model: StudioModel,
    plane: View,
    aux_w: f64,
    aux_h: f64,
    dpr: f64,
    plane_focused: bool,
    rotating: Option<(f64, f64)>,
}

impl Studio {
    fn wrap(model: StudioModel) -> Studio {
        let mut s = Studio {
            model,
            plane: View::new(300.0, 300.0, 0.0, 0.0, 1.0),
            aux_w: 300.0,
            aux_h: 300.0,
            dpr: 1.0,
            plane_focused: false,
            rotating: None,
        };
        s.refit();
        s
    }
    fn refit(&mut self) {
        let (c, half) = self.model.fit();
        self.plane = View::new(self.plane.w, self.plane.h, c.x, c.y, half);
    }
    /// Refit the plane when the bodies or the C-obstacle have grown past the visible window (after a reshape).
    fn refit_if_outside(&mut self) {
        let (c, half) = self.model.fit();
        let v = self.plane;
        let m = v.w.min(v.h);
        let (hw, hh) = (v.half * v.w / m, v.half * v.h / m);
        let outside = c.x - half < v.cx - hw
            || c.x + half > v.cx + hw
            || c.y - half < v.cy - hh
            || c.y + half > v.cy + hh;
        if outside {
            self.refit();
        }
    }
    /// The model (native tests use it).
    pub fn model(&self) -> &StudioModel {
        &self.model
    }
    fn slack(&self) -> f64 {
        9.0 / self.plane.scale()
    }
    fn world(&self, x: f64, y: f64) -> Vec2 {
        let (wx, wy) = self.plane.to_world(x, y);
        // Drags may leave the canvas (they listen on the document); keep what is dragged inside the window.
        let (cx, cy, h) = (self.plane.cx, self.plane.cy, self.plane.half);
        let hw = h * (self.plane.w / self.plane.w.min(self.plane.h));
        let hh = h * (self.plane.h / self.plane.w.min(self.plane.h));
        // max/min rather than clamp: never a panic, whatever the sizes.
        v2(wx.max(cx - hw).min(cx + hw), wy.max(cy - hh).min(cy + hh))
    }
}

#[wasm_bindgen]
impl Studio {
    /// A studio on a preset: `star` (the default) or `contacts_f7`.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str) -> Result<Studio, JsError> {
        StudioModel::from_preset(preset)
            .map(Studio::wrap)
            .map_err(js_err)
    }

    /// The robot's vertices as JSON `[[x, y], …]` in its own frame, convex and counterclockwise.
    /// On error the previous robot stays.
    #[wasm_bindgen(js_name = setRobot)]
    pub fn set_robot(&mut self, json: &str) -> Result<(), JsError> {
        let v = parse_vertices("robot", json)?;
        self.model.set_robot(&v).map_err(js_err)?;
        self.refit();
        Ok(())
    }

    /// The obstacle's vertices as JSON `[[x, y], …]`, convex and counterclockwise. On error the previous stays.
    #[wasm_bindgen(js_name = setObstacle)]
    pub fn set_obstacle(&mut self, json: &str) -> Result<(), JsError> {
        let v = parse_vertices("obstacle", json)?;
        self.model.set_obstacle(&v).map_err(js_err)?;
        self.refit();
        Ok(())
    }

    /// The heading in degrees.
    #[wasm_bindgen(js_name = setTheta)]
    pub fn set_theta(&mut self, degrees: f64) -> Result<(), JsError> {
        self.model.set_theta_deg(degrees).map_err(js_err)
    }

    /// `star`, `stack` or `gjk`.
    #[wasm_bindgen(js_name = setMode)]
    pub fn set_mode(&mut self, mode: &str) -> Result<(), JsError> {
        self.model.set_mode(mode).map_err(js_err)
    }

    /// The robot's reference point (metres). False when unchanged or not finite.
    #[wasm_bindgen(js_name = setPose)]
    pub fn set_pose(&mut self, x: f64, y: f64) -> bool {
        self.model.set_pose(x, y)
    }

    /// `qa` or `qb` (the contacts_f7 preset).
    #[wasm_bindgen(js_name = setAt)]
    pub fn set_at(&mut self, at: &str) -> Result<(), JsError> {
        self.model.set_at(at).map_err(js_err)
    }

    /// One step forward in the current mode's stepper.
    #[wasm_bindgen(js_name = next)]
    pub fn step_forward(&mut self) -> bool {
        self.model.step_forward()
    }
    /// One step back.
    #[wasm_bindgen(js_name = prev)]
    pub fn step_back(&mut self) -> bool {
        self.model.step_back()
    }
    /// Set the current mode's stepper.
    #[wasm_bindgen(js_name = setStep)]
    pub fn set_step(&mut self, k: f64) -> bool {
        if !k.is_finite() || k < 0.0 {
            return false;
        }
        self.model.set_step(k as usize)
    }
    /// [value, min, max] of the current mode's stepper.
    pub fn stepper(&self) -> Vec<f64> {
        let (a, b, c) = self.model.stepper();
        vec![a as f64, b as f64, c as f64]
    }
    /// Whether the stepper is at its end (play restarts from the start).
    #[wasm_bindgen(js_name = atEnd)]
    pub fn at_end(&self) -> bool {
        self.model.at_end()
    }

    /// Overlay the brute-force hull of all o_j − r_i.
    #[wasm_bindgen(js_name = setShowBruteForce)]
    pub fn set_show_brute_force(&mut self, on: bool) {
        self.model.show_brute = on;
    }

    /// The stack view's rotation about the θ axis (degrees).
    #[wasm_bindgen(js_name = setYaw)]
    pub fn set_yaw(&mut self, degrees: f64) -> bool {
        self.model.set_yaw_deg(degrees)
    }
    /// The stack view's elevation (degrees, 5…85).
    #[wasm_bindgen(js_name = setElevation)]
    pub fn set_elevation(&mut self, degrees: f64) -> bool {
        self.model.set_elevation_deg(degrees)
    }

    /// The readout as a plain object (camelCase keys).
    pub fn readout(&self) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.model.readout()).map_err(js_err)
    }

    /// Canvas sizes in CSS pixels and the device pixel ratio.
    pub fn resize(&mut self, plane_w: f64, plane_h: f64, aux_w: f64, aux_h: f64, dpr: f64) {
        self.plane = View::new(
            plane_w.max(1.0),
            plane_h.max(1.0),
            self.plane.cx,
            self.plane.cy,
            self.plane.half,
        );
        self.aux_w = aux_w.max(1.0);
        self.aux_h = aux_h.max(1.0);
        self.dpr = crate::canvas::sane_dpr(dpr);
    }

    /// Pointer down on the plane: "vertex", "robot" or "none".
    #[wasm_bindgen(js_name = planeDown)]
    pub fn plane_down(&mut self, x: f64, y: f64) -> String {
        let p = self.world(x, y);
        let slack = self.slack();
        match self.model.plane_down(p, slack) {
            Grab::Vertex(..) => "vertex",
            Grab::Pose(_) => "robot",
            Grab::None => "none",
        }
        .into()
    }

    /// Pointer moved on the plane (drag or hover): true when the widget must repaint. A refused edit is an error
    /// (the body keeps its last valid shape).
    #[wasm_bindgen(js_name = planeMove)]
    pub fn plane_move(&mut self, x: f64, y: f64) -> Result<bool, JsError> {
        let p = self.world(x, y);
        let slack = self.slack();
        self.model.plane_move(p, slack).map_err(js_err)
    }

    /// The pointer left the plane.
    #[wasm_bindgen(js_name = planeLeave)]
    pub fn plane_leave(&mut self) -> bool {
        let changed = self.model.hover.is_some();
        self.model.hover = None;
        changed
    }

    /// Pointer released (anywhere).
    pub fn release(&mut self) {
        let reshaped = matches!(self.model.grab, Grab::Vertex(..));
        self.model.release();
        self.rotating = None;
        if reshaped {
            self.refit_if_outside();
        }
    }

    /// Pointer down on the second canvas: in stack mode it starts rotating the view. True when grabbed.
    #[wasm_bindgen(js_name = auxDown)]
    pub fn aux_down(&mut self, x: f64, y: f64) -> bool {
        if self.model.mode == Mode::Stack {
            self.rotating = Some((x, y));
            true
        } else {
            false
        }
    }

    /// Pointer dragged on the second canvas: rotates the stack (0.5° per pixel).
    #[wasm_bindgen(js_name = auxMove)]
    pub fn aux_move(&mut self, x: f64, y: f64) -> bool {
        match self.rotating {
            Some((x0, y0)) => {
                self.rotating = Some((x, y));
                let a = self
                    .model
                    .set_yaw_deg(self.model.yaw_deg() + 0.5 * (x - x0));
                let b = self
                    .model
                    .set_elevation_deg(self.model.elevation_deg() + 0.4 * (y - y0));
                a || b
            }
            None => false,
        }
    }

    /// Select picker entry k (0 = the robot's pose, then r1…, then o1…).
    #[wasm_bindgen(js_name = setPick)]
    pub fn set_pick(&mut self, k: usize) {
        self.model.set_pick_index(k);
    }

    /// Move the picked vertex or the pose by (dx, dy) metres. A refused edit is an error.
    pub fn nudge(&mut self, dx: f64, dy: f64) -> Result<bool, JsError> {
        let moved = self.model.nudge(dx, dy).map_err(js_err)?;
        if moved {
            self.refit_if_outside();
        }
        Ok(moved)
    }

    /// Move vertex k of "robot" or "obstacle" to the world point (x, y). A refused edit is an error.
    #[wasm_bindgen(js_name = moveVertex)]
    pub fn move_vertex(&mut self, body: &str, k: usize, x: f64, y: f64) -> Result<bool, JsError> {
        let b = match body {
            "robot" => Body::Robot,
            "obstacle" => Body::Obstacle,
            other => {
                return Err(JsError::new(&format!(
                    "body \"{other}\": use robot or obstacle"
                )))
            }
        };
        self.model.move_vertex(b, k, v2(x, y)).map_err(js_err)
    }

    /// Whether the plane canvas has keyboard focus (the picked handle is ringed).
    #[wasm_bindgen(js_name = setPlaneFocus)]
    pub fn set_plane_focus(&mut self, on: bool) {
        self.plane_focused = on;
    }

    /// A world point (metres) in plane-canvas CSS pixels: [x, y].
    #[wasm_bindgen(js_name = worldToScreen)]
    pub fn world_to_screen(&self, x: f64, y: f64) -> Vec<f64> {
        let (a, b) = self.plane.to_screen(x, y);
        vec![a, b]
    }

    /// The world position of vertex k of "robot" (at its pose) or "obstacle": [x, y].
    #[wasm_bindgen(js_name = vertexWorld)]
    pub fn vertex_world(&self, body: &str, k: usize) -> Vec<f64> {
        let b = if body == "robot" {
            Body::Robot
        } else {
            Body::Obstacle
        };
        let p = self.model.vertex_world(b, k);
        vec![p.x, p.y]
    }

    /// Paint both canvases: the plane and the mode's second view.
    pub fn paint(&mut self, plane: &Ctx, aux: &Ctx) -> Result<(), JsError> {
        self.paint_plane(plane)
            .map_err(|e| JsError::new(&format!("{e:?}")))?;
        let r = match self.model.mode {
            Mode::Star => self.paint_normals(aux),
            Mode::Stack => self.paint_stack(aux),
            Mode::Gjk => self.paint_z(aux),
        };
        r.map_err(|e| JsError::new(&format!("{e:?}")))
    }
}

/// Parses `[[x, y], …]` through the browser's JSON.
fn parse_vertices(what: &str, json: &str) -> Result<Vec<[f64; 2]>, JsError> {
    let v = js_sys::JSON::parse(json).map_err(|e| {
        let msg = e
            .dyn_ref::<js_sys::Error>()
            .map(|e| String::from(e.message()))
            .unwrap_or_default();
        JsError::new(&format!(
            "{what} is not valid JSON ({msg}); give a list of [x, y] vertices, e.g. [[0,0],[0.2,0],[0,0.2]]"
        ))
    })?;
    serde_wasm_bindgen::from_value::<Vec<[f64; 2]>>(v).map_err(|_| {
        JsError::new(&format!(
            "{what} must be a list of [x, y] number pairs, e.g. [[0,0],[0.2,0],[0,0.2]]"
        ))
    })
}

type R = Result<(), JsValue>;

/// Small drawing helpers over a view.
struct Pen<'a> {
    ctx: &'a Ctx,
    view: View,
}

impl Pen<'_> {
    fn s(&self, p: Vec2) -> (f64, f64) {
        self.view.to_screen(p.x, p.y)
    }
    fn path(&self, vs: &[Vec2], close: bool) {
        self.ctx.begin_path();
        for (k, &v) in vs.iter().enumerate() {
            let (x, y) = self.s(v);
            if k == 0 {
                self.ctx.move_to(x, y);
            } else {
                self.ctx.line_to(x, y);
            }
        }
        if close {
            self.ctx.close_path();
        }
    }
    fn fill_poly(&self, vs: &[Vec2], fill: &str) {
        self.path(vs, true);
        self.ctx.set_fill_style_str(fill);
        self.ctx.fill();
    }
    fn stroke_poly(&self, vs: &[Vec2], close: bool, color: &str, width: f64) {
        self.path(vs, close);
        self.ctx.set_stroke_style_str(color);
        self.ctx.set_line_width(width);
        self.ctx.stroke();
    }
    fn seg(&self, a: Vec2, b: Vec2, color: &str, width: f64) {
        self.stroke_poly(&[a, b], false, color, width);
    }
    fn dot(&self, p: Vec2, r: f64, fill: &str) -> R {
        let (x, y) = self.s(p);
        self.ctx.begin_path();
        self.ctx.arc(x, y, r, 0.0, TAU)?;
        self.ctx.set_fill_style_str(fill);
        self.ctx.fill();
        Ok(())
    }
    fn ring(&self, p: Vec2, r: f64, color: &str, width: f64) -> R {
        let (x, y) = self.s(p);
        self.ctx.begin_path();
        self.ctx.arc(x, y, r, 0.0, TAU)?;
        self.ctx.set_stroke_style_str(color);
        self.ctx.set_line_width(width);
        self.ctx.stroke();
        Ok(())
    }
    fn handle(&self, p: Vec2, color: &str, big: bool) -> R {
        self.dot(p, if big { 6.0 } else { 4.0 }, "#ffffff")?;
        self.ring(p, if big { 6.0 } else { 4.0 }, color, 1.6)
    }
    /// A label at p + (dx, dy) pixels, kept inside the canvas, on a white halo so it reads over any fill.
    fn text(&self, p: Vec2, s: &str, dx: f64, dy: f64, color: &str) -> R {
        let (x, y) = self.s(p);
        halo_text(self.ctx, s, x + dx, y + dy, self.view.w, self.view.h, color)
    }
    /// The whole line through p along d, clipped by the canvas.
    fn line(&self, p: Vec2, d: Vec2, color: &str, width: f64) {
        let l = d.norm();
        if l.is_nan() || l <= 0.0 {
            return;
        }
        let u = d * (8.0 * self.view.half / l);
        self.seg(p - u, p + u, color, width);
    }
    fn dash(&self, on: bool) -> R {
        if on {
            self.ctx
                .set_line_dash(&js_sys::Array::of2(&6.0.into(), &4.0.into()))
        } else {
            self.ctx.set_line_dash(&js_sys::Array::new())
        }
    }
}

/// Left-aligned text at (x, y) moved inside a w × h canvas, over a white halo.
fn halo_text(ctx: &Ctx, s: &str, x: f64, y: f64, w: f64, h: f64, color: &str) -> R {
    ctx.set_text_align("left");
    let tw = ctx.measure_text(s)?.width();
    let x = x.min(w - tw - 4.0).max(4.0);
    // Not `clamp`: a canvas shorter than 16 px would make its bounds cross, and clamp panics then.
    let y = y.min(h - 4.0).max(12.0);
    ctx.set_line_dash(&js_sys::Array::new())?;
    ctx.set_stroke_style_str("rgba(255, 255, 255, 0.92)");
    ctx.set_line_width(3.5);
    ctx.stroke_text(s, x, y)?;
    ctx.set_fill_style_str(color);
    ctx.fill_text(s, x, y)
}

/// [`halo_text`] with the anchor at the left, centre or right of the text.
#[allow(clippy::too_many_arguments)]
fn aligned_text(ctx: &Ctx, s: &str, x: f64, y: f64, align: &str, w: f64, h: f64, color: &str) -> R {
    let tw = ctx.measure_text(s)?.width();
    let x = match align {
        "center" => x - tw / 2.0,
        "right" => x - tw,
        _ => x,
    };
    halo_text(ctx, s, x, y, w, h, color)
}

fn clear(ctx: &Ctx, w: f64, h: f64, dpr: f64) -> R {
    ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0)?;
    ctx.set_global_alpha(1.0);
    ctx.set_line_dash(&js_sys::Array::new())?;
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, w, h);
    ctx.set_font("12px system-ui, sans-serif");
    ctx.set_text_align("left");
    ctx.set_line_cap("round");
    ctx.set_line_join("round");
    Ok(())
}

/// Outward offset of a label at vertex k of a polygon (pixels, y down).
fn label_offset(poly: &ConvexPolygon, k: usize, px: f64) -> (f64, f64) {
    let c = poly.centroid();
    let d = poly.vertex(k) - c;
    let l = d.norm();
    if l > 0.0 {
        (d.x / l * px - 6.0, -d.y / l * px + 4.0)
    } else {
        (6.0, -6.0)
    }
}

impl Studio {
    fn paint_grid(&self, pen: &Pen) {
        let v = self.plane;
        let (x0, y1) = v.to_world(0.0, 0.0);
        let (x1, y0) = v.to_world(v.w, v.h);
        let step = if v.half > 3.0 { 1.0 } else { 0.5 };
        pen.ctx.set_line_width(1.0);
        pen.ctx.set_stroke_style_str(GRID_CSS);
        let mut g = (x0 / step).floor() * step;
        while g <= x1 {
            pen.seg(
                v2(g, y0),
                v2(g, y1),
                GRID_CSS,
                if g == 0.0 { 1.6 } else { 1.0 },
            );
            g += step;
        }
        let mut g = (y0 / step).floor() * step;
        while g <= y1 {
            pen.seg(
                v2(x0, g),
                v2(x1, g),
                GRID_CSS,
                if g == 0.0 { 1.6 } else { 1.0 },
            );
            g += step;
        }
    }

    fn paint_bodies(&self, pen: &Pen, labels: bool) -> R {
        let m = &self.model;
        let ob = m.obstacle();
        pen.fill_poly(ob.vertices(), SLATE_CSS);
        let rb = m.placed();
        pen.fill_poly(rb.vertices(), ROBOT_FILL);
        pen.stroke_poly(rb.vertices(), true, ROBOT_CSS, 2.0);
        // The reference point.
        let p = m.pose();
        pen.dot(p, 3.0, ROBOT_CSS)?;
        let (x, y) = pen.s(p);
        pen.ctx.set_stroke_style_str(ROBOT_CSS);
        pen.ctx.set_line_width(1.2);
        pen.ctx.begin_path();
        pen.ctx.move_to(x - 7.0, y);
        pen.ctx.line_to(x + 7.0, y);
        pen.ctx.move_to(x, y - 7.0);
        pen.ctx.line_to(x, y + 7.0);
        pen.ctx.stroke();
        if labels {
            pen.ctx.set_font("11px system-ui, sans-serif");
            // Obstacle vertices are named inside the obstacle, so that the C-obstacle's points keep the outside.
            for k in 0..ob.len() {
                let (dx, dy) = label_offset(ob, k, -13.0);
                let (x, y) = pen.s(ob.vertex(k));
                pen.ctx.set_fill_style_str("#ffffff");
                pen.ctx.fill_text(&format!("o{}", k + 1), x + dx, y + dy)?;
            }
            for k in 0..rb.len() {
                let (dx, dy) = label_offset(rb, k, 11.0);
                pen.text(rb.vertex(k), &format!("r{}", k + 1), dx, dy, ROBOT_CSS)?;
            }
            pen.ctx.set_font("12px system-ui, sans-serif");
        }
        Ok(())
    }

    fn paint_handles(&self, pen: &Pen) -> R {
        let m = &self.model;
        let hot = |p: Pick| m.hover == Some(p) || (m.pick == p && self.plane_focused);
        for k in 0..m.obstacle().len() {
            let p = Pick::Vertex(Body::Obstacle, k);
            pen.handle(m.obstacle().vertex(k), SLATE_HOT_CSS, hot(p))?;
        }
        for k in 0..m.placed().len() {
            let p = Pick::Vertex(Body::Robot, k);
            pen.handle(m.placed().vertex(k), ROBOT_CSS, hot(p))?;
        }
        if self.plane_focused {
            let at = match m.pick {
                Pick::Pose => m.pose(),
                Pick::Vertex(b, k) => m.vertex_world(b, k),
            };
            pen.ring(at, 10.0, AMBER_CSS, 2.5)?;
        }
        Ok(())
    }

    fn paint_separating(&self, pen: &Pen) -> R {
        let m = &self.model;
        if let Some(c) = m.separating() {
            let (p, d) = match c.kind {
                ContactKind::A { robot_edge, .. } => {
                    (m.placed().vertex(robot_edge), m.placed().edge(robot_edge))
                }
                ContactKind::B { obstacle_edge, .. } => (
                    m.obstacle().vertex(obstacle_edge),
                    m.obstacle().edge(obstacle_edge),
                ),
            };
            pen.dash(true)?;
            pen.line(p, d, SEP_CSS, 1.6);
            pen.dash(false)?;
            let v = self.plane;
            pen.ctx.set_fill_style_str(SEP_CSS);
            pen.ctx.fill_text(
                &format!("separating line: {} violated", c.kind.label()),
                8.0,
                v.h - 24.0,
            )?;
        }
        Ok(())
    }

    fn paint_plane(&mut self, ctx: &Ctx) -> R {
        let v = self.plane;
        clear(ctx, v.w, v.h, self.dpr)?;
        let pen = Pen { ctx, view: v };
        self.paint_grid(&pen);
        let m = &self.model;
        match m.mode {
            Mode::Star => self.paint_star_plane(&pen)?,
            Mode::Stack => {
                pen.fill_poly(m.star_result().polygon.vertices(), QO_FILL);
                pen.stroke_poly(m.star_result().polygon.vertices(), true, AMBER_CSS, 2.0);
                self.paint_bodies(&pen, true)?;
                let poly = &m.star_result().polygon;
                let top = (0..poly.len())
                    .max_by(|&a, &b| poly.vertex(a).y.total_cmp(&poly.vertex(b).y))
                    .unwrap_or(0);
                pen.ctx.set_font("600 12px system-ui, sans-serif");
                pen.text(
                    poly.vertex(top),
                    &format!("QO({}°), exact", fmt_num(m.theta_deg(), 1)),
                    -40.0,
                    -10.0,
                    HOT_CSS,
                )?;
                pen.ctx.set_font("12px system-ui, sans-serif");
            }
            Mode::Gjk => self.paint_gjk_plane(&pen)?,
        }
        self.paint_separating(&pen)?;
        self.paint_handles(&pen)?;
        ctx.set_fill_style_str(MUTED);
        ctx.fill_text(
            &format!(
                "grid {} m · robot heading θ = {}°",
                if v.half > 3.0 { "1" } else { "0.5" },
                fmt_num(m.theta_deg(), 1)
            ),
            8.0,
            v.h - 8.0,
        )?;
        Ok(())
    }

    fn paint_star_plane(&self, pen: &Pen) -> R {
        let m = &self.model;
        let s = m.star_result();
        let k = m.step();
        let n = s.steps.len();
        // The final QO(θ), faint, and the part built so far.
        pen.dash(true)?;
        pen.stroke_poly(s.polygon.vertices(), true, "rgba(207, 122, 0, 0.55)", 1.0);
        pen.dash(false)?;
        let upto = (k + 1).min(s.emitted.len());
        if upto >= 3 {
            pen.fill_poly(&s.emitted[..upto], QO_FILL);
        }
        self.paint_bodies(pen, true)?;
        for st in &s.steps[..k] {
            pen.seg(st.from, st.to, AMBER_CSS, 3.0);
        }
        // The brute-force hull of all n_R · n_W differences, and the differences themselves.
        if m.show_brute {
            if let Some(b) = m.brute() {
                pen.dash(true)?;
                pen.stroke_poly(b.vertices(), true, Z_STROKE, 2.2);
                pen.dash(false)?;
            }
            let pts = m.brute_points();
            for &p in &pts {
                pen.ring(p, 3.5, Z_STROKE, 1.4)?;
            }
            halo_text(
                pen.ctx,
                &format!("violet: hull of all {} differences o_j − r_i", pts.len()),
                8.0,
                18.0,
                self.plane.w,
                self.plane.h,
                Z_STROKE,
            )?;
        }
        // The current step: the edge slid, the ghost robot half way along it, the emitted vertex.
        if let Some(st) = k.checked_sub(1).and_then(|i| s.steps.get(i)) {
            let mid = (st.from + st.to) * 0.5;
            let ghost = m.robot().transformed(mid.x, mid.y, m.theta());
            pen.dash(true)?;
            pen.stroke_poly(ghost.vertices(), true, ROBOT_CSS, 1.4);
            pen.dash(false)?;
            match st.contact {
                ContactKind::A {
                    robot_edge,
                    obstacle_vertex,
                } => {
                    pen.seg(
                        ghost.vertex(robot_edge),
                        ghost.vertex(robot_edge + 1),
                        HOT_CSS,
                        4.0,
                    );
                    pen.dot(m.obstacle().vertex(obstacle_vertex), 4.5, HOT_CSS)?;
                }
                ContactKind::B {
                    obstacle_edge,
                    robot_vertex,
                } => {
                    pen.seg(
                        m.obstacle().vertex(obstacle_edge),
                        m.obstacle().vertex(obstacle_edge + 1),
                        HOT_CSS,
                        4.0,
                    );
                    pen.dot(ghost.vertex(robot_vertex), 4.5, HOT_CSS)?;
                }
            }
            pen.seg(st.from, st.to, HOT_CSS, 4.0);
            pen.ctx.set_font("600 12px system-ui, sans-serif");
            pen.text(
                st.to,
                &format!("step {k}: {}", st.contact.label()),
                8.0,
                -8.0,
                HOT_CSS,
            )?;
            pen.ctx.set_font("12px system-ui, sans-serif");
        }
        // Emitted points so far, numbered in scan order.
        pen.ctx.set_font("10px system-ui, sans-serif");
        let c = s.polygon.centroid();
        for (i, &p) in s.emitted[..upto].iter().enumerate() {
            pen.dot(p, 3.2, INK_CSS)?;
            let d = p - c;
            let l = d.norm().max(1e-12);
            if n > 0 {
                pen.text(
                    p,
                    &format!("{}", i + 1),
                    d.x / l * 11.0 - 3.0,
                    -d.y / l * 11.0 + 4.0,
                    HOT_CSS,
                )?;
            }
        }
        pen.ctx.set_font("12px system-ui, sans-serif");
        Ok(())
    }

    fn paint_gjk_plane(&self, pen: &Pen) -> R {
        let m = &self.model;
        self.paint_bodies(pen, true)?;
        let o = m.gjk_output();
        let shown = m.gjk_shown();
        let last = shown == m.gjk_trace().len();
        if let Some(st) = shown.checked_sub(1).and_then(|k| m.gjk_trace().get(k)) {
            if !last {
                pen.ring(st.support_a, 7.0, Z_STROKE, 2.0)?;
                pen.ring(st.support_b, 7.0, Z_STROKE, 2.0)?;
                pen.text(st.support_a, "s_A(−x_k)", 9.0, -8.0, Z_STROKE)?;
                pen.text(st.support_b, "s_B(x_k)", 9.0, -8.0, Z_STROKE)?;
            }
        }
        if last {
            if o.intersecting {
                pen.dot(o.witness_a, 5.0, SEP_CSS)?;
                pen.ctx.set_font("600 12px system-ui, sans-serif");
                pen.text(o.witness_a, "overlap: a common point", 8.0, -8.0, SEP_CSS)?;
            } else {
                pen.seg(o.witness_a, o.witness_b, CERT_CSS, 2.5);
                pen.dot(o.witness_a, 4.5, CERT_CSS)?;
                pen.dot(o.witness_b, 4.5, CERT_CSS)?;
                let mid = (o.witness_a + o.witness_b) * 0.5;
                pen.ctx.set_font("600 12px system-ui, sans-serif");
                pen.text(
                    mid,
                    &format!("d = {} m", fmt_num(o.distance, 3)),
                    -30.0,
                    -12.0,
                    CERT_CSS,
                )?;
            }
            pen.ctx.set_font("12px system-ui, sans-serif");
        }
        Ok(())
    }

    /// Star mode's second canvas: the normal circle.
    fn paint_normals(&self, ctx: &Ctx) -> R {
        let (w, h) = (self.aux_w, self.aux_h);
        clear(ctx, w, h, self.dpr)?;
        let m = &self.model;
        let s = m.star_result();
        let k = m.step();
        let (cx, cy) = (w * 0.5, h * 0.5 + 4.0);
        let r = (w.min(h) * 0.33).max(10.0);
        let at = |a: f64, rr: f64| (cx + rr * cos(a), cy - rr * sin(a));
        ctx.set_stroke_style_str(GRID_CSS);
        ctx.set_line_width(1.2);
        ctx.begin_path();
        ctx.arc(cx, cy, r, 0.0, TAU)?;
        ctx.stroke();
        ctx.set_font("11px system-ui, sans-serif");
        // Ticks, labelled just inside the rim on the side of the axis that no arrow label uses.
        for (d, dx, dy, align) in [
            (0.0, -8.0, 16.0, "right"),
            (90.0, 8.0, 16.0, "left"),
            (180.0, 8.0, -8.0, "left"),
            (270.0, -8.0, -8.0, "right"),
        ] {
            let a = rad(d);
            let (x0, y0) = at(a, r - 4.0);
            let (x1, y1) = at(a, r + 4.0);
            ctx.set_stroke_style_str(GRID_CSS);
            ctx.begin_path();
            ctx.move_to(x0, y0);
            ctx.line_to(x1, y1);
            ctx.stroke();
            let (tx, ty) = at(a, r);
            aligned_text(ctx, &format!("{d}°"), tx + dx, ty + dy, align, w, h, MUTED)?;
        }
        ctx.set_font("600 12px system-ui, sans-serif");
        aligned_text(
            ctx,
            "the normal circle, merged by angle",
            cx,
            16.0,
            "center",
            w,
            h,
            INK_CSS,
        )?;
        // One arrow per merged entry; robot entries reach the circle, obstacle entries stop short of it.
        let arrow = |a: f64, len: f64, color: &str, width: f64| -> R {
            let (x, y) = at(a, len);
            ctx.set_stroke_style_str(color);
            ctx.set_fill_style_str(color);
            ctx.set_line_width(width);
            ctx.begin_path();
            ctx.move_to(cx, cy);
            ctx.line_to(x, y);
            ctx.stroke();
            let (ux, uy) = (cos(a), -sin(a));
            let hs = 5.0 + width;
            ctx.begin_path();
            ctx.move_to(x, y);
            ctx.line_to(x - hs * ux - 0.6 * hs * uy, y - hs * uy + 0.6 * hs * ux);
            ctx.line_to(x - hs * ux + 0.6 * hs * uy, y - hs * uy - 0.6 * hs * ux);
            ctx.close_path();
            ctx.fill();
            Ok(())
        };
        let draw = |t: usize, e: &cspace::star::NormalEntry, labels: bool| -> R {
            let robot = e.source == Source::Robot;
            let len = if robot { r } else { r * 0.72 };
            let current = t + 1 == k;
            let done = t < k;
            let base = if robot { ROBOT_CSS } else { SLATE_CSS };
            let color = if current { HOT_CSS } else { base };
            ctx.set_global_alpha(if done || current { 1.0 } else { 0.35 });
            if !labels {
                return arrow(e.angle, len, color, if current { 3.5 } else { 1.8 });
            }
            let (c, sn) = (cos(e.angle), sin(e.angle));
            let text = format!("{}·{}", t + 1, label_entry(e.source, e.edge));
            ctx.set_font(if current {
                "600 12px system-ui, sans-serif"
            } else {
                "11px system-ui, sans-serif"
            });
            if robot {
                let (x, y) = at(e.angle, r + 9.0);
                let align = if c > 0.35 {
                    "left"
                } else if c < -0.35 {
                    "right"
                } else {
                    "center"
                };
                let dy = if sn > 0.35 {
                    -2.0
                } else if sn < -0.35 {
                    12.0
                } else {
                    4.0
                };
                aligned_text(ctx, &text, x, y + dy, align, w, h, color)?;
            } else {
                // Beside the obstacle arrow's tip, on its counterclockwise side.
                let (x, y) = at(e.angle, r * 0.72);
                let (px, py) = (-sn, -c);
                let align = if px > 0.35 {
                    "left"
                } else if px < -0.35 {
                    "right"
                } else {
                    "center"
                };
                aligned_text(
                    ctx,
                    &text,
                    x + 9.0 * px,
                    y + 9.0 * py + 4.0,
                    align,
                    w,
                    h,
                    color,
                )?;
            }
            Ok(())
        };
        for pass in [false, true] {
            for (t, e) in s.merged.iter().enumerate() {
                draw(t, e, pass)?;
            }
        }
        ctx.set_global_alpha(1.0);
        ctx.set_font("11px system-ui, sans-serif");
        aligned_text(
            ctx,
            &format!(
                "blue −n_iR (robot) · slate n_jW (obstacle) · step {k}/{}",
                s.steps.len()
            ),
            8.0,
            h - 8.0,
            "left",
            w,
            h,
            MUTED,
        )?;
        Ok(())
    }

    /// Stack mode's second canvas: the 24 exact slices along a vertical θ axis, obliquely.
    fn paint_stack(&self, ctx: &Ctx) -> R {
        let (w, h) = (self.aux_w, self.aux_h);
        clear(ctx, w, h, self.dpr)?;
        let m = &self.model;
        let ob = Oblique::new(m, w, h);
        let path = |vs: &[Vec2], theta: f64| {
            ctx.begin_path();
            for (k, &v) in vs.iter().enumerate() {
                let (x, y) = ob.project(v, theta);
                if k == 0 {
                    ctx.move_to(x, y);
                } else {
                    ctx.line_to(x, y);
                }
            }
            ctx.close_path();
        };
        // The θ axis through the stack's centre, with ticks.
        let (ax0, ay0) = ob.project(ob.c, -PI);
        let (ax1, ay1) = ob.project(ob.c, PI);
        ctx.set_stroke_style_str(INK_CSS);
        ctx.set_line_width(1.2);
        ctx.begin_path();
        ctx.move_to(ax0, ay0 + 10.0);
        ctx.line_to(ax1, ay1 - 10.0);
        ctx.stroke();
        // Base directions x and y, to see the rotation.
        let span = 40.0 / ob.scale;
        for (d, name) in [(v2(span, 0.0), "x"), (v2(0.0, span), "y")] {
            let (x1, y1) = ob.project(ob.c + d, -PI);
            ctx.set_stroke_style_str(MUTED);
            ctx.begin_path();
            ctx.move_to(ax0, ay0);
            ctx.line_to(x1, y1);
            ctx.stroke();
            ctx.set_fill_style_str(MUTED);
            ctx.fill_text(name, x1 + 3.0, y1 + 4.0)?;
        }
        let cur = m.theta();
        let slices = m.slices();
        let mut drawn_current = false;
        for (t, s) in slices {
            // Painter's order: bottom to top, the current heading's exact slice in its place.
            if !drawn_current && cur <= *t {
                self.stack_current(ctx, &path)?;
                drawn_current = true;
            }
            if m.on_slice_at(*t) {
                continue;
            }
            path(s.vertices(), *t);
            ctx.set_fill_style_str("rgba(207, 122, 0, 0.16)");
            ctx.fill();
            ctx.set_stroke_style_str("rgba(180, 83, 9, 0.55)");
            ctx.set_line_width(1.0);
            ctx.stroke();
        }
        if !drawn_current {
            self.stack_current(ctx, &path)?;
        }
        // The robot's configuration (x, y, θ) as a point of SE(2).
        let (qx, qy) = ob.project(m.pose(), cur);
        ctx.begin_path();
        ctx.arc(qx, qy, 4.5, 0.0, TAU)?;
        ctx.set_fill_style_str(ROBOT_CSS);
        ctx.fill();
        ctx.set_font("11px system-ui, sans-serif");
        ctx.set_fill_style_str(ROBOT_CSS);
        ctx.fill_text("q", qx + 6.0, qy - 4.0)?;
        ctx.set_fill_style_str(INK_CSS);
        for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
            let (x, y) = ob.project(ob.c, rad(d));
            ctx.begin_path();
            ctx.move_to(x - 4.0, y);
            ctx.line_to(x + 4.0, y);
            ctx.stroke();
            ctx.set_text_align("right");
            ctx.fill_text(&format!("{d}°"), x - 6.0, y + 4.0)?;
        }
        ctx.set_text_align("left");
        ctx.fill_text("θ", ax1 + 6.0, ay1 - 6.0)?;
        ctx.set_fill_style_str(MUTED);
        ctx.fill_text(
            &format!(
                "{} exact slices, 15° apart · drag to rotate ({}°, {}°)",
                slices.len(),
                fmt_num(m.yaw_deg(), 0),
                fmt_num(m.elevation_deg(), 0)
            ),
            8.0,
            h - 8.0,
        )?;
        Ok(())
    }

    fn stack_current(&self, ctx: &Ctx, path: &dyn Fn(&[Vec2], f64)) -> R {
        let m = &self.model;
        path(m.star_result().polygon.vertices(), m.theta());
        ctx.set_fill_style_str("rgba(207, 122, 0, 0.62)");
        ctx.fill();
        ctx.set_stroke_style_str(HOT_CSS);
        ctx.set_line_width(2.6);
        ctx.stroke();
        Ok(())
    }

    /// GJK mode's second canvas: Z = A ⊖ B, the origin, the iteration on display.
    fn paint_z(&self, ctx: &Ctx) -> R {
        let (w, h) = (self.aux_w, self.aux_h);
        clear(ctx, w, h, self.dpr)?;
        let m = &self.model;
        let Some(z) = m.minkowski_difference() else {
            return Ok(());
        };
        let extent = z
            .vertices()
            .iter()
            .fold(0.1f64, |e, p| e.max(p.x.abs()).max(p.y.abs()));
        // Half-size in steps of 0.25 m, so the view does not breathe on every drag.
        let half = (extent * 1.12 / 0.25).ceil() * 0.25;
        let view = View::new(w, h, 0.0, 0.0, half);
        let pen = Pen { ctx, view };
        // Axes through the origin.
        pen.seg(v2(-2.0 * half, 0.0), v2(2.0 * half, 0.0), GRID_CSS, 1.0);
        pen.seg(v2(0.0, -2.0 * half), v2(0.0, 2.0 * half), GRID_CSS, 1.0);
        pen.fill_poly(z.vertices(), Z_FILL);
        pen.stroke_poly(z.vertices(), true, Z_STROKE, 1.6);
        for &p in z.vertices() {
            pen.dot(p, 2.2, Z_STROKE)?;
        }
        let o = m.gjk_output();
        let shown = m.gjk_shown();
        let last = shown == m.gjk_trace().len();
        if let Some(st) = shown.checked_sub(1).and_then(|k| m.gjk_trace().get(k)) {
            let x = st.nearest;
            let xl = x.norm();
            if last && !o.intersecting && xl > 0.0 {
                // The certificate: the supporting line through x ⟂ x; no point of Z lies on the origin's side.
                let d = v2(-x.y, x.x);
                let u = x / xl;
                let far = 4.0 * half;
                let band = [
                    x - d / xl * far,
                    x + d / xl * far,
                    x + d / xl * far - u * far,
                    x - d / xl * far - u * far,
                ];
                pen.fill_poly(&band, "rgba(21, 128, 61, 0.08)");
                pen.line(x, d, CERT_CSS, 2.5);
            } else if xl > 0.0 {
                // The line through z_k ⟂ x_k bounds how far Z reaches toward the origin.
                pen.dash(true)?;
                pen.line(st.support, v2(-x.y, x.x), HOT_CSS, 1.2);
                pen.line(x, v2(-x.y, x.x), MUTED, 1.0);
                pen.dash(false)?;
            }
            match st.simplex.len() {
                1 => pen.dot(st.simplex[0], 5.0, ROBOT_CSS)?,
                _ => {
                    if st.simplex.len() == 3 {
                        pen.fill_poly(&st.simplex, "rgba(37, 99, 235, 0.15)");
                    }
                    pen.stroke_poly(&st.simplex, st.simplex.len() == 3, ROBOT_CSS, 2.4);
                    for &p in &st.simplex {
                        pen.dot(p, 3.5, ROBOT_CSS)?;
                    }
                }
            }
            pen.dash(true)?;
            pen.seg(Vec2::zeros(), x, INK_CSS, 1.4);
            pen.dash(false)?;
            pen.dot(x, 4.5, INK_CSS)?;
            pen.ctx.set_font("600 12px system-ui, sans-serif");
            pen.text(x, &format!("x{shown}"), 7.0, -7.0, INK_CSS)?;
            if !(last && o.intersecting) {
                pen.dot(st.support, 4.5, HOT_CSS)?;
                pen.text(st.support, &format!("z{shown}"), 7.0, 14.0, HOT_CSS)?;
            }
            pen.ctx.set_font("12px system-ui, sans-serif");
        }
        // The origin.
        let (ox, oy) = view.to_screen(0.0, 0.0);
        ctx.set_stroke_style_str(INK_CSS);
        ctx.set_line_width(1.8);
        ctx.begin_path();
        ctx.move_to(ox - 7.0, oy);
        ctx.line_to(ox + 7.0, oy);
        ctx.move_to(ox, oy - 7.0);
        ctx.line_to(ox, oy + 7.0);
        ctx.stroke();
        ctx.set_fill_style_str(INK_CSS);
        ctx.fill_text("origin", ox + 6.0, oy + 14.0)?;
        ctx.set_font("600 12px system-ui, sans-serif");
        ctx.fill_text("Z = robot ⊖ obstacle", 8.0, 16.0)?;
        ctx.set_font("12px system-ui, sans-serif");
        ctx.set_fill_style_str(MUTED);
        let note = if !last {
            format!(
                "iteration {shown} of {}: simplex, nearest point x{shown}, support z{shown}",
                o.iterations
            )
        } else if o.intersecting {
            "the origin lies in Z: the bodies overlap".to_string()
        } else {
            format!(
                "green line: certificate · ‖x{shown}‖ = {} m",
                fmt_num(o.distance, 3)
            )
        };
        ctx.fill_text(&note, 8.0, h - 8.0)?;
        Ok(())
    }
}

impl StudioModel {
    /// Whether the heading sits exactly on the stack slice at θ (radians).
    fn on_slice_at(&self, t: f64) -> bool {
        (deg(t) - self.theta_deg).abs() < 1e-9
    }
}

/// A number with `d` decimals, without "-0".
fn fmt_num(x: f64, d: usize) -> String {
    let s = format!("{x:.d$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s.replace('-', "−")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cspace::gjk::gjk;
    use cspace::rng::SplitMix64;

    fn close(a: [f64; 2], b: [f64; 2]) -> bool {
        (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12
    }

    #[test]
    fn star_preset_at_0_and_30_degrees() {
        let mut m = StudioModel::from_preset("star").unwrap();
        let r = m.readout();
        let angles: Vec<f64> = r.merged.iter().map(|e| e.angle_deg).collect();
        let want = [0.0, 0.0, 90.0, 90.0, 180.0, 225.0, 270.0];
        assert_eq!(angles.len(), 7);
        for (a, b) in angles.iter().zip(want) {
            assert!((a - b).abs() < 1e-9, "{angles:?}");
        }
        let labels: Vec<&str> = r.merged.iter().map(|e| e.label.as_str()).collect();
        assert_eq!(labels, ["−n3R", "n1W", "−n1R", "n2W", "n3W", "−n2R", "n4W"]);
        let emitted = [
            [2.0, 0.8],
            [2.0, 1.0],
            [2.0, 2.0],
            [1.8, 2.0],
            [0.8, 2.0],
            [0.8, 1.0],
            [1.0, 0.8],
        ];
        assert_eq!(r.emitted.len(), 7);
        for (a, b) in r.emitted.iter().zip(emitted) {
            assert!(close(*a, b), "{:?}", r.emitted);
        }
        assert_eq!((r.vertex_count, r.steps, r.step), (5, 7, 7));
        let want_v = [[1.0, 0.8], [2.0, 0.8], [2.0, 2.0], [0.8, 2.0], [0.8, 1.0]];
        let k0 = r
            .vertices
            .iter()
            .position(|v| close(*v, want_v[0]))
            .unwrap();
        for (t, w) in want_v.iter().enumerate() {
            assert!(close(r.vertices[(k0 + t) % 5], *w), "{:?}", r.vertices);
        }
        assert!((r.area - 1.42).abs() < 1e-12, "{}", r.area);
        assert!(r.brute_force_agrees);
        assert_eq!(r.brute_force_vertex_count, 5);
        m.set_theta_deg(30.0).unwrap();
        let r = m.readout();
        assert_eq!((r.vertex_count, r.theta), (7, 30.0));
        assert!(r.brute_force_agrees);
        assert_eq!(r.step, r.steps, "a stepper at its end stays there");
    }

    #[test]
    fn stepping_walks_the_merged_list() {
        let mut m = StudioModel::from_preset("star").unwrap();
        assert!(m.set_step(0));
        assert!(m.readout().current.is_none());
        assert!(!m.step_back());
        assert!(m.step_forward());
        let c = m.readout().current.unwrap();
        assert_eq!((c.index, c.kind, c.label.as_str()), (1, "A", "E3R, o1"));
        assert!(close(c.from, [2.0, 0.8]) && close(c.to, [2.0, 1.0]));
        assert!(m.step_forward());
        let c = m.readout().current.unwrap();
        assert_eq!(
            (c.kind, c.label.as_str(), c.entry.as_str()),
            ("B", "E1W, r1", "n1W")
        );
        while m.step_forward() {}
        assert_eq!(m.step(), 7);
        assert!(m.at_end());
        // Stack mode steps through the slices, setting θ.
        m.set_mode("stack").unwrap();
        m.set_theta_deg(30.0).unwrap();
        assert_eq!(m.slice_index(), 14);
        assert!(m.step_forward());
        assert_eq!(m.theta_deg(), 45.0);
        assert_eq!(m.readout().slices, 24);
        // GJK mode steps through the iterations.
        m.set_mode("gjk").unwrap();
        m.set_theta_deg(0.0).unwrap();
        let n = m.gjk_trace().len();
        assert!(n == 3 && m.gjk_shown() == n, "{n}");
        assert!(m.set_step(1));
        assert_eq!(m.readout().gjk.shown, 1);
        assert!(m.set_mode("cube").is_err() && m.mode == Mode::Gjk);
    }

    #[test]
    fn f7_table_at_qa_and_qb() {
        let mut m = StudioModel::from_preset("contacts_f7").unwrap();
        let want: [(&str, f64, f64); 7] = [
            ("E1R, o4", -0.658, -0.575),
            ("E2R, o1", -0.565, -0.233),
            ("E3R, o2", -1.236, -1.715),
            ("E1W, r3", -0.800, -0.800),
            ("E2W, r1", -1.200, -1.700),
            ("E3W, r1", -0.700, -0.700),
            ("E4W, r2", -0.400, 0.100),
        ];
        let r = m.readout();
        assert_eq!((r.at, r.contacts.len()), (Some("qa"), 7));
        for (row, w) in r.contacts.iter().zip(want) {
            assert_eq!(row.label, w.0);
            assert!(
                (row.value - w.1).abs() < 5e-4,
                "{} {}",
                row.label,
                row.value
            );
        }
        assert!(r.collision && r.separating.is_none() && r.gjk.intersecting);
        assert_eq!(r.contacts.iter().filter(|c| c.kind == "A").count(), 3);
        m.set_at("qb").unwrap();
        let r = m.readout();
        assert_eq!(r.at, Some("qb"));
        for (row, w) in r.contacts.iter().zip(want) {
            assert!(
                (row.value - w.2).abs() < 5e-4,
                "{} {}",
                row.label,
                row.value
            );
            assert_eq!(row.holds, w.2 <= 0.0);
        }
        assert!(!r.collision);
        assert_eq!(r.separating.as_deref(), Some("E4W, r2"));
        assert!(!r.gjk.intersecting && (r.gjk.distance - 0.1).abs() < 1e-12);
        assert!(m.set_at("qc").is_err());
        let mut s = StudioModel::from_preset("star").unwrap();
        assert!(s.set_at("qa").is_err());
        assert!(StudioModel::from_preset("square").is_err());
    }

    fn random_convex(rng: &mut SplitMix64, centre: Vec2, size: f64) -> ConvexPolygon {
        rng.convex_polygon(centre, size)
    }

    #[test]
    fn gjk_and_contacts_equal_the_core_on_seeded_pairs() {
        let mut rng = SplitMix64::new(0x5eed_0005);
        let mut m = StudioModel::from_preset("star").unwrap();
        let mut overlaps = 0;
        for _ in 0..50 {
            let size = rng.range(0.1, 0.6);
            let robot = random_convex(&mut rng, v2(0.0, 0.0), size);
            let centre = v2(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let obstacle = random_convex(&mut rng, centre, 0.7);
            let (x, y, th) = (
                rng.range(-1.5, 1.5),
                rng.range(-1.5, 1.5),
                rng.range(-180.0, 180.0),
            );
            let vs = |p: &ConvexPolygon| p.vertices().iter().map(|&v| pt(v)).collect::<Vec<_>>();
            m.set_robot(&vs(&robot)).unwrap();
            m.set_obstacle(&vs(&obstacle)).unwrap();
            m.set_theta_deg(th).unwrap();
            m.set_pose(x, y);
            let placed = robot.transformed(x, y, rad(th));
            let core = gjk(&Rounded::polygon(&placed), &Rounded::polygon(&obstacle));
            let g = m.readout().gjk;
            assert_eq!(g.distance, core.distance);
            assert_eq!(g.iterations, core.iterations);
            assert_eq!(g.intersecting, core.intersecting);
            assert_eq!(
                (g.witness_a, g.witness_b),
                (pt(core.witness_a), pt(core.witness_b))
            );
            overlaps += g.intersecting as usize;
            let table = contact_table(&robot, (x, y, rad(th)), &obstacle);
            let r = m.readout();
            assert_eq!(r.contacts.len(), table.len());
            assert_eq!(r.collision, core.intersecting, "contacts and GJK agree");
            assert!(r.brute_force_agrees);
        }
        assert!(overlaps > 0 && overlaps < 50, "{overlaps}");
    }

    #[test]
    fn refused_edits_keep_the_previous_polygon() {
        let mut m = StudioModel::from_preset("star").unwrap();
        let before = m.obstacle().clone();
        // Pull o1 = (2, 1) into the square: a right turn at o1.
        let err = m.move_vertex(Body::Obstacle, 0, v2(1.3, 1.6)).unwrap_err();
        assert!(
            err.contains("refused") && err.contains("not be convex"),
            "{err}"
        );
        assert_eq!(*m.obstacle(), before);
        // Drag the robot's r2 = (0.2, 0) across the edge r3 → r1: the triangle turns clockwise.
        let robot = m.robot().clone();
        let p = m.placed().vertex(0) + v2(-0.3, 0.1);
        let err = m.move_vertex(Body::Robot, 1, p).unwrap_err();
        assert!(err.contains("clockwise"), "{err}");
        assert_eq!(*m.robot(), robot);
        assert_eq!(m.readout().vertex_count, 5);
        // A valid edit goes through and everything follows.
        assert!(m.move_vertex(Body::Obstacle, 0, v2(2.3, 0.9)).unwrap());
        let r = m.readout();
        assert!(close(r.obstacle[0], [2.3, 0.9]) && r.brute_force_agrees);
        assert!(m
            .set_obstacle(&[[0.0, 0.0], [0.0, 1.0], [1.0, 0.0]])
            .is_err());
        assert!(close(m.readout().obstacle[0], [2.3, 0.9]));
    }

    #[test]
    fn drags_and_keys() {
        let mut m = StudioModel::from_preset("star").unwrap();
        // Grab the obstacle's o3 = (1, 2) and drag it.
        assert_eq!(
            m.plane_down(v2(1.01, 2.0), 0.05),
            Grab::Vertex(Body::Obstacle, 2)
        );
        assert!(m.plane_move(v2(0.9, 2.2), 0.05).unwrap());
        m.release();
        assert!(close(pt(m.obstacle().vertex(2)), [0.9, 2.2]));
        assert!(m.readout().brute_force_agrees);
        // Grab the robot's body and move it.
        let inside = m.pose() + v2(0.05, 0.05);
        assert!(matches!(m.plane_down(inside, 0.01), Grab::Pose(_)));
        assert!(m.plane_move(inside + v2(0.1, 0.0), 0.01).unwrap());
        m.release();
        assert!(close(pt(m.pose()), [0.6, 1.3]));
        // The keyboard moves the picked vertex (robot vertices in the world frame).
        m.set_theta_deg(90.0).unwrap();
        m.set_pick_index(2); // r2
        assert_eq!(m.pick, Pick::Vertex(Body::Robot, 1));
        let w0 = m.vertex_world(Body::Robot, 1);
        assert!(m.nudge(0.0, 0.02).unwrap());
        let w1 = m.vertex_world(Body::Robot, 1);
        assert!((w1 - w0 - v2(0.0, 0.02)).norm() < 1e-12);
        assert_eq!(m.picks().len(), 1 + 3 + 4);
        m.set_pick_index(0);
        assert!(m.nudge(-0.1, 0.0).unwrap());
        assert!(close(pt(m.pose()), [0.5, 1.3]));
        // Contacts follow the pose.
        let t = contact_table(m.robot(), (0.5, 1.3, rad(90.0)), m.obstacle());
        assert_eq!(m.readout().contacts.len(), t.len());
    }

    #[test]
    fn formatting() {
        assert_eq!(fmt_num(-0.0001, 2), "0.00");
        assert_eq!(fmt_num(-1.5, 1), "−1.5");
        assert_eq!(fmt_num(30.0, 1), "30.0");
    }
}
