//! The heading planner's state (Exercise 6): a translation scene, its verdict at the current heading (the QO_i(θ),
//! the decomposition, the start's component, a path) and the strip of every whole-degree heading with its verdict
//! and the exact boundary headings, recomputed when an obstacle moves. Plain Rust over the core, tested natively.
use cspace::math::{deg, norm, rad};
use cspace::translate::{Decomposition, Sweep, SweepPass, TranslationScene, Verdict};
use cspace::{presets, v2, Vec2};

/// The preset of the exercise.
pub const PRESET: &str = "rod";
/// Metres per second the robot moves along the path when it plays.
pub const PLAY_SPEED: f64 = 1.0;

/// What can be picked and moved: an obstacle, the start or the goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Item {
    Obstacle(usize),
    Start,
    Goal,
}

/// What a pointer holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grab {
    None,
    /// An item, grabbed at this offset from its centre.
    Item(Item, Vec2),
    /// Vertex i of obstacle k.
    Vertex(usize, usize),
    /// The heading strip (sets θ).
    Strip,
}

/// How many headings of the strip a drag step (or an animation frame after it) brings up to date at most: the
/// strip's 360 verdicts cost about 13 ms in wasm for the exercise's scene, too much for every pointer move on a phone
/// (issue 12), so during a drag they are redone 45 at a time, going round the strip, until all 360 hold for the scene
/// as it now is.
pub const STRIP_CHUNK: usize = 45;

/// What one step of the strip may cost, in the units of `cspace::cost::sweep_cost` (one decomposition of E
/// C-obstacle edges counts E³): 16 headings of 9 crossing bars (the page's budget), about 12 ms in wasm at CPU ×1.
pub const STEP_COST: f64 = 6e6;

/// A strip that costs at most this much is swept in one step when nothing is held (a key, a new scene, the end of a
/// drag): the exercise's rod costs 4.0 × 10⁷ (about 13 ms in wasm).
pub const ONE_STEP_STRIP: f64 = 5e7;

/// The planner's state.
#[derive(Debug, Clone)]
pub struct PlannerModel {
    pub scene: TranslationScene,
    verdict: Verdict,
    decomposition: Decomposition,
    strip: Sweep,
    /// The strip's verdicts being redone after an edit (`strip` is the last complete sweep until they all are).
    strip_pass: Option<SweepPass>,
    /// A predict box asks for the boundary headings: the strip is painted blank until it is answered.
    pub strip_concealed: bool,
    pub pick: Item,
    pub hovered: Option<Item>,
    /// The reference point under the pointer on the plane.
    pub ghost: Option<Vec2>,
    pub grab: Grab,
    pub keyboard: Option<usize>,
    /// How far along the path the robot is while it plays, m.
    play: Option<f64>,
}

impl PlannerModel {
    pub fn new(scene: TranslationScene) -> PlannerModel {
        PlannerModel::showing(scene, None)
    }

    /// The model of `scene`, its strip swept now when one step's cost allows it and otherwise over the frames after,
    /// `before` (the strip of the scene it replaces, or none: no heading with a path) shown meanwhile.
    fn showing(scene: TranslationScene, before: Option<Sweep>) -> PlannerModel {
        let before = before.unwrap_or_else(|| SweepPass::over(1.0, None).finish());
        let mut m = PlannerModel {
            verdict: scene.verdict(scene.theta),
            decomposition: scene.decompose(scene.theta),
            strip_pass: Some(SweepPass::over(1.0, Some(&before))),
            strip: before,
            strip_concealed: false,
            scene,
            pick: Item::Obstacle(0),
            hovered: None,
            ghost: None,
            grab: Grab::None,
            keyboard: None,
            play: None,
        };
        m.refine_strip();
        m
    }

    /// A preset by name (`rod`).
    ///
    /// # Errors
    /// Any other name.
    pub fn from_preset(name: &str) -> Result<PlannerModel, String> {
        presets::translation(name)
            .map(PlannerModel::new)
            .ok_or_else(|| format!("preset \"{name}\" is not accepted; use: {PRESET}"))
    }

    /// Replace the scene from its JSON text, keeping the heading; the previous state stays on error.
    ///
    /// # Errors
    /// The scene parser's message.
    pub fn set_scene_json(&mut self, json: &str) -> Result<(), String> {
        let theta = self.scene.theta;
        let scene = TranslationScene::from_json(json).map_err(|e| e.to_string())?;
        // The strip decomposes the free space at 360 headings: bounded before any of it (issue 35.2).
        cspace::cost::sweep_within(
            &scene,
            360,
            cspace::cost::PAGE_SWEEP_BUDGET,
            "the page's widgets",
        )?;
        let before = core::mem::replace(&mut self.strip, SweepPass::over(1.0, None).finish());
        *self = PlannerModel::showing(scene, Some(before));
        self.set_theta_deg(deg(theta))
    }

    /// The verdict at the current heading.
    pub fn verdict(&self) -> &Verdict {
        &self.verdict
    }
    pub fn decomposition(&self) -> &Decomposition {
        &self.decomposition
    }
    /// The 1° strip of headings.
    pub fn strip(&self) -> &Sweep {
        &self.strip
    }
    /// The heading in degrees.
    pub fn theta_deg(&self) -> f64 {
        cspace::math::round(deg(self.scene.theta) * 1e9) / 1e9
    }

    /// The heading, within ±1e6 degrees (wrapped to −180…180).
    ///
    /// # Errors
    /// Not a number or beyond ±1e6.
    pub fn set_theta_deg(&mut self, d: f64) -> Result<(), String> {
        if d.is_nan() || d.abs() > 1e6 {
            return Err(format!(
                "theta {d} is not accepted; give the heading in degrees"
            ));
        }
        let d = d - 360.0 * libm::floor((d + 180.0) / 360.0);
        if rad(d) != self.scene.theta {
            self.scene.theta = rad(d);
            self.play = None;
            self.recompute_heading();
        }
        Ok(())
    }

    fn recompute_heading(&mut self) {
        self.verdict = self.scene.verdict(self.scene.theta);
        self.decomposition = self.scene.decompose(self.scene.theta);
    }

    /// Everything again: the heading's verdict and the strip (an obstacle moved). The strip is redone a step at a
    /// time ([`PlannerModel::refine_strip`]), the first step now: all of it when the scene is cheap and nothing is
    /// held (a key).
    fn recompute_all(&mut self) {
        self.recompute_heading();
        match self.strip_pass.as_mut() {
            Some(pass) => pass.restart(),
            None => self.strip_pass = Some(SweepPass::over(1.0, Some(&self.strip))),
        }
        self.refine_strip();
    }

    /// Decompositions one step of the strip may do: all of them for a cheap strip with nothing held; otherwise
    /// [`STEP_COST`] over one decomposition's cost, and during a drag at most [`STRIP_CHUNK`].
    fn step_budget(&self) -> usize {
        let held = !matches!(self.grab, Grab::None);
        if !held && cspace::cost::sweep_cost(&self.scene, 360) <= ONE_STEP_STRIP {
            return usize::MAX;
        }
        let one = cspace::cost::sweep_cost(&self.scene, 1).max(1.0);
        let n = libm::floor(STEP_COST / one).clamp(1.0, 360.0) as usize;
        if held {
            n.min(STRIP_CHUNK)
        } else {
            n
        }
    }

    /// One step of the strip still owed to the current scene; once none is owed, the strip is the sweep of the
    /// scene as it is (bit for bit what `cspace::translate::sweep` gives). True when it did something.
    pub fn refine_strip(&mut self) -> bool {
        let budget = self.step_budget();
        let Some(pass) = self.strip_pass.as_mut() else {
            return false;
        };
        if pass.advance(&self.scene, budget) {
            if let Some(done) = self.strip_pass.take() {
                self.strip = done.finish();
            }
        }
        true
    }

    /// Whether the strip still owes verdicts to the scene (it shows the last complete sweep meanwhile).
    pub fn strip_pending(&self) -> bool {
        self.strip_pass.is_some()
    }

    /// An item's centre: an obstacle's centroid, the start or the goal.
    pub fn position(&self, it: Item) -> Option<Vec2> {
        match it {
            Item::Obstacle(k) => self.scene.obstacles.get(k).map(|o| o.polygon.centroid()),
            Item::Start => Some(self.scene.start),
            Item::Goal => Some(self.scene.goal),
        }
    }

    /// Every item, in the order `n` cycles them: the movable obstacles, the start, the goal.
    pub fn items(&self) -> Vec<Item> {
        (0..self.scene.obstacles.len())
            .filter(|&k| self.movable(k))
            .map(Item::Obstacle)
            .chain([Item::Start, Item::Goal])
            .collect()
    }

    /// Move an item so its centre is at c (kept inside the bounds); true when it moved.
    pub fn move_to(&mut self, it: Item, c: Vec2) -> bool {
        let [x0, y0, x1, y1] = self.scene.bounds;
        if !(c.x.is_finite() && c.y.is_finite()) {
            return false;
        }
        let c = v2(c.x.clamp(x0, x1), c.y.clamp(y0, y1));
        let moved = match it {
            Item::Obstacle(k) if !self.movable(k) => false,
            Item::Obstacle(k) => match self.scene.obstacles.get_mut(k) {
                Some(o) => {
                    let d = c - o.polygon.centroid();
                    o.polygon = o.polygon.translated(d);
                    d != Vec2::zeros()
                }
                None => false,
            },
            Item::Start => std::mem::replace(&mut self.scene.start, c) != c,
            Item::Goal => std::mem::replace(&mut self.scene.goal, c) != c,
        };
        if moved {
            self.play = None;
            self.recompute_all();
        }
        moved
    }

    /// Whether obstacle k can be dragged: its centre lies inside the bounds (the room's walls, outside, stay).
    pub fn movable(&self, k: usize) -> bool {
        let [x0, y0, x1, y1] = self.scene.bounds;
        self.scene.obstacles.get(k).is_some_and(|o| {
            let c = o.polygon.centroid();
            c.x > x0 && c.x < x1 && c.y > y0 && c.y < y1
        })
    }

    /// The item under a world point (the start and goal first, then the topmost movable obstacle), within `slack`
    /// metres.
    pub fn item_at(&self, p: Vec2, slack: f64) -> Option<Item> {
        for it in [Item::Start, Item::Goal] {
            if self
                .position(it)
                .is_some_and(|q| norm(q - p) <= 2.0 * slack)
            {
                return Some(it);
            }
        }
        (0..self.scene.obstacles.len())
            .rev()
            .filter(|&k| self.movable(k))
            .find(|&k| self.scene.obstacles[k].polygon.dist_sq_to_point(p) <= slack * slack)
            .map(Item::Obstacle)
    }

    /// The vertex (obstacle, index) of a movable obstacle within `slack` of p, if any.
    pub fn vertex_at(&self, p: Vec2, slack: f64) -> Option<(usize, usize)> {
        (0..self.scene.obstacles.len())
            .rev()
            .filter(|&k| self.movable(k))
            .find_map(|k| {
                let vs = self.scene.obstacles[k].polygon.vertices();
                (0..vs.len())
                    .find(|&i| norm(vs[i] - p) <= slack)
                    .map(|i| (k, i))
            })
    }

    /// Moves vertex i of obstacle k to p (kept inside the bounds), as the Studio edits its polygons: an edit that
    /// would make the obstacle non-convex, clockwise or merge two vertices is refused and the obstacle stays.
    ///
    /// # Errors
    /// The refusal, in words.
    pub fn move_vertex(&mut self, k: usize, i: usize, p: Vec2) -> Result<bool, String> {
        let [x0, y0, x1, y1] = self.scene.bounds;
        if !self.movable(k) || !p.x.is_finite() || !p.y.is_finite() {
            return Ok(false);
        }
        let p = v2(p.x.clamp(x0, x1), p.y.clamp(y0, y1));
        let o = &self.scene.obstacles[k];
        let mut vs = o.polygon.vertices().to_vec();
        if i >= vs.len() || vs[i] == p {
            return Ok(false);
        }
        vs[i] = p;
        let n = vs.len();
        match cspace::ConvexPolygon::try_new(vs) {
            Ok(q) if q.len() == n && self.contains_centre(&q) => {
                self.scene.obstacles[k].polygon = q;
                self.play = None;
                self.recompute_all();
                Ok(true)
            }
            Ok(_) => Err(format!(
                "Edit refused: with vertex {} there, {} would lose a vertex or leave the box. The previous shape is kept.",
                i + 1,
                o.name
            )),
            Err(e) => Err(format!(
                "Edit refused: with vertex {} there, {} {e}. The previous shape is kept.",
                i + 1,
                o.name
            )),
        }
    }

    /// Whether an edited obstacle stays movable (its centre inside the bounds).
    fn contains_centre(&self, q: &cspace::ConvexPolygon) -> bool {
        let [x0, y0, x1, y1] = self.scene.bounds;
        let c = q.centroid();
        c.x > x0 && c.x < x1 && c.y > y0 && c.y < y1
    }

    /// The robot's outline with its reference point at p, at the current heading.
    pub fn robot_at(&self, p: Vec2) -> Vec<Vec2> {
        self.scene
            .robot
            .transformed(p.x, p.y, self.scene.theta)
            .vertices()
            .to_vec()
    }

    /// Play the path (false when there is none).
    pub fn set_playing(&mut self, on: bool) -> bool {
        self.play = (on && self.verdict.path.is_some()).then_some(0.0);
        self.play.is_some()
    }
    pub fn playing(&self) -> bool {
        self.play.is_some()
    }

    /// Advance the robot along the path by dt seconds; it stops at the goal.
    pub fn step(&mut self, dt: f64) -> bool {
        let (Some(s), Some(len)) = (self.play, self.verdict.path_length()) else {
            return false;
        };
        let s = s + dt.clamp(0.0, 0.25) * PLAY_SPEED;
        self.play = (s < len).then_some(s);
        true
    }

    /// Where the robot's reference point is along the path while it plays.
    pub fn play_point(&self) -> Option<Vec2> {
        let (s, path) = (self.play?, self.verdict.path.as_ref()?);
        let mut left = s;
        for w in path.windows(2) {
            let l = norm(w[1] - w[0]);
            if left <= l && l > 0.0 {
                return Some(w[0] + (w[1] - w[0]) * (left / l));
            }
            left -= l;
        }
        path.last().copied()
    }

    /// The end of a drag: the strip catches up in one step when it is cheap, else over the frames after.
    pub fn release(&mut self) {
        self.grab = Grab::None;
        self.refine_strip();
    }
}
