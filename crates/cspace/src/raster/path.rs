//! The shortest path between two free cells of a torus raster (§3.2.2: once C-free is a grid of cells, planning is
//! a graph search). The graph is the one the components use: 4-neighbour moves with both seams glued, so a path
//! exists exactly when start and goal share a free component.
use alloc::vec::Vec;

use super::grid::BitGrid;

/// A shortest path over free cells: the cells from start to goal, each a 4-neighbour of the last.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TorusPath {
    /// (row i, column j) from the start cell to the goal cell.
    pub cells: Vec<[usize; 2]>,
}

impl TorusPath {
    /// The breadth-first distance: the number of moves (the same for every shortest path).
    pub fn moves(&self) -> usize {
        self.cells.len().saturating_sub(1)
    }
    /// How many moves cross the θ1 seam (row n1 − 1 ↔ row 0) and the θ2 seam (column n2 − 1 ↔ column 0).
    pub fn wraps(&self) -> [usize; 2] {
        let mut w = [0, 0];
        for s in self.cells.windows(2) {
            for (axis, count) in w.iter_mut().enumerate() {
                if s[0][axis].abs_diff(s[1][axis]) > 1 {
                    *count += 1;
                }
            }
        }
        w
    }
}

/// Breadth-first search on the torus, with buffers kept between searches (the Morph searches on every drag step).
#[derive(Debug, Clone, Default)]
pub struct PathSearch {
    dist: Vec<u32>,
    queue: Vec<u32>,
}

const UNSEEN: u32 = u32::MAX;

impl PathSearch {
    pub fn new() -> Self {
        Self::default()
    }

    /// A shortest path from cell `a` to cell `b` through free cells of `bits`, or None when either is occupied,
    /// outside the grid, or they lie in different free components. Ties go to the first neighbour in the order
    /// θ1 − 1, θ1 + 1, θ2 − 1, θ2 + 1 (walking back from the goal), so the path is the same on every run. Grids up
    /// to 65,535 cells a side (scenes allow 1,440); a larger one has no path here.
    pub fn shortest(&mut self, bits: &BitGrid, a: [usize; 2], b: [usize; 2]) -> Option<TorusPath> {
        let (n1, n2) = (bits.n1(), bits.n2());
        let ok = |c: [usize; 2]| c[0] < n1 && c[1] < n2 && !bits.get(c[0], c[1]);
        if n1 > 0xffff || n2 > 0xffff || !ok(a) || !ok(b) {
            return None;
        }
        self.dist.clear();
        self.dist.resize(n1 * n2, UNSEEN);
        self.queue.clear();
        let goal = b[0] * n2 + b[1];
        self.dist[a[0] * n2 + a[1]] = 0;
        // Cells queue as (i << 16) | j (rasters are at most 1440 a side): no division on the hot path.
        self.queue.push(pack(a));
        let mut head = 0;
        while head < self.queue.len() && self.dist[goal] == UNSEEN {
            let c = unpack(self.queue[head]);
            head += 1;
            let d = self.dist[c[0] * n2 + c[1]] + 1;
            for nb in neighbours(c[0], c[1], n1, n2) {
                let k = nb[0] * n2 + nb[1];
                if self.dist[k] == UNSEEN && !bits.get(nb[0], nb[1]) {
                    self.dist[k] = d;
                    self.queue.push(pack(nb));
                }
            }
        }
        (self.dist[goal] != UNSEEN).then(|| self.walk_back(a, b, n1, n2))
    }

    /// From the goal to the start, each step to a neighbour one move nearer the start.
    fn walk_back(&self, a: [usize; 2], b: [usize; 2], n1: usize, n2: usize) -> TorusPath {
        let mut cells = Vec::with_capacity(self.dist[b[0] * n2 + b[1]] as usize + 1);
        let mut c = b;
        cells.push(c);
        while c != a {
            let d = self.dist[c[0] * n2 + c[1]];
            c = neighbours(c[0], c[1], n1, n2)
                .into_iter()
                .find(|nb| self.dist[nb[0] * n2 + nb[1]] == d - 1)
                .unwrap_or(a);
            cells.push(c);
        }
        cells.reverse();
        TorusPath { cells }
    }
}

/// The four neighbours of cell (i, j), both axes wrapping.
pub(crate) fn neighbours(i: usize, j: usize, n1: usize, n2: usize) -> [[usize; 2]; 4] {
    let before = |k: usize, n: usize| if k == 0 { n - 1 } else { k - 1 };
    let after = |k: usize, n: usize| if k + 1 == n { 0 } else { k + 1 };
    [
        [before(i, n1), j],
        [after(i, n1), j],
        [i, before(j, n2)],
        [i, after(j, n2)],
    ]
}

fn pack(c: [usize; 2]) -> u32 {
    ((c[0] as u32) << 16) | c[1] as u32
}

fn unpack(c: u32) -> [usize; 2] {
    [(c >> 16) as usize, (c & 0xffff) as usize]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_torus_is_crossed_the_short_way_round() {
        let bits = BitGrid::new(10, 10);
        let p = PathSearch::new()
            .shortest(&bits, [1, 1], [8, 1])
            .expect("a path");
        assert_eq!((p.moves(), p.wraps()), (3, [1, 0]));
        assert!(p
            .cells
            .windows(2)
            .all(|s| neighbours(s[0][0], s[0][1], 10, 10).contains(&s[1])));
    }

    #[test]
    fn a_closed_ring_of_cells_separates() {
        let mut bits = BitGrid::new(8, 8);
        for j in 0..8 {
            bits.set(3, j, true);
            bits.set(6, j, true);
        }
        let mut s = PathSearch::new();
        assert_eq!(s.shortest(&bits, [4, 0], [1, 0]), None);
        assert_eq!(s.shortest(&bits, [3, 0], [4, 0]), None, "an occupied end");
        assert_eq!(
            s.shortest(&bits, [4, 2], [5, 2]).map(|p| p.moves()),
            Some(1)
        );
        assert_eq!(
            s.shortest(&bits, [2, 0], [2, 0]).map(|p| p.moves()),
            Some(0)
        );
    }
}
