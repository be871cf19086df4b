//! The Workbench raster too long for a frame (issue 35.3): a scene, a resolution or a link radius whose raster
//! costs more than [`OFFLOAD_COST`] column–edge tests waits for a Worker ([`crate::jobs`]) while the widget shows
//! the state before it; the Worker rasterizes it on the same wasm and sends back every obstacle's grid
//! (`cspace::raster::Rasterizer::to_bytes`), which the widget takes whole. Without Workers it is done at once.
use cspace::raster::{Engine, Rasterizer};
use cspace::Scene;

use super::model::MorphModel;
use crate::jobs::Job;

/// The kind of job [`run_job`] does.
pub const JOB_KIND: &str = "workbench";

/// Column–edge tests above which a raster waits for a Worker: about 25 ms in wasm at CPU ×1 (the page's budget of
/// 1.5 × 10⁷ took 150–250 ms of one task).
pub const OFFLOAD_COST: f64 = 2e6;

/// A scene waiting for its raster: the job's number, the scene, and whether it is new (everything but q, Certify
/// and the planner starts again) or the same one at another resolution or link radius. A new scene keeps the
/// resolution and link radius it was written with, which removing those attributes restores, whatever they were
/// set to while it waited.
#[derive(Debug, Clone)]
struct Waiting {
    seq: u32,
    scene: Scene,
    new_scene: bool,
    written: (f64, f64),
}

/// The resolution (degrees per cell) and link radius a scene is written with.
fn written_by(scene: &Scene) -> (f64, f64) {
    (360.0 / scene.n1.max(1) as f64, scene.arm.radius())
}

/// Whether rasters may wait for a Worker, and the one that waits.
#[derive(Debug, Clone, Default)]
pub struct Jobs {
    pub offload: bool,
    seq: u32,
    waiting: Option<Waiting>,
}

impl Jobs {
    /// What a model of another preset keeps: whether Workers may start, and the count of jobs (so a late answer to
    /// the old model's job is superseded, not taken for a new one's); nothing waits.
    pub(super) fn carried(&self) -> Jobs {
        Jobs {
            offload: self.offload,
            seq: self.seq,
            waiting: None,
        }
    }
}

impl MorphModel {
    /// A new scene: taken now, or left waiting for a Worker when Workers can start and its raster is costly.
    pub(super) fn adopt(&mut self, scene: Scene) {
        let written = written_by(&scene);
        self.wait_or_take(scene, true, written);
    }

    /// A change of the latest scene (a resolution, a link radius): a new scene still waiting stays new, with the
    /// values it was written with.
    pub(super) fn adopt_change(&mut self, scene: Scene) {
        match &self.jobs.waiting {
            Some(w) if w.new_scene => {
                let written = w.written;
                self.wait_or_take(scene, true, written);
            }
            _ => self.wait_or_take(scene, false, self.written),
        }
    }

    fn wait_or_take(&mut self, scene: Scene, new_scene: bool, written: (f64, f64)) {
        if self.jobs.offload && cspace::cost::raster_cost(&scene) > OFFLOAD_COST {
            self.jobs.seq += 1;
            let seq = self.jobs.seq;
            self.jobs.waiting = Some(Waiting {
                seq,
                scene,
                new_scene,
                written,
            });
            return;
        }
        self.jobs.waiting = None;
        self.take(scene, new_scene, written, None);
    }

    /// Obstacle k was moved on screen while a raster waits: the same scene at another resolution or link radius
    /// takes the move too, and its job starts again (a new scene waiting replaces the one on screen when it comes,
    /// so there the move is the screen's alone).
    pub(super) fn moved_while_waiting(&mut self, k: usize) {
        let (Some(w), Some(o)) = (self.jobs.waiting.as_mut(), self.scene.obstacles.get(k)) else {
            return;
        };
        if w.new_scene {
            return;
        }
        if let Some(to) = w.scene.obstacles.get_mut(k) {
            *to = o.clone();
        }
        self.jobs.seq += 1;
        w.seq = self.jobs.seq;
    }

    /// The query's ends moved on screen while the same scene waits at another resolution or link radius: it takes
    /// them (its raster does not depend on them).
    pub(super) fn query_while_waiting(&mut self) {
        if let Some(w) = self.jobs.waiting.as_mut().filter(|w| !w.new_scene) {
            w.scene.query = self.scene.query;
        }
    }

    /// The `centres` property, on the scene the widget is going to show: a new scene waiting for its raster takes
    /// the moves (its job starts again), else the scene on screen does (and a waiting change of it with them).
    ///
    /// # Errors
    /// Not such an object, or a name the scene does not have (with the names it has); nothing moves then.
    pub fn set_centres(&mut self, text: &str) -> Result<(), String> {
        let Some(w) = self.jobs.waiting.as_mut().filter(|w| w.new_scene) else {
            return crate::editor::BlockEditor::set_centres_text(self, text);
        };
        let moves = {
            let names: Vec<&str> = w.scene.obstacles.iter().map(|o| o.name.as_str()).collect();
            crate::input::centres(text, &names)?
        };
        let window = w.scene.view_half_width();
        for (k, [x, y]) in moves {
            w.scene.move_obstacle_within(k, cspace::v2(x, y), window);
        }
        self.jobs.seq += 1;
        w.seq = self.jobs.seq;
        Ok(())
    }

    /// The scene the widget is going to show: the one waiting for a Worker, else the one it shows.
    pub(super) fn latest_scene(&self) -> &Scene {
        self.jobs.waiting.as_ref().map_or(&self.scene, |w| &w.scene)
    }

    fn take(
        &mut self,
        scene: Scene,
        new_scene: bool,
        written: (f64, f64),
        raster: Option<Rasterizer>,
    ) {
        if new_scene {
            self.take_new_scene(scene, raster);
            self.written = written;
        } else {
            self.take_same_scene(scene, raster);
        }
    }

    /// The raster waiting for a Worker, as a job for it (None when nothing waits).
    pub fn job(&self) -> Option<Job> {
        let w = self.jobs.waiting.as_ref()?;
        Some(Job {
            seq: w.seq,
            kind: JOB_KIND,
            what: format!(
                "the C-obstacles on {} × {} cells ({} obstacles)",
                w.scene.n1,
                w.scene.n2,
                w.scene.obstacles.len()
            ),
            input: w.scene.to_json(),
        })
    }

    /// The Worker's raster for job `seq` ([`run_job`]'s bytes): the waiting scene becomes the widget's. False for a
    /// job superseded since (nothing changes).
    ///
    /// # Errors
    /// Bytes that are not a raster of the waiting scene's size and obstacles (the scene waits on).
    pub fn finish_job(&mut self, seq: u32, bytes: &[u8]) -> Result<bool, String> {
        if self.jobs.waiting.as_ref().map(|w| w.seq) != Some(seq) {
            return Ok(false);
        }
        let raster = Rasterizer::from_bytes(bytes).map_err(String::from)?;
        let Some(w) = self.jobs.waiting.take() else {
            return Ok(false);
        };
        let fits = raster.grid().n1 == w.scene.n1
            && raster.grid().n2 == w.scene.n2
            && (0..=w.scene.obstacles.len())
                .all(|k| raster.obstacle_grid(k).is_some() == (k < w.scene.obstacles.len()));
        if !fits {
            let (n1, n2, k) = (w.scene.n1, w.scene.n2, w.scene.obstacles.len());
            self.jobs.waiting = Some(w);
            return Err(format!(
                "a Workbench raster of {} × {} cells for a job of {n1} × {n2} cells and {k} obstacles",
                raster.grid().n1,
                raster.grid().n2
            ));
        }
        self.take(w.scene, w.new_scene, w.written, Some(raster));
        Ok(true)
    }

    /// The reader stopped the job: the state on screen stays. False when nothing was waiting.
    pub fn cancel_job(&mut self) -> bool {
        self.jobs.waiting.take().is_some()
    }
}

/// A Workbench job run where it was sent (a Worker): the scene of [`MorphModel::job`] (its JSON), rasterized with a
/// call after each obstacle, and every obstacle's grid as bytes for [`MorphModel::finish_job`].
///
/// # Errors
/// An input that is not a two-link scene (its message names the field), or a raster over the page's budget.
pub fn run_job(input: &str, progress: &mut dyn FnMut(usize, usize)) -> Result<Vec<u8>, String> {
    let scene = super::model::morph_scene(input)?;
    let mut r = Rasterizer::new(scene.n1, scene.n2);
    r.rasterize_with(&scene, 0.0, Engine::Fast, progress);
    Ok(r.to_bytes())
}
