//! A three-link arm on T³ (the chapter's Exercise 5): the fast rasterizer over a 3-D torus grid, components
//! wrapping all three axes, and θ3-slices as 2-D grids. Storage: a [`BitGrid`] whose rows are the (θ1, θ2) cells
//! (row i·n2 + j) and whose columns are θ3.
use alloc::vec::Vec;

mod rasterizer;
pub use rasterizer::Rasterizer3;

use crate::math::Vec2;
use crate::math::{ceil, floor, PI, TAU};
use crate::polygon::ConvexPolygon;
use crate::raster::{
    apply_sweep, capsule_hits, cell_angle, cell_hits_q, sweep, BitGrid, Components, Prepared,
    RowTrig,
};
use crate::robot::{link_end, Arm, ArmError};
use crate::scene::Scene;

/// The occupancy of T³ = (θ1, θ2, θ3) on an n1 × n2 × n3 grid of cell centres.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Raster3 {
    pub n1: usize,
    pub n2: usize,
    pub n3: usize,
    pub bits: BitGrid,
}

impl Raster3 {
    pub fn new(n1: usize, n2: usize, n3: usize) -> Self {
        Raster3 {
            n1,
            n2,
            n3,
            bits: BitGrid::new(n1 * n2, n3),
        }
    }
    pub fn get(&self, i: usize, j: usize, k: usize) -> bool {
        self.bits.get(i * self.n2 + j, k)
    }
    pub fn count(&self) -> usize {
        self.bits.count()
    }
    pub fn cells(&self) -> usize {
        self.n1 * self.n2 * self.n3
    }
    /// Adds another raster's occupied cells (same grid): the union of two C-obstacles.
    pub fn union_with(&mut self, other: &Raster3) {
        self.bits.union_with(&other.bits);
    }
    /// The θ3 = θ3_k slice as a 2-D (θ1, θ2) grid.
    pub fn slice(&self, k: usize) -> BitGrid {
        let (n1, n2) = (self.n1, self.n2);
        let mut g = BitGrid::new(n1, n2);
        for i in 0..n1 {
            for w in 0..n2.div_ceil(64) {
                let word = (w * 64..((w + 1) * 64).min(n2)).fold(0u64, |a, j| {
                    a | (self.bits.get(i * n2 + j, k) as u64) << (j % 64)
                });
                g.set_word(i, w, word);
            }
        }
        g
    }
    /// Several θ3-slices in one pass over the raster: a slice is one bit of every row, so each row is read once for
    /// all of them, and rows that are empty or full (most of them: link 1's slabs, link 2's rows, out of reach) are
    /// settled by one comparison.
    pub fn slices(&self, ks: &[usize]) -> Vec<BitGrid> {
        let (n1, n2) = (self.n1, self.n2);
        let mut out: Vec<BitGrid> = ks.iter().map(|_| BitGrid::new(n1, n2)).collect();
        let at: Vec<(usize, u32)> = ks.iter().map(|&k| (k / 64, (k % 64) as u32)).collect();
        let mut full = BitGrid::new(1, self.n3);
        full.fill_row(0);
        let full = full.row_words(0);
        let mut acc = alloc::vec![0u64; ks.len()];
        for i in 0..n1 {
            for w in 0..n2.div_ceil(64) {
                acc.fill(0);
                for j in w * 64..((w + 1) * 64).min(n2) {
                    let words = self.bits.row_words(i * n2 + j);
                    let bit = 1u64 << (j % 64);
                    let (any, diff) = words
                        .iter()
                        .zip(full)
                        .fold((0, 0), |(a, d), (&x, &f)| (a | x, d | (x ^ f)));
                    if any == 0 {
                        continue;
                    }
                    if diff == 0 {
                        acc.iter_mut().for_each(|a| *a |= bit);
                        continue;
                    }
                    for (a, &(wk, sk)) in acc.iter_mut().zip(&at) {
                        *a |= (words[wk] >> sk & 1) << (j % 64);
                    }
                }
                for (g, &a) in out.iter_mut().zip(&acc) {
                    g.set_word(i, w, a);
                }
            }
        }
        out
    }
    /// [`Raster3::slices`] of a raster whose occupied cells all lie in the (θ1, θ2) rows listed (row i·n2 + j,
    /// ascending): the other rows are not read (a held block's raster, mostly empty).
    pub fn slices_in_rows(&self, ks: &[usize], rows: &[usize]) -> Vec<BitGrid> {
        let n2 = self.n2;
        let mut out: Vec<BitGrid> = ks.iter().map(|_| BitGrid::new(self.n1, n2)).collect();
        let at: Vec<(usize, u32)> = ks.iter().map(|&k| (k / 64, (k % 64) as u32)).collect();
        let mut acc = alloc::vec![0u64; ks.len()];
        // Rows come in (θ1 row, word of θ2) groups: each group's bits are gathered, then written as one word.
        let mut group = None;
        for &rw in rows {
            let (i, j) = (rw / n2, rw % n2);
            if group != Some((i, j / 64)) {
                if let Some((gi, gw)) = group {
                    out.iter_mut()
                        .zip(&acc)
                        .for_each(|(g, &a)| g.set_word(gi, gw, a));
                }
                acc.fill(0);
                group = Some((i, j / 64));
            }
            let words = self.bits.row_words(rw);
            for (a, &(wk, sk)) in acc.iter_mut().zip(&at) {
                *a |= (words[wk] >> sk & 1) << (j % 64);
            }
        }
        if let Some((gi, gw)) = group {
            out.iter_mut()
                .zip(&acc)
                .for_each(|(g, &a)| g.set_word(gi, gw, a));
        }
        out
    }
    /// Components of the occupied (or free) cells, 6-connected, all three axes periodic.
    pub fn components(&self, occupied: bool, labels: &mut Components) -> usize {
        let (n1, n2) = (self.n1, self.n2);
        let pairs = (0..n1 * n2).flat_map(move |r| {
            let (i, j) = (r / n2, r % n2);
            [(r, i * n2 + (j + 1) % n2), (r, ((i + 1) % n1) * n2 + j)]
        });
        labels
            .compute_with_neighbours(&self.bits, occupied, true, pairs)
            .count()
    }
}

/// The per-cell oracle on T³: one exact test per cell centre, obstacle and link.
pub fn rasterize3_per_cell(arm: &Arm, r: f64, scene: &Scene, n: [usize; 3]) -> Raster3 {
    let mut out = Raster3::new(n[0], n[1], n[2]);
    for i in 0..n[0] {
        for j in 0..n[1] {
            for k in 0..n[2] {
                let q = [
                    cell_angle(n[0], i),
                    cell_angle(n[1], j),
                    cell_angle(n[2], k),
                ];
                if scene.polygons().any(|p| cell_hits_q(arm, r, p, &q)) {
                    out.bits.set(i * n[1] + j, k, true);
                }
            }
        }
    }
    out
}

/// The fast rasterizer for a three-link arm: link 1 fills θ1-slabs, link 2 fills (θ1, θ2) rows, link 3's headings
/// about the wrist form one closed-form interval per row and obstacle; interval ends are decided by the exact test,
/// as on T², so the result equals [`rasterize3_per_cell`] bit for bit.
///
/// Returns `None` unless the arm has exactly three links.
pub fn rasterize3_fast(arm: &Arm, r: f64, scene: &Scene, n: [usize; 3]) -> Option<Raster3> {
    rasterize3_polygons(arm, r, scene.polygons(), n)
}

/// The C-obstacle of one obstacle alone on T³: since QO(A ∪ B) = QO(A) ∪ QO(B), the union of these over a scene's
/// obstacles is [`rasterize3_fast`] of the scene, bit for bit (a widget re-rasterizes only the obstacle dragged).
pub fn rasterize3_obstacle(
    arm: &Arm,
    r: f64,
    obstacle: &ConvexPolygon,
    n: [usize; 3],
) -> Option<Raster3> {
    rasterize3_polygons(arm, r, core::iter::once(obstacle), n)
}

/// The cells j of an axis of n whose centres lie within [lo, lo + span] (mod 2π), with a cell to spare at each end.
fn cells_spanned(n: usize, lo: f64, span: f64) -> impl Iterator<Item = usize> {
    let step = TAU / n as f64;
    let first = floor((lo + PI) / step - 0.5) as i64 - 1;
    let count = (ceil(span / step) as i64 + 3).min(n as i64).max(0);
    (0..count).map(move |m| (first + m).rem_euclid(n as i64) as usize)
}

/// [`rasterize3_obstacle`] written into `out` at a cost in proportion to what the obstacle occupies, for a widget
/// that re-rasterizes a held block on every drag step. `rows` lists the (θ1, θ2) rows of `out` that may hold cells
/// (all others must be empty, as the last call left them): they are cleared, and `rows` becomes the rows this call
/// occupies, ascending. Returns false, changing nothing, for an arm of other than three links.
pub fn rasterize3_obstacle_into(
    arm: &Arm,
    r: f64,
    obstacle: &ConvexPolygon,
    out: &mut Raster3,
    rows: &mut Vec<usize>,
) -> bool {
    if arm.links() != 3 {
        return false;
    }
    rows.drain(..).for_each(|rw| out.bits.clear_row(rw));
    rasterize3_into(arm, r, core::iter::once(obstacle), out, rows);
    true
}

fn rasterize3_polygons<'a>(
    arm: &Arm,
    r: f64,
    polygons: impl Iterator<Item = &'a ConvexPolygon>,
    [n1, n2, n3]: [usize; 3],
) -> Option<Raster3> {
    if arm.links() != 3 {
        return None;
    }
    let mut out = Raster3::new(n1, n2, n3);
    rasterize3_into(arm, r, polygons, &mut out, &mut Vec::new());
    Some(out)
}

/// The three-link arm's C-obstacle of `polygons` united into `out` (empty on entry), the rows it occupies pushed on
/// `rows`, ascending. Link 1 fills whole θ1 slabs, link 2 whole (θ1, θ2) rows, and link 3 one heading interval per
/// row, walked only where the wrist can reach the obstacle.
fn rasterize3_into<'a>(
    arm: &Arm,
    r: f64,
    polygons: impl Iterator<Item = &'a ConvexPolygon>,
    out: &mut Raster3,
    rows: &mut Vec<usize>,
) {
    let [n1, n2, n3] = [out.n1, out.n2, out.n3];
    let (l1, l2, l3) = (arm.lengths()[0], arm.lengths()[1], arm.lengths()[2]);
    let (trig, trig2) = (RowTrig::new(n1), RowTrig::new(n2));
    let preps: Vec<Prepared> = polygons.map(Prepared::new).collect();
    let mut exact: Vec<usize> = Vec::new();
    let slab = link1_slabs(&preps, l1, r, &trig, &mut exact);
    let (mut full, mut mine, mut wrote) = (
        alloc::vec![false; n2],
        alloc::vec![false; n2],
        alloc::vec![false; n2],
    );
    let mut row = BitGrid::new(1, n3);
    for i in 0..n1 {
        if slab[i] {
            (i * n2..(i + 1) * n2).for_each(|rw| out.bits.fill_row(rw));
            rows.extend(i * n2..(i + 1) * n2);
            continue;
        }
        let t1 = cell_angle(n1, i);
        let e = Vec2::new(l1 * trig.cos[i], l1 * trig.sin[i]);
        link2_rows(&preps, (e, t1), l2, r, &mut full, &mut mine, &mut exact);
        for j in (0..n2).filter(|&j| full[j]) {
            out.bits.fill_row(i * n2 + j);
        }
        wrote.copy_from_slice(&full);
        for p in &preps {
            let Some((lo, span)) = p.headings_within(e, l2, l3 + r) else {
                continue;
            };
            for j in cells_spanned(n2, lo - t1, span).filter(|&j| !full[j]) {
                // Link 2's heading t1 + t2 by the angle-addition formulas from the two tables (no trig per row): w
                // is off by a few ulps, far inside the tolerance that sends interval ends to the exact test.
                let (c1, s1, c2, s2) = (trig.cos[i], trig.sin[i], trig2.cos[j], trig2.sin[j]);
                let w = e + Vec2::new(c1 * c2 - s1 * s2, s1 * c2 + c1 * s2) * l2;
                if link3_row(arm, r, p, w, (t1, cell_angle(n2, j)), &mut row, &mut exact) {
                    out.bits.or_row_from(i * n2 + j, &row, 0);
                    wrote[j] = true;
                }
            }
        }
        rows.extend((0..n2).filter(|&j| wrote[j]).map(|j| i * n2 + j));
    }
}

/// Link 1 alone: for each θ1 cell, whether the first link meets an obstacle (whatever θ2 and θ3 are).
fn link1_slabs(
    preps: &[Prepared],
    l1: f64,
    r: f64,
    trig: &RowTrig,
    exact: &mut Vec<usize>,
) -> Vec<bool> {
    let n1 = trig.cos.len();
    let mut slab = alloc::vec![false; n1];
    for p in preps {
        let mut mine = alloc::vec![false; n1];
        apply_sweep(
            sweep(Vec2::zeros(), l1, r, p),
            n1,
            0.0,
            |a, b| mine[a..=b].fill(true),
            |i| exact.push(i),
        );
        for i in exact.drain(..) {
            let end = Vec2::new(l1 * trig.cos[i], l1 * trig.sin[i]);
            mine[i] = capsule_hits(Vec2::zeros(), end, r, p.poly);
        }
        slab.iter_mut().zip(&mine).for_each(|(s, m)| *s |= *m);
    }
    slab
}

/// Link 2 from the elbow e at θ1 = t1: `full[j]` becomes whether the second link meets an obstacle at θ2 cell j
/// (whatever θ3 is); `mine` is scratch of the same length.
fn link2_rows(
    preps: &[Prepared],
    (e, t1): (Vec2, f64),
    l2: f64,
    r: f64,
    full: &mut [bool],
    mine: &mut [bool],
    exact: &mut Vec<usize>,
) {
    let n2 = full.len();
    full.fill(false);
    for p in preps {
        mine.fill(false);
        apply_sweep(
            sweep(e, l2, r, p),
            n2,
            t1,
            |a, b| mine[a..=b].fill(true),
            |j| exact.push(j),
        );
        for j in exact.drain(..) {
            mine[j] = capsule_hits(e, link_end(e, l2, t1 + cell_angle(n2, j)), r, p.poly);
        }
        full.iter_mut().zip(mine.iter()).for_each(|(f, m)| *f |= *m);
    }
}

/// Link 3 from the wrist w at (θ1, θ2) = (t1, t2) against one obstacle: its θ3 cells written into `row` (cleared
/// first; an exact test may clear an interval's end); true when there are any.
fn link3_row(
    arm: &Arm,
    r: f64,
    p: &Prepared,
    w: Vec2,
    (t1, t2): (f64, f64),
    row: &mut BitGrid,
    exact: &mut Vec<usize>,
) -> bool {
    let n3 = row.n2();
    row.clear();
    apply_sweep(
        sweep(w, arm.lengths()[2], r, p),
        n3,
        t1 + t2,
        |a, b| row.set_run(0, a, b),
        |k| exact.push(k),
    );
    for k in exact.drain(..) {
        let hit = cell_hits_q(arm, r, p.poly, &[t1, t2, cell_angle(n3, k)]);
        row.set(0, k, hit);
    }
    row.row_words(0).iter().any(|&w| w != 0)
}

/// What `cspace raster3` prints (snake_case keys, as the command writes them).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Readout3 {
    pub n: usize,
    pub l3: f64,
    pub cells: usize,
    pub occupied: usize,
    pub percent: f64,
    pub qo_components: usize,
    pub free_components: usize,
    /// The evenly spaced θ3-slices, in order.
    pub slices: Vec<Slice3>,
}

/// One θ3-slice of a [`Readout3`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Slice3 {
    /// θ3 of the slice's cells, degrees.
    pub theta3_deg: f64,
    /// Its occupied cells.
    pub occupied: usize,
    /// Its free space's components on T².
    pub free_components: usize,
}

/// What a [`Readout3`] takes whole from the raster: its occupied cells and its components (QO's, free space's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts3 {
    pub occupied: usize,
    pub qo_components: usize,
    pub free_components: usize,
}

/// Why a T³ raster was not made.
#[derive(Debug, Clone, PartialEq)]
pub enum Raster3Error {
    /// The third link's length is not finite, or outside 0…1000 m.
    ThirdLink { l3: f64 },
    /// The cells per axis are outside 8…360.
    Cells { n: usize },
    /// The three links are not an arm (a length or the radius refused).
    Arm(ArmError),
}

impl core::fmt::Display for Raster3Error {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Raster3Error::ThirdLink { l3 } => write!(
                f,
                "l3 {l3} is not accepted; give the third link's length, a finite number between 0 and 1000 m"
            ),
            Raster3Error::Cells { n } => write!(
                f,
                "n {n} is not accepted; give between 8 and 360 cells per axis"
            ),
            Raster3Error::Arm(e) => write!(f, "the three-link arm is refused: {e}"),
        }
    }
}

/// The scene's first two links plus a third of length `l3`.
///
/// # Errors
/// When `l3` is not a finite length between 0 and 1000 m.
pub fn arm3(scene: &Scene, l3: f64) -> Result<Arm, Raster3Error> {
    if !(0.0..=1e3).contains(&l3) {
        return Err(Raster3Error::ThirdLink { l3 });
    }
    let ls = scene.arm.lengths();
    Arm::try_new(alloc::vec![ls[0], ls[1], l3], scene.arm.radius()).map_err(Raster3Error::Arm)
}

/// The scene's first two links plus a third of length `l3`, rasterized on an n³ grid.
///
/// # Errors
/// When `l3` is not a finite length in 0…1000 m, or n is outside 8…360.
pub fn readout(scene: &Scene, l3: f64, n: usize, slices: usize) -> Result<Readout3, Raster3Error> {
    let arm = arm3(scene, l3)?;
    if !(8..=360).contains(&n) {
        return Err(Raster3Error::Cells { n });
    }
    let raster =
        rasterize3_fast(&arm, arm.radius(), scene, [n, n, n]).ok_or(Raster3Error::Cells { n })?;
    Ok(Readout3::of(&raster, l3, slices, &mut Components::new()))
}

/// The θ3 index of slice s of K: k = s·n/K (as `numbers.md` pins it).
pub fn slice_index(n: usize, s: usize, slices: usize) -> usize {
    s * n / slices.max(1)
}

impl Readout3 {
    /// The numbers of a raster on an n³ grid (n = `raster.n3`) with its first `slices` evenly spaced θ3 slices:
    /// components face-adjacent with all three axes wrapping; each slice's free components on T².
    pub fn of(raster: &Raster3, l3: f64, slices: usize, c: &mut Components) -> Readout3 {
        let qo = raster.components(true, c);
        let free = raster.components(false, c);
        Readout3::with_components(raster, l3, slices, c, (qo, free))
    }

    /// [`Readout3::of`] with the two T³ component counts given (QO's, free space's) instead of counted: for a widget
    /// that counts them a frame later while a block is dragged.
    pub fn with_components(
        raster: &Raster3,
        l3: f64,
        slices: usize,
        c: &mut Components,
        (qo, free): (usize, usize),
    ) -> Readout3 {
        let n = raster.n3;
        let ks: Vec<usize> = (0..slices.min(n))
            .map(|s| slice_index(n, s, slices))
            .collect();
        let grids = raster.slices(&ks);
        let cut: Vec<(usize, &BitGrid)> = ks.iter().copied().zip(&grids).collect();
        let counts = Counts3 {
            occupied: raster.count(),
            qo_components: qo,
            free_components: free,
        };
        Readout3::with_slices(raster, l3, &cut, c, counts)
    }

    /// [`Readout3::with_components`] with the slices already cut, as (θ3 index, slice) pairs, and the raster's
    /// occupied cells counted (a widget that draws the slices cuts them once, and counts a held block's rows).
    pub fn with_slices(
        raster: &Raster3,
        l3: f64,
        cut: &[(usize, &BitGrid)],
        c: &mut Components,
        counts: Counts3,
    ) -> Readout3 {
        let n = raster.n3;
        let slices = cut
            .iter()
            .map(|&(k, g)| Slice3 {
                theta3_deg: crate::math::deg(cell_angle(n, k)),
                occupied: g.count(),
                free_components: c.compute(g, false, true, true).count(),
            })
            .collect();
        Readout3 {
            n,
            l3,
            cells: raster.cells(),
            occupied: counts.occupied,
            percent: 100.0 * counts.occupied as f64 / raster.cells() as f64,
            qo_components: counts.qo_components,
            free_components: counts.free_components,
            slices,
        }
    }
}
