//! Torus rasters of C-obstacles (Choset §3.2.2, the pixel method): the grid of cell centres, a bit grid, the
//! per-cell rasterizer (the exact oracle), the fast row-by-row rasterizer held bit-identical to it, and
//! 4-connected components on the torus.
use alloc::borrow::Cow;
use alloc::vec::Vec;

use crate::math::{ceil, cos, cross, floor, round, sin, sqrt, wrap_pi, PI, TAU};
use crate::math::{closest_on_segment, point_segment_dist_sq, segment_segment_dist_sq};
use crate::polygon::ConvexPolygon;
use crate::robot::{link_end, Arm, T2};
use crate::scene::Scene;
use crate::Vec2;

/// The centre of cell k of n on one axis: θ = −π + k·2π/n, written π(2k − n)/n so that the middle cell is exactly 0
/// and cells k and n − k are exact negatives.
#[inline]
pub fn cell_angle(n: usize, k: usize) -> f64 {
    PI * (2.0 * k as f64 - n as f64) / n as f64
}

/// Cells centred on a uniform grid of [−π, π)²: with n = 360 the centres are the integer degrees −180…179.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TorusGrid {
    pub n1: usize,
    pub n2: usize,
}

impl TorusGrid {
    pub fn new(n1: usize, n2: usize) -> Self {
        TorusGrid { n1, n2 }
    }
    /// θ1 of row i.
    pub fn theta1(&self, i: usize) -> f64 {
        cell_angle(self.n1, i)
    }
    /// θ2 of column j.
    pub fn theta2(&self, j: usize) -> f64 {
        cell_angle(self.n2, j)
    }
    /// The configuration of cell (i, j).
    pub fn point(&self, i: usize, j: usize) -> T2 {
        T2::new(self.theta1(i), self.theta2(j))
    }
    /// The cell whose centre is nearest to q (scene-format.md: queries are looked up there).
    pub fn nearest_cell(&self, q: T2) -> (usize, usize) {
        let k = |n: usize, t: f64| {
            let x = round((wrap_pi(t) + PI) * n as f64 / TAU) as i64;
            x.rem_euclid(n as i64) as usize
        };
        (k(self.n1, q.th1()), k(self.n2, q.th2()))
    }
}

/// One bit per cell, rows padded to whole 64-bit words (padding bits stay 0): set iff the cell is in QO.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BitGrid {
    n1: usize,
    n2: usize,
    wpr: usize,
    bits: Vec<u64>,
}

impl BitGrid {
    pub fn new(n1: usize, n2: usize) -> Self {
        let wpr = n2.div_ceil(64);
        BitGrid {
            n1,
            n2,
            wpr,
            bits: alloc::vec![0; n1 * wpr],
        }
    }
    pub fn n1(&self) -> usize {
        self.n1
    }
    pub fn n2(&self) -> usize {
        self.n2
    }
    /// The words of row i.
    pub fn row_words(&self, i: usize) -> &[u64] {
        &self.bits[i * self.wpr..(i + 1) * self.wpr]
    }
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> bool {
        self.bits[i * self.wpr + j / 64] >> (j % 64) & 1 == 1
    }
    #[inline]
    pub fn set(&mut self, i: usize, j: usize, v: bool) {
        let w = &mut self.bits[i * self.wpr + j / 64];
        if v {
            *w |= 1 << (j % 64);
        } else {
            *w &= !(1 << (j % 64));
        }
    }
    /// Set cells j0..=j1 of row i (j0 ≤ j1 < n2).
    pub fn set_run(&mut self, i: usize, j0: usize, j1: usize) {
        let row = &mut self.bits[i * self.wpr..(i + 1) * self.wpr];
        let (w0, w1) = (j0 / 64, j1 / 64);
        let lo = !0u64 << (j0 % 64);
        let hi = !0u64 >> (63 - j1 % 64);
        if w0 == w1 {
            row[w0] |= lo & hi;
        } else {
            row[w0] |= lo;
            for w in &mut row[w0 + 1..w1] {
                *w = !0;
            }
            row[w1] |= hi;
        }
    }
    /// Set every cell of row i.
    pub fn fill_row(&mut self, i: usize) {
        if self.n2 > 0 {
            self.set_run(i, 0, self.n2 - 1);
        }
    }
    /// Clear every cell.
    pub fn clear(&mut self) {
        self.bits.fill(0);
    }
    /// Row `i` ← row `i` ∪ row `k` of `other` (same width).
    pub fn or_row_from(&mut self, i: usize, other: &BitGrid, k: usize) {
        let w = self.wpr;
        for (a, b) in self.bits[i * w..(i + 1) * w]
            .iter_mut()
            .zip(other.row_words(k))
        {
            *a |= *b;
        }
    }
    /// Clear row i.
    pub fn clear_row(&mut self, i: usize) {
        self.bits[i * self.wpr..(i + 1) * self.wpr].fill(0);
    }
    /// self ← self ∪ other (QO(A ∪ B) = QO(A) ∪ QO(B), Choset problem 3.5).
    pub fn union_with(&mut self, other: &BitGrid) {
        for (a, b) in self.bits.iter_mut().zip(&other.bits) {
            *a |= *b;
        }
    }
    /// Occupied cells.
    pub fn count(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }
    /// Occupied cells in row i.
    pub fn row_count(&self, i: usize) -> usize {
        self.row_words(i)
            .iter()
            .map(|w| w.count_ones() as usize)
            .sum()
    }
    /// All row counts.
    pub fn row_counts(&self) -> Vec<usize> {
        (0..self.n1).map(|i| self.row_count(i)).collect()
    }
    /// 100 · occupied / cells.
    pub fn percent(&self) -> f64 {
        100.0 * self.count() as f64 / (self.n1 * self.n2) as f64
    }
    /// Whether some occupied cell lies in the first or last row or column of the chart.
    pub fn touches_seam(&self) -> bool {
        if self.n1 == 0 || self.n2 == 0 {
            return false;
        }
        self.row_count(0) > 0
            || self.row_count(self.n1 - 1) > 0
            || (0..self.n1).any(|i| self.get(i, 0) || self.get(i, self.n2 - 1))
    }
    /// First cell at or after `from` in row i whose value is `v` (n2 if none).
    fn next_with(&self, i: usize, from: usize, v: bool) -> usize {
        let row = self.row_words(i);
        let mut w = from / 64;
        if w >= self.wpr {
            return self.n2;
        }
        let mut x = if v { row[w] } else { !row[w] };
        x &= !0u64 << (from % 64);
        loop {
            if x != 0 {
                return (w * 64 + x.trailing_zeros() as usize).min(self.n2);
            }
            w += 1;
            if w >= self.wpr {
                return self.n2;
            }
            x = if v { row[w] } else { !row[w] };
        }
    }
    /// Calls `f(j0, j1)` for every maximal run of cells with value `v` in row i, left to right.
    pub fn for_each_run(&self, i: usize, v: bool, mut f: impl FnMut(usize, usize)) {
        let mut j = 0;
        while j < self.n2 {
            let s = self.next_with(i, j, v);
            if s >= self.n2 {
                break;
            }
            let e = self.next_with(i, s, !v);
            f(s, e - 1);
            j = e;
        }
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The exact contact test and the per-cell rasterizer (the oracle).

/// Squared distance between the closed segment [a, b] and the closed convex polygon (0 when they meet).
pub fn segment_polygon_dist_sq(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> f64 {
    if poly.contains(a) || poly.contains(b) {
        return 0.0;
    }
    let n = poly.len();
    let mut best = f64::INFINITY;
    for k in 0..n {
        let d = segment_segment_dist_sq(a, b, poly.vertex(k), poly.vertex(k + 1));
        if d < best {
            best = d;
            if d == 0.0 {
                break;
            }
        }
    }
    best
}

/// A capsule (axis [a, b], radius r) meets a convex polygon iff distance(segment, polygon) ≤ r (closed sets).
#[inline]
pub fn capsule_hits(a: Vec2, b: Vec2, r: f64, poly: &ConvexPolygon) -> bool {
    segment_polygon_dist_sq(a, b, poly) <= r * r
}

/// The exact per-cell test for one obstacle: does any link of the arm (radius r) meet it at joint angles
/// (θ1, θ2, 0, …)? Later joints of a longer arm are held at 0 on the T² chart.
pub fn cell_hits(arm: &Arm, r: f64, poly: &ConvexPolygon, th1: f64, th2: f64) -> bool {
    cell_hits_q(arm, r, poly, &[th1, th2])
}

/// The exact test at joint angles q (missing angles are 0): any link capsule meets the polygon.
pub fn cell_hits_q(arm: &Arm, r: f64, poly: &ConvexPolygon, q: &[f64]) -> bool {
    let mut p = Vec2::zeros();
    let mut heading = 0.0;
    for (k, &l) in arm.lengths().iter().enumerate() {
        heading += q.get(k).copied().unwrap_or(0.0);
        let e = link_end(p, l, heading);
        if capsule_hits(p, e, r, poly) {
            return true;
        }
        p = e;
    }
    false
}

/// Choset's pixel method over any checker: cell (i, j) is set iff `collides(θ1_i, θ2_j)`.
pub fn rasterize_cells(
    grid: TorusGrid,
    out: &mut BitGrid,
    mut collides: impl FnMut(f64, f64) -> bool,
) {
    for i in 0..grid.n1 {
        let t1 = grid.theta1(i);
        for j in 0..grid.n2 {
            out.set(i, j, collides(t1, grid.theta2(j)));
        }
    }
}

/// The per-cell rasterizer: one exact capsule-vs-polygon query per cell centre and obstacle, with the links
/// thickened by `thicken` (§3.2.2: a thickened link makes a free cell certify a neighbourhood).
pub fn rasterize_per_cell(scene: &Scene, thicken: f64) -> BitGrid {
    let grid = TorusGrid::new(scene.n1, scene.n2);
    let mut out = BitGrid::new(scene.n1, scene.n2);
    let r = scene.arm.radius() + thicken;
    rasterize_cells(grid, &mut out, |t1, t2| {
        scene
            .polygons()
            .any(|p| cell_hits(&scene.arm, r, p, t1, t2))
    });
    out
}

// ---------------------------------------------------------------------------------------------------------------
// The fast rasterizer.

/// The headings at which a capsule (from `e`, length l, radius r) meets a convex polygon P.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Sweep {
    /// No heading.
    Empty,
    /// Every heading (e lies in P ⊕ B_r).
    Full,
    /// Too close to a boundary case to decide in closed form: ask the exact test per cell.
    Uncertain,
    /// The headings φ ∈ [lo, hi] (hi − lo < π; hi may exceed π).
    Arc { lo: f64, hi: f64 },
}

/// A polygon with what every row asks of it precomputed: outward normals and a bounding circle.
#[derive(Debug, Clone)]
pub(crate) struct Prepared<'a> {
    pub poly: &'a ConvexPolygon,
    normals: Cow<'a, [Vec2]>,
    centre: Vec2,
    bound: f64,
    scale: f64,
}

impl<'a> Prepared<'a> {
    /// With its own normals (for one-off rasters such as T³).
    pub fn new(poly: &'a ConvexPolygon) -> Self {
        Self::with_normals(
            poly,
            Cow::Owned((0..poly.len()).map(|k| poly.normal(k)).collect()),
        )
    }
    /// With its normals written into a caller-owned buffer (the per-frame path allocates nothing).
    pub fn reusing(poly: &'a ConvexPolygon, buf: &'a mut Vec<Vec2>) -> Self {
        buf.clear();
        buf.extend((0..poly.len()).map(|k| poly.normal(k)));
        Self::with_normals(poly, Cow::Borrowed(buf.as_slice()))
    }
    fn with_normals(poly: &'a ConvexPolygon, normals: Cow<'a, [Vec2]>) -> Self {
        let centre = poly.centroid();
        let bound = poly
            .vertices()
            .iter()
            .map(|v| crate::math::norm(*v - centre))
            .fold(0.0, f64::max);
        let scale = 1.0 + crate::math::norm(centre) + bound;
        Prepared {
            poly,
            normals,
            centre,
            bound,
            scale,
        }
    }
}

/// Angular tolerance: cells whose centre lies this close to an interval end are decided by the exact test.
const TOL_ANGLE: f64 = 1e-7;

/// Derivation for the fast path (issue 3): for fixed e the set of headings at which the segment from e of length l
/// meets K = P ⊕ B_r is the angular span, seen from e, of the convex set C = K ∩ D(e, l). Its extreme directions
/// are attained at tangent points of K inside D or at points of ∂K ∩ ∂D, so the span is the min/max over those
/// candidates (any other point of C may be added without harm).
pub(crate) fn sweep(e: Vec2, l: f64, r: f64, p: &Prepared) -> Sweep {
    let tol_d = 1e-9 * (p.scale + sqrt(e.dot(&e)) + l + r);
    // Quick reject by the bounding circle.
    let dc = e - p.centre;
    let reach = l + r + p.bound + tol_d;
    if dc.dot(&dc) > reach * reach {
        return Sweep::Empty;
    }
    let poly = p.poly;
    let n = poly.len();
    // Distance from e to P.
    let (d2, nearest) = if poly.contains(e) {
        (0.0, e)
    } else {
        let mut best = (f64::INFINITY, e);
        for k in 0..n {
            let c = closest_on_segment(e, poly.vertex(k), poly.vertex(k + 1));
            let dd = (c - e).dot(&(c - e));
            if dd < best.0 {
                best = (dd, c);
            }
        }
        best
    };
    let d = sqrt(d2);
    if d <= r - tol_d {
        return Sweep::Full;
    }
    if d <= r + tol_d {
        return Sweep::Uncertain;
    }
    let gap = d - r;
    if gap > l + tol_d {
        return Sweep::Empty;
    }
    if gap >= l - tol_d {
        return Sweep::Uncertain;
    }
    let _ = nearest;
    // Candidates, as directions from e; track the extreme ones by cross products (all lie in an open half-plane).
    let mut lo = Vec2::zeros();
    let mut hi = Vec2::zeros();
    let mut any = false;
    let mut add = |w: Vec2| {
        if !any {
            lo = w;
            hi = w;
            any = true;
        } else {
            if cross(hi, w) > 0.0 {
                hi = w;
            }
            if cross(lo, w) < 0.0 {
                lo = w;
            }
        }
    };
    let l2 = l * l;
    for k in 0..n {
        let w = poly.vertex(k) - e;
        let dd = w.dot(&w);
        if r == 0.0 {
            if dd <= l2 {
                add(w);
            }
        } else {
            let dv = sqrt(dd);
            let t2 = dd - r * r;
            if t2 > 0.0 && t2 <= l2 {
                // Tangent points of the vertex disc B_r(v): rotate w/|w| by ±α, cos α = t/|w|, sin α = r/|w|.
                let (ca, sa) = (sqrt(t2) / dv, r / dv);
                let u = w / dv;
                add(Vec2::new(u.x * ca - u.y * sa, u.x * sa + u.y * ca));
                add(Vec2::new(u.x * ca + u.y * sa, -u.x * sa + u.y * ca));
            }
            // ∂B_r(v) ∩ ∂D(e, l): points of K on the circle.
            if dv > 0.0 && dv <= l + r && dv >= (l - r).abs() {
                let a = (l2 - r * r + dd) / (2.0 * dv);
                let h = sqrt((l2 - a * a).max(0.0));
                let u = w / dv;
                let perp = Vec2::new(-u.y, u.x);
                add(u * a + perp * h);
                add(u * a - perp * h);
            }
        }
        // The (offset) edge k ∩ ∂D(e, l).
        let nk = p.normals[k];
        let p0 = poly.vertex(k) + nk * r - e;
        let p1 = poly.vertex(k + 1) + nk * r - e;
        let dv = p1 - p0;
        let a = dv.dot(&dv);
        let b = p0.dot(&dv);
        let c = p0.dot(&p0) - l2;
        let disc = b * b - a * c;
        if a > 0.0 && disc >= -1e-12 * (b * b + (a * c).abs()) {
            let s = sqrt(disc.max(0.0));
            for t in [(-b - s) / a, (-b + s) / a] {
                if (0.0..=1.0).contains(&t) {
                    add(p0 + dv * t);
                }
            }
        }
    }
    if !any {
        return Sweep::Uncertain;
    }
    let lo_a = crate::math::atan2(lo.y, lo.x);
    let span = crate::math::atan2(cross(lo, hi), lo.dot(&hi)).max(0.0);
    Sweep::Arc {
        lo: lo_a,
        hi: lo_a + span,
    }
}

/// Applies a sweep on one axis of n cells whose angle offset is `offset` (cell k is in the interval iff
/// θ_k + offset ∈ [lo, hi]); `set(k)` marks a decided cell, `exact(k)` decides a cell near an end.
pub(crate) fn apply_sweep(
    sweep: Sweep,
    n: usize,
    offset: f64,
    mut set: impl FnMut(usize, usize),
    mut exact: impl FnMut(usize),
) {
    match sweep {
        Sweep::Empty => {}
        Sweep::Full => set(0, n - 1),
        Sweep::Uncertain => (0..n).for_each(&mut exact),
        Sweep::Arc { lo, hi } => {
            let step = TAU / n as f64;
            let (a, b) = (lo - offset, hi - offset);
            let ka = ceil((a + PI) / step) as i64;
            let kb = floor((b + PI) / step) as i64;
            if kb >= ka {
                let len = ((kb - ka + 1) as usize).min(n);
                let s = ka.rem_euclid(n as i64) as usize;
                if s + len <= n {
                    set(s, s + len - 1);
                } else {
                    set(s, n - 1);
                    set(0, s + len - n - 1);
                }
            }
            for end in [a, b] {
                let k = (round((end + PI) / step) as i64).rem_euclid(n as i64) as usize;
                if wrap_pi(cell_angle(n, k) - end).abs() <= TOL_ANGLE {
                    exact(k);
                }
            }
        }
    }
}

/// The fast rasterizer for one obstacle and a two-link arm, written into `out` (cleared first).
/// Link 1 depends on θ1 alone (whole rows, the chapter's vertical bands); for each remaining row the elbow is fixed
/// and link 2's headings form one closed-form interval, filled as a bit run. Cells near an interval end are decided
/// by [`cell_hits`], so the result equals the per-cell oracle bit for bit. Arms with other link counts use the oracle.
pub fn rasterize_obstacle_fast(
    arm: &Arm,
    r: f64,
    poly: &ConvexPolygon,
    grid: TorusGrid,
    scratch: &mut Scratch,
    out: &mut BitGrid,
) {
    out.clear();
    if arm.links() != 2 || scratch.trig.cos.len() != grid.n1 {
        rasterize_cells(grid, out, |t1, t2| cell_hits(arm, r, poly, t1, t2));
        return;
    }
    let Scratch {
        trig,
        full,
        exact,
        normals,
    } = scratch;
    let prep = Prepared::reusing(poly, normals);
    let (l1, l2) = (arm.lengths()[0], arm.lengths()[1]);
    let (n1, n2) = (grid.n1, grid.n2);
    // Link 1, from the base: which rows are full.
    let s1 = sweep(Vec2::zeros(), l1, r, &prep);
    full.clear();
    full.resize(n1, false);
    exact.clear();
    apply_sweep(
        s1,
        n1,
        0.0,
        |a, b| full[a..=b].fill(true),
        |i| exact.push(i),
    );
    for &i in exact.iter() {
        let e = Vec2::new(l1 * trig.cos[i], l1 * trig.sin[i]);
        full[i] = capsule_hits(Vec2::zeros(), e, r, poly);
    }
    for i in 0..n1 {
        if full[i] {
            out.fill_row(i);
            continue;
        }
        let t1 = grid.theta1(i);
        let e = Vec2::new(l1 * trig.cos[i], l1 * trig.sin[i]);
        let s2 = sweep(e, l2, r, &prep);
        let mut exact_cols: [usize; 2] = [usize::MAX; 2];
        let mut uncertain = false;
        let mut ne = 0;
        apply_sweep(
            s2,
            n2,
            t1,
            |a, b| out.set_run(i, a, b),
            |j| {
                if ne < 2 {
                    exact_cols[ne] = j;
                    ne += 1;
                } else {
                    uncertain = true;
                }
            },
        );
        if uncertain {
            for j in 0..n2 {
                out.set(i, j, cell_hits(arm, r, poly, t1, grid.theta2(j)));
            }
        } else {
            for &j in &exact_cols[..ne] {
                out.set(i, j, cell_hits(arm, r, poly, t1, grid.theta2(j)));
            }
        }
    }
}

/// cos θ1 and sin θ1 of every row, through libm (so the elbow is the same bits the oracle computes).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RowTrig {
    pub cos: Vec<f64>,
    pub sin: Vec<f64>,
}

impl RowTrig {
    pub fn new(n1: usize) -> Self {
        let t = (0..n1).map(|i| cell_angle(n1, i));
        RowTrig {
            cos: t.clone().map(cos).collect(),
            sin: t.map(sin).collect(),
        }
    }
}

/// Buffers the fast rasterizer reuses from frame to frame, so a drag allocates nothing (design.md, convention 5).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scratch {
    trig: RowTrig,
    full: Vec<bool>,
    exact: Vec<usize>,
    normals: Vec<Vec2>,
}

impl Scratch {
    /// Buffers for a raster with n1 rows.
    pub fn new(n1: usize) -> Self {
        Scratch {
            trig: RowTrig::new(n1),
            ..Default::default()
        }
    }
}

/// Which rasterizer to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    PerCell,
    Fast,
}

/// The rasterizer a widget keeps: one cached grid per obstacle (QO(A ∪ B) = QO(A) ∪ QO(B)), so a drag recomputes
/// only the obstacle that moved; buffers are reused between frames.
#[derive(Debug, Clone)]
pub struct Rasterizer {
    grid: TorusGrid,
    scratch: Scratch,
    per_obstacle: Vec<BitGrid>,
    combined: BitGrid,
}

impl Rasterizer {
    pub fn new(n1: usize, n2: usize) -> Self {
        Rasterizer {
            grid: TorusGrid::new(n1, n2),
            scratch: Scratch::new(n1),
            per_obstacle: Vec::new(),
            combined: BitGrid::new(n1, n2),
        }
    }
    pub fn grid(&self) -> TorusGrid {
        self.grid
    }
    fn fit(&mut self, scene: &Scene) {
        if self.grid.n1 != scene.n1 || self.grid.n2 != scene.n2 {
            *self = Rasterizer::new(scene.n1, scene.n2);
        }
        self.per_obstacle
            .resize_with(scene.obstacles.len(), || BitGrid::new(scene.n1, scene.n2));
    }
    /// Rasterize every obstacle of the scene.
    pub fn rasterize(&mut self, scene: &Scene, thicken: f64, engine: Engine) -> &BitGrid {
        self.fit(scene);
        for k in 0..scene.obstacles.len() {
            self.raster_one(scene, thicken, engine, k);
        }
        self.combine()
    }
    /// Re-rasterize only obstacle k (the one being dragged) and recombine.
    pub fn update_obstacle(
        &mut self,
        scene: &Scene,
        thicken: f64,
        engine: Engine,
        k: usize,
    ) -> &BitGrid {
        self.fit(scene);
        if k < scene.obstacles.len() {
            self.raster_one(scene, thicken, engine, k);
        }
        self.combine()
    }
    fn raster_one(&mut self, scene: &Scene, thicken: f64, engine: Engine, k: usize) {
        let r = scene.arm.radius() + thicken;
        let poly = &scene.obstacles[k].polygon;
        let out = &mut self.per_obstacle[k];
        match engine {
            Engine::Fast => {
                rasterize_obstacle_fast(&scene.arm, r, poly, self.grid, &mut self.scratch, out)
            }
            Engine::PerCell => rasterize_cells(self.grid, out, |t1, t2| {
                cell_hits(&scene.arm, r, poly, t1, t2)
            }),
        }
    }
    fn combine(&mut self) -> &BitGrid {
        self.combined.clear();
        for g in &self.per_obstacle {
            self.combined.union_with(g);
        }
        &self.combined
    }
    /// The combined grid of the last call.
    pub fn combined(&self) -> &BitGrid {
        &self.combined
    }
    /// Obstacle k's own C-obstacle.
    pub fn obstacle_grid(&self, k: usize) -> Option<&BitGrid> {
        self.per_obstacle.get(k)
    }
}

/// The fast rasterizer over a whole scene.
pub fn rasterize_fast(scene: &Scene, thicken: f64) -> BitGrid {
    Rasterizer::new(scene.n1, scene.n2)
        .rasterize(scene, thicken, Engine::Fast)
        .clone()
}

// ---------------------------------------------------------------------------------------------------------------
// Components.

/// A maximal run of equal cells in one row, with its component label.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Run {
    pub row: u32,
    pub j0: u32,
    pub j1: u32,
    pub label: u32,
}

/// 4-connected components of the occupied (or free) cells, labelled run by run with union–find, with either axis
/// periodic. Labels are numbered 0, 1, … in row-major order of first appearance. Buffers are reused.
#[derive(Debug, Clone, Default)]
pub struct Components {
    n1: usize,
    n2: usize,
    runs: Vec<Run>,
    row_start: Vec<u32>,
    parent: Vec<u32>,
    sizes: Vec<u32>,
    remap: Vec<u32>,
}

fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let p = parent[parent[x as usize] as usize];
        parent[x as usize] = p;
        x = p;
    }
    x
}

fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        parent[hi as usize] = lo;
    }
}

impl Components {
    pub fn new() -> Self {
        Self::default()
    }
    /// Label the cells equal to `occupied`; `wrap1` glues row n1−1 to row 0, `wrap2` column n2−1 to column 0.
    pub fn compute(&mut self, grid: &BitGrid, occupied: bool, wrap1: bool, wrap2: bool) -> &Self {
        let n1 = grid.n1();
        let pairs = n1.saturating_sub(1) + usize::from(wrap1 && n1 > 1);
        self.compute_with_neighbours(grid, occupied, wrap2, (0..pairs).map(|p| (p, (p + 1) % n1)))
    }

    /// Label runs along the columns of `grid` whose rows are adjacent as `row_pairs` says (T³ uses rows
    /// (θ1, θ2) with four neighbours each); `wrap_cols` glues the last column to the first.
    pub fn compute_with_neighbours(
        &mut self,
        grid: &BitGrid,
        occupied: bool,
        wrap2: bool,
        row_pairs: impl Iterator<Item = (usize, usize)>,
    ) -> &Self {
        let (n1, n2) = (grid.n1(), grid.n2());
        self.n1 = n1;
        self.n2 = n2;
        self.runs.clear();
        self.row_start.clear();
        for i in 0..n1 {
            self.row_start.push(self.runs.len() as u32);
            let runs = &mut self.runs;
            grid.for_each_run(i, occupied, |j0, j1| {
                runs.push(Run {
                    row: i as u32,
                    j0: j0 as u32,
                    j1: j1 as u32,
                    label: 0,
                })
            });
        }
        self.row_start.push(self.runs.len() as u32);
        self.parent.clear();
        self.parent.extend(0..self.runs.len() as u32);
        let rs = |s: &Self, i: usize| (s.row_start[i] as usize, s.row_start[i + 1] as usize);
        // Vertical neighbours: overlapping runs of adjacent rows.
        for (ia, ib) in row_pairs {
            let ((a0, a1), (b0, b1)) = (rs(self, ia), rs(self, ib));
            let (mut x, mut y) = (a0, b0);
            while x < a1 && y < b1 {
                let (ra, rb) = (self.runs[x], self.runs[y]);
                if ra.j0 <= rb.j1 && rb.j0 <= ra.j1 {
                    union(&mut self.parent, x as u32, y as u32);
                }
                if ra.j1 < rb.j1 {
                    x += 1;
                } else {
                    y += 1;
                }
            }
        }
        // Horizontal seam: a run ending at the last column touches one starting at column 0.
        if wrap2 && n2 > 0 {
            for i in 0..n1 {
                let (a, b) = rs(self, i);
                if b > a + 1 && self.runs[a].j0 == 0 && self.runs[b - 1].j1 as usize == n2 - 1 {
                    union(&mut self.parent, a as u32, (b - 1) as u32);
                }
            }
        }
        // Compact labels in order of first appearance; sizes per component.
        self.sizes.clear();
        self.remap.clear();
        self.remap.resize(self.runs.len(), u32::MAX);
        for k in 0..self.runs.len() {
            let root = find(&mut self.parent, k as u32) as usize;
            if self.remap[root] == u32::MAX {
                self.remap[root] = self.sizes.len() as u32;
                self.sizes.push(0);
            }
            let label = self.remap[root];
            let run = &mut self.runs[k];
            run.label = label;
            self.sizes[label as usize] += run.j1 - run.j0 + 1;
        }
        self
    }
    /// Number of components.
    pub fn count(&self) -> usize {
        self.sizes.len()
    }
    /// Cells per component.
    pub fn sizes(&self) -> &[u32] {
        &self.sizes
    }
    /// The runs, row by row.
    pub fn runs(&self) -> &[Run] {
        &self.runs
    }
    /// The runs of row i.
    pub fn row_runs(&self, i: usize) -> &[Run] {
        if i >= self.n1 {
            return &[];
        }
        &self.runs[self.row_start[i] as usize..self.row_start[i + 1] as usize]
    }
    /// The component of cell (i, j), or `None` when the cell is not of the labelled kind.
    pub fn label_at(&self, i: usize, j: usize) -> Option<u32> {
        let row = self.row_runs(i);
        let k = row.partition_point(|r| (r.j1 as usize) < j);
        row.get(k).filter(|r| r.j0 as usize <= j).map(|r| r.label)
    }
    /// Per-cell labels, row-major; −1 for cells of the other kind.
    pub fn cell_labels(&self) -> Vec<i32> {
        let mut out = alloc::vec![-1; self.n1 * self.n2];
        for r in &self.runs {
            let base = r.row as usize * self.n2;
            out[base + r.j0 as usize..=base + r.j1 as usize].fill(r.label as i32);
        }
        out
    }
}

/// A plain flood fill (the oracle for [`Components`]): per-cell labels (−1 for other cells) and the count.
pub fn components_flood(
    grid: &BitGrid,
    occupied: bool,
    wrap1: bool,
    wrap2: bool,
) -> (usize, Vec<i32>) {
    let (n1, n2) = (grid.n1(), grid.n2());
    let mut labels = alloc::vec![-1i32; n1 * n2];
    let mut count = 0;
    let mut stack = Vec::new();
    for i0 in 0..n1 {
        for j0 in 0..n2 {
            if grid.get(i0, j0) != occupied || labels[i0 * n2 + j0] >= 0 {
                continue;
            }
            labels[i0 * n2 + j0] = count as i32;
            stack.push((i0, j0));
            while let Some((i, j)) = stack.pop() {
                let mut nb: [Option<(usize, usize)>; 4] = [None; 4];
                if i > 0 {
                    nb[0] = Some((i - 1, j));
                } else if wrap1 && n1 > 1 {
                    nb[0] = Some((n1 - 1, j));
                }
                if i + 1 < n1 {
                    nb[1] = Some((i + 1, j));
                } else if wrap1 && n1 > 1 {
                    nb[1] = Some((0, j));
                }
                if j > 0 {
                    nb[2] = Some((i, j - 1));
                } else if wrap2 && n2 > 1 {
                    nb[2] = Some((i, n2 - 1));
                }
                if j + 1 < n2 {
                    nb[3] = Some((i, j + 1));
                } else if wrap2 && n2 > 1 {
                    nb[3] = Some((i, 0));
                }
                for (a, b) in nb.into_iter().flatten() {
                    if grid.get(a, b) == occupied && labels[a * n2 + b] < 0 {
                        labels[a * n2 + b] = count as i32;
                        stack.push((a, b));
                    }
                }
            }
            count += 1;
        }
    }
    (count, labels)
}

/// Writes one RGBA pixel per cell (row i = θ1 down the image… the caller chooses the layout through `index`):
/// `occupied` colour for QO, `free` for Qfree, `hot` for cells of `highlight` (an obstacle's own C-obstacle).
/// Pixels are little-endian u32 in RGBA byte order. Filled run by run.
pub fn paint_rgba(
    grid: &BitGrid,
    highlight: Option<&BitGrid>,
    occupied: u32,
    free: u32,
    hot: u32,
    out: &mut [u32],
) {
    let (n1, n2) = (grid.n1(), grid.n2());
    if out.len() < n1 * n2 {
        return;
    }
    for i in 0..n1 {
        let row = &mut out[i * n2..(i + 1) * n2];
        row.fill(free);
        grid.for_each_run(i, true, |a, b| row[a..=b].fill(occupied));
        if let Some(h) = highlight {
            h.for_each_run(i, true, |a, b| row[a..=b].fill(hot));
        }
    }
}

/// Squared distance from a point to a segment, re-exported for callers of this module.
pub fn dist_sq_point_segment(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    point_segment_dist_sq(p, a, b)
}
