//! The Morph's Certify control (§3.2.2: a raster is a picture, not a certificate; issue 29). With it on, every cell
//! of the raster is decided whole ([`cspace::certify`]): certified free, certified occupied or mixed, and mixed
//! cells are refined to the depth the reader picks. The work runs a budget of classifications at a time, off the
//! drag's hot path (the element calls the `refine` action once an animation frame after the pointer rests); the
//! last finished certificate stays on screen, marked stale, until the new one holds.
use cspace::certify::{certified_path, fine_point, path_collision, Certified, Refined, REFINE_MAX};
use cspace::math::deg_clean;
use cspace::raster::{Components, PathSearch, TorusGrid, TorusPath};
use cspace::scene::Query;
use cspace::{Scene, T2};
use serde::Serialize;

/// Cell–edge tests one `refine` step makes ([`cspace::cost::certify_unit`] per classification: 24,000 of the lab's,
/// about 5 ms in wasm on a 2-core machine).
pub const STEP_BUDGET: usize = 2_000_000;

/// A free component of the sampled raster this small, beside a larger one, is a pocket: the figure rings it and
/// the Certify control offers to refine it.
pub const POCKET_CELLS: u32 = 24;

/// The depth "Refine the pocket" picks: 0.125° cells on a 1° raster.
pub const POCKET_DEPTH: u32 = 3;

/// What one certificate proves: its cells, coarse and refined, and their components.
#[derive(Debug, Clone)]
pub struct Proof {
    pub coarse: Certified,
    pub refined: Refined,
    /// Components of the refined certified-free cells, and of the cells that may be free.
    free: Components,
    possible: Components,
    /// The path through certified-free fine cells, when start and goal share a certified-free component.
    pub path: Option<TorusPath>,
    /// What each coarse cell shows as on the chart, row-major.
    shown: Vec<Shown>,
}

/// What a coarse cell shows as on the chart: all its fine cells certified free, all certified occupied, some still
/// mixed at the finest level, or decided on refinement but split between free and occupied parts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shown {
    Free,
    Occupied,
    Mixed,
    Split,
}

/// A certificate under way: the coarse rows certified so far, then the refined rows.
#[derive(Debug, Clone)]
struct Job {
    coarse: Certified,
    refined: Option<Refined>,
    /// The next cell to do: its row and column.
    row: usize,
    col: usize,
    /// Cell–edge tests spent so far.
    spent: f64,
}

impl Job {
    /// Certifies, then refines, cells in order until `end` cell–edge tests are spent or the job is done; true when
    /// the job has spent more than `limit` in all with cells still to do (a job whose last cell crosses it is done).
    fn work(&mut self, scene: &Scene, depth: u32, end: f64, limit: f64) -> bool {
        let polys = cspace::certify::bounded(scene);
        let unit = cspace::cost::certify_unit(scene);
        let (n1, n2) = (scene.n1, scene.n2);
        while self.spent < end && self.row < n1 {
            let (i, j) = (self.row, self.col);
            match self.refined.as_mut() {
                None => {
                    // As many cells of this row as the budget left pays for (at least one).
                    let k = (((end - self.spent) / unit).ceil() as usize).clamp(1, n2 - j);
                    self.coarse.certify_cells(scene, &polys, i, j..j + k);
                    self.spent += k as f64 * unit;
                    self.col += k;
                }
                Some(r) => {
                    let classified = r.classified;
                    r.refine_cells(scene, &polys, &self.coarse, i, j..j + 1);
                    self.spent += (r.classified - classified).max(1) as f64 * unit;
                    self.col += 1;
                }
            }
            if self.col == n2 {
                (self.row, self.col) = (self.row + 1, 0);
            }
            if self.row == n1 && self.refined.is_none() {
                // The refinement's cells are allocated once the coarse ones hold.
                self.refined = Refined::empty(scene, depth).ok();
                self.row = 0;
            }
            let done = self.refined.is_some() && self.row >= n1;
            if self.spent > limit && !done {
                return true;
            }
        }
        false
    }
}

/// The control's state.
#[derive(Debug, Clone, Default)]
pub struct Certify {
    pub on: bool,
    pub depth: u32,
    job: Option<Job>,
    proof: Option<Proof>,
    /// Cell–edge tests a certificate may spend (None: the page's, [`cspace::cost::PAGE_CERTIFY_BUDGET`]).
    pub budget: Option<f64>,
    /// Why no certificate is made for the scene as it is: over the budget (issue 35), in words.
    refused: Option<String>,
    /// The proof on screen is for an older scene (a new one is under way).
    stale: bool,
    search: PathSearch,
}

impl Certify {
    /// Turn the control on or off (off drops the work; on starts it).
    pub fn set_on(&mut self, on: bool) {
        if on != self.on {
            self.on = on;
            self.invalidate();
        }
    }

    /// The refinement depth, 0 (the raster's own cells) to [`REFINE_MAX`].
    ///
    /// # Errors
    /// Any other depth, with the range named.
    pub fn set_depth(&mut self, depth: f64) -> Result<(), String> {
        if !(0.0..=REFINE_MAX as f64).contains(&depth) || depth.fract() != 0.0 {
            return Err(format!(
                "refine {depth} is not accepted; give a whole depth from 0 to {REFINE_MAX} (each level splits a mixed cell into four)"
            ));
        }
        if depth as u32 != self.depth {
            self.depth = depth as u32;
            self.invalidate();
        }
        Ok(())
    }

    /// The scene's cells changed: what is on screen goes stale and the work starts again.
    pub fn invalidate(&mut self) {
        self.job = None;
        self.refused = None;
        self.stale = self.proof.is_some();
        if !self.on {
            self.proof = None;
            self.stale = false;
        }
    }

    /// Work is left: the control is on and no proof holds for the scene as it is.
    pub fn pending(&self) -> bool {
        self.on && self.refused.is_none() && (self.proof.is_none() || self.stale)
    }

    /// Why the control makes no certificate for this scene (over its budget), when it does not.
    pub fn refused(&self) -> Option<&str> {
        self.refused.as_deref().filter(|_| self.on)
    }

    /// No certificate for this scene: `why`, and nothing stale left on screen.
    fn refuse(&mut self, why: String) {
        self.job = None;
        self.proof = None;
        self.stale = false;
        self.refused = Some(why);
    }

    /// The last finished proof (stale or not), when the control is on.
    pub fn proof(&self) -> Option<&Proof> {
        self.proof.as_ref().filter(|_| self.on)
    }

    pub fn stale(&self) -> bool {
        self.stale
    }

    /// One budget of work on the scene (`query`: its start and goal, for the certified path). True when a new
    /// proof was finished (the picture changed).
    pub fn step(&mut self, scene: &Scene, budget: usize) -> bool {
        if !self.pending() {
            return false;
        }
        let limit = self.budget.unwrap_or(cspace::cost::PAGE_CERTIFY_BUDGET);
        if self.job.is_none() {
            if let Err(why) = self.affordable(scene, limit) {
                self.refuse(why);
                return false;
            }
        }
        let depth = self.depth;
        let job = self.job.get_or_insert_with(|| Job {
            coarse: Certified::empty(scene),
            refined: None,
            row: 0,
            col: 0,
            spent: 0.0,
        });
        let end = job.spent + budget as f64;
        if job.work(scene, depth, end, limit) {
            let (row, n1) = (job.row, scene.n1);
            self.refuse(format!(
                "certified cells refined {depth} levels were stopped after {row} of {n1} rows, at the {} cell–edge tests {}: lower the depth, the raster's resolution or the obstacles' vertices",
                cspace::cost::sci(limit),
                if limit == cspace::cost::PAGE_CERTIFY_BUDGET { "the page's widgets allow" } else { "allowed" }
            ));
            return false;
        }
        let n1 = scene.n1;
        let finished = job.refined.is_some() && job.row >= n1;
        if finished {
            let Job {
                coarse, refined, ..
            } = self.job.take().expect("a job");
            let refined = refined.expect("refined cells");
            self.proof = Some(self.prove(coarse, refined, scene.query));
            self.stale = false;
        }
        finished
    }

    /// Whether a certificate of `scene` at this depth may start: its coarse pass within `limit`, and one coarse
    /// cell's refinement within what a step can do.
    fn affordable(&self, scene: &Scene, limit: f64) -> Result<(), String> {
        use cspace::cost;
        cost::within(
            "cell–edge tests for certified cells",
            cost::certify_cost(scene),
            limit,
            scene,
        )?;
        let cell = Refined::cell_worst(self.depth) as f64 * cost::certify_unit(scene);
        let bytes = cost::refine_bytes(scene, self.depth);
        if limit == cost::PAGE_CERTIFY_BUDGET && bytes > cost::PAGE_REFINE_BYTES {
            return Err(format!(
                "refining {} × {} cells {} levels needs {:.0} MB of fine cells; the page's widgets allow {:.0} MB: lower the depth or the raster's resolution",
                scene.n1,
                scene.n2,
                self.depth,
                bytes / 1e6,
                cost::PAGE_REFINE_BYTES / 1e6
            ));
        }
        if limit == cost::PAGE_CERTIFY_BUDGET && cell > cost::PAGE_CERTIFY_CELL_MAX {
            return Err(format!(
                "refining one cell {} levels can take {} classifications of {} obstacle edges each (about {} cell–edge tests), more than a frame's {}: lower the depth or the obstacles' vertices",
                self.depth,
                Refined::cell_worst(self.depth),
                cost::edges(scene),
                cost::sci(cell),
                cost::sci(cost::PAGE_CERTIFY_CELL_MAX)
            ));
        }
        Ok(())
    }

    /// How far the certificate under way is: (rows done, rows in all), a coarse pass and a refinement of `n1` rows
    /// each (a caller's progress line).
    pub fn progress(&self, n1: usize) -> (usize, usize) {
        let done = self
            .job
            .as_ref()
            .map_or(0, |j| j.row + if j.refined.is_some() { n1 } else { 0 });
        (done, 2 * n1)
    }

    /// Runs the work to the end (tests, the figure command).
    pub fn finish(&mut self, scene: &Scene) {
        while self.pending() {
            self.step(scene, usize::MAX);
        }
    }

    /// The components of a finished certificate, and the path when the query's ends share a certified one.
    fn prove(&mut self, coarse: Certified, refined: Refined, query: Option<Query>) -> Proof {
        let mut free = Components::new();
        free.compute(&refined.free, true, true, true);
        let mut possible = Components::new();
        possible.compute(&refined.possible, true, true, true);
        let shown = shown_cells(&coarse, &refined);
        let mut p = Proof {
            coarse,
            refined,
            free,
            possible,
            path: None,
            shown,
        };
        p.path = query.and_then(|q| self.path(&p, q));
        p
    }

    fn path(&mut self, p: &Proof, q: Query) -> Option<TorusPath> {
        (p.verdict(Some(q)) == Verdict::PathProved)
            .then(|| certified_path(&p.refined, q.start, q.goal, &mut self.search))
            .flatten()
    }

    /// The query's ends moved: the verdict and the path are redone on the same cells.
    pub fn requery(&mut self, query: Option<Query>) {
        if let Some(mut p) = self.proof.take() {
            p.path = query.and_then(|q| self.path(&p, q));
            self.proof = Some(p);
        }
    }
}

/// What the cells prove about the query.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    PathProved,
    NoPathProved,
    Undecided,
}

impl Proof {
    /// The verdict for the query (undecided without one).
    pub fn verdict(&self, query: Option<Query>) -> Verdict {
        let Some(q) = query else {
            return Verdict::Undecided;
        };
        let (a, b) = (self.refined.cell_of(q.start), self.refined.cell_of(q.goal));
        let label = |c: &Components, k: (usize, usize)| c.label_at(k.0, k.1);
        if let (Some(x), Some(y)) = (label(&self.free, a), label(&self.free, b)) {
            if x == y {
                return Verdict::PathProved;
            }
        }
        match (label(&self.possible, a), label(&self.possible, b)) {
            (Some(x), Some(y)) if x == y => Verdict::Undecided,
            _ => Verdict::NoPathProved,
        }
    }

    /// How a sampled pocket (coarse cells) stands against the rest of the free space: "joined" when a fine cell in
    /// it is certified free and in the largest certified-free component (a path joins them), "apart" when none of
    /// its fine cells shares a may-be-free component with that one (no path can), "undecided" otherwise; with the
    /// count of its fine cells in the largest certified-free component.
    pub fn pocket(&self, cells: &[[usize; 2]]) -> (&'static str, usize) {
        let s = 1usize << self.refined.depth;
        let main = largest(&self.free);
        let main_possible = main.and_then(|m| self.possible_label_of(m));
        let (mut joined, mut touching) = (0, false);
        for &[i, j] in cells {
            for a in i * s..(i + 1) * s {
                for b in j * s..(j + 1) * s {
                    if main.is_some() && self.free.label_at(a, b) == main {
                        joined += 1;
                    }
                    touching |=
                        main_possible.is_some() && self.possible.label_at(a, b) == main_possible;
                }
            }
        }
        let word = match (joined > 0, touching) {
            (true, _) => "joined",
            (false, false) => "apart",
            (false, true) => "undecided",
        };
        (word, joined)
    }

    /// The may-be-free component holding the certified-free component `label`.
    fn possible_label_of(&self, label: u32) -> Option<u32> {
        let r = self.free.runs().iter().find(|r| r.label == label)?;
        self.possible.label_at(r.row as usize, r.j0 as usize)
    }

    /// Counts and components at both levels, for the readout.
    pub fn readout(&self, query: Option<Query>, stale: bool) -> CertifyReadout {
        let c = &self.coarse;
        let r = &self.refined;
        let (n1, n2) = r.n();
        let (free, possible) = (r.free.count(), r.possible.count());
        let mut comps = Components::new();
        let verdict = self.verdict(query);
        CertifyReadout {
            on: true,
            pending: stale,
            depth: r.depth,
            eps: c.eps.clone(),
            certified_free: c.free.count(),
            certified_occupied: c.occupied.count(),
            mixed: c.mixed(),
            certified_free_components: c.free_components(&mut comps),
            possibly_free_components: c.possibly_free_components(&mut comps),
            refined_cells: [n1, n2],
            refined_free: free,
            refined_occupied: n1 * n2 - possible,
            refined_mixed: possible - free,
            refined_free_components: self.free.count(),
            refined_possibly_free_components: self.possible.count(),
            separate_at_least: self.separate_pieces(),
            classified: r.classified,
            status: match (query, verdict) {
                (None, _) => "no query",
                (_, Verdict::Undecided) => "undecided",
                _ => "proved",
            },
            path: match verdict {
                Verdict::PathProved => Some(true),
                Verdict::NoPathProved => Some(false),
                Verdict::Undecided => None,
            },
            certified_path_moves: self.path.as_ref().map(|p| p.moves()),
            path_cells_max: cspace::certify::PATH_CELLS_MAX,
            refused: None,
        }
    }

    /// The free space has at least this many pieces: the may-be-free components that hold a certified-free cell
    /// (each holds free configurations, and no path leaves a may-be-free component).
    fn separate_pieces(&self) -> usize {
        let mut seen = vec![false; self.possible.count()];
        for r in self.free.runs() {
            if let Some(l) = self.possible.label_at(r.row as usize, r.j0 as usize) {
                seen[l as usize] = true;
            }
        }
        seen.iter().filter(|&&x| x).count()
    }

    /// What each coarse cell shows as, row-major.
    pub fn shown(&self) -> &[Shown] {
        &self.shown
    }

    /// What fine cell (a, b) is: certified free, certified occupied, or mixed at the finest level.
    pub fn fine(&self, a: usize, b: usize) -> Shown {
        match (self.refined.free.get(a, b), self.refined.possible.get(a, b)) {
            (true, _) => Shown::Free,
            (false, true) => Shown::Mixed,
            _ => Shown::Occupied,
        }
    }

    /// The certified path's configurations, in degrees, cell centre by cell centre.
    pub fn path_deg(&self) -> Vec<[f64; 2]> {
        self.path.as_ref().map_or_else(Vec::new, |p| {
            p.cells
                .iter()
                .map(|&[i, j]| {
                    let q = fine_point(&self.refined, i, j);
                    [deg_clean(q.th1()), deg_clean(q.th2())]
                })
                .collect()
        })
    }
}

/// What every coarse cell shows as (row-major): a mixed coarse cell by what its fine cells came to.
fn shown_cells(coarse: &Certified, refined: &Refined) -> Vec<Shown> {
    let (n1, n2) = (coarse.free.n1(), coarse.free.n2());
    let s = 1usize << refined.depth;
    let mut out = Vec::with_capacity(n1 * n2);
    for i in 0..n1 {
        for j in 0..n2 {
            out.push(if coarse.free.get(i, j) {
                Shown::Free
            } else if coarse.occupied.get(i, j) {
                Shown::Occupied
            } else {
                let (mut free, mut possible) = (0, 0);
                for a in i * s..(i + 1) * s {
                    for b in j * s..(j + 1) * s {
                        free += refined.free.get(a, b) as usize;
                        possible += refined.possible.get(a, b) as usize;
                    }
                }
                match (free, possible) {
                    (f, p) if f == s * s && p == s * s => Shown::Free,
                    (_, 0) => Shown::Occupied,
                    (f, p) if f == p => Shown::Split,
                    _ => Shown::Mixed,
                }
            });
        }
    }
    out
}

/// The label of the component with the most cells.
fn largest(c: &Components) -> Option<u32> {
    (0..c.count() as u32).max_by_key(|&l| (c.sizes()[l as usize], core::cmp::Reverse(l)))
}

/// The Certify control in the readout (camelCase on the JS side): the same keys as `cspace raster --certify`.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct CertifyReadout {
    pub on: bool,
    /// The numbers are for an older scene; new ones are being computed.
    pub pending: bool,
    pub depth: u32,
    /// εᵢ per link, metres.
    pub eps: Vec<f64>,
    pub certified_free: usize,
    pub certified_occupied: usize,
    pub mixed: usize,
    pub certified_free_components: usize,
    pub possibly_free_components: usize,
    pub refined_cells: [usize; 2],
    pub refined_free: usize,
    pub refined_occupied: usize,
    pub refined_mixed: usize,
    pub refined_free_components: usize,
    pub refined_possibly_free_components: usize,
    /// Pieces the free space surely has at least.
    pub separate_at_least: usize,
    pub classified: usize,
    /// "proved", "undecided" or "no query".
    pub status: &'static str,
    /// Whether a path is proved to exist (true) or not to (false); null when undecided.
    pub path: Option<bool>,
    /// Moves of the path through certified-free cells (null when none is proved, or the fine grid is larger than
    /// `pathCellsMax` cells).
    pub certified_path_moves: Option<usize>,
    pub path_cells_max: usize,
    /// Why no certificate is made for this scene (over the page's budget, in words); null when one is.
    pub refused: Option<String>,
}

/// A small free component of the sampled raster beside a larger one (readout).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PocketReadout {
    pub cells: usize,
    /// Its first cell's centre, degrees.
    pub at: [f64; 2],
    /// With a certificate: "joined", "apart" or "undecided"; null without one.
    pub verdict: Option<&'static str>,
    /// Its fine cells in the largest certified-free component.
    pub joined_cells: usize,
}

/// The pockets of a sampled raster's free components: components of at most [`POCKET_CELLS`] cells when there is
/// a larger one, each with its cells.
pub fn pockets(free: &Components) -> Vec<Vec<[usize; 2]>> {
    let sizes = free.sizes();
    let big = sizes.iter().copied().max().unwrap_or(0);
    if sizes.len() < 2 {
        return Vec::new();
    }
    let mut out: Vec<(u32, Vec<[usize; 2]>)> = Vec::new();
    for run in free.runs() {
        let size = sizes[run.label as usize];
        if size > POCKET_CELLS || size >= big {
            continue;
        }
        let cells = (run.j0..=run.j1).map(|j| [run.row as usize, j as usize]);
        match out.iter_mut().find(|(l, _)| *l == run.label) {
            Some((_, v)) => v.extend(cells),
            None => out.push((run.label, cells.collect())),
        }
    }
    out.into_iter().map(|(_, v)| v).collect()
}

/// The first configuration at which the sampled path (between its cell centres) collides, with the link and the
/// obstacle (0-based): where the raster's picture is wrong.
pub fn sampled_path_collision(
    scene: &Scene,
    path: &TorusPath,
    grid: TorusGrid,
) -> Option<(T2, (usize, usize))> {
    let (_, q) = path_collision(scene, &path.cells, |i, j| grid.point(i, j), 32)?;
    let contact = scene.contacts_at(&q.angles()).first().copied()?;
    Some((q, contact))
}

#[cfg(test)]
mod tests {
    use super::Job;
    use cspace::certify::Certified;

    fn job(scene: &cspace::Scene) -> Job {
        Job {
            coarse: Certified::empty(scene),
            refined: None,
            row: 0,
            col: 0,
            spent: 0.0,
        }
    }

    /// A certificate whose last cell crosses the limit is done, not stopped (it was refused "after 60 of 60 rows").
    #[test]
    fn the_last_cell_over_the_limit_finishes_the_job() {
        let mut scene = cspace::presets::scene("lab").unwrap();
        (scene.n1, scene.n2) = (60, 60);
        let mut whole = job(&scene);
        assert!(!whole.work(&scene, 1, f64::INFINITY, f64::INFINITY));
        let spent = whole.spent;
        let mut near = job(&scene);
        assert!(
            !near.work(&scene, 1, f64::INFINITY, spent - 0.5),
            "stopped at its last cell"
        );
        assert!(near.refined.is_some() && near.row == scene.n1);
        let mut short = job(&scene);
        assert!(
            short.work(&scene, 1, f64::INFINITY, spent / 2.0),
            "half the cost is a stop"
        );
    }
}
