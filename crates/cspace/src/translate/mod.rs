//! Translation at a fixed heading (the chapter's Exercise 6, Choset's problem 3.18): a convex robot that only
//! translates, at heading θ, among convex obstacles. Its reference point collides with obstacle WO_i exactly when it
//! lies in QO_i(θ) = WO_i ⊕ (−R(θ)), which the star algorithm builds (App. F.3); a path exists when start and goal
//! lie in one component of `bounds` minus the union of the QO_i(θ). Exact: the free space is decomposed into
//! trapezoids ([`decompose`]), never sampled. Closed sets: touching is collision.
pub mod decompose;
#[cfg(feature = "serde")]
mod json;

use alloc::vec::Vec;

use crate::math::Vec2;
use crate::math::{norm, rad};
use crate::polygon::ConvexPolygon;
use crate::scene::Obstacle;
use crate::star::star;
pub use decompose::{Cell, Decomposition, Portal};

/// A translation scene: one convex robot (counterclockwise, its reference point the origin of its vertex list),
/// convex obstacles, the box the reference point ranges over, a heading and a query.
#[derive(Debug, Clone, PartialEq)]
pub struct TranslationScene {
    pub robot: ConvexPolygon,
    pub obstacles: Vec<Obstacle>,
    /// [xmin, ymin, xmax, ymax].
    pub bounds: [f64; 4],
    /// The heading, radians.
    pub theta: f64,
    pub start: Vec2,
    pub goal: Vec2,
}

/// The verdict at one heading.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    pub theta_deg: f64,
    pub start_free: bool,
    pub goal_free: bool,
    pub free_components: usize,
    pub path_exists: bool,
    /// A polyline from start to goal through free space (portals and cell centres), when a path exists.
    pub path: Option<Vec<Vec2>>,
    /// The QO_i(θ), one per obstacle, counterclockwise.
    pub cobstacles: Vec<ConvexPolygon>,
}

impl Verdict {
    /// The length of the drawn path (not the shortest one), m.
    pub fn path_length(&self) -> Option<f64> {
        self.path
            .as_ref()
            .map(|p| p.windows(2).map(|w| norm(w[1] - w[0])).sum())
    }
}

impl TranslationScene {
    /// The C-obstacles at heading θ (radians).
    pub fn cobstacles(&self, theta: f64) -> Vec<ConvexPolygon> {
        self.obstacles
            .iter()
            .map(|o| star(&self.robot, theta, &o.polygon).polygon)
            .collect()
    }

    /// The free space at heading θ, decomposed.
    pub fn decompose(&self, theta: f64) -> Decomposition {
        Decomposition::new(self.bounds, self.cobstacles(theta))
    }

    /// Everything at heading θ (radians): the C-obstacles, the free components, the query's verdict and a path.
    pub fn verdict(&self, theta: f64) -> Verdict {
        let d = self.decompose(theta);
        let (s, g) = (d.cell_of(self.start), d.cell_of(self.goal));
        let path = match (s, g) {
            (Some(a), Some(b)) if d.component[a] == d.component[b] => {
                Some(path_through(&d, self.start, a, self.goal, b))
            }
            _ => None,
        };
        Verdict {
            theta_deg: crate::math::deg_clean(theta),
            start_free: s.is_some(),
            goal_free: g.is_some(),
            free_components: d.components,
            path_exists: path.is_some(),
            path,
            cobstacles: d.obstacles().to_vec(),
        }
    }

    /// Whether a path exists at heading θ (radians).
    pub fn path_exists(&self, theta: f64) -> bool {
        let d = self.decompose(theta);
        match (d.cell_of(self.start), d.cell_of(self.goal)) {
            (Some(a), Some(b)) => d.component[a] == d.component[b],
            _ => false,
        }
    }
}

/// A polyline from p (in cell a) to q (in cell b): breadth first over the portals, through each portal and the
/// centre of each cell between (inside a convex cell every such segment is free).
fn path_through(d: &Decomposition, p: Vec2, a: usize, q: Vec2, b: usize) -> Vec<Vec2> {
    let n = d.cells.len();
    let mut via: Vec<Option<(usize, Vec2)>> = alloc::vec![None; n];
    let mut seen = alloc::vec![false; n];
    let mut queue = alloc::collections::VecDeque::from([a]);
    seen[a] = true;
    while let Some(c) = queue.pop_front() {
        if c == b {
            break;
        }
        for pt in &d.portals {
            let next = if pt.left == c {
                pt.right
            } else if pt.right == c {
                pt.left
            } else {
                continue;
            };
            if !seen[next] {
                seen[next] = true;
                via[next] = Some((c, pt.at));
                queue.push_back(next);
            }
        }
    }
    let mut back = alloc::vec![q];
    let mut c = b;
    while let Some((prev, at)) = via[c] {
        if c != b {
            back.push(d.cells[c].centre(d));
        }
        back.push(at);
        c = prev;
    }
    back.push(p);
    back.reverse();
    back
}

/// The headings swept: −180 ≤ θ < 180 at `step_deg`, each with its verdict, as intervals of headings with a path,
/// and every heading where the verdict changes, refined by bisection.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    pub step_deg: f64,
    /// The headings (degrees) and whether a path exists at each.
    pub headings: Vec<(f64, bool)>,
    /// Runs of headings with a path, [first, last] in degrees (a run through −180° wraps: it is split there).
    pub intervals: Vec<[f64; 2]>,
    /// Where the verdict changes between neighbouring headings, to 1e−6°.
    pub boundaries: Vec<f64>,
}

impl Sweep {
    /// How many of the headings have a path.
    pub fn with_path(&self) -> usize {
        self.headings.iter().filter(|h| h.1).count()
    }
}

/// A sweep step outside 0.1° … 90° (or not a number).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepError {
    pub step_deg: f64,
}

impl core::fmt::Display for SweepError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "--sweep {} is not accepted; give a step between 0.1 and 90 degrees",
            self.step_deg
        )
    }
}

/// Sweeps the headings at `step_deg` (0.1° … 90°).
///
/// # Errors
/// A step outside that range.
pub fn sweep(scene: &TranslationScene, step_deg: f64) -> Result<Sweep, SweepError> {
    if !(0.1..=90.0).contains(&step_deg) {
        return Err(SweepError { step_deg });
    }
    let mut pass = SweepPass::over(step_deg, None);
    pass.advance(scene, usize::MAX);
    Ok(pass.finish())
}

/// The headings a sweep at `step_deg` visits: −180° + k·step, below 180°.
pub fn sweep_headings(step_deg: f64) -> Vec<f64> {
    let count = crate::math::round(360.0 / step_deg) as usize;
    (0..count)
        .map(|k| -180.0 + k as f64 * step_deg)
        .filter(|t| *t < 180.0)
        .collect()
}

/// Decompositions one change of verdict costs: bisecting a step of at most 90° down to 1e−7° (§4.3.4's sweep).
pub const BISECTION_DECOMPOSITIONS: usize = 30;

/// A [`sweep`] done a bounded number of decompositions at a time (a page spreads it over animation frames): first
/// the verdict at every heading, going round from where the last pass stopped, then each change of verdict bisected.
/// Once [`SweepPass::advance`] says it is done, [`SweepPass::finish`] gives bit for bit what [`sweep`] gives.
#[derive(Debug, Clone)]
pub struct SweepPass {
    step_deg: f64,
    headings: Vec<(f64, bool)>,
    /// The heading whose verdict is redone next.
    cursor: usize,
    /// Verdicts still owed to the scene.
    owed: usize,
    /// The next heading whose change of verdict (to its successor) is looked for.
    bracket: usize,
    boundaries: Vec<f64>,
}

impl SweepPass {
    /// A pass at `step_deg` (checked by the caller) that starts from `before` (an earlier sweep's verdicts at the
    /// same step, shown meanwhile) or from no path anywhere; every verdict is owed.
    pub fn over(step_deg: f64, before: Option<&Sweep>) -> SweepPass {
        let headings = match before {
            Some(s) if s.step_deg == step_deg => s.headings.clone(),
            _ => sweep_headings(step_deg)
                .into_iter()
                .map(|t| (t, false))
                .collect(),
        };
        SweepPass {
            step_deg,
            owed: headings.len(),
            headings,
            cursor: 0,
            bracket: 0,
            boundaries: Vec::new(),
        }
    }

    /// The scene changed again: every verdict is owed again (going on round from the cursor) and the boundaries
    /// are looked for afresh.
    pub fn restart(&mut self) {
        self.owed = self.headings.len();
        self.bracket = 0;
        self.boundaries.clear();
    }

    /// Does at most about `budget` decompositions (at least one step); true when the pass is done.
    pub fn advance(&mut self, scene: &TranslationScene, budget: usize) -> bool {
        let mut spent = 0;
        while self.owed > 0 && spent < budget.max(1) {
            let t = self.headings[self.cursor].0;
            self.headings[self.cursor].1 = scene.path_exists(rad(t));
            self.cursor = (self.cursor + 1) % self.headings.len();
            self.owed -= 1;
            spent += 1;
        }
        let n = self.headings.len();
        while self.owed == 0 && self.bracket < n {
            let k = self.bracket;
            let (a, b) = (self.headings[k], self.headings[(k + 1) % n]);
            if a.1 != b.1 {
                if spent >= budget.max(1) {
                    break;
                }
                let hi = if k + 1 == n { b.0 + 360.0 } else { b.0 };
                let t = bisect(scene, a.0, a.1, hi);
                self.boundaries.push(crate::math::round(t * 1e6) / 1e6);
                spent += BISECTION_DECOMPOSITIONS;
            }
            self.bracket += 1;
        }
        self.done()
    }

    /// How far the pass is, as (steps done, steps in all): a verdict per heading, then a look for a change of
    /// verdict after each (a caller's progress line).
    pub fn progress(&self) -> (usize, usize) {
        let n = self.headings.len();
        (n - self.owed + self.bracket, 2 * n)
    }

    /// Every verdict and every boundary is for the scene as it is now.
    pub fn done(&self) -> bool {
        self.owed == 0 && self.bracket == self.headings.len()
    }

    /// The sweep (call once [`SweepPass::done`]): the runs of headings with a path and the boundaries.
    pub fn finish(self) -> Sweep {
        let headings = self.headings;
        let mut intervals: Vec<[f64; 2]> = Vec::new();
        for (k, &(t, ok)) in headings.iter().enumerate() {
            match (ok, k > 0 && headings[k - 1].1) {
                (true, true) => intervals.last_mut().expect("a run is open")[1] = t,
                (true, false) => intervals.push([t, t]),
                _ => {}
            }
        }
        Sweep {
            step_deg: self.step_deg,
            headings,
            intervals,
            boundaries: self.boundaries,
        }
    }
}

fn bisect(scene: &TranslationScene, mut lo: f64, at_lo: bool, mut hi: f64) -> f64 {
    while hi - lo > 1e-7 {
        let mid = (lo + hi) / 2.0;
        if scene.path_exists(rad(mid)) == at_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let t = (lo + hi) / 2.0;
    if t >= 180.0 {
        t - 360.0
    } else {
        t
    }
}
