//! The frame kernels the benchmark times in wasm (under node) — the same core calls the native bench makes.
use cspace::raster::{Components, Engine, PathSearch, Rasterizer};
use wasm_bindgen::prelude::*;

use crate::draw::cells::{CellColours, Cells};
use crate::draw::Palette;
use crate::editor::BlockEditor;

/// One scene's raster, labelling and pixels, reusable between runs.
#[wasm_bindgen]
pub struct BenchKernel {
    scene: cspace::Scene,
    engine: Engine,
    raster: Rasterizer,
    qo: Components,
    free: Components,
    cells: Cells,
    search: PathSearch,
}

#[wasm_bindgen]
impl BenchKernel {
    /// `engine`: "fast" or "per-cell".
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str, engine: &str) -> Result<BenchKernel, JsError> {
        let scene = cspace::presets::scene(preset).ok_or_else(|| JsError::new("unknown preset"))?;
        let engine = if engine == "per-cell" {
            Engine::PerCell
        } else {
            Engine::Fast
        };
        Ok(BenchKernel {
            raster: Rasterizer::new(scene.n1, scene.n2),
            cells: Cells::default(),
            scene,
            engine,
            qo: Components::new(),
            free: Components::new(),
            search: PathSearch::new(),
        })
    }
    /// Rasterize the whole scene; returns the occupied count (so the work cannot be optimized away).
    pub fn raster(&mut self) -> usize {
        self.raster.rasterize(&self.scene, 0.0, self.engine).count()
    }
    /// A full frame: raster, components of QO and Qfree, RGBA pixels.
    pub fn frame(&mut self) -> usize {
        let bits = self.raster.rasterize(&self.scene, 0.0, self.engine);
        let a = self.qo.compute(bits, true, true, true).count();
        let b = self.free.compute(bits, false, true, true).count();
        let px = self.cells.paint(bits, None, colours(), None);
        a + b + px[0] as usize % 2
    }
    /// The path search between the query's cells on the current raster, components or not (issue 13.1; in the
    /// lab they are apart, so the search visits the start's whole component: its worst case). Returns the moves + 1,
    /// or 0 without a path or a query.
    pub fn path(&mut self) -> usize {
        let Some(q) = self.scene.query else { return 0 };
        let g = self.raster.grid();
        let (a, b) = (g.nearest_cell(q.start), g.nearest_cell(q.goal));
        let bits = self.raster.combined();
        self.search
            .shortest(bits, [a.0, a.1], [b.0, b.1])
            .map_or(0, |p| p.cells.len())
    }
    /// The pixels alone (the floor a frame cannot go below).
    pub fn pixels_only(&mut self) -> usize {
        let bits = self.raster.combined();
        let px = self.cells.paint(bits, None, colours(), None);
        px[px.len() / 2] as usize % 2
    }
}

/// The light palette's raster colours.
fn colours() -> CellColours {
    let p = Palette::light();
    CellColours {
        occupied: p.amber,
        free: p.free,
        hot: p.amber_hot,
    }
}

/// Exercise 5's widget (`<torus-slices>`) for the benchmark: a step of a held block at 2° (the block rasterized
/// again in place, united, cut and counted where it was or is; the T³ components wait for the next frame), a
/// keyboard nudge (the same with the components counted), the pixels a frame colours, and a whole recompute.
#[wasm_bindgen]
pub struct SlicesKernel {
    model: crate::slices::SlicesModel,
    cells: Cells,
    flip: bool,
}

#[wasm_bindgen]
impl SlicesKernel {
    /// The exercise's scene (`workbench3`) at `degrees` per cell (1, 2 or 3).
    #[wasm_bindgen(constructor)]
    pub fn new(degrees: f64) -> Result<SlicesKernel, JsError> {
        let mut model =
            crate::slices::SlicesModel::from_preset("workbench3").map_err(crate::js_err)?;
        model.set_resolution(degrees).map_err(crate::js_err)?;
        Ok(SlicesKernel {
            model,
            cells: Cells::default(),
            flip: false,
        })
    }
    /// One drag step of the first block, held (1 cm, back and forth), and the pixels a frame colours.
    pub fn drag_step(&mut self) -> usize {
        self.model.grab = crate::slices::model::Grab::Obstacle(0, cspace::v2(0.0, 0.0));
        self.nudge() + self.pixels()
    }
    /// The first block moved by a key (1 cm, back and forth): everything counted at once.
    pub fn key_step(&mut self) -> usize {
        self.model.release();
        self.nudge()
    }
    fn nudge(&mut self) -> usize {
        self.flip = !self.flip;
        let d = if self.flip { 0.01 } else { -0.01 };
        self.model.nudge_obstacle(0, d, 0.0);
        self.model.readout().occupied
    }
    /// Every block rasterized again, united and labelled (a new resolution or third link).
    pub fn recompute(&mut self) -> usize {
        self.model.release();
        self.model.recompute_all();
        self.model.numbers().occupied
    }
    /// The pixels of one frame: the K slices, and the stack's faint slices at half the resolution.
    pub fn pixels(&mut self) -> usize {
        let (m, n) = (&self.model, self.model.n());
        let k3 = (0..crate::slices::model::STACK).map(|s| s * n / crate::slices::model::STACK);
        let mut bit = 0;
        for s in 0..m.slices {
            if let Some(g) = m.slice_grid(s) {
                bit ^= self.cells.paint(g, None, colours(), None)[0] as usize & 1;
            }
        }
        for g in k3.filter_map(|k| m.slice_at(k)) {
            bit ^= self
                .cells
                .paint_halved(g, colours().occupied)
                .map_or(0, |p| p.0[0] as usize & 1);
        }
        bit
    }
}

/// Exercise 6's core for the benchmark: one heading of the rod preset (slices, union, decomposition, components,
/// path) and the 1° strip of 360 headings (the verdict at each).
#[wasm_bindgen]
pub struct TranslateKernel {
    scene: cspace::translate::TranslationScene,
}

impl Default for TranslateKernel {
    fn default() -> Self {
        Self::new().expect("the rod preset exists")
    }
}

#[wasm_bindgen]
impl TranslateKernel {
    /// The rod preset.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<TranslateKernel, JsError> {
        let scene =
            cspace::presets::translation("rod").ok_or_else(|| JsError::new("no rod preset"))?;
        Ok(TranslateKernel { scene })
    }
    /// The verdict and path at 90° (a path exists); returns the number of path points.
    pub fn heading(&self) -> usize {
        let v = self.scene.verdict(cspace::math::rad(90.0));
        v.path.map_or(0, |p| p.len()) + v.free_components
    }
    /// The verdict at each whole degree −180…179; returns how many have a path (214).
    pub fn strip(&self) -> usize {
        (0..360)
            .filter(|k| {
                self.scene
                    .path_exists(cspace::math::rad(-180.0 + *k as f64))
            })
            .count()
    }
}

/// The glued torus (issue 17) for the benchmark, on the lab at 1° and a 360 px panel: a drag step's texture update
/// (the raster coloured into one texel a cell with its component tints, and the byte copy a WebGL2 upload reads), a
/// turn (camera, depth order, pick buffer, seams), a roll step (the mesh moved as well), and the canvas-2D fallback's
/// surface painted into a recorder (its wasm side; the browser's fills come on top).
#[wasm_bindgen]
pub struct GluedKernel {
    raster: Rasterizer,
    free: Components,
    cells: Cells,
    view: crate::draw::glued::GluedView,
    flip: bool,
}

#[wasm_bindgen]
impl GluedKernel {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<GluedKernel, JsError> {
        let scene = cspace::presets::scene("lab").ok_or_else(|| JsError::new("no lab"))?;
        let mut raster = Rasterizer::new(scene.n1, scene.n2);
        raster.rasterize(&scene, 0.0, Engine::Fast);
        let mut free = Components::new();
        free.compute(raster.combined(), false, true, true);
        let mut view = crate::draw::glued::GluedView::default();
        view.resize(360.0, 360.0);
        Ok(GluedKernel {
            raster,
            free,
            cells: Cells::default(),
            view,
            flip: false,
        })
    }
    /// The texels of a drag step: colour the raster (tinted by component) and copy the bytes out. Returns a byte.
    pub fn texture(&mut self) -> usize {
        let p = Palette::light();
        let tints = crate::draw::cells::Tints {
            components: &self.free,
            start: Some(0),
            goal: Some(1),
            colours: [p.tint_start, p.tint_goal, p.tint_other],
        };
        let px = self
            .cells
            .paint(self.raster.combined(), None, colours(), Some(tints));
        let bytes: Vec<u8> = bytemuck::cast_slice(px).to_vec();
        bytes[bytes.len() / 2] as usize
    }
    /// A turn of 1° (what one pointer move of a turning drag costs before painting).
    pub fn turn(&mut self) -> usize {
        self.flip = !self.flip;
        self.view.turn(if self.flip { 1.0 } else { -1.0 }, 0.0) as usize
    }
    /// A roll step: the mesh moved to a new stage, then the camera's work.
    pub fn roll(&mut self) -> usize {
        self.flip = !self.flip;
        self.view.set_roll(if self.flip { 1.5 } else { 1.6 }) as usize
    }
    /// The canvas-2D surface (4,050 quads, far to near) painted into a recorder: the fallback's wasm side.
    pub fn paint2d(&mut self) -> usize {
        let pal = Palette::light();
        let mut rec = crate::draw::surface::Recorder::default();
        let view = crate::draw::View::new(360.0, 360.0, 0.0, 0.0, 1.0);
        let mut pen =
            crate::draw::Pen::begin(&mut rec, view, &pal, crate::draw::Focus::All, pal.bg);
        let (n1, n2) = (self.raster.combined().n1(), self.raster.combined().n2());
        if self.cells.pixels().len() != n1 * n2 {
            self.texture();
        }
        self.view
            .paint_surface(&mut pen, self.cells.pixels(), n1, n2);
        drop(pen);
        rec.fills.len()
    }
}

/// Certified cells for the benchmark (issue 29): the Workbench with its block at (0.75, 0.35), at 1°, certified and
/// its mixed cells refined three levels (the pocket's proof), against the same scene's plain raster.
#[wasm_bindgen]
pub struct CertifyKernel {
    scene: cspace::Scene,
}

impl Default for CertifyKernel {
    fn default() -> Self {
        Self::new().expect("the workbench preset exists")
    }
}

#[wasm_bindgen]
impl CertifyKernel {
    /// The pocket scene.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<CertifyKernel, JsError> {
        let mut scene =
            cspace::presets::scene("workbench").ok_or_else(|| JsError::new("no workbench"))?;
        let k = scene
            .obstacles
            .iter()
            .position(|o| o.name == "block")
            .ok_or_else(|| JsError::new("no block"))?;
        scene.move_obstacle_within(k, cspace::v2(0.75, 0.35), 10.0);
        Ok(CertifyKernel { scene })
    }
    /// The sampled raster (the baseline); returns its occupied cells.
    pub fn raster(&self) -> usize {
        cspace::raster::rasterize_fast(&self.scene, 0.0).count()
    }
    /// Every cell certified; returns the certified-free cells.
    pub fn certify(&self) -> usize {
        cspace::certify::Certified::of(&self.scene).free.count()
    }
    /// Certified, then refined `depth` levels; returns the refined certified-free cells.
    pub fn refine(&self, depth: u32) -> usize {
        let coarse = cspace::certify::Certified::of(&self.scene);
        cspace::certify::Refined::of(&self.scene, &coarse, depth).map_or(0, |r| r.free.count())
    }
    /// The Morph's whole Certify job at `depth`, as "Refine the pocket" runs it over animation frames: the cells,
    /// their components on both sides and the pocket's verdict. Returns the pocket's fine cells in the main
    /// certified-free component.
    pub fn proof(&self, depth: u32) -> usize {
        let mut m = crate::morph::MorphModel::new(self.scene.clone());
        m.set_certify(true);
        if m.certify.set_depth(depth as f64).is_err() {
            return 0;
        }
        m.certify.finish(&m.scene);
        m.readout_with(Default::default())
            .pockets
            .first()
            .map_or(0, |p| p.joined_cells)
    }
}

/// The planners for the benchmark (issue 30): A* on the lab at 1° with the clamp out of the first link's reach (the
/// 258-move path), and a PRM of 10,000 samples on the lab as it is, against the raster they run on.
#[wasm_bindgen]
pub struct PlanKernel {
    scene: cspace::Scene,
    open: cspace::BitGrid,
    lab: cspace::BitGrid,
}

#[wasm_bindgen]
impl PlanKernel {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<PlanKernel, JsError> {
        let lab = cspace::presets::scene("lab").ok_or_else(|| JsError::new("no lab"))?;
        let mut scene = lab.clone();
        let k = scene
            .obstacles
            .iter()
            .position(|o| o.name == "clamp")
            .ok_or_else(|| JsError::new("no clamp"))?;
        scene.move_obstacle_within(k, cspace::v2(-1.3, 0.9), 10.0);
        Ok(PlanKernel {
            open: cspace::raster::rasterize_fast(&scene, 0.0),
            lab: cspace::raster::rasterize_fast(&lab, 0.0),
            scene,
        })
    }
    /// The raster (the baseline); returns its occupied cells.
    pub fn raster(&self) -> usize {
        cspace::raster::rasterize_fast(&self.scene, 0.0).count()
    }
    /// A full A* run; returns its expansions.
    pub fn astar(&self) -> usize {
        let g = cspace::raster::TorusGrid::new(360, 360);
        let q = self.scene.query.unwrap_or(cspace::scene::Query {
            start: cspace::T2::new(0.0, 0.0),
            goal: cspace::T2::new(0.0, 0.0),
        });
        let (a, b) = (g.nearest_cell(q.start), g.nearest_cell(q.goal));
        cspace::plan::search(
            &self.open,
            [a.0, a.1],
            [b.0, b.1],
            cspace::plan::Order::AStar,
        )
        .map_or(0, |r| r.expanded.len())
    }
    /// A PRM of 10,000 samples on the lab; returns its nodes.
    pub fn prm(&self) -> usize {
        let q = self.scene.query.unwrap_or(cspace::scene::Query {
            start: cspace::T2::new(0.0, 0.0),
            goal: cspace::T2::new(0.0, 0.0),
        });
        cspace::plan::prm(&self.lab, q.start, q.goal, 10_000, 0.1, 1).map_or(0, |m| m.nodes.len())
    }
}
