//! The torus grid of cell centres (Choset §3.2.2) and one bit per cell.
use alloc::vec::Vec;

use crate::math::{round, wrap_pi, PI, TAU};
use crate::robot::T2;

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
    /// The cell whose centre is nearest to q (docs/scene-format.md: queries are looked up there).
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
    /// Every word, row after row (a row is `n2.div_ceil(64)` words; the bits past a row's end are 0): the grid's
    /// bytes for a Worker to send back (issue 34.2).
    pub fn words(&self) -> &[u64] {
        &self.bits
    }
    /// The grid of [`BitGrid::words`]; None when the count is not n1 rows of whole words or a padding bit is set.
    pub fn from_words(n1: usize, n2: usize, words: Vec<u64>) -> Option<Self> {
        let wpr = n2.div_ceil(64);
        let tail = n2 % 64;
        let padded = |i: usize| tail != 0 && words[i * wpr + wpr - 1] >> tail != 0;
        if words.len() != n1.checked_mul(wpr)? || (wpr > 0 && (0..n1).any(padded)) {
            return None;
        }
        Some(BitGrid {
            n1,
            n2,
            wpr,
            bits: words,
        })
    }
    /// The words of row i.
    pub fn row_words(&self, i: usize) -> &[u64] {
        &self.bits[i * self.wpr..(i + 1) * self.wpr]
    }
    /// Sets word w of row i (cells 64·w…64·w + 63); bits past the row's end must be 0.
    pub fn set_word(&mut self, i: usize, w: usize, word: u64) {
        debug_assert!(
            w + 1 < self.wpr || self.n2.is_multiple_of(64) || word >> (self.n2 % 64) == 0
        );
        self.bits[i * self.wpr + w] = word;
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
    /// This grid ← a ∪ b (all three the same size), reusing its storage.
    pub fn set_union(&mut self, a: &BitGrid, b: &BitGrid) {
        for ((o, x), y) in self.bits.iter_mut().zip(&a.bits).zip(&b.bits) {
            *o = *x | *y;
        }
    }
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
