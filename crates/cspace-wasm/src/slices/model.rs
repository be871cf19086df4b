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
            slices: 3,
            t3: Rasterizer3::default(),
            components: Components::new(),
            numbers: Readout3::of(&Raster3::new(1, 1, 1), l3, 0, &mut Components::new()),
            cut: Vec::new(),
            arm_slice: ArmSlice::default(),
            q: [rad(90.0), rad(-60.0), 0.0],
            hover: None,
            hovered_obstacle: None,
            pick: 0,
            keyboard: None,
            grab: Grab::None,
            yaw_deg: -30.0,
            columns: 3,
            window: 1.0,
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
        let scene = if name == PRESET {
            presets::scene("workbench")
        } else {
            presets::scene(name)
        };
        let scene = scene.ok_or_else(|| {
            format!(
                "preset \"{name}\" is not accepted; use one of: {}",
                PRESETS.join(", ")
            )
        })?;
        Self::new(scene, 0.5)
    }

    /// Replace the scene (a Workbench scene; its first two links are kept and l3 added), keeping l3, the
    /// resolution, K and q; the previous state is untouched on error.
    ///
    /// # Errors
    /// The scene parser's message.
    pub fn set_scene_json(&mut self, json: &str) -> Result<(), String> {
        let scene = Scene::from_json(json).map_err(|e| e.to_string())?;
        let cost = cspace::cost::t3_cost(&scene, self.n);
        cspace::cost::within(
            "column–slice–edge tests",
            cost,
            cspace::cost::PAGE_T3_BUDGET,
            &scene,
        )?;
        cspace::cost::t3_fits(&scene, self.n)?;
        let mut m = SlicesModel::new(scene, self.l3)?;
        m.n = self.n;
        m.slices = self.slices;
        m.yaw_deg = self.yaw_deg;
        m.columns = self.columns;
        m.recompute_all();
        m.set_q(self.q);
        *self = m;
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
        if n != self.n {
            let cost = cspace::cost::t3_cost(&self.scene, n);
            cspace::cost::within(
                "column–slice–edge tests",
                cost,
                cspace::cost::PAGE_T3_BUDGET,
                &self.scene,
            )?;
            cspace::cost::t3_fits(&self.scene, n)?;
            self.n = n;
            self.recompute_all();
            self.set_q(self.q);
        }
        Ok(())
    }

    /// The third link's length, 0…0.8 m.
    ///
    /// # Errors
    /// Outside that range or not finite.
    pub fn set_l3(&mut self, l3: f64) -> Result<(), String> {
        check_l3(l3)?;
        if l3 != self.l3 {
            self.scene.arm = arm3(&self.scene, l3).map_err(|e| e.to_string())?;
            self.l3 = l3;
            self.window = self.scene.view_half_width();
            self.recompute_all();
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
    }
}
