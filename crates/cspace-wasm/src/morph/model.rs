//! The C-Space Morph's state: a Workbench scene, its torus raster kept live while the reader drags (one cached grid
//! per obstacle, QO(A ∪ B) = QO(A) ∪ QO(B)), the components of QO and Qfree, the arm's configuration and what the
//! pointer and the keyboard hold. Plain Rust over the core, tested natively.
use cspace::math::{norm, rad, TAU};
use cspace::raster::readout::query_path;
use cspace::raster::{Components, Engine, PathSearch, Rasterizer, TorusGrid, TorusPath};
use cspace::rng::SplitMix64;
use cspace::robot::elbow_up_at;
use cspace::{presets, v2, Scene, Vec2, T2};

use crate::editor::BlockEditor;

/// What a pointer grabbed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grab {
    None,
    /// Obstacle k, grabbed at this offset from its centroid.
    Obstacle(usize, Vec2),
    /// The arm's tip (moved by inverse kinematics).
    Tip,
    /// The torus chart (sets q).
    Chart,
    /// The query's start or goal on the chart.
    End(End),
}

/// An end of the query.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    Start,
    Goal,
}

/// What the arrow keys move on the chart: q, or an end of the query (`n` cycles them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartItem {
    Q,
    End(End),
}

impl ChartItem {
    pub fn name(self) -> &'static str {
        match self {
            ChartItem::Q => "q",
            ChartItem::End(End::Start) => "start",
            ChartItem::End(End::Goal) => "goal",
        }
    }
}

/// θ1 rows of the naive edge test's comparison done per deferred step.
pub const MISSES_ROWS: usize = 40;

/// Cells per second the arm moves along the path when the path plays.
pub const PATH_CELLS_PER_S: f64 = 60.0;

/// Link radii the thickness control accepts (metres).
pub const THICKNESS_MAX: f64 = cspace::scene::LINK_RADIUS_MAX;

/// The seeded "play" motion: the first obstacle slides on a Lissajous curve while the arm sweeps. Stopping puts
/// both back where they were when play began.
#[derive(Debug, Clone)]
struct Play {
    t: f64,
    phase: [f64; 2],
    origin: Vec2,
    /// The first obstacle as it was when play began, restored exactly on Stop.
    saved: Option<cspace::ConvexPolygon>,
    q: T2,
    on: bool,
}

/// The Morph's state.
#[derive(Debug, Clone)]
pub struct MorphModel {
    /// The scene; its arm's link radius is the widget's thickness.
    pub scene: Scene,
    pub thickness: f64,
    raster: Rasterizer,
    qo: Components,
    free: Components,
    pub q: T2,
    pub elbow_up: bool,
    /// The configuration under the pointer on the chart.
    pub hover: Option<T2>,
    pub hovered_obstacle: Option<usize>,
    /// The obstacle the arrow keys move.
    pub pick: usize,
    /// Whether the workspace canvas has keyboard focus (the picked obstacle is ringed then).
    pub keyboard: bool,
    pub grab: Grab,
    /// What the chart's arrow keys move.
    pub chart_pick: ChartItem,
    play: Play,
    /// The shortest path between the query's cells on the current raster (§3.2.2), kept with the raster.
    path: Option<TorusPath>,
    search: PathSearch,
    /// Where the arm is along the path while it plays, in moves from the start.
    path_play: Option<f64>,
    /// Half the side of the square window the workspace shows (and keeps every obstacle inside), m.
    window: f64,
    /// The preset the scene came from, if it came from one.
    pub preset: Option<String>,
    /// The resolution (degrees per cell) and link radius the scene was written with: what removing the
    /// `resolution` or `thickness` attribute goes back to.
    pub written: (f64, f64),
    /// The cells the naive edge-crossing test calls free although the capsule test collides ([`cspace::naive`]),
    /// kept only for a scene that asks for the comparison (the `buried` preset).
    misses: Option<cspace::BitGrid>,
    /// The misses are for an older raster: a drag step left them for a later frame ([`MorphModel::refine_misses`]).
    misses_stale: bool,
    /// The pass that brings the misses up to date, a few rows a frame: its grid and the rows done.
    misses_work: Option<(cspace::BitGrid, usize)>,
    /// The Certify control: whole cells decided, refined on request (§3.2.2).
    pub certify: super::certify::Certify,
    /// With Certify on: where the sampled path first collides between its cell centres, with (link, obstacle).
    sampled_hit: Option<(T2, (usize, usize))>,
    /// The planner panel: a planner's recorded run on this raster between the query's ends.
    pub plan: super::plan::PlanPanel,
    /// A raster too long for a frame, waiting for a Worker ([`super::job`]).
    pub jobs: super::job::Jobs,
}

impl MorphModel {
    /// A model of a validated scene.
    pub fn new(scene: Scene) -> Self {
        MorphModel::build(scene, None)
    }

    /// A model of a validated scene, with its raster when a Worker made it (else it is made here).
    pub(super) fn build(scene: Scene, raster: Option<Rasterizer>) -> Self {
        let thickness = scene.arm.radius();
        let q = scene
            .query
            .map(|q| q.start)
            .unwrap_or(T2::from_deg(90.0, -60.0));
        let mut m = MorphModel {
            raster: Rasterizer::new(scene.n1, scene.n2),
            scene,
            thickness,
            qo: Components::new(),
            free: Components::new(),
            q,
            elbow_up: elbow_up_at(q, true),
            hover: None,
            hovered_obstacle: None,
            pick: 0,
            keyboard: false,
            grab: Grab::None,
            chart_pick: ChartItem::Q,
            path: None,
            search: PathSearch::new(),
            path_play: None,
            play: Play {
                t: 0.0,
                phase: [0.0; 2],
                origin: Vec2::zeros(),
                saved: None,
                q,
                on: false,
            },
            window: 1.0,
            preset: None,
            written: (0.0, 0.0),
            misses: None,
            misses_stale: false,
            misses_work: None,
            certify: Default::default(),
            sampled_hit: None,
            plan: Default::default(),
            jobs: Default::default(),
        };
        m.written = (360.0 / m.scene.n1.max(1) as f64, m.thickness);
        m.window = m.scene.view_half_width();
        let mut rng = SplitMix64::new(2026);
        m.play.phase = [rng.range(0.0, TAU), rng.range(0.0, TAU)];
        match raster {
            Some(r) => {
                m.raster = r;
                m.relabel();
            }
            None => m.recompute_all(),
        }
        m
    }

    /// A scene preset by name.
    ///
    /// # Errors
    /// When the name is not a scene preset.
    pub fn from_preset(name: &str) -> Result<Self, String> {
        let mut m = presets::scene(name).map(Self::new).ok_or_else(|| {
            format!(
                "preset \"{name}\" is not a Workbench preset; use one of: {}",
                presets::SCENE_PRESETS.join(", ")
            )
        })?;
        m.preset = Some(name.to_string());
        if name == "buried" {
            m.misses = Some(cspace::BitGrid::new(0, 0));
            m.relabel();
        }
        Ok(m)
    }

    /// Whether the naive test's misses wait for a later frame.
    pub fn misses_pending(&self) -> bool {
        self.misses.is_some() && self.misses_stale
    }

    /// One deferred step of the naive test's misses: `MISSES_ROWS` rows (a whole pass was 130 ms of one task on a
    /// phone); true when the pass is done and they changed.
    pub fn refine_misses(&mut self) -> bool {
        if !self.misses_pending() {
            return false;
        }
        let bits = self.raster.combined();
        let (mut grid, done) = self
            .misses_work
            .take()
            .unwrap_or_else(|| (cspace::BitGrid::new(bits.n1(), bits.n2()), 0));
        let end = (done + MISSES_ROWS).min(bits.n1());
        cspace::naive::misses_rows(&self.scene, bits, done..end, &mut grid);
        if end < bits.n1() {
            self.misses_work = Some((grid, end));
            return false;
        }
        self.misses = Some(grid);
        self.misses_stale = false;
        true
    }

    /// Where the naive edge-crossing test disagrees with the capsule test, when the scene compares them.
    pub fn misses(&self) -> Option<&cspace::BitGrid> {
        self.misses.as_ref()
    }

    /// Whether the torus panel shows when no attribute says: on the lab, whose argument is about the torus.
    pub fn torus_by_default(&self) -> bool {
        self.preset.as_deref() == Some("lab")
    }

    /// Replace the scene, keeping q; the previous state is untouched on error.
    ///
    /// # Errors
    /// The scene parser's message.
    pub fn set_scene_json(&mut self, json: &str) -> Result<(), String> {
        let scene = morph_scene(json)?;
        self.adopt(scene);
        Ok(())
    }

    /// A new scene (its raster made, or made here), keeping q, the Certify control, the planner and the naive
    /// test's comparison.
    pub(super) fn take_new_scene(&mut self, scene: Scene, raster: Option<Rasterizer>) {
        let q = self.q;
        let compare = self.misses.is_some();
        let (on, depth) = (self.certify.on, self.certify.depth);
        let planner = self.plan.name();
        let jobs = core::mem::take(&mut self.jobs);
        *self = MorphModel::build(scene, raster);
        self.jobs = jobs;
        self.certify.depth = depth;
        self.set_certify(on);
        // The name was accepted before, so it is again.
        let kept = self.set_planner(planner);
        debug_assert!(kept.is_ok());
        if compare {
            self.misses = Some(cspace::BitGrid::new(0, 0));
            self.relabel();
        }
        self.set_q(q);
    }

    /// The same scene at another resolution or link radius (its raster made, or made here).
    pub(super) fn take_same_scene(&mut self, scene: Scene, raster: Option<Rasterizer>) {
        self.thickness = scene.arm.radius();
        self.scene = scene;
        match raster {
            Some(r) => {
                self.raster = r;
                self.relabel();
            }
            None => self.recompute_all(),
        }
    }

    /// Rasterize every obstacle and relabel.
    pub fn recompute_all(&mut self) {
        self.raster.rasterize(&self.scene, 0.0, Engine::Fast);
        self.relabel();
    }

    /// Rasterize only obstacle k and relabel.
    pub fn recompute_obstacle(&mut self, k: usize) {
        self.raster
            .update_obstacle(&self.scene, 0.0, Engine::Fast, k);
        self.relabel();
    }

    fn relabel(&mut self) {
        let bits = self.raster.combined();
        self.qo.compute(bits, true, true, true);
        self.free.compute(bits, false, true, true);
        // The naive test's misses cost a pass over every cell and edge: a drag step leaves them for a frame without
        // one (the buried pin's drag took 83 ms a frame with them inline).
        if self.misses.is_some() {
            if matches!(self.grab, Grab::Obstacle(..)) {
                self.misses_stale = true;
                self.misses_work = None;
            } else {
                self.misses = Some(cspace::naive::misses(&self.scene, bits));
                self.misses_stale = false;
            }
        }
        self.certify.invalidate();
        self.research();
    }

    /// Search the query's path again (the raster or an end changed); a playing path stops.
    fn research(&mut self) {
        let bits = self.raster.combined();
        self.path = query_path(bits, &self.free, self.scene.query, &mut self.search);
        self.path_play = None;
        self.check_sampled_path();
        if matches!(self.grab, Grab::Obstacle(..)) {
            self.plan
                .refresh_during_drag(self.raster.combined(), self.scene.query);
        } else {
            self.plan.refresh(self.raster.combined(), self.scene.query);
        }
    }

    /// Choose the planner panel's planner (by the `planner` property's names) and run it.
    ///
    /// # Errors
    /// An unknown name, with the names accepted.
    pub fn set_planner(&mut self, name: &str) -> Result<(), String> {
        self.plan.set_planner(name)?;
        self.plan.refresh(self.raster.combined(), self.scene.query);
        Ok(())
    }

    /// With Certify on, find where the sampled path collides between its cell centres.
    fn check_sampled_path(&mut self) {
        self.sampled_hit = match (&self.path, self.certify.on) {
            (Some(p), true) => super::certify::sampled_path_collision(&self.scene, p, self.grid()),
            _ => None,
        };
    }

    /// Turn the Certify control on or off.
    pub fn set_certify(&mut self, on: bool) {
        self.certify.set_on(on);
        self.check_sampled_path();
    }

    /// Where the sampled path first collides between cell centres (with Certify on), with (link, obstacle).
    pub fn sampled_hit(&self) -> Option<(T2, (usize, usize))> {
        self.sampled_hit
    }

    /// The sampled raster's pockets: small free components beside a larger one, each as its cells.
    pub fn pockets(&self) -> Vec<Vec<[usize; 2]>> {
        super::certify::pockets(&self.free)
    }

    /// The shortest path between start and goal, when they share a free component.
    pub fn path(&self) -> Option<&TorusPath> {
        self.path.as_ref()
    }

    /// Move an end of the query to the cell centre nearest q (a scene without a query has no ends). True when it
    /// moved.
    pub fn set_end(&mut self, end: End, q: T2) -> bool {
        let snapped = {
            let g = self.grid();
            let (i, j) = g.nearest_cell(q);
            g.point(i, j)
        };
        let Some(query) = self.scene.query.as_mut() else {
            return false;
        };
        let slot = match end {
            End::Start => &mut query.start,
            End::Goal => &mut query.goal,
        };
        if self.raster.grid().nearest_cell(*slot) == self.raster.grid().nearest_cell(snapped) {
            return false;
        }
        *slot = snapped;
        self.query_while_waiting();
        self.research();
        self.certify.requery(self.scene.query);
        true
    }

    /// An end of the query (None without one).
    pub fn end(&self, end: End) -> Option<T2> {
        self.scene.query.map(|q| match end {
            End::Start => q.start,
            End::Goal => q.goal,
        })
    }

    /// Play the path: the arm starts at the start cell and walks the path (false when there is none).
    pub fn set_playing_path(&mut self, on: bool) -> bool {
        self.set_playing(false);
        self.path_play = (on && self.path.is_some()).then_some(0.0);
        if let (Some(p), true) = (&self.path, on) {
            let [i, j] = p.cells[0];
            self.set_q(self.grid().point(i, j));
        }
        self.path_play.is_some()
    }

    pub fn playing_path(&self) -> bool {
        self.path_play.is_some()
    }

    /// Advance the arm along the path by dt seconds; it stops at the goal.
    fn step_path(&mut self, dt: f64) -> bool {
        let (Some(s), Some(p)) = (self.path_play, &self.path) else {
            return false;
        };
        let s = (s + dt * PATH_CELLS_PER_S).min(p.moves() as f64);
        let q = along(self.grid(), &p.cells, s);
        self.path_play = (s < p.moves() as f64).then_some(s);
        self.set_q(q);
        true
    }

    pub fn raster(&self) -> &Rasterizer {
        &self.raster
    }
    pub fn qo_components(&self) -> &Components {
        &self.qo
    }
    pub fn free_components(&self) -> &Components {
        &self.free
    }
    pub fn grid(&self) -> TorusGrid {
        self.raster.grid()
    }
    pub fn playing(&self) -> bool {
        self.play.on
    }

    /// 1 or 2 degrees per cell.
    ///
    /// # Errors
    /// Any other value.
    pub fn set_resolution(&mut self, degrees: f64) -> Result<(), String> {
        let n = if degrees == 1.0 {
            360
        } else if degrees == 2.0 {
            180
        } else {
            return Err(format!(
                "resolution {degrees} is not accepted; use 1 or 2 (degrees per cell)"
            ));
        };
        let latest = self.latest_scene();
        if latest.n1 != n || latest.n2 != n {
            let mut finer = latest.clone();
            (finer.n1, finer.n2) = (n, n);
            let cost = cspace::cost::raster_cost(&finer);
            cspace::cost::within(
                "column–edge tests",
                cost,
                cspace::cost::PAGE_RASTER_BUDGET,
                &finer,
            )?;
            self.adopt_change(finer);
        }
        Ok(())
    }

    /// The link radius in metres, 0…0.1.
    ///
    /// # Errors
    /// Outside that range or not finite.
    pub fn set_thickness(&mut self, r: f64) -> Result<(), String> {
        if !r.is_finite() || !(0.0..=THICKNESS_MAX).contains(&r) {
            return Err(format!(
                "thickness {r} is not accepted; give a link radius between 0 and {THICKNESS_MAX} m"
            ));
        }
        let latest = self.latest_scene();
        if r != latest.arm.radius() {
            let mut thicker = latest.clone();
            thicker.arm = thicker.arm.with_radius(r).map_err(|e| e.to_string())?;
            self.adopt_change(thicker);
        }
        Ok(())
    }

    /// Joints (base, elbow, …, tip) at q.
    pub fn joints(&self, q: T2) -> Vec<Vec2> {
        self.scene.arm.joints(&q.angles())
    }

    /// Which (link, obstacle) meet at q, with the current thickness (0-based).
    pub fn contacts(&self, q: T2) -> Vec<(usize, usize)> {
        self.scene.contacts_at(&q.angles())
    }

    /// Set q (radians), as a click on the torus does.
    pub fn set_q(&mut self, q: T2) {
        self.q = q;
        self.elbow_up = elbow_up_at(q, self.elbow_up);
    }

    /// A pointer went down on the workspace at world point p; `slack` is a few pixels in metres.
    pub fn workspace_down(&mut self, p: Vec2, slack: f64) -> Grab {
        self.interrupt_play();
        let tip = self.scene.arm.tip(&self.q.angles());
        self.grab = if norm(p - tip) <= 2.0 * slack {
            Grab::Tip
        } else if let Some(k) = self.obstacle_at(p, slack) {
            self.pick = k;
            Grab::Obstacle(k, p - self.scene.obstacles[k].polygon.centroid())
        } else {
            Grab::None
        };
        self.grab
    }

    /// The pointer moved on the workspace (dragging or hovering). Returns true when something changed.
    pub fn workspace_move(&mut self, p: Vec2, slack: f64) -> bool {
        match self.grab {
            Grab::Obstacle(k, off) => self.move_obstacle_to(k, p - off),
            Grab::Tip => self.move_tip_to(p),
            Grab::Chart | Grab::End(_) => false,
            Grab::None => {
                let h = self.obstacle_at(p, slack);
                let changed = h != self.hovered_obstacle;
                self.hovered_obstacle = h;
                changed
            }
        }
    }

    /// The drag ended: what it deferred comes in the next frames (the misses, a pass spread over frames) or now
    /// (a roadmap, a few milliseconds).
    pub fn release(&mut self) {
        self.grab = Grab::None;
        if self.plan.pending {
            self.plan.refresh(self.raster.combined(), self.scene.query);
        }
    }

    /// Move the tip toward p by the core's clamped inverse kinematics on the current elbow branch.
    pub fn move_tip_to(&mut self, p: Vec2) -> bool {
        let reached = self.scene.arm.reach_toward(p, self.elbow_up, self.q.th1());
        reached.map(|q| self.q = q).is_some()
    }

    /// Switch to the other inverse-kinematics branch, keeping the tip (a straight or folded arm is its own mirror).
    pub fn toggle_elbow(&mut self) {
        self.elbow_up = !self.elbow_up;
        self.q = self.scene.arm.other_elbow(self.q);
    }

    /// Hover on the torus at (degrees), or leave it (`None`).
    pub fn hover_chart(&mut self, d: Option<(f64, f64)>) {
        self.hover = d.map(|(a, b)| self.snap(rad(a), rad(b)));
    }

    /// The cell-centre configuration nearest to (θ1, θ2).
    pub fn snap(&self, t1: f64, t2: f64) -> T2 {
        let g = self.grid();
        let (i, j) = g.nearest_cell(T2::new(t1, t2));
        g.point(i, j)
    }

    /// Start the seeded motion, or stop it and put the obstacle and the arm back where they were.
    pub fn set_playing(&mut self, on: bool) {
        if on {
            self.path_play = None;
        }
        if on && !self.play.on {
            self.play.origin = self
                .scene
                .obstacles
                .first()
                .map(|o| o.polygon.centroid())
                .unwrap_or_default();
            self.play.saved = self.scene.obstacles.first().map(|o| o.polygon.clone());
            self.play.q = self.q;
            self.play.t = 0.0;
        }
        if !on && self.play.on {
            self.set_q(self.play.q);
            if let (Some(p), Some(o)) = (self.play.saved.take(), self.scene.obstacles.first_mut()) {
                o.polygon = p;
                self.recompute_obstacle(0);
            }
        }
        self.play.on = on;
    }

    /// Stop the motion (and a playing path) where it is (the reader took hold of something).
    pub fn interrupt_play(&mut self) {
        self.play.on = false;
        self.path_play = None;
    }

    /// Advance the motion by dt seconds.
    pub fn step_play(&mut self, dt: f64) -> bool {
        if self.path_play.is_some() && dt.is_finite() {
            return self.step_path(dt.clamp(0.0, 0.25));
        }
        if !self.play.on || self.scene.obstacles.is_empty() || !dt.is_finite() {
            return false;
        }
        let dt = dt.clamp(0.0, 0.25);
        self.play.t += dt;
        let (t, [a, b], o) = (self.play.t, self.play.phase, self.play.origin);
        let sin = cspace::math::sin;
        let c = v2(
            o.x + 0.35 * sin(0.7 * t + a) - 0.35 * sin(a),
            o.y + 0.3 * sin(0.45 * t + b) - 0.3 * sin(b),
        );
        self.set_q(T2::new(self.q.th1() + 0.6 * dt, self.q.th2() + 0.25 * dt));
        self.move_obstacle_to(0, c)
    }
}

/// The configuration s moves along a path of cells (between cell centres, the short way across a seam).
fn along(g: TorusGrid, cells: &[[usize; 2]], s: f64) -> T2 {
    let k = (s.max(0.0) as usize).min(cells.len().saturating_sub(1));
    let a = g.point(cells[k][0], cells[k][1]);
    let Some(next) = cells.get(k + 1) else {
        return a;
    };
    let b = g.point(next[0], next[1]);
    let t = s - k as f64;
    let d = |x: f64, y: f64| cspace::math::wrap_pi(y - x);
    T2::new(
        a.th1() + t * d(a.th1(), b.th1()),
        a.th2() + t * d(a.th2(), b.th2()),
    )
}

impl BlockEditor for MorphModel {
    fn scene(&self) -> &Scene {
        &self.scene
    }
    fn scene_mut(&mut self) -> &mut Scene {
        &mut self.scene
    }
    fn window(&self) -> f64 {
        self.window
    }
    fn obstacle_moved(&mut self, k: usize) {
        self.recompute_obstacle(k);
        self.moved_while_waiting(k);
    }
}

/// A scene the Morph can show: parsed, of two links, and within the page's raster budget.
///
/// # Errors
/// The parser's message, the number of links, or the budget with the estimate.
pub(super) fn morph_scene(json: &str) -> Result<Scene, String> {
    let scene = Scene::from_json(json).map_err(|e| e.to_string())?;
    if scene.arm.links() != 2 {
        return Err(format!(
            "scene: arm.lengths has {} entries; the Morph's chart is the torus of two joint angles, so give two links (three links: <torus-slices>)",
            scene.arm.links()
        ));
    }
    // Each limit allows it; together they may still be more than a page can do in a few frames.
    cspace::cost::within(
        "column–edge tests",
        cspace::cost::raster_cost(&scene),
        cspace::cost::PAGE_RASTER_BUDGET,
        &scene,
    )?;
    Ok(scene)
}
