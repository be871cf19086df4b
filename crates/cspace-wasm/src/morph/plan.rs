//! The Morph's planner panel (issue 30): one of the planners the chapter names ([`cspace::plan`]) run on the Morph's
//! own raster between the query's ends, kept as a recorded run the reader can step through and scrub: the searches'
//! expansions, the field's descent, the roadmap's or tree's nodes. The run is redone when the raster or an end
//! changes; the step is kept (clamped to the new run's length).
use cspace::plan::{descend, prm, rrt, search, Descent, Order, Roadmap, SearchRun};
use cspace::raster::{BitGrid, TorusGrid};
use cspace::scene::Query;
use serde::Serialize;

/// Samples the panel's PRM and RRT draw, and their seed.
pub const SAMPLES: usize = 2000;
pub const SEED: u64 = 1;
/// The PRM's connection radius and the RRT's step, radians.
pub const REACH: f64 = 0.1;

/// The planners the panel offers, by the names the `planner` property takes.
pub const PLANNERS: &[&str] = &["off", "bfs", "dijkstra", "astar", "field", "prm", "rrt"];

/// A recorded run.
#[derive(Debug, Clone)]
pub enum Run {
    Search(SearchRun),
    Field(Descent),
    Roadmap(Roadmap),
}

impl Run {
    /// How many steps it has: expansions, cells walked, nodes added.
    pub fn steps(&self) -> usize {
        match self {
            Run::Search(r) => r.expanded.len(),
            Run::Field(d) => d.cells.len().saturating_sub(1),
            Run::Roadmap(m) => m.nodes.len(),
        }
    }
}

/// The panel: which planner, its run on the current raster (None: off, or no query, or an end in collision), and the
/// step shown.
#[derive(Debug, Clone)]
pub struct PlanPanel {
    /// An index into [`PLANNERS`] (0: off).
    pub planner: usize,
    run: Option<Run>,
    /// Steps shown; `usize::MAX` means the end.
    pub step: usize,
    /// Playing: the step advances every frame.
    pub playing: bool,
    /// A roadmap's run waits for the drag's end (its raster changed under a drag; no stale run is shown).
    pub pending: bool,
}

impl Default for PlanPanel {
    /// Off, showing the end of any run (the `plan-step` property's default).
    fn default() -> Self {
        PlanPanel {
            planner: 0,
            run: None,
            step: usize::MAX,
            playing: false,
            pending: false,
        }
    }
}

impl PlanPanel {
    /// Choose a planner by name.
    ///
    /// # Errors
    /// A name that is not one of [`PLANNERS`].
    pub fn set_planner(&mut self, name: &str) -> Result<(), String> {
        let k = PLANNERS.iter().position(|&p| p == name).ok_or_else(|| {
            format!(
                "planner \"{name}\" is not accepted; use one of: {}",
                PLANNERS.join(", ")
            )
        })?;
        if k != self.planner {
            self.planner = k;
            self.run = None;
            self.step = usize::MAX;
            self.playing = false;
        }
        Ok(())
    }

    pub fn name(&self) -> &'static str {
        PLANNERS[self.planner]
    }

    /// Runs the planner on the raster and query as they are now (the Morph calls it whenever either changes).
    pub fn refresh(&mut self, bits: &BitGrid, query: Option<Query>) {
        self.pending = false;
        self.run = if self.planner > 0 {
            compute(self.name(), bits, query)
        } else {
            None
        };
    }

    /// [`PlanPanel::refresh`] during a drag: a search (about a millisecond) runs now; a PRM or an RRT, which samples
    /// and tests thousands of edges, is dropped until [`PlanPanel::refresh`] at the drag's end (issue 34: on a
    /// throttled phone it doubled the drag's frame time).
    pub fn refresh_during_drag(&mut self, bits: &BitGrid, query: Option<Query>) {
        if matches!(self.name(), "prm" | "rrt") {
            self.run = None;
            self.pending = true;
        } else {
            self.refresh(bits, query);
        }
    }

    /// The run already computed (painters read it; the handle computes it first).
    pub fn current(&self) -> Option<&Run> {
        self.run.as_ref().filter(|_| self.planner > 0)
    }

    /// The step shown, within the run.
    pub fn shown(&self) -> usize {
        self.current().map_or(0, |r| self.step.min(r.steps()))
    }

    /// Step by `d` (negative: back), or to the end (`None`); true when the step changed.
    pub fn step_by(&mut self, d: Option<i64>) -> bool {
        let Some(total) = self.current().map(Run::steps) else {
            return false;
        };
        let now = self.step.min(total);
        let next = match d {
            None => total,
            Some(d) => (now as i64 + d).clamp(0, total as i64) as usize,
        };
        self.step = if next == total { usize::MAX } else { next };
        next != now
    }
}

/// The run of the named planner between the query's cells.
fn compute(name: &str, bits: &BitGrid, query: Option<Query>) -> Option<Run> {
    let q = query?;
    let g = TorusGrid::new(bits.n1(), bits.n2());
    let (a, b) = (g.nearest_cell(q.start), g.nearest_cell(q.goal));
    let (a, b) = ([a.0, a.1], [b.0, b.1]);
    let (qa, qb) = (g.point(a[0], a[1]), g.point(b[0], b[1]));
    Some(match name {
        "bfs" => Run::Search(search(bits, a, b, Order::BreadthFirst)?),
        "dijkstra" => Run::Search(search(bits, a, b, Order::Dijkstra)?),
        "astar" => Run::Search(search(bits, a, b, Order::AStar)?),
        "field" => Run::Field(descend(bits, a, b)?),
        "prm" => Run::Roadmap(prm(bits, qa, qb, SAMPLES, REACH, SEED)?),
        "rrt" => Run::Roadmap(rrt(bits, qa, qb, SAMPLES, REACH, SEED)?),
        _ => return None,
    })
}

/// The panel in the readout (camelCase on the JS side).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PlanReadout {
    /// The planner's name ("off" when none).
    pub planner: &'static str,
    /// Its run waits for the drag's end.
    pub pending: bool,
    pub step: usize,
    pub steps: usize,
    pub playing: bool,
    /// At the end of the run: "path", "no path", "local minimum", "not joined"; before it, "running".
    pub verdict: &'static str,
    /// Why, in words (at the end).
    pub why: String,
    /// Cells expanded so far (searches); cells walked (field); nodes so far (roadmaps).
    pub done: usize,
    /// The open list's size at this step (searches).
    pub frontier: usize,
    /// The path's moves, at the end, when there is one (searches, field).
    pub path_moves: Option<usize>,
    /// Roadmaps: nodes, edges, components at the end.
    pub nodes: usize,
    pub edges: usize,
    pub components: usize,
}

impl PlanPanel {
    /// The readout at the step shown (the run must have been computed).
    pub fn readout(&self, start_cells: Option<u32>) -> PlanReadout {
        let mut r = PlanReadout {
            planner: self.name(),
            playing: self.playing,
            pending: self.pending,
            ..PlanReadout::default()
        };
        let Some(run) = self.current() else {
            return r;
        };
        let (step, steps) = (self.shown(), run.steps());
        let end = step == steps;
        r.step = step;
        r.steps = steps;
        match run {
            Run::Search(s) => {
                r.done = step;
                r.frontier = s.frontier_at(step).len();
                r.path_moves = s.path.as_ref().filter(|_| end).map(|p| p.moves());
                (r.verdict, r.why) = match (&s.path, end) {
                    (_, false) => ("running", String::new()),
                    (Some(_), true) => (
                        "path",
                        format!("the goal was reached after {} expansions", grouped(steps)),
                    ),
                    (None, true) => (
                        "no path",
                        format!(
                            "the start's component, {} cells, is exhausted",
                            grouped(start_cells.map_or(steps, |c| c as usize))
                        ),
                    ),
                };
            }
            Run::Field(d) => {
                r.done = step;
                r.path_moves = (end && d.reached).then_some(steps);
                (r.verdict, r.why) = match (d.reached, end) {
                    (_, false) => ("running", String::new()),
                    (true, true) => ("path", "the descent reached the goal".into()),
                    (false, true) => (
                        "local minimum",
                        "no neighbour has a lower potential, and this is not the goal".into(),
                    ),
                };
            }
            Run::Roadmap(m) => {
                r.done = step;
                r.nodes = m.nodes.len();
                r.edges = m.edges.len();
                r.components = m.components;
                (r.verdict, r.why) = match (m.joined, end) {
                    (_, false) => ("running", String::new()),
                    (true, true) => (
                        "path",
                        format!("start and goal joined after {} samples", grouped(m.samples)),
                    ),
                    (false, true) => (
                        "not joined",
                        format!(
                            "after {} samples start and goal lie in different pieces ({} in all)",
                            grouped(m.samples),
                            grouped(m.components)
                        ),
                    ),
                };
            }
        }
        r
    }
}

/// A count with thousands separators, as the page writes counts ("20,026").
fn grouped(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}
