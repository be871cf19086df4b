//! The T³ raster a widget keeps, mirroring [`crate::raster::Rasterizer`]: one raster per obstacle (since
//! QO(A ∪ B) = QO(A) ∪ QO(B)), their union, and its components. A moved obstacle is rasterized again alone; a held
//! one (dragged) in place, united row by row with the union of the others (made once per hold), and its component
//! counts wait for [`Rasterizer3::refine_components`]: they are the priciest part of a drag step on a phone.
//!
//! Each obstacle's raster is kept as its occupied (θ1, θ2) rows only ([`Packed`]): a block's C-obstacle crosses a
//! small part of the torus, so 40 blocks at 1° keep tens of MB, not the 245 MB of whole rasters, and memory
//! (which wasm never gives back) stays near that after a move too (issue 35). Only the union, the union of the
//! others and the held obstacle's raster are whole.
use alloc::vec::Vec;

use super::{rasterize3_obstacle, rasterize3_obstacle_into, Counts3, Raster3};
use crate::polygon::ConvexPolygon;
use crate::raster::{BitGrid, Components};
use crate::robot::Arm;

/// The first bytes of [`Rasterizer3::to_bytes`].
const BYTES_MAGIC: &[u8] = b"T3R2";

/// While obstacle k is held: the union of every other obstacle's raster, k's raster whole, the slices of the union
/// last asked for, and the (θ1, θ2) rows k's raster occupies (a block's rows are mostly empty).
#[derive(Debug, Clone)]
struct Others {
    k: usize,
    raster: Raster3,
    held: Raster3,
    cut: (Vec<usize>, Vec<BitGrid>),
    /// The rows k's raster occupies, once a step has rasterized it in place (before, it is a whole raster).
    rows: Option<Vec<usize>>,
}

/// A scene's T³ C-obstacle, kept up to date obstacle by obstacle.
#[derive(Debug, Clone)]
pub struct Rasterizer3 {
    /// Each obstacle's raster, occupied rows only (while one is held, its entry is stale: [`Others::held`]).
    per_obstacle: Vec<Packed>,
    others: Option<Others>,
    raster: Raster3,
    components: Components,
    counts: Counts3,
    pending: bool,
}

impl Default for Rasterizer3 {
    fn default() -> Self {
        Rasterizer3 {
            per_obstacle: Vec::new(),
            others: None,
            raster: Raster3::new(1, 1, 1),
            components: Components::new(),
            counts: Counts3 {
                occupied: 0,
                qo_components: 0,
                free_components: 0,
            },
            pending: false,
        }
    }
}

impl Rasterizer3 {
    /// The united raster.
    pub fn raster(&self) -> &Raster3 {
        &self.raster
    }

    /// Cells per axis of the raster (1 before the first [`Rasterizer3::rasterize`]).
    pub fn n(&self) -> usize {
        self.raster.n1
    }

    /// The occupied cells and the two component counts (while a held obstacle's counts wait, the last counted).
    pub fn counts(&self) -> Counts3 {
        self.counts
    }

    /// The bytes the per-obstacle rasters take (their occupied rows' words), beside the whole union.
    pub fn kept_bytes(&self) -> usize {
        self.per_obstacle
            .iter()
            .map(|p| 8 * (p.words.len() + p.rows.len()))
            .sum()
    }

    /// Whether the component counts are the last ones counted, not yet this raster's.
    pub fn components_pending(&self) -> bool {
        self.pending
    }

    /// Every obstacle rasterized for a three-link arm (its own radius) on an n³ grid, united and counted.
    pub fn rasterize<'a>(
        &mut self,
        arm: &Arm,
        obstacles: impl Iterator<Item = &'a ConvexPolygon>,
        n: usize,
    ) {
        self.rasterize_with(arm, obstacles, n, &mut |_, _| {});
    }

    /// [`Rasterizer3::rasterize`] with a call after each obstacle (`progress(done, total)`), for work done in a
    /// Worker that reports how far it is.
    pub fn rasterize_with<'a>(
        &mut self,
        arm: &Arm,
        obstacles: impl Iterator<Item = &'a ConvexPolygon>,
        n: usize,
        progress: &mut dyn FnMut(usize, usize),
    ) {
        self.others = None;
        let obstacles: Vec<_> = obstacles.collect();
        let total = obstacles.len();
        self.per_obstacle = Vec::with_capacity(total);
        for (k, p) in obstacles.into_iter().enumerate() {
            if let Some(g) = rasterize3_obstacle(arm, arm.radius(), p, [n; 3]) {
                self.per_obstacle.push(Packed::of(&g));
            }
            progress(k + 1, total);
        }
        self.unite(n);
    }

    /// The rasters and the counts as bytes (little-endian u64 words): "T3R2", n, the obstacle count, the three
    /// counts, then each obstacle's raster as its count of occupied (θ1, θ2) rows and, for each, its index and words
    /// (a block's raster is mostly empty rows: the Workbench's at 1° are 2 MB so, 18 MB whole). What a Worker sends
    /// back; [`Rasterizer3::from_bytes`] reads it.
    pub fn to_bytes(&self) -> Vec<u8> {
        let n = self.n();
        let mut out = Vec::new();
        out.extend_from_slice(BYTES_MAGIC);
        let put = |out: &mut Vec<u8>, x: u64| out.extend_from_slice(&x.to_le_bytes());
        let c = self.counts;
        for x in [
            n,
            self.per_obstacle.len(),
            c.occupied,
            c.qo_components,
            c.free_components,
        ] {
            put(&mut out, x as u64);
        }
        let held = self.others.as_ref().filter(|o| o.rows.is_some());
        for (k, stored) in self.per_obstacle.iter().enumerate() {
            let fresh = held.filter(|o| o.k == k).map(|o| Packed::of(&o.held));
            let p = fresh.as_ref().unwrap_or(stored);
            put(&mut out, p.rows.len() as u64);
            for (r, words) in p.rows.iter().zip(p.words.chunks(p.wpr.max(1))) {
                put(&mut out, u64::from(*r));
                words.iter().for_each(|&w| put(&mut out, w));
            }
        }
        out
    }

    /// The rasterizer [`Rasterizer3::to_bytes`] wrote: the rasters and their union made again here (row by row,
    /// only the occupied rows written), the component counts as counted there.
    ///
    /// # Errors
    /// Bytes of another form or length (a truncated message, another version), or counts that do not match.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, &'static str> {
        let body = bytes
            .strip_prefix(BYTES_MAGIC)
            .ok_or("not a T³ raster message")?;
        if body.len() % 8 != 0 {
            return Err("a T³ raster message of the wrong length");
        }
        let mut words = Words { body, at: 0 };
        let (n, k) = (words.size()?, words.size()?);
        let counts = Counts3 {
            occupied: words.size()?,
            qo_components: words.size()?,
            free_components: words.size()?,
        };
        // The finest T³ a widget or the command makes is 1° (n = 360): no union is allocated for more.
        if n == 0 || n > 360 || k > body.len() / 8 {
            return Err("a T³ raster message of another size");
        }
        let mut union = Raster3::new(n, n, n);
        let mut packed = Vec::with_capacity(k);
        for _ in 0..k {
            packed.push(Packed::read(&mut words, n, &mut union)?);
        }
        if 8 * words.at != body.len() {
            return Err("a T³ raster message of the wrong length");
        }
        let r = Rasterizer3 {
            per_obstacle: packed,
            counts,
            raster: union,
            ..Rasterizer3::default()
        };
        if r.raster.count() != counts.occupied {
            return Err("a T³ raster message whose count does not match its cells");
        }
        Ok(r)
    }

    /// A hold ends: the held obstacle's raster, if a step made it, is kept (packed) and the others' union let go.
    fn let_go(&mut self) {
        if let Some(o) = self.others.take() {
            if o.rows.is_some() {
                self.per_obstacle[o.k] = Packed::of(&o.held);
            }
        }
    }

    /// Obstacle k moved (not held): only it is rasterized again, then the union is made and counted. An index
    /// without a raster changes nothing and returns false (the caller rasterizes the whole scene).
    pub fn update(&mut self, arm: &Arm, k: usize, obstacle: &ConvexPolygon) -> bool {
        if k >= self.per_obstacle.len() {
            return false;
        }
        // Another obstacle than a held one moved (a key while one is held): the union of the others is stale.
        self.let_go();
        let n = self.n();
        if let Some(g) = rasterize3_obstacle(arm, arm.radius(), obstacle, [n; 3]) {
            self.per_obstacle[k] = Packed::of(&g);
        }
        self.unite(n);
        true
    }

    /// Held obstacle k moved: its raster is made again in place and united with the others' union row by row,
    /// where it was or is now. Returns the slices at θ3 indices `ks` of the united raster (cut only in those rows);
    /// the component counts wait. False for an index without a raster.
    pub fn update_held(
        &mut self,
        arm: &Arm,
        k: usize,
        obstacle: &ConvexPolygon,
        ks: &[usize],
    ) -> Option<Vec<BitGrid>> {
        if k >= self.per_obstacle.len() {
            return None;
        }
        if self.others.as_ref().map(|o| o.k) != Some(k) {
            self.let_go();
            self.others = Some(self.others_than(k));
        }
        let others = self.others.as_mut()?;
        let held = &mut others.held;
        let before = others.rows.take();
        let mut rows = match &before {
            Some(rows) => rows.clone(),
            None => {
                held.bits.clear();
                Vec::new()
            }
        };
        rasterize3_obstacle_into(arm, arm.radius(), obstacle, held, &mut rows);
        match &before {
            None => {
                self.raster.bits.set_union(&others.raster.bits, &held.bits);
                self.counts.occupied = self.raster.count();
            }
            Some(before) => {
                for rw in merged(before, &rows) {
                    let was = self.raster.bits.row_count(rw);
                    let (a, b) = (others.raster.bits.row_words(rw), held.bits.row_words(rw));
                    for (w, (x, y)) in a.iter().zip(b).enumerate() {
                        self.raster.bits.set_word(rw, w, x | y);
                    }
                    self.counts.occupied =
                        self.counts.occupied + self.raster.bits.row_count(rw) - was;
                }
            }
        }
        if others.cut.0 != ks {
            others.cut = (ks.to_vec(), others.raster.slices(ks));
        }
        let mut grids = held.slices_in_rows(ks, &rows);
        grids
            .iter_mut()
            .zip(&others.cut.1)
            .for_each(|(g, o)| g.union_with(o));
        others.rows = Some(rows);
        self.pending = true;
        Some(grids)
    }

    /// The hold ended: the union of the others is let go (the counts catch up on the next
    /// [`Rasterizer3::refine_components`]).
    pub fn release(&mut self) {
        self.let_go();
    }

    /// Counts the components a held step left for later; true when there were any to count.
    pub fn refine_components(&mut self) -> bool {
        if !self.pending {
            return false;
        }
        self.count_components();
        true
    }

    fn count_components(&mut self) {
        self.counts.qo_components = self.raster.components(true, &mut self.components);
        self.counts.free_components = self.raster.components(false, &mut self.components);
        self.pending = false;
    }

    /// The union of every obstacle's raster but k's, and an empty raster for k's (the first step writes it whole).
    fn others_than(&self, k: usize) -> Others {
        let n = self.n();
        let mut raster = Raster3::new(n, n, n);
        for (_, p) in self
            .per_obstacle
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != k)
        {
            p.union_into(&mut raster);
        }
        Others {
            k,
            raster,
            held: Raster3::new(n, n, n),
            cut: (Vec::new(), Vec::new()),
            rows: None,
        }
    }

    /// The union of every obstacle's raster on an n³ grid, counted.
    fn unite(&mut self, n: usize) {
        let mut all = core::mem::replace(&mut self.raster, Raster3::new(1, 1, 1));
        if all.n1 != n {
            all = Raster3::new(n, n, n);
        } else {
            all.bits.clear();
        }
        self.per_obstacle
            .iter()
            .for_each(|p| p.union_into(&mut all));
        self.raster = all;
        self.counts.occupied = self.raster.count();
        self.count_components();
    }
}

/// One obstacle's T³ raster as its occupied (θ1, θ2) rows: their indices and, row after row, their words.
#[derive(Debug, Clone)]
struct Packed {
    wpr: usize,
    rows: Vec<u32>,
    words: Vec<u64>,
}

impl Packed {
    fn of(g: &Raster3) -> Packed {
        let wpr = g.n3.div_ceil(64);
        let rows: Vec<u32> = (0..g.bits.n1())
            .filter(|&r| g.bits.row_words(r).iter().any(|&w| w != 0))
            .map(|r| r as u32)
            .collect();
        let words = rows
            .iter()
            .flat_map(|&r| g.bits.row_words(r as usize).iter().copied())
            .collect();
        Packed { wpr, rows, words }
    }

    /// One obstacle's rows from a message (its row count, then each row's index and words), each also united into
    /// `union`.
    fn read(words: &mut Words, n: usize, union: &mut Raster3) -> Result<Packed, &'static str> {
        let (rows, wpr) = (n * n, n.div_ceil(64));
        let count = words.size()?;
        if count > rows {
            return Err("a T³ raster with more rows than its grid");
        }
        if count * (1 + wpr) > words.body.len() / 8 - words.at {
            return Err("a T³ raster message cut short");
        }
        let mut p = Packed {
            wpr,
            rows: Vec::with_capacity(count),
            words: Vec::with_capacity(count * wpr),
        };
        for _ in 0..count {
            let r = words.size()?;
            if r >= rows {
                return Err("a T³ raster row past the grid");
            }
            p.rows.push(r as u32);
            for w in 0..wpr {
                let word = words.next()?;
                if w + 1 == wpr && !n.is_multiple_of(64) && word >> (n % 64) != 0 {
                    return Err("a T³ raster with bits past its rows");
                }
                p.words.push(word);
                union.bits.set_word(r, w, union.bits.row_words(r)[w] | word);
            }
        }
        Ok(p)
    }

    /// Its cells added to `union` (a raster of the same n).
    fn union_into(&self, union: &mut Raster3) {
        for (&r, words) in self.rows.iter().zip(self.words.chunks(self.wpr.max(1))) {
            for (w, &x) in words.iter().enumerate() {
                union
                    .bits
                    .set_word(r as usize, w, union.bits.row_words(r as usize)[w] | x);
            }
        }
    }
}

/// The little-endian u64 words of a message, read in turn.
struct Words<'a> {
    body: &'a [u8],
    at: usize,
}

impl Words<'_> {
    fn next(&mut self) -> Result<u64, &'static str> {
        let c = self
            .body
            .get(8 * self.at..8 * self.at + 8)
            .ok_or("a T³ raster message cut short")?;
        self.at += 1;
        Ok(u64::from_le_bytes([
            c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7],
        ]))
    }
    fn size(&mut self) -> Result<usize, &'static str> {
        self.next().map(|w| w as usize)
    }
}

/// Two ascending lists merged, each value once.
fn merged(a: &[usize], b: &[usize]) -> Vec<usize> {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        let next = match (a.get(i), b.get(j)) {
            (Some(&x), Some(&y)) => x.min(y),
            (Some(&x), None) => x,
            (None, Some(&y)) => y,
            (None, None) => break,
        };
        i += usize::from(a.get(i) == Some(&next));
        j += usize::from(b.get(j) == Some(&next));
        out.push(next);
    }
    out
}
