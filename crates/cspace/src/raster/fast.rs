//! The fast rasterizer: link 1 fills whole rows, link 2 one closed-form heading interval per row, and cells within
//! a hair of an interval end go to the exact test, so the result is the per-cell oracle's bit for bit.
use alloc::borrow::Cow;
use alloc::vec::Vec;

use super::grid::{cell_angle, BitGrid, TorusGrid};
use super::oracle::{cell_hits, rasterize_cells};
use crate::math::Vec2;
use crate::math::{
    ceil, closest_on_segment, cos, cross, floor, round, sin, sqrt, wrap_pi, PI, TAU,
};
use crate::polygon::capsule_hits;
use crate::polygon::ConvexPolygon;
use crate::robot::Arm;
use crate::scene::Scene;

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

    /// The headings φ at which the far end of a segment from e of length l comes within `reach` (and a margin
    /// a thousand times [`sweep`]'s tolerance) of the polygon's bounding circle, as (first, span) with span ≤ 2π;
    /// `None` when none does. Outside them a capsule of length + radius ≤ reach hung from that end is out of
    /// [`sweep`]'s reach (T³'s link 3 on its wrist, found before the rows are walked).
    /// |e − c + l·u(φ)|² ≤ R² ⇔ cos(φ − ψ) ≤ (R² − |e − c|² − l²) / (2 l |e − c|), ψ the heading of e − c.
    pub(crate) fn headings_within(&self, e: Vec2, l: f64, reach: f64) -> Option<(f64, f64)> {
        let d = e - self.centre;
        let margin = 1e-6 * (self.scale + sqrt(e.dot(&e)) + l + reach);
        let big = reach + self.bound + margin;
        let dn = sqrt(d.dot(&d));
        if l == 0.0 || dn == 0.0 {
            return (dn + l <= big).then_some((0.0, TAU));
        }
        let k = (big * big - dn * dn - l * l) / (2.0 * l * dn);
        if k >= 1.0 {
            return Some((0.0, TAU));
        }
        if k < -1.0 {
            return None;
        }
        let a = crate::math::acos_clamped(k);
        Some((crate::math::atan2(d.y, d.x) + a, TAU - 2.0 * a))
    }
}

/// Angular tolerance: cells whose centre lies this close to an interval end are decided by the exact test.
const TOL_ANGLE: f64 = 1e-7;

/// Derivation for the fast path (§3.2.2, the pixel method in closed form): for fixed e the set of headings at which
/// the segment from e of length l meets K = P ⊕ B_r is the angular span, seen from e, of the convex set
/// C = K ∩ D(e, l). Its extreme directions are attained at tangent points of K inside D or at points of ∂K ∩ ∂D, so
/// the span is the min/max over those candidates (any other point of C may be added without harm).
pub(crate) fn sweep(e: Vec2, l: f64, r: f64, p: &Prepared) -> Sweep {
    if let Some(decided) = decide_by_distance(e, l, r, p) {
        return decided;
    }
    let mut ext = Extremes::default();
    for k in 0..p.poly.len() {
        vertex_candidates(p.poly.vertex(k) - e, l, r, &mut ext);
        edge_candidates(p, k, e, l, r, &mut ext);
    }
    match ext.span() {
        Some((lo, hi)) => Sweep::Arc { lo, hi },
        None => Sweep::Uncertain,
    }
}

/// The cases the distance from e to P settles alone: nothing in reach, every heading, or too close to call.
fn decide_by_distance(e: Vec2, l: f64, r: f64, p: &Prepared) -> Option<Sweep> {
    let tol_d = 1e-9 * (p.scale + sqrt(e.dot(&e)) + l + r);
    // Quick reject by the bounding circle.
    let dc = e - p.centre;
    let reach = l + r + p.bound + tol_d;
    if dc.dot(&dc) > reach * reach {
        return Some(Sweep::Empty);
    }
    let poly = p.poly;
    let d2 = if poly.contains(e) {
        0.0
    } else {
        (0..poly.len())
            .map(|k| {
                let c = closest_on_segment(e, poly.vertex(k), poly.vertex(k + 1));
                (c - e).dot(&(c - e))
            })
            .fold(f64::INFINITY, |best, dd| if dd < best { dd } else { best })
    };
    let d = sqrt(d2);
    if d <= r - tol_d {
        return Some(Sweep::Full);
    }
    if d <= r + tol_d {
        return Some(Sweep::Uncertain);
    }
    let gap = d - r;
    if gap > l + tol_d {
        return Some(Sweep::Empty);
    }
    if gap >= l - tol_d {
        return Some(Sweep::Uncertain);
    }
    None
}

/// The extreme directions seen so far, tracked by cross products (all candidates lie in an open half-plane).
#[derive(Default)]
struct Extremes {
    lo: Vec2,
    hi: Vec2,
    any: bool,
}

impl Extremes {
    fn add(&mut self, w: Vec2) {
        if !self.any {
            (self.lo, self.hi, self.any) = (w, w, true);
            return;
        }
        if cross(self.hi, w) > 0.0 {
            self.hi = w;
        }
        if cross(self.lo, w) < 0.0 {
            self.lo = w;
        }
    }
    /// The headings [lo, lo + span] between the extremes, or `None` when no candidate was seen.
    fn span(&self) -> Option<(f64, f64)> {
        if !self.any {
            return None;
        }
        let lo = crate::math::atan2(self.lo.y, self.lo.x);
        let span = crate::math::atan2(cross(self.lo, self.hi), self.lo.dot(&self.hi)).max(0.0);
        Some((lo, lo + span))
    }
}

/// Candidates from the vertex disc B_r(v), w = v − e: the vertex itself (r = 0), its tangent points, and where its
/// circle meets ∂D(e, l).
fn vertex_candidates(w: Vec2, l: f64, r: f64, ext: &mut Extremes) {
    let l2 = l * l;
    let dd = w.dot(&w);
    if r == 0.0 {
        if dd <= l2 {
            ext.add(w);
        }
        return;
    }
    let dv = sqrt(dd);
    let t2 = dd - r * r;
    if t2 > 0.0 && t2 <= l2 {
        // Tangent points of the vertex disc B_r(v): rotate w/|w| by ±α, cos α = t/|w|, sin α = r/|w|.
        let (ca, sa) = (sqrt(t2) / dv, r / dv);
        let u = w / dv;
        ext.add(Vec2::new(u.x * ca - u.y * sa, u.x * sa + u.y * ca));
        ext.add(Vec2::new(u.x * ca + u.y * sa, -u.x * sa + u.y * ca));
    }
    // ∂B_r(v) ∩ ∂D(e, l): points of K on the circle.
    if dv > 0.0 && dv <= l + r && dv >= (l - r).abs() {
        let a = (l2 - r * r + dd) / (2.0 * dv);
        let h = sqrt((l2 - a * a).max(0.0));
        let u = w / dv;
        let perp = Vec2::new(-u.y, u.x);
        ext.add(u * a + perp * h);
        ext.add(u * a - perp * h);
    }
}

/// Candidates where edge k, pushed out by r along its normal, meets ∂D(e, l).
fn edge_candidates(p: &Prepared, k: usize, e: Vec2, l: f64, r: f64, ext: &mut Extremes) {
    let nk = p.normals[k];
    let p0 = p.poly.vertex(k) + nk * r - e;
    let p1 = p.poly.vertex(k + 1) + nk * r - e;
    let dv = p1 - p0;
    let a = dv.dot(&dv);
    let b = p0.dot(&dv);
    let c = p0.dot(&p0) - l * l;
    let disc = b * b - a * c;
    if a > 0.0 && disc >= -1e-12 * (b * b + (a * c).abs()) {
        let s = sqrt(disc.max(0.0));
        for t in [(-b - s) / a, (-b + s) / a] {
            if (0.0..=1.0).contains(&t) {
                ext.add(p0 + dv * t);
            }
        }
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

/// Buffers the fast rasterizer reuses from frame to frame, so a drag allocates nothing (docs/conventions.md, "Hot paths").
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
        self.rasterize_with(scene, thicken, engine, &mut |_, _| {})
    }
    /// [`Rasterizer::rasterize`], calling `progress(done, of)` after each obstacle (the command reports a long
    /// raster on stderr with it).
    pub fn rasterize_with(
        &mut self,
        scene: &Scene,
        thicken: f64,
        engine: Engine,
        progress: &mut dyn FnMut(usize, usize),
    ) -> &BitGrid {
        self.fit(scene);
        let n = scene.obstacles.len();
        for k in 0..n {
            self.raster_one(scene, thicken, engine, k);
            progress(k + 1, n);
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

    /// The per-obstacle grids as bytes, for a Worker to send back (issue 35.3): "T2R1", n1, n2 and the obstacle
    /// count as u32 little-endian, then each grid's words ([`BitGrid::words`]) little-endian.
    pub fn to_bytes(&self) -> Vec<u8> {
        let (n1, n2) = (self.grid.n1, self.grid.n2);
        let words: usize = self.per_obstacle.iter().map(|g| g.words().len()).sum();
        let mut out = Vec::with_capacity(16 + 8 * words);
        out.extend_from_slice(RASTER_MAGIC);
        for x in [n1, n2, self.per_obstacle.len()] {
            out.extend_from_slice(&(x as u32).to_le_bytes());
        }
        for g in &self.per_obstacle {
            for w in g.words() {
                out.extend_from_slice(&w.to_le_bytes());
            }
        }
        out
    }

    /// The rasterizer of [`Rasterizer::to_bytes`], its grids united.
    ///
    /// # Errors
    /// Bytes that are not such a raster (a wrong header, length or padding).
    pub fn from_bytes(bytes: &[u8]) -> Result<Rasterizer, &'static str> {
        const NOT: &str = "bytes that are not a Workbench raster";
        let body = bytes.strip_prefix(RASTER_MAGIC).ok_or(NOT)?;
        let header = |i: usize| -> Result<usize, &'static str> {
            let b = body.get(4 * i..4 * i + 4).ok_or(NOT)?;
            Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
        };
        let (n1, n2, k) = (header(0)?, header(1)?, header(2)?);
        // A scene's raster is at most RASTER_MAX on a side: nothing is allocated for a header outside that.
        let sides = 1..=crate::scene::RASTER_MAX;
        if !sides.contains(&n1) || !sides.contains(&n2) {
            return Err(NOT);
        }
        let per = n1 * n2.div_ceil(64);
        let words = &body[12..];
        let size = k.checked_mul(8).and_then(|b| b.checked_mul(per));
        if size != Some(words.len()) {
            return Err(NOT);
        }
        let mut r = Rasterizer::new(n1, n2);
        for g in words.chunks_exact(8 * per.max(1)).take(k) {
            let w = g
                .chunks_exact(8)
                .map(|b| u64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]))
                .collect();
            r.per_obstacle
                .push(BitGrid::from_words(n1, n2, w).ok_or(NOT)?);
        }
        r.combine();
        Ok(r)
    }
}

/// The first bytes of [`Rasterizer::to_bytes`].
const RASTER_MAGIC: &[u8] = b"T2R1";

/// The fast rasterizer over a whole scene.
pub fn rasterize_fast(scene: &Scene, thicken: f64) -> BitGrid {
    Rasterizer::new(scene.n1, scene.n2)
        .rasterize(scene, thicken, Engine::Fast)
        .clone()
}
