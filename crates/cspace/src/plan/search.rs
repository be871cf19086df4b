//! Graph search on the torus raster, recorded: breadth-first (a FIFO queue), Dijkstra (cost so far) and A*
//! (cost so far plus the torus Manhattan distance to the goal, h = min(|Δi|, n1 − |Δi|) + min(|Δj|, n2 − |Δj|): each
//! move changes one index by one, so h never overestimates and is consistent). Every move costs one cell. Each run
//! keeps the order cells were expanded and the step each was first reached, so the frontier at any step can be
//! rebuilt ([`SearchRun::frontier_at`]).
use alloc::collections::{BinaryHeap, VecDeque};
use alloc::vec::Vec;
use core::cmp::Reverse;

use super::{cell, index};
use crate::raster::path::neighbours;
use crate::raster::{BitGrid, TorusPath};

/// Which search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    BreadthFirst,
    Dijkstra,
    AStar,
}

/// A recorded search: the path (None: the start's component was exhausted), the expansion order, and per cell the
/// step at which it was first reached (`u32::MAX`: never).
#[derive(Debug, Clone, PartialEq)]
pub struct SearchRun {
    pub path: Option<TorusPath>,
    /// Cell indices (i·n2 + j) in the order they were expanded.
    pub expanded: Vec<u32>,
    /// Per cell, the number of expansions made before it was first reached (the start: 0).
    pub reached: Vec<u32>,
    pub n2: usize,
}

impl SearchRun {
    /// The frontier after `step` expansions: cells reached but not yet expanded.
    pub fn frontier_at(&self, step: usize) -> Vec<[usize; 2]> {
        let mut done = alloc::vec![false; self.reached.len()];
        for &k in &self.expanded[..step.min(self.expanded.len())] {
            done[k as usize] = true;
        }
        (0..self.reached.len())
            .filter(|&k| {
                (self.reached[k] as usize) <= step && self.reached[k] != u32::MAX && !done[k]
            })
            .map(|k| cell(self.n2, k as u32))
            .collect()
    }
}

/// The torus Manhattan distance between two cells.
pub fn torus_manhattan(n: [usize; 2], a: [usize; 2], b: [usize; 2]) -> u32 {
    let d = |x: usize, y: usize, m: usize| {
        let e = x.abs_diff(y);
        e.min(m - e) as u32
    };
    d(a[0], b[0], n[0]) + d(a[1], b[1], n[1])
}

/// Searches from `start` to `goal` over the free cells of `occupied` (None when either end is occupied or outside).
pub fn search(
    occupied: &BitGrid,
    start: [usize; 2],
    goal: [usize; 2],
    order: Order,
) -> Option<SearchRun> {
    let (n1, n2) = (occupied.n1(), occupied.n2());
    let free = |c: [usize; 2]| c[0] < n1 && c[1] < n2 && !occupied.get(c[0], c[1]);
    if !free(start) || !free(goal) {
        return None;
    }
    let mut run = SearchRun {
        path: None,
        expanded: Vec::new(),
        reached: alloc::vec![u32::MAX; n1 * n2],
        n2,
    };
    let mut g = alloc::vec![u32::MAX; n1 * n2];
    let mut parent = alloc::vec![u32::MAX; n1 * n2];
    let mut closed = alloc::vec![false; n1 * n2];
    let h = |c: [usize; 2]| match order {
        Order::AStar => torus_manhattan([n1, n2], c, goal),
        _ => 0,
    };
    let s = index(n2, start);
    g[s as usize] = 0;
    run.reached[s as usize] = 0;
    let mut open = Open::new(order);
    open.push(h(start), 0, s);
    while let Some(k) = open.pop() {
        if closed[k as usize] {
            continue;
        }
        closed[k as usize] = true;
        run.expanded.push(k);
        let c = cell(n2, k);
        if c == goal {
            run.path = Some(walk_back(&parent, n2, s, k));
            break;
        }
        let step = run.expanded.len() as u32;
        for nb in neighbours(c[0], c[1], n1, n2) {
            let m = index(n2, nb) as usize;
            if occupied.get(nb[0], nb[1]) || g[k as usize] + 1 >= g[m] {
                continue;
            }
            g[m] = g[k as usize] + 1;
            parent[m] = k;
            if run.reached[m] == u32::MAX {
                run.reached[m] = step;
            }
            open.push(g[m] + h(nb), g[m], m as u32);
        }
    }
    Some(run)
}

/// The open list: a FIFO queue for breadth-first, a binary heap on (f, insertion) for the others, so ties go to the
/// cell queued first and every run is the same on every machine.
enum Open {
    Fifo(VecDeque<u32>),
    Heap(BinaryHeap<Reverse<(u32, u32, u32)>>, u32),
}

impl Open {
    fn new(order: Order) -> Open {
        match order {
            Order::BreadthFirst => Open::Fifo(VecDeque::new()),
            _ => Open::Heap(BinaryHeap::new(), 0),
        }
    }
    fn push(&mut self, f: u32, _g: u32, k: u32) {
        match self {
            Open::Fifo(q) => q.push_back(k),
            Open::Heap(h, seq) => {
                h.push(Reverse((f, *seq, k)));
                *seq += 1;
            }
        }
    }
    fn pop(&mut self) -> Option<u32> {
        match self {
            Open::Fifo(q) => q.pop_front(),
            Open::Heap(h, _) => h.pop().map(|Reverse((_, _, k))| k),
        }
    }
}

/// The path from the start to `k` by parents.
fn walk_back(parent: &[u32], n2: usize, s: u32, mut k: u32) -> TorusPath {
    let mut cells = alloc::vec![cell(n2, k)];
    while k != s {
        k = parent[k as usize];
        cells.push(cell(n2, k));
    }
    cells.reverse();
    TorusPath { cells }
}
