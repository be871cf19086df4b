//! The T³ widget's state (Exercise 5): the Workbench's two links plus a third of length l3, its raster of
//! T³ = (θ1, θ2, θ3) kept live while the reader drags (one raster per obstacle, QO(A ∪ B) = QO(A) ∪ QO(B)), the
//! numbers of [`Readout3`], the K θ3-slices, the arm's configuration and what the pointer and the keyboard hold.
//! Plain Rust over the core, tested natively.
use cspace::math::rad;
use cspace::raster::TorusGrid;
use cspace::raster::{cell_angle, BitGrid, Components};
use cspace::raster3::{arm3, slice_index, Counts3, Raster3, Rasterizer3, Readout3};
use cspace::{presets, Scene, Vec2, T2};

use crate::editor::BlockEditor;
use crate::jobs::Job;

/// The third link's longest length the widget takes, m.
pub const L3_MAX: f64 = 0.8;
/// The most θ3-slices drawn side by side.
pub const SLICES_MAX: usize = 6;
/// Slices drawn in the stacked view (every 20°).
pub const STACK: usize = 18;
/// The preset of the exercise: the Workbench with a third link of 0.5 m.
pub const PRESET: &str = "workbench3";
/// The names the `preset` property takes.
pub const PRESETS: [&str; 4] = ["workbench3", "micro", "workbench", "lab"];

/// What a pointer grabbed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grab {
    None,
    /// Obstacle k, grabbed at this offset from its centroid.
    Obstacle(usize, Vec2),
    /// The configuration marker on slice chart s (θ3 = that slice's).
    Marker(usize),
    /// The stacked view, turned by a horizontal drag: where it went down and the yaw then (degrees).
    Turn(f64, f64),
}

/// The numbers of the θ3-slice the arm's configuration lies on.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ArmSlice {
    /// Its θ3 index.
    pub k: usize,
    pub occupied: usize,
    pub free_components: usize,
    /// Occupied cells in each θ1 row.
    pub row_counts: Vec<usize>,
}

impl ArmSlice {
    fn of(k: usize, g: &BitGrid, c: &mut Components) -> ArmSlice {
        ArmSlice {
            k,
            occupied: g.count(),
            free_components: c.compute(g, false, true, true).count(),
            row_counts: g.row_counts(),
        }
    }
}

/// The state of `<torus-slices>`.
#[derive(Debug, Clone)]
pub struct SlicesModel {
    /// The scene, its arm the three-link arm (the scene's first two links and l3).
    pub scene: Scene,
    pub l3: f64,
    n: usize,
    /// How many θ3-slices are drawn side by side (K).
    pub slices: usize,
    /// The T³ C-obstacle, obstacle by obstacle. While a block is dragged its two component counts wait for the
    /// next animation frame (the priciest part of a step on a phone, issue 12); `numbers` holds the last counted.
    t3: Rasterizer3,
    /// Scratch labels for the slices' components on T².
    components: Components,
    numbers: Readout3,
    /// Every slice drawn or counted (the K side by side, the stack's, the arm's) as (θ3 index, slice), sorted.
    cut: Vec<(usize, BitGrid)>,
    /// The θ3-slice through the arm's configuration, counted.
    arm_slice: ArmSlice,
    /// The arm's configuration (radians, on cell centres).
    pub q: [f64; 3],
    /// The configuration under the pointer on a slice chart.
    pub hover: Option<[f64; 3]>,
    pub hovered_obstacle: Option<usize>,
    /// The obstacle the arrow keys move.
    pub pick: usize,
    /// Which canvas has keyboard focus.
    pub keyboard: Option<usize>,
    pub grab: Grab,
    /// The stacked view's turn about the θ3 axis, degrees.
    pub yaw_deg: f64,
    /// How many slice charts the canvas fits side by side (set by the handle's layout; the readout tells the
    /// element, which sizes the canvas by it).
    pub columns: usize,
    window: f64,
    /// Whether a raster too long for a frame waits for a Worker (the element has one) rather than being made here.
    pub offload: bool,
    /// The state waiting for its raster from a Worker, while this one stays on screen.
    waiting: Option<Waiting>,
    /// The number of the last job asked for (each new one supersedes the one before).
    job_seq: u32,
}

/// What a T³ raster too long for a frame is made for, elsewhere (a Worker; issue 34.2): the widget keeps showing
/// the state before it until [`SlicesModel::finish_job`] brings the raster back.
#[derive(Debug, Clone)]
struct Waiting {
    seq: u32,
    scene: Scene,
    l3: f64,
    n: usize,
    /// A new scene (a preset or a `scene`): the pick and the hover start again when it arrives. Otherwise the same
    /// blocks at another resolution or third link, which follow the blocks the reader moves meanwhile.
    new_scene: bool,
}

/// Column tests over which a T³ raster at 2° or 3° leaves the main thread too (the Workbench's at 2° are 5 × 10⁵).
pub const OFFLOAD_COST: f64 = 2e6;

/// Whether the whole T³ raster of `scene` at n cells an axis is work for a Worker: every 1° raster (46.7 million
/// cells: the Workbench's took 31 ms of one task at CPU ×1 and 113 ms at ×4 on a 360 px page) and any over
/// [`OFFLOAD_COST`].
pub fn heavy(scene: &Scene, n: usize) -> bool {
    n >= 360 || cspace::cost::t3_cost(scene, n) > OFFLOAD_COST
}

impl SlicesModel {
    /// The widget on a scene, at 2° per cell with three slices.
    ///
    /// # Errors
    /// When `l3` is outside 0…[`L3_MAX`].
    pub fn new(scene: Scene, l3: f64) -> Result<Self, String> {
        check_l3(l3)?;
        let arm = arm3(&scene, l3).map_err(|e| e.to_string())?;
        let scene = Scene { arm, ..scene };
        let mut m = SlicesModel {
            scene,
            l3,
            n: 180,
            slices: START_SLICES,
            t3: Rasterizer3::default(),
            components: Components::new(),
            numbers: Readout3::of(&Raster3::new(1, 1, 1), l3, 0, &mut Components::new()),
            cut: Vec::new(),
            arm_slice: ArmSlice::default(),
            q: START_Q.map(rad),
            hover: None,
            hovered_obstacle: None,
            pick: 0,
            keyboard: None,
            grab: Grab::None,
            yaw_deg: -30.0,
            columns: 3,
            window: 1.0,
            offload: false,
            waiting: None,
            job_seq: 0,
        };
        m.window = m.scene.view_half_width();
        m.recompute_all();
        m.set_q(m.q);
        Ok(m)
    }

    /// A preset by name: `workbench3` (the exercise: the Workbench, l3 = 0.5 m) or a Workbench scene preset with
    /// the same third link.
    ///
    /// # Errors
    /// When the name is not one of [`PRESETS`].
    pub fn from_preset(name: &str) -> Result<Self, String> {
        Self::new(preset_scene(name)?, PRESET_L3)
    }

    /// Opens preset `name` (its third link [`PRESET_L3`]) at the resolution this widget has or waits for.
    ///
    /// # Errors
    /// When the name is not one of [`PRESETS`], or its raster is over the page's budgets at this resolution.
    pub fn open_preset(&mut self, name: &str) -> Result<(), String> {
        let scene = preset_scene(name)?;
        let n = self.target().2;
        check_cost(&scene, n)?;
        let arm = arm3(&scene, PRESET_L3).map_err(|e| e.to_string())?;
        // As a fresh widget: the arm and the slices drawn start again.
        self.q = START_Q.map(rad);
        self.slices = START_SLICES;
        self.adopt(Scene { arm, ..scene }, PRESET_L3, n, true);
        Ok(())
    }

    /// Replace the scene (a Workbench scene; its first two links are kept and l3 added), keeping l3, the
    /// resolution, K and q; the previous state is untouched on error.
    ///
    /// # Errors
    /// The scene parser's message.
    pub fn set_scene_json(&mut self, json: &str) -> Result<(), String> {
        let scene = Scene::from_json(json).map_err(|e| e.to_string())?;
        let (_, l3, n) = self.target();
        check_cost(&scene, n)?;
        let arm = arm3(&scene, l3).map_err(|e| e.to_string())?;
        self.adopt(Scene { arm, ..scene }, l3, n, true);
        Ok(())
    }

    /// The scene as the scene format writes it: the two links of the Workbench (l3 is its own property).
    pub fn scene_json(&self) -> String {
        let ls = self.scene.arm.lengths();
        let two = cspace::Arm::try_new(ls[..2].to_vec(), self.scene.arm.radius());
        let scene = match two {
            Ok(arm) => Scene {
                arm,
                n1: self.n,
                n2: self.n,
                query: None,
                ..self.scene.clone()
            },
            Err(_) => self.scene.clone(),
        };
        scene.to_json()
    }

    /// Cells per axis.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Degrees per cell.
    pub fn resolution_deg(&self) -> f64 {
        360.0 / self.n as f64
    }

    /// 1, 2 or 3 degrees per cell (360³, 180³ or 120³ cells).
    ///
    /// # Errors
    /// Any other value.
    pub fn set_resolution(&mut self, degrees: f64) -> Result<(), String> {
        let n = match degrees {
            1.0 => 360,
            2.0 => 180,
            3.0 => 120,
            _ => {
                return Err(format!(
                    "resolution {degrees} is not accepted; use 1, 2 or 3 (degrees per cell on each axis)"
                ))
            }
        };
        let (scene, l3, to) = self.target();
        if n != to {
            check_cost(scene, n)?;
            let scene = scene.clone();
            self.adopt(scene, l3, n, false);
        }
        Ok(())
    }

    /// The third link's length, 0…0.8 m.
    ///
    /// # Errors
    /// Outside that range or not finite.
    pub fn set_l3(&mut self, l3: f64) -> Result<(), String> {
        check_l3(l3)?;
        let (scene, was, n) = self.target();
        if l3 != was {
            let arm = arm3(scene, l3).map_err(|e| e.to_string())?;
            let scene = Scene {
                arm,
                ..scene.clone()
            };
            self.adopt(scene, l3, n, false);
        }
        Ok(())
    }

    /// How many θ3-slices to draw side by side, 1…6.
    ///
    /// # Errors
    /// Outside that range or not a whole number.
    pub fn set_slices(&mut self, k: f64) -> Result<(), String> {
        if !(1.0..=SLICES_MAX as f64).contains(&k) || k.fract() != 0.0 {
            return Err(format!(
                "slices {k} is not accepted; give a whole number of θ3-slices from 1 to {SLICES_MAX}"
            ));
        }
        if k as usize != self.slices {
            self.slices = k as usize;
            self.cut_slices();
        }
        Ok(())
    }

    /// The state the widget is heading to (scene, l3, cells per axis): the one waiting for its raster, else its own.
    fn target(&self) -> (&Scene, f64, usize) {
        match &self.waiting {
            Some(w) => (&w.scene, w.l3, w.n),
            None => (&self.scene, self.l3, self.n),
        }
    }

    /// Takes (scene, l3, n) as the widget's state: rasterized now, or, when the element has a Worker and the raster
    /// is [`heavy`], left waiting for it (the state before stays on screen, and a job before it is superseded).
    fn adopt(&mut self, scene: Scene, l3: f64, n: usize, new_scene: bool) {
        if self.offload && heavy(&scene, n) {
            self.job_seq += 1;
            let seq = self.job_seq;
            self.waiting = Some(Waiting {
                seq,
                scene,
                l3,
                n,
                new_scene,
            });
            return;
        }
        self.waiting = None;
        self.take_state(scene, l3, n, new_scene);
        self.recompute_all();
        self.set_q(self.q);
    }

    /// The scene, l3 and resolution become these; with a new scene, the pick and the hover start again.
    fn take_state(&mut self, scene: Scene, l3: f64, n: usize, new_scene: bool) {
        self.window = scene.view_half_width();
        self.scene = scene;
        self.l3 = l3;
        self.n = n;
        if new_scene {
            self.pick = 0;
            self.hover = None;
            self.hovered_obstacle = None;
            if matches!(self.grab, Grab::Obstacle(..)) {
                self.grab = Grab::None;
            }
        }
    }

    /// The raster waiting for a Worker, as a job for it (None when nothing waits).
    pub fn job(&self) -> Option<Job> {
        let w = self.waiting.as_ref()?;
        let cells = (w.n * w.n * w.n) as f64 / 1e6;
        Some(Job {
            seq: w.seq,
            kind: JOB_KIND,
            what: format!("T³ at {}° per cell ({cells:.1} million cells)", 360 / w.n),
            input: job_input(&w.scene, w.n),
        })
    }

    /// The Worker's raster for job `seq` (`cspace_wasm::jobs::run`'s bytes): the waiting state becomes the
    /// widget's. False for a job superseded since (nothing changes).
    ///
    /// # Errors
    /// Bytes that are not a T³ raster of the job's size (the state waits on).
    pub fn finish_job(&mut self, seq: u32, bytes: &[u8]) -> Result<bool, String> {
        if self.waiting.as_ref().map(|w| w.seq) != Some(seq) {
            return Ok(false);
        }
        let t3 = Rasterizer3::from_bytes(bytes).map_err(String::from)?;
        let Some(w) = self.waiting.take() else {
            return Ok(false);
        };
        if t3.n() != w.n {
            let n = w.n;
            self.waiting = Some(w);
            return Err(format!(
                "a T³ raster of {}³ cells for a job of {n}³",
                t3.n()
            ));
        }
        self.take_state(w.scene, w.l3, w.n, w.new_scene);
        self.t3 = t3;
        self.cut_slices();
        self.set_q(self.q);
        Ok(true)
    }

    /// The reader stopped the job: the state on screen stays. False when nothing was waiting.
    pub fn cancel_job(&mut self) -> bool {
        self.waiting.take().is_some()
    }

    /// Rasterize every obstacle, unite and relabel.
    pub fn recompute_all(&mut self) {
        self.t3
            .rasterize(&self.scene.arm, self.scene.polygons(), self.n);
        self.cut_slices();
    }

    /// Rasterize only obstacle k, unite and relabel (while k is held: in place, relabelled a frame later).
    pub fn recompute_obstacle(&mut self, k: usize) {
        let Some(p) = self.scene.obstacles.get(k) else {
            return self.recompute_all();
        };
        let held = matches!(self.grab, Grab::Obstacle(d, _) if d == k) && self.t3.n() == self.n;
        if held {
            let ks = self.shown_ks();
            if let Some(grids) = self.t3.update_held(&self.scene.arm, k, &p.polygon, &ks) {
                return self.set_cut(ks, grids, self.t3.counts());
            }
        } else if self.t3.update(&self.scene.arm, k, &p.polygon) {
            return self.cut_slices();
        }
        self.recompute_all();
    }

    /// Counts the T³ components a drag step left for later; true when there were any to count.
    pub fn refine_components(&mut self) -> bool {
        if !self.t3.refine_components() {
            return false;
        }
        let c = self.t3.counts();
        self.numbers.qo_components = c.qo_components;
        self.numbers.free_components = c.free_components;
        true
    }

    /// Whether the T³ component counts in the numbers are the last ones counted, not yet this raster's.
    pub fn components_pending(&self) -> bool {
        self.t3.components_pending()
    }

    /// The θ3 indices of every slice the widget draws or counts, sorted: the K side by side, the stack's
    /// [`STACK`], the arm's.
    fn shown_ks(&self) -> Vec<usize> {
        let n = self.n;
        let mut ks: Vec<usize> = (0..self.slices).map(|s| self.slice_k(s)).collect();
        ks.extend((0..STACK).map(|s| s * n / STACK));
        ks.push(self.cell_of(self.q[2]));
        ks.sort_unstable();
        ks.dedup();
        ks
    }

    /// Cuts every slice shown in one pass over the raster ([`Raster3::slices`]) and counts them, with the T³
    /// counts the rasterizer holds.
    fn cut_slices(&mut self) {
        let ks = self.shown_ks();
        let grids = self.t3.raster().slices(&ks);
        self.set_cut(ks, grids, self.t3.counts());
    }

    /// Keeps the slices cut (grids[s] at θ3 index ks[s]) and counts the K side by side and the arm's.
    fn set_cut(&mut self, ks: Vec<usize>, grids: Vec<BitGrid>, counts: Counts3) {
        self.cut = ks.into_iter().zip(grids).collect();
        let kq = self.cell_of(self.q[2]);
        let side_ks: Vec<usize> = (0..self.slices).map(|s| self.slice_k(s)).collect();
        let (cut, c) = (&self.cut, &mut self.components);
        self.arm_slice = ArmSlice::of(kq, find(cut, kq).expect("the arm's slice is cut"), c);
        let side: Vec<(usize, &BitGrid)> = side_ks
            .into_iter()
            .filter_map(|k| find(cut, k).map(|g| (k, g)))
            .collect();
        self.numbers = Readout3::with_slices(self.t3.raster(), self.l3, &side, c, counts);
    }

    /// The θ3-slice at index k, if the widget shows it (one of the K, the stack's or the arm's).
    pub fn slice_at(&self, k: usize) -> Option<&BitGrid> {
        find(&self.cut, k)
    }

    /// The θ3-slice the arm is on, counted.
    pub fn arm_slice(&self) -> &ArmSlice {
        &self.arm_slice
    }

    /// The numbers `cspace raster3` prints for this scene, l3, n and K.
    pub fn numbers(&self) -> &Readout3 {
        &self.numbers
    }
    pub fn raster(&self) -> &Raster3 {
        self.t3.raster()
    }
    /// Slice s of the K drawn side by side, as a (θ1, θ2) grid.
    pub fn slice_grid(&self, s: usize) -> Option<&BitGrid> {
        (s < self.slices).then(|| self.slice_at(self.slice_k(s)))?
    }
    /// The θ3 index of slice s of K.
    pub fn slice_k(&self, s: usize) -> usize {
        slice_index(self.n, s, self.slices)
    }
    /// The θ3 of slice s, radians.
    pub fn slice_theta3(&self, s: usize) -> f64 {
        cell_angle(self.n, self.slice_k(s))
    }

    /// The cell whose centre is nearest to an angle on an axis of n cells (a boundary goes to the cell above, as on
    /// the Morph's chart).
    pub fn cell_of(&self, t: f64) -> usize {
        TorusGrid::new(self.n, self.n)
            .nearest_cell(T2::new(t, 0.0))
            .0
    }

    /// The cell indices of a configuration.
    pub fn cells_of(&self, q: [f64; 3]) -> [usize; 3] {
        q.map(|t| self.cell_of(t))
    }

    /// Set q, snapped to the nearest cell centre on every axis.
    pub fn set_q(&mut self, q: [f64; 3]) {
        if q.iter().all(|t| t.is_finite()) {
            let cells = self.cells_of(q);
            self.q = cells.map(|i| cell_angle(self.n, i));
            if cells[2] != self.arm_slice.k && self.t3.n() == self.n {
                self.cut_slices();
            }
        }
    }

    /// Move q by whole cells on each axis (wrapping).
    pub fn step_q(&mut self, d: [i64; 3]) -> bool {
        let step = cspace::math::TAU / self.n as f64;
        let q = [0, 1, 2].map(|a| self.q[a] + d[a] as f64 * step);
        let before = self.q;
        self.set_q(q);
        self.q != before
    }

    /// The slice (of the K drawn) the arm's θ3 lies on, if any.
    pub fn on_slice(&self) -> Option<usize> {
        let k = self.cell_of(self.q[2]);
        (0..self.slices).find(|&s| self.slice_k(s) == k)
    }

    /// Which (link, obstacle) meet at q (0-based), by the exact test.
    pub fn contacts(&self, q: [f64; 3]) -> Vec<(usize, usize)> {
        self.scene.contacts_at(&q)
    }

    /// Whether the raster marks the cell of q occupied (equal to the exact test at the cell centre).
    pub fn occupied_at(&self, q: [f64; 3]) -> bool {
        let [i, j, k] = self.cells_of(q);
        self.t3.raster().get(i, j, k)
    }

    /// Joints (base, elbow, wrist, tip) at q.
    pub fn joints(&self, q: [f64; 3]) -> Vec<Vec2> {
        self.scene.arm.joints(&q)
    }

    /// The stacked view's turn, wrapped to −180…180°.
    ///
    /// # Errors
    /// When it is not a number within ±1e6.
    pub fn set_yaw_deg(&mut self, d: f64) -> Result<bool, String> {
        if d.is_nan() || d.abs() > 1e6 {
            return Err(format!(
                "yaw {d} is not accepted; give the stacked view's turn in degrees (within ±1e6)"
            ));
        }
        let d = d - 360.0 * libm::floor((d + 180.0) / 360.0);
        let changed = d != self.yaw_deg;
        self.yaw_deg = d;
        Ok(changed)
    }

    /// The end of a drag: the T³ counts catch up at once.
    pub fn release(&mut self) {
        self.grab = Grab::None;
        self.t3.release();
        self.refine_components();
    }
}

/// The slice at θ3 index k in a sorted list of cut slices.
fn find(cut: &[(usize, BitGrid)], k: usize) -> Option<&BitGrid> {
    cut.binary_search_by_key(&k, |c| c.0)
        .ok()
        .map(|i| &cut[i].1)
}

/// Where a fresh widget's arm is, degrees.
const START_Q: [f64; 3] = [90.0, -60.0, 0.0];
/// The θ3-slices a fresh widget draws side by side.
const START_SLICES: usize = 3;

/// The l3 of every preset (the exercise's third link), m.
pub const PRESET_L3: f64 = 0.5;

/// What [`crate::jobs::run`] calls a T³ raster.
pub const JOB_KIND: &str = "t3";

/// The scene of preset `name`, its arm still the preset's two links.
fn preset_scene(name: &str) -> Result<Scene, String> {
    let scene = if name == PRESET {
        presets::scene("workbench")
    } else {
        presets::scene(name)
    };
    scene.ok_or_else(|| {
        format!(
            "preset \"{name}\" is not accepted; use one of: {}",
            PRESETS.join(", ")
        )
    })
}

/// The page's two budgets for a T³ raster of `scene` at n: its column tests and its memory.
fn check_cost(scene: &Scene, n: usize) -> Result<(), String> {
    let cost = cspace::cost::t3_cost(scene, n);
    cspace::cost::within(
        "column–slice–edge tests",
        cost,
        cspace::cost::PAGE_T3_BUDGET,
        scene,
    )?;
    cspace::cost::t3_fits(scene, n)
}

/// A T³ job's input: the scene (its three-link arm) and the cells per axis, as JSON.
fn job_input(scene: &Scene, n: usize) -> String {
    serde_json::json!({ "scene": scene.to_json(), "n": n }).to_string()
}

/// A T³ job run where it was sent (a Worker): the input of [`SlicesModel::job`], rasterized with a call after each
/// obstacle, and the rasters as bytes for [`SlicesModel::finish_job`].
///
/// # Errors
/// An input that is not a job's (its message names the field), or a raster over the page's budgets.
pub fn run_job(input: &str, progress: &mut dyn FnMut(usize, usize)) -> Result<Vec<u8>, String> {
    #[derive(serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Input {
        scene: String,
        n: usize,
    }
    let i: Input = serde_json::from_str(input).map_err(|e| format!("a T³ job's input: {e}"))?;
    if ![120, 180, 360].contains(&i.n) {
        return Err(format!(
            "a T³ job of {} cells an axis; 120, 180 or 360 are made",
            i.n
        ));
    }
    let scene = Scene::from_json(&i.scene).map_err(|e| e.to_string())?;
    check_cost(&scene, i.n)?;
    let mut t3 = Rasterizer3::default();
    t3.rasterize_with(&scene.arm, scene.polygons(), i.n, progress);
    Ok(t3.to_bytes())
}

fn check_l3(l3: f64) -> Result<(), String> {
    if l3.is_finite() && (0.0..=L3_MAX).contains(&l3) {
        Ok(())
    } else {
        Err(format!(
            "l3 {l3} is not accepted; give the third link's length between 0 and {L3_MAX} m"
        ))
    }
}

impl BlockEditor for SlicesModel {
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
        // A raster waiting for the same blocks at another resolution or third link is asked for again with the block
        // where the reader put it.
        if let Some(w) = self.waiting.as_mut().filter(|w| !w.new_scene) {
            w.scene.obstacles.clone_from(&self.scene.obstacles);
            self.job_seq += 1;
            w.seq = self.job_seq;
        }
    }
}
