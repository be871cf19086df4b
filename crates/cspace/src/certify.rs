//! Certified cells (§3.2.2: a raster is a picture, not a certificate). A raster tests the centre of each cell; here
//! a whole cell is decided. Inside a cell of half-widths h₁, h₂, … around its centre q_c, the absolute angle of link
//! j changes by at most Hⱼ = h₁ + … + hⱼ, so a point of link i at distance t from its joint moves at most
//! Σ_{j<i} Lⱼ·Hⱼ + t·Hᵢ, and every point of link i by at most
//!
//! εᵢ = Σ_{j<i} Lⱼ·Hⱼ + Lᵢ·Hᵢ  (equal half-widths h: εᵢ = (Σ_{j<i} j·Lⱼ + i·Lᵢ)·h; two links: ε₁ = L₁h, ε₂ = (L₁ + 2L₂)h).
//!
//! So the cell is **certified free** when the arm at q_c with link i's radius grown to r + εᵢ meets nothing (every
//! configuration of the cell keeps its links within εᵢ of where they are at q_c), **certified occupied** when some
//! point of link i's centre line at q_c lies at signed distance ≤ r − εᵢ from an obstacle (negative inside: that
//! point stays within r of the obstacle throughout the cell), and **mixed** otherwise. `docs/certified-cells.md`
//! derives the bound; `tests/certify.rs` samples inside cells to hold it.
use alloc::vec::Vec;

use crate::math::{Vec2, PI};
use crate::polygon::ConvexPolygon;
use crate::raster::{cell_angle, BitGrid, Components};
use crate::robot::Arm;
use crate::scene::Scene;

/// What a whole cell is, for every configuration in it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellKind {
    /// Every configuration in the cell is free.
    Free,
    /// Every configuration in the cell collides.
    Occupied,
    /// Neither could be shown at this size.
    Mixed,
}

/// The most each link's points move inside a cell of half-widths `h` (radians, one per joint): εᵢ as above.
pub fn link_slack(lengths: &[f64], h: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(lengths.len());
    let (mut turn, mut carried) = (0.0, 0.0);
    for (i, &l) in lengths.iter().enumerate() {
        turn += h.get(i).copied().unwrap_or(0.0);
        out.push(carried + l * turn);
        carried += l * turn;
    }
    out
}

/// The least signed distance from a point of segment [a, b] to a convex polygon: the distance when they are apart,
/// minus the greatest depth of a segment point inside when they meet (depth: the distance to the boundary).
pub fn segment_signed_distance(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> f64 {
    let d2 = poly.segment_dist_sq(a, b);
    if d2 > 0.0 {
        return libm::sqrt(d2);
    }
    -deepest(a, b, poly)
}

/// The greatest depth inside the polygon of a point of [a, b] (they meet): the maximum over t ∈ [0, 1] of
/// f(t) = minₑ (pₑ + sₑ·t), each term the distance of a + t(b − a) to edge e's line. f is concave, so its maximum is at
/// an end or at the kink where the active edge line's slope turns from rising to falling: bisection on that slope
/// brackets the kink, and the two active lines' crossing is where it is. Every candidate is f at a real point of the
/// segment, so the result never exceeds the true depth (a certificate may only be cautious). O(n) per bisection step:
/// the all-pairs search it replaces was O(n³), 62 s for a 90² raster of 26 obstacles of 400 vertices (issue 35).
fn deepest(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> f64 {
    let n = poly.len();
    // depth_e(t) = c_e − n_e·(a + t(b − a)) = p_e + s_e·t, with n_e the unit outward normal.
    let lines: Vec<(f64, f64)> = (0..n)
        .map(|e| {
            let nv = poly.normal(e);
            let c = nv.dot(&poly.vertex(e));
            (c - nv.dot(&a), -nv.dot(&(b - a)))
        })
        .collect();
    // The line attaining the minimum at t, and the minimum.
    let active = |t: f64| {
        lines
            .iter()
            .copied()
            .fold((f64::INFINITY, (0.0, 0.0)), |best, (p, s)| {
                let v = p + s * t;
                if v < best.0 {
                    (v, (p, s))
                } else {
                    best
                }
            })
    };
    let mut best = active(0.0).0.max(active(1.0).0);
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let (v, (_, s)) = active(mid);
        best = best.max(v);
        if s > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let ((_, (p, s)), (_, (q, u))) = (active(lo), active(hi));
    if s != u {
        let t = (q - p) / (s - u);
        if (0.0..=1.0).contains(&t) {
            best = best.max(active(t).0);
        }
    }
    best
}

/// An obstacle with the circle about its centroid that holds it: a link farther than the circle's radius from its
/// centre misses it without the polygon test.
#[derive(Debug, Clone, Copy)]
pub struct Bounded<'a> {
    pub polygon: &'a ConvexPolygon,
    centre: Vec2,
    radius: f64,
}

impl<'a> Bounded<'a> {
    pub fn new(polygon: &'a ConvexPolygon) -> Bounded<'a> {
        let centre = polygon.centroid();
        let radius = polygon
            .vertices()
            .iter()
            .map(|&v| crate::math::norm(v - centre))
            .fold(0.0, f64::max);
        Bounded {
            polygon,
            centre,
            radius,
        }
    }
}

/// Every obstacle of a scene, bounded.
pub fn bounded(scene: &Scene) -> Vec<Bounded<'_>> {
    scene.polygons().map(Bounded::new).collect()
}

/// The kind of the cell centred at `q` for an arm (its own radius r) among obstacles, with link slacks `eps`.
pub fn classify(arm: &Arm, obstacles: &[Bounded<'_>], q: &[f64], eps: &[f64]) -> CellKind {
    let joints = arm.joints(q);
    let r = arm.radius();
    let mut free = true;
    for (i, &e) in eps.iter().enumerate().take(arm.links()) {
        let (a, b) = (joints[i], joints[i + 1]);
        for ob in obstacles {
            let grown = r + e;
            let reach = grown + ob.radius;
            if crate::math::point_segment_dist_sq(ob.centre, a, b) > reach * reach {
                continue;
            }
            let poly = ob.polygon;
            if poly.segment_dist_sq(a, b) > grown * grown {
                continue;
            }
            free = false;
            if segment_signed_distance(a, b, poly) <= r - e {
                return CellKind::Occupied;
            }
        }
    }
    if free {
        CellKind::Free
    } else {
        CellKind::Mixed
    }
}

/// A whole scene's cells, certified at its n1 × n2 resolution.
#[derive(Debug, Clone, PartialEq)]
pub struct Certified {
    /// Certified-free cells.
    pub free: BitGrid,
    /// Certified-occupied cells (the rest are mixed).
    pub occupied: BitGrid,
    /// εᵢ per link, metres.
    pub eps: Vec<f64>,
}

impl Certified {
    /// Certifies every cell of the scene's raster (cells centred at −π + k·2π/n on each axis).
    pub fn of(scene: &Scene) -> Certified {
        let mut c = Certified::empty(scene);
        c.certify_rows(scene, 0..scene.n1);
        c
    }

    /// No cell certified yet (all mixed), with the scene's εᵢ: [`Certified::certify_rows`] decides them a few rows
    /// at a time (a widget spreads the work over animation frames).
    pub fn empty(scene: &Scene) -> Certified {
        let (n1, n2) = (scene.n1, scene.n2);
        Certified {
            free: BitGrid::new(n1, n2),
            occupied: BitGrid::new(n1, n2),
            eps: link_slack(scene.arm.lengths(), &[PI / n1 as f64, PI / n2 as f64]),
        }
    }

    /// Certifies the cells of rows `rows` (θ1 indices; rows past the raster are ignored).
    pub fn certify_rows(&mut self, scene: &Scene, rows: core::ops::Range<usize>) {
        let polys = bounded(scene);
        for i in rows.start..rows.end.min(scene.n1) {
            self.certify_cells(scene, &polys, i, 0..scene.n2);
        }
    }

    /// Certifies cells `js` of row `i` among the scene's obstacles `polys` ([`bounded`]): a widget spreads the
    /// work a few cells at a time when one row is more than a frame's worth.
    pub fn certify_cells(
        &mut self,
        scene: &Scene,
        polys: &[Bounded<'_>],
        i: usize,
        js: core::ops::Range<usize>,
    ) {
        let t1 = cell_angle(scene.n1, i);
        for j in js.start..js.end.min(scene.n2) {
            let q = [t1, cell_angle(scene.n2, j)];
            match classify(&scene.arm, polys, &q, &self.eps) {
                CellKind::Free => self.free.set(i, j, true),
                CellKind::Occupied => self.occupied.set(i, j, true),
                CellKind::Mixed => {}
            }
        }
    }

    /// Cells neither certified free nor certified occupied.
    pub fn mixed(&self) -> usize {
        self.free.n1() * self.free.n2() - self.free.count() - self.occupied.count()
    }

    /// Four-neighbour components (both seams wrapping) of the certified-free cells: surely connected, since
    /// adjacent whole cells share an edge.
    pub fn free_components(&self, c: &mut Components) -> usize {
        c.compute(&self.free, true, true, true).count()
    }

    /// Four-neighbour components of the cells that may hold a free configuration (all but the certified occupied):
    /// two configurations in different ones are surely not connected (a path through free space passes only
    /// through such cells, from each to a neighbour; the cells are closed, so a corner belongs to all four).
    pub fn possibly_free_components(&self, c: &mut Components) -> usize {
        c.compute(&self.occupied, false, true, true).count()
    }
}

/// The deepest refinement a scene's cells take (each level halves a mixed cell's sides).
pub const REFINE_MAX: u32 = 4;

/// Why a refinement was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RefineError {
    pub depth: u32,
}

impl core::fmt::Display for RefineError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "refine {} is not accepted; give a depth from 0 to {REFINE_MAX} (each level splits a mixed cell into four)", self.depth)
    }
}

/// The cells refined: every mixed cell split into four, again and again, down to `depth` levels, on a fine grid of
/// n·2^depth cells per axis (a coarse cell's block of fine cells; the fine grid is the coarse one subdivided, so its
/// centres sit half a fine cell off −π + k·2π/N).
#[derive(Debug, Clone, PartialEq)]
pub struct Refined {
    pub depth: u32,
    /// Fine cells certified free.
    pub free: BitGrid,
    /// Fine cells that may hold a free configuration (certified free, or still mixed at the finest level).
    pub possible: BitGrid,
    /// How many classifications the refinement made (its cost).
    pub classified: usize,
}

impl Refined {
    /// Refines the scene's mixed cells to `depth` levels.
    ///
    /// # Errors
    /// A depth above [`REFINE_MAX`].
    pub fn of(scene: &Scene, coarse: &Certified, depth: u32) -> Result<Refined, RefineError> {
        let mut out = Refined::empty(scene, depth)?;
        out.refine_rows(scene, coarse, 0..scene.n1);
        Ok(out)
    }

    /// Nothing refined yet (every fine cell certified occupied): [`Refined::refine_rows`] fills it a few coarse rows
    /// at a time.
    ///
    /// # Errors
    /// A depth above [`REFINE_MAX`].
    pub fn empty(scene: &Scene, depth: u32) -> Result<Refined, RefineError> {
        if depth > REFINE_MAX {
            return Err(RefineError { depth });
        }
        let s = 1usize << depth;
        Ok(Refined {
            depth,
            free: BitGrid::new(scene.n1 * s, scene.n2 * s),
            possible: BitGrid::new(scene.n1 * s, scene.n2 * s),
            classified: 0,
        })
    }

    /// Refines the coarse cells of rows `rows` (θ1 indices of the scene's raster, as certified in `coarse`).
    pub fn refine_rows(
        &mut self,
        scene: &Scene,
        coarse: &Certified,
        rows: core::ops::Range<usize>,
    ) {
        let polys = bounded(scene);
        for i in rows.start..rows.end.min(scene.n1) {
            self.refine_cells(scene, &polys, coarse, i, 0..scene.n2);
        }
    }

    /// Refines coarse cells `js` of row `i` among the scene's obstacles `polys` ([`bounded`]).
    pub fn refine_cells(
        &mut self,
        scene: &Scene,
        polys: &[Bounded<'_>],
        coarse: &Certified,
        i: usize,
        js: core::ops::Range<usize>,
    ) {
        let (n1, n2) = (scene.n1, scene.n2);
        let s = 1usize << self.depth;
        let h = [PI / n1 as f64, PI / n2 as f64];
        for j in js.start..js.end.min(n2) {
            let block = Block {
                i: i * s,
                j: j * s,
                side: s,
            };
            if coarse.free.get(i, j) {
                self.fill(block, true);
            } else if coarse.occupied.get(i, j) {
                continue;
            } else if self.depth == 0 {
                self.fill(block, false);
            } else {
                let c = [cell_angle(n1, i), cell_angle(n2, j)];
                self.split(scene, polys, c, h, block);
            }
        }
    }

    /// The most classifications refining one coarse cell `depth` levels can take: 4 + 16 + … + 4^depth.
    pub fn cell_worst(depth: u32) -> usize {
        ((1usize << (2 * depth + 2)) - 4) / 3
    }

    /// Fine cells per axis.
    pub fn n(&self) -> (usize, usize) {
        (self.free.n1(), self.free.n2())
    }

    /// A mixed cell (centre c, half-widths h) covering `block` (a side of 2 or more) split into four, each classified
    /// in turn; a quarter still mixed is split again while its block has more than one fine cell.
    fn split(
        &mut self,
        scene: &Scene,
        polys: &[Bounded<'_>],
        c: [f64; 2],
        h: [f64; 2],
        block: Block,
    ) {
        let half = block.side / 2;
        let hh = [h[0] / 2.0, h[1] / 2.0];
        let eps = link_slack(scene.arm.lengths(), &hh);
        for (di, dj) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
            let sub = Block {
                i: block.i + di * half,
                j: block.j + dj * half,
                side: half,
            };
            let q = [
                c[0] + (2.0 * di as f64 - 1.0) * hh[0],
                c[1] + (2.0 * dj as f64 - 1.0) * hh[1],
            ];
            self.classified += 1;
            match classify(&scene.arm, polys, &q, &eps) {
                CellKind::Free => self.fill(sub, true),
                CellKind::Occupied => {}
                CellKind::Mixed if half == 1 => self.fill(sub, false),
                CellKind::Mixed => self.split(scene, polys, q, hh, sub),
            }
        }
    }

    /// Marks a block possible, and free when `free`.
    fn fill(&mut self, b: Block, free: bool) {
        for i in b.i..b.i + b.side {
            self.possible.set_run(i, b.j, b.j + b.side - 1);
            if free {
                self.free.set_run(i, b.j, b.j + b.side - 1);
            }
        }
    }

    /// The fine cell holding a configuration.
    pub fn cell_of(&self, q: crate::robot::T2) -> (usize, usize) {
        let (n1, n2) = self.n();
        let at = |t: f64, n: usize| {
            // Fine cell k spans −π − π/m + k·2π/n … (k + 1) of them, with m the coarse count n / 2^depth.
            let m = n >> self.depth;
            let start = -PI - PI / m as f64;
            let x = t - start;
            let x = x - 2.0 * PI * libm::floor(x / (2.0 * PI));
            let k = libm::floor(x / (2.0 * PI / n as f64));
            (k as usize).min(n - 1)
        };
        (at(q.th1(), n1), at(q.th2(), n2))
    }
}

/// A square block of fine cells: its first row and column and its side.
#[derive(Debug, Clone, Copy)]
struct Block {
    i: usize,
    j: usize,
    side: usize,
}

/// What the cells prove about a path between two configurations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Both lie in one component of certified-free cells: a path exists (through whole free cells).
    PathProved,
    /// No component of the cells that may be free holds both (or one end surely collides): no path exists.
    NoPathProved,
    /// Neither: refine further.
    Undecided,
}

/// The verdict for a start and a goal on refined cells (`c` is scratch).
pub fn verdict(
    cells: &Refined,
    start: crate::robot::T2,
    goal: crate::robot::T2,
    c: &mut Components,
) -> Verdict {
    let (a, b) = (cells.cell_of(start), cells.cell_of(goal));
    c.compute(&cells.free, true, true, true);
    if let (Some(x), Some(y)) = (c.label_at(a.0, a.1), c.label_at(b.0, b.1)) {
        if x == y {
            return Verdict::PathProved;
        }
    }
    c.compute(&cells.possible, true, true, true);
    match (c.label_at(a.0, a.1), c.label_at(b.0, b.1)) {
        (Some(x), Some(y)) if x == y => Verdict::Undecided,
        _ => Verdict::NoPathProved,
    }
}

/// The most fine cells a certified path is searched over (720 × 720: a 1° raster refined one level, a 2° one two).
pub const PATH_CELLS_MAX: usize = 720 * 720;

/// The configuration at the centre of a fine cell (the fine grid sits half a fine cell off −π + k·2π/N).
pub fn fine_point(cells: &Refined, i: usize, j: usize) -> crate::robot::T2 {
    let (n1, n2) = cells.n();
    let at = |k: usize, n: usize| {
        let m = (n >> cells.depth) as f64;
        -PI - PI / m + (k as f64 + 0.5) * 2.0 * PI / n as f64
    };
    crate::robot::T2::new(at(i, n1), at(j, n2))
}

/// A shortest path through certified-free fine cells from the cell of `start` to that of `goal` (None when they do
/// not share a certified-free component, or the fine grid is larger than [`PATH_CELLS_MAX`]). Every configuration
/// on the straight segments between its cell centres is free: each segment lies in the union of two closed
/// certified-free cells.
pub fn certified_path(
    cells: &Refined,
    start: crate::robot::T2,
    goal: crate::robot::T2,
    search: &mut crate::raster::PathSearch,
) -> Option<crate::raster::TorusPath> {
    let (n1, n2) = cells.n();
    if n1 * n2 > PATH_CELLS_MAX {
        return None;
    }
    let mut blocked = BitGrid::new(n1, n2);
    for i in 0..n1 {
        blocked.fill_row(i);
        cells.free.for_each_run(i, true, |a, b| {
            (a..=b).for_each(|j| blocked.set(i, j, false));
        });
    }
    let (a, b) = (cells.cell_of(start), cells.cell_of(goal));
    search.shortest(&blocked, [a.0, a.1], [b.0, b.1])
}

/// The first configuration, checked at `substeps` points along each move (the straight segment between
/// neighbouring cell centres `point(i, j)`), where the arm collides; with the move's index. A sampled raster's
/// path tests only its cell centres: this finds where it passes through an obstacle between them.
pub fn path_collision(
    scene: &Scene,
    cells: &[[usize; 2]],
    point: impl Fn(usize, usize) -> crate::robot::T2,
    substeps: usize,
) -> Option<(usize, crate::robot::T2)> {
    let wrap = crate::math::wrap_pi;
    for (k, m) in cells.windows(2).enumerate() {
        let (a, b) = (point(m[0][0], m[0][1]), point(m[1][0], m[1][1]));
        let d = [wrap(b.th1() - a.th1()), wrap(b.th2() - a.th2())];
        for s in 0..=substeps {
            let t = s as f64 / substeps.max(1) as f64;
            let q = crate::robot::T2::new(a.th1() + t * d[0], a.th2() + t * d[1]);
            if scene.collides(&q.angles()) {
                return Some((k, q));
            }
        }
    }
    None
}
