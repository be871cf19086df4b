//! A potential-field planner on the torus raster (Khatib's potential, on cells): the arm descends
//!
//! U(c) = ½·ρ(c)² + ½·η·(1/d(c) − 1/d₀)²  (the second term only where d(c) ≤ d₀),
//!
//! with ρ the torus Euclidean distance to the goal and d the 4-neighbour distance to the nearest occupied cell (a
//! breadth-first distance transform with both seams glued), both in cells; η = 10⁵ and d₀ = 10 cells. From the
//! start it moves to the neighbour of least U while that is lower than where it stands, and stops at the goal or
//! where no neighbour is lower: a local minimum, the planner's honest failure.
use alloc::collections::VecDeque;
use alloc::vec::Vec;

use super::{cell, index};
use crate::raster::path::neighbours;
use crate::raster::BitGrid;

/// The repulsive gain η.
pub const ETA: f64 = 1e5;
/// The repulsion's reach d₀, in cells.
pub const REACH: f64 = 10.0;

/// Where a descent went: the cells it visited, and whether it reached the goal (else it stopped in a local minimum
/// at its last cell).
#[derive(Debug, Clone, PartialEq)]
pub struct Descent {
    pub cells: Vec<[usize; 2]>,
    pub reached: bool,
    /// U at the cell it stopped in.
    pub potential: f64,
}

/// The 4-neighbour distance of every cell to the nearest occupied one (0 on them; `u32::MAX` with none at all).
pub fn distance_transform(occupied: &BitGrid) -> Vec<u32> {
    let (n1, n2) = (occupied.n1(), occupied.n2());
    let mut d = alloc::vec![u32::MAX; n1 * n2];
    let mut q = VecDeque::new();
    for i in 0..n1 {
        occupied.for_each_run(i, true, |a, b| {
            for j in a..=b {
                d[i * n2 + j] = 0;
                q.push_back(index(n2, [i, j]));
            }
        });
    }
    while let Some(k) = q.pop_front() {
        let c = cell(n2, k);
        for nb in neighbours(c[0], c[1], n1, n2) {
            let m = index(n2, nb) as usize;
            if d[m] == u32::MAX {
                d[m] = d[k as usize] + 1;
                q.push_back(m as u32);
            }
        }
    }
    d
}

/// U at cell c (see the module doc), given the distance transform.
pub fn potential(n: [usize; 2], dist: &[u32], c: [usize; 2], goal: [usize; 2]) -> f64 {
    let wrap = |x: usize, y: usize, m: usize| {
        let e = x.abs_diff(y);
        e.min(m - e) as f64
    };
    let (a, b) = (wrap(c[0], goal[0], n[0]), wrap(c[1], goal[1], n[1]));
    let attract = 0.5 * (a * a + b * b);
    let d = dist[c[0] * n[1] + c[1]] as f64;
    let repel = if d == 0.0 {
        f64::INFINITY
    } else if d <= REACH {
        0.5 * ETA * (1.0 / d - 1.0 / REACH) * (1.0 / d - 1.0 / REACH)
    } else {
        0.0
    };
    attract + repel
}

/// Steepest descent from `start` (None when an end is occupied).
pub fn descend(occupied: &BitGrid, start: [usize; 2], goal: [usize; 2]) -> Option<Descent> {
    let n = [occupied.n1(), occupied.n2()];
    let free = |c: [usize; 2]| c[0] < n[0] && c[1] < n[1] && !occupied.get(c[0], c[1]);
    if !free(start) || !free(goal) {
        return None;
    }
    let dist = distance_transform(occupied);
    let u = |c: [usize; 2]| potential(n, &dist, c, goal);
    let mut cells = alloc::vec![start];
    let mut here = start;
    // Each step strictly lowers U, so no cell is visited twice; the bound is only a guard.
    for _ in 0..n[0] * n[1] {
        if here == goal {
            break;
        }
        let best = neighbours(here[0], here[1], n[0], n[1])
            .into_iter()
            .filter(|&c| free(c))
            .min_by(|&a, &b| u(a).total_cmp(&u(b)));
        match best {
            Some(c) if u(c) < u(here) => {
                here = c;
                cells.push(c);
            }
            _ => break,
        }
    }
    Some(Descent {
        reached: here == goal,
        potential: u(here),
        cells,
    })
}
