//! Sampling planners on the torus raster: a probabilistic roadmap (PRM) and a rapidly exploring random tree (RRT),
//! both seeded (SplitMix64, the same stream on every machine). Configurations are continuous (θ1, θ2); a sample is
//! kept only in a free cell, and an edge only when every cell its straight segment crosses (the short way round the
//! torus, corners counting both neighbours) is free ([`segment_free`]). So a roadmap never joins two free components
//! of the raster: when they hold start and goal apart, no number of samples connects them.
use alloc::vec::Vec;

use crate::math::{wrap_pi, PI, TAU};
use crate::raster::BitGrid;
use crate::rng::SplitMix64;
use crate::robot::T2;
use crate::unionfind::{find, union};

/// A roadmap or a tree: its nodes (start first, goal second for a PRM; start first for an RRT), edges, and
/// whether start and goal ended up joined, with the path of nodes when they did.
#[derive(Debug, Clone, PartialEq)]
pub struct Roadmap {
    pub nodes: Vec<T2>,
    pub edges: Vec<[u32; 2]>,
    /// Samples drawn (kept or not).
    pub samples: usize,
    pub components: usize,
    pub joined: bool,
    /// Node indices from start to goal, when joined.
    pub path: Vec<u32>,
}

impl Roadmap {
    /// A roadmap of these nodes and no edges yet.
    fn of(nodes: Vec<T2>, samples: usize) -> Roadmap {
        Roadmap {
            components: nodes.len(),
            nodes,
            edges: Vec::new(),
            samples,
            joined: false,
            path: Vec::new(),
        }
    }
}

/// A configuration in cell units: x = (θ + π)/δ + ½, so cell k spans [k, k + 1).
fn to_cells(n: [usize; 2], q: T2) -> [f64; 2] {
    [
        (q.th1() + PI) / (TAU / n[0] as f64) + 0.5,
        (q.th2() + PI) / (TAU / n[1] as f64) + 0.5,
    ]
}

/// The cell holding a configuration.
pub fn cell_of(n: [usize; 2], q: T2) -> [usize; 2] {
    let x = to_cells(n, q);
    [
        (libm::floor(x[0]) as i64).rem_euclid(n[0] as i64) as usize,
        (libm::floor(x[1]) as i64).rem_euclid(n[1] as i64) as usize,
    ]
}

/// Whether every cell the straight segment from a to b crosses (the short way round each axis) is free: a grid walk
/// (Amanatides and Woo) that, where the segment passes exactly through a cell corner, checks both cells beside it.
pub fn segment_free(occupied: &BitGrid, a: T2, b: T2) -> bool {
    let n = [occupied.n1(), occupied.n2()];
    let p = to_cells(n, a);
    let d = [
        wrap_pi(b.th1() - a.th1()) / (TAU / n[0] as f64),
        wrap_pi(b.th2() - a.th2()) / (TAU / n[1] as f64),
    ];
    let occ = |i: i64, j: i64| {
        occupied.get(
            i.rem_euclid(n[0] as i64) as usize,
            j.rem_euclid(n[1] as i64) as usize,
        )
    };
    let mut c = [libm::floor(p[0]) as i64, libm::floor(p[1]) as i64];
    let step = [d[0].signum() as i64, d[1].signum() as i64];
    let first = |k: usize| {
        if d[k] == 0.0 {
            f64::INFINITY
        } else {
            let edge = if d[k] > 0.0 {
                c[k] as f64 + 1.0
            } else {
                c[k] as f64
            };
            (edge - p[k]) / d[k]
        }
    };
    let mut t = [first(0), first(1)];
    let delta = [1.0 / d[0].abs(), 1.0 / d[1].abs()];
    loop {
        if occ(c[0], c[1]) {
            return false;
        }
        if t[0] > 1.0 && t[1] > 1.0 {
            return true;
        }
        if (t[0] - t[1]).abs() < 1e-12 {
            // Through a corner: both side cells count.
            if occ(c[0] + step[0], c[1]) || occ(c[0], c[1] + step[1]) {
                return false;
            }
            c = [c[0] + step[0], c[1] + step[1]];
            t = [t[0] + delta[0], t[1] + delta[1]];
        } else if t[0] < t[1] {
            c[0] += step[0];
            t[0] += delta[0];
        } else {
            c[1] += step[1];
            t[1] += delta[1];
        }
    }
}

/// Whether a configuration's cell is free.
pub fn in_free_cell(occupied: &BitGrid, q: T2) -> bool {
    let c = cell_of([occupied.n1(), occupied.n2()], q);
    !occupied.get(c[0], c[1])
}

/// The torus distance between two configurations, radians.
pub fn torus_distance(a: T2, b: T2) -> f64 {
    let (x, y) = (wrap_pi(b.th1() - a.th1()), wrap_pi(b.th2() - a.th2()));
    libm::sqrt(x * x + y * y)
}

/// A uniform configuration.
fn sample(rng: &mut SplitMix64) -> T2 {
    T2::new(rng.range(-PI, PI), rng.range(-PI, PI))
}

/// A PRM: `samples` configurations drawn, those in free cells kept, each joined to every earlier node within
/// `radius` (radians) whose segment is free; start and goal are nodes 0 and 1. None when an end is occupied.
pub fn prm(
    occupied: &BitGrid,
    start: T2,
    goal: T2,
    samples: usize,
    radius: f64,
    seed: u64,
) -> Option<Roadmap> {
    let free = |q: T2| in_free_cell(occupied, q);
    if !free(start) || !free(goal) {
        return None;
    }
    let mut rng = SplitMix64::new(seed);
    let mut map = Roadmap::of(alloc::vec![start, goal], samples);
    let buckets = Buckets::new(radius);
    let mut grid = buckets.empty();
    for (k, &q) in map.nodes.iter().enumerate() {
        grid[buckets.of(q)].push(k as u32);
    }
    for _ in 0..samples {
        let q = sample(&mut rng);
        if !free(q) {
            continue;
        }
        let k = map.nodes.len() as u32;
        for m in buckets.near(&grid, q) {
            let p = map.nodes[m as usize];
            if torus_distance(p, q) <= radius && segment_free(occupied, p, q) {
                map.edges.push([m, k]);
            }
        }
        grid[buckets.of(q)].push(k);
        map.nodes.push(q);
    }
    finish(&mut map, 1);
    Some(map)
}

/// An RRT from the start: up to `samples` iterations, each drawing a configuration (the goal one time in twenty),
/// stepping from the nearest node toward it by at most `step` radians, and keeping the new node when the segment
/// is free; it stops once the goal joins the tree by a free segment of at most `step`.
pub fn rrt(
    occupied: &BitGrid,
    start: T2,
    goal: T2,
    samples: usize,
    step: f64,
    seed: u64,
) -> Option<Roadmap> {
    let free = |q: T2| in_free_cell(occupied, q);
    if !free(start) || !free(goal) {
        return None;
    }
    let mut rng = SplitMix64::new(seed);
    let mut map = Roadmap::of(alloc::vec![start], 0);
    while map.samples < samples {
        map.samples += 1;
        let target = if rng.int(0, 19) == 0 {
            goal
        } else {
            sample(&mut rng)
        };
        let (near, d) = map
            .nodes
            .iter()
            .enumerate()
            .map(|(k, &p)| (k, torus_distance(p, target)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0, 0.0));
        let p = map.nodes[near];
        let s = if d <= step { 1.0 } else { step / d };
        let q = T2::new(
            p.th1() + s * wrap_pi(target.th1() - p.th1()),
            p.th2() + s * wrap_pi(target.th2() - p.th2()),
        );
        if !segment_free(occupied, p, q) {
            continue;
        }
        let k = map.nodes.len() as u32;
        map.nodes.push(q);
        map.edges.push([near as u32, k]);
        if torus_distance(q, goal) <= step && segment_free(occupied, q, goal) {
            map.nodes.push(goal);
            map.edges.push([k, k + 1]);
            break;
        }
    }
    let goal_node = if map.nodes.len() > 1 && map.nodes[map.nodes.len() - 1] == goal {
        map.nodes.len() - 1
    } else {
        usize::MAX
    };
    finish(&mut map, goal_node);
    Some(map)
}

/// Components by union–find, whether node 0 and `goal` are joined, and then the path of nodes (breadth-first).
fn finish(map: &mut Roadmap, goal: usize) {
    let mut parent: Vec<u32> = (0..map.nodes.len() as u32).collect();
    for e in &map.edges {
        union(&mut parent, e[0], e[1]);
    }
    map.components = (0..parent.len() as u32)
        .filter(|&k| find(&mut parent, k) == k)
        .count();
    map.joined = goal < map.nodes.len() && find(&mut parent, 0) == find(&mut parent, goal as u32);
    if map.joined {
        map.path = node_path(map, goal as u32);
    }
}

/// The fewest-edges path of nodes from node 0 to `goal`.
fn node_path(map: &Roadmap, goal: u32) -> Vec<u32> {
    let n = map.nodes.len();
    let mut adj: Vec<Vec<u32>> = alloc::vec![Vec::new(); n];
    for e in &map.edges {
        adj[e[0] as usize].push(e[1]);
        adj[e[1] as usize].push(e[0]);
    }
    let mut from = alloc::vec![u32::MAX; n];
    from[0] = 0;
    let mut queue = alloc::collections::VecDeque::from([0u32]);
    while let Some(k) = queue.pop_front() {
        for &m in &adj[k as usize] {
            if from[m as usize] == u32::MAX {
                from[m as usize] = k;
                queue.push_back(m);
            }
        }
    }
    let mut path = alloc::vec![goal];
    let mut k = goal;
    while k != 0 {
        k = from[k as usize];
        path.push(k);
    }
    path.reverse();
    path
}

/// Square buckets of side ≥ radius on the torus, so a node's neighbours within the radius lie in its 3 × 3 block.
struct Buckets {
    side: usize,
}

impl Buckets {
    fn new(radius: f64) -> Buckets {
        Buckets {
            side: ((TAU / radius.max(1e-6)) as usize).clamp(1, 512),
        }
    }
    fn empty(&self) -> Vec<Vec<u32>> {
        alloc::vec![Vec::new(); self.side * self.side]
    }
    fn at(&self, q: T2) -> [usize; 2] {
        let k = |t: f64| (((t + PI) / TAU * self.side as f64) as usize).min(self.side - 1);
        [k(q.th1()), k(q.th2())]
    }
    fn of(&self, q: T2) -> usize {
        let [a, b] = self.at(q);
        a * self.side + b
    }
    /// The nodes in the 3 × 3 block of buckets about q (each bucket once, even when the side is under 3).
    fn near<'g>(&self, grid: &'g [Vec<u32>], q: T2) -> impl Iterator<Item = u32> + 'g {
        let [a, b] = self.at(q);
        let s = self.side;
        let mut seen: Vec<usize> = Vec::new();
        for da in [s - 1, 0, 1] {
            for db in [s - 1, 0, 1] {
                let k = ((a + da) % s) * s + (b + db) % s;
                if !seen.contains(&k) {
                    seen.push(k);
                }
            }
        }
        seen.into_iter().flat_map(move |k| grid[k].iter().copied())
    }
}
