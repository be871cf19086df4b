//! 4-connected components of a torus raster, labelled run by run with union–find, and the flood fill they are
//! held to.
use alloc::vec::Vec;

use super::grid::BitGrid;
use crate::unionfind::{find, union};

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
