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
/// and the planner starts again) or the same one at another resolution or link radius.
#[derive(Debug, Clone)]
struct Waiting {
    seq: u32,
    scene: Scene,
    new_scene: bool,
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
    /// Takes `scene` now, or leaves it waiting for a Worker when Workers can start and its raster is costly.
    pub(super) fn adopt(&mut self, scene: Scene, new_scene: bool) {
        if self.jobs.offload && cspace::cost::raster_cost(&scene) > OFFLOAD_COST {
            self.jobs.seq += 1;
            let seq = self.jobs.seq;
            self.jobs.waiting = Some(Waiting {
                seq,
                scene,
                new_scene,
            });
            return;
        }
        self.jobs.waiting = None;
        self.take(scene, new_scene, None);
    }

    /// A change of the latest scene (a resolution, a link radius): a new scene still waiting stays new.
    pub(super) fn adopt_change(&mut self, scene: Scene) {
        let new_scene = self.jobs.waiting.as_ref().is_some_and(|w| w.new_scene);
        self.adopt(scene, new_scene);
    }

    /// The scene the widget is going to show: the one waiting for a Worker, else the one it shows.
    pub(super) fn latest_scene(&self) -> &Scene {
        self.jobs.waiting.as_ref().map_or(&self.scene, |w| &w.scene)
    }

    fn take(&mut self, scene: Scene, new_scene: bool, raster: Option<Rasterizer>) {
        if new_scene {
            self.take_new_scene(scene, raster);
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
        self.take(w.scene, w.new_scene, Some(raster));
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
