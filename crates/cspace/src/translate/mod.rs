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
    let headings = sweep_headings(step_deg)
        .into_iter()
        .map(|t| (t, scene.path_exists(rad(t))))
        .collect();
    Ok(summarize(scene, step_deg, headings))
}

/// The headings a sweep at `step_deg` visits: −180° + k·step, below 180°.
pub fn sweep_headings(step_deg: f64) -> Vec<f64> {
    let count = crate::math::round(360.0 / step_deg) as usize;
    (0..count)
        .map(|k| -180.0 + k as f64 * step_deg)
        .filter(|t| *t < 180.0)
        .collect()
}

/// The sweep of `scene` from its verdict at every heading of [`sweep_headings`]: the runs with a path, and each
/// change of verdict bisected to 1e−6° (a caller that computes the verdicts a few at a time ends here).
pub fn summarize(scene: &TranslationScene, step_deg: f64, headings: Vec<(f64, bool)>) -> Sweep {
    let mut intervals: Vec<[f64; 2]> = Vec::new();
    for (k, &(t, ok)) in headings.iter().enumerate() {
        match (ok, k > 0 && headings[k - 1].1) {
            (true, true) => intervals.last_mut().expect("a run is open")[1] = t,
            (true, false) => intervals.push([t, t]),
            _ => {}
        }
    }
    let mut boundaries = Vec::new();
    for k in 0..headings.len() {
        let (a, b) = (headings[k], headings[(k + 1) % headings.len()]);
        if a.1 != b.1 {
            let hi = if k + 1 == headings.len() {
                b.0 + 360.0
            } else {
                b.0
            };
            boundaries.push(crate::math::round(bisect(scene, a.0, a.1, hi) * 1e6) / 1e6);
        }
    }
    Sweep {
        step_deg,
        headings,
        intervals,
        boundaries,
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
