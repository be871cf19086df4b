//! The free space of a translating robot, exactly: a vertical decomposition of `bounds` minus the union of closed
//! convex C-obstacles (Choset §4.1's trapezoids, applied to the QO_i(θ) of Exercise 6). No lattice: every
//! verdict is a comparison of coordinates computed from the polygons.
//!
//! The x-coordinates of every vertex and of every crossing of two edges cut `bounds` into slabs. Inside a slab no
//! vertex lies and no two edges cross, so each polygon is a band between two lines and the free part of the slab is
//! a stack of open trapezoids (cells) whose order does not change. Cells of neighbouring slabs are joined where
//! their sides on the common line overlap in a free open interval of that line (a vertex touching the line, or a
//! polygon with a vertical edge on it, closes what it covers).
use alloc::vec::Vec;

use crate::math::Vec2;
use crate::polygon::ConvexPolygon;
use crate::unionfind::{find, union};

/// One free cell: the open trapezoid over the slab (x0, x1) between its floor and its ceiling.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    pub slab: usize,
    /// The floor's and the ceiling's heights at the slab's left and right lines.
    pub floor: [f64; 2],
    pub ceiling: [f64; 2],
}

impl Cell {
    /// The cell's centre (the middle of its mid-line).
    pub fn centre(&self, d: &Decomposition) -> Vec2 {
        let (x0, x1) = d.slab(self.slab);
        let lo = (self.floor[0] + self.floor[1]) / 2.0;
        let hi = (self.ceiling[0] + self.ceiling[1]) / 2.0;
        Vec2::new((x0 + x1) / 2.0, (lo + hi) / 2.0)
    }
}

/// A join between two cells of neighbouring slabs through a free point of their common line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Portal {
    pub left: usize,
    pub right: usize,
    /// A free point on the common line, in the middle of the widest free interval both sides share.
    pub at: Vec2,
}

/// The decomposition of `bounds` minus the union of `obstacles`.
#[derive(Debug, Clone, PartialEq)]
pub struct Decomposition {
    pub bounds: [f64; 4],
    /// The slab boundaries, increasing, from xmin to xmax.
    pub xs: Vec<f64>,
    pub cells: Vec<Cell>,
    pub portals: Vec<Portal>,
    /// The free component of each cell, 0-based.
    pub component: Vec<usize>,
    pub components: usize,
    obstacles: Vec<ConvexPolygon>,
}

/// The closed vertical cross-section [lo, hi] of a convex polygon at x, or `None` when the line misses it.
pub fn cross_section(p: &ConvexPolygon, x: f64) -> Option<(f64, f64)> {
    let vs = p.vertices();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..vs.len() {
        let (a, b) = (vs[i], vs[(i + 1) % vs.len()]);
        let (xa, xb) = (a.x.min(b.x), a.x.max(b.x));
        if x < xa || x > xb {
            continue;
        }
        let ys = if a.x == b.x {
            [a.y, b.y]
        } else {
            let t = (x - a.x) / (b.x - a.x);
            let y = a.y + t * (b.y - a.y);
            [y, y]
        };
        for y in ys {
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// The closed intervals the polygons cover on the vertical line at x, merged, in increasing order.
fn covered(obstacles: &[ConvexPolygon], x: f64) -> Vec<(f64, f64)> {
    let mut iv: Vec<(f64, f64)> = obstacles
        .iter()
        .filter_map(|p| cross_section(p, x))
        .collect();
    iv.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (a, b) in iv {
        match out.last_mut() {
            Some(last) if a <= last.1 => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    out
}

/// The free open intervals of (lo, hi) on the line at x, given what is covered there.
fn free_between(cover: &[(f64, f64)], lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut y = lo;
    for &(a, b) in cover {
        if b <= y {
            continue;
        }
        if a >= hi {
            break;
        }
        if a > y {
            out.push((y, a));
        }
        y = y.max(b);
    }
    if y < hi {
        out.push((y, hi));
    }
    out
}

/// The x of every vertex and every proper crossing of two edges (or of an edge and the bounds' bottom or top)
/// strictly inside (x0, x1), with x0 and x1.
fn slab_lines(obstacles: &[ConvexPolygon], [x0, y0, x1, y1]: [f64; 4]) -> Vec<f64> {
    // The bounds' bottom and top count as edges: where a polygon's edge crosses them, the cells change too.
    let sides = [
        (Vec2::new(x0, y0), Vec2::new(x1, y0)),
        (Vec2::new(x0, y1), Vec2::new(x1, y1)),
    ];
    let edges: Vec<(Vec2, Vec2)> = obstacles
        .iter()
        .flat_map(|p| {
            let vs = p.vertices();
            (0..vs.len()).map(move |i| (vs[i], vs[(i + 1) % vs.len()]))
        })
        .chain(sides)
        .collect();
    let mut xs: Vec<f64> = obstacles
        .iter()
        .flat_map(|p| p.vertices().iter().map(|v| v.x))
        .collect();
    for (i, &(a, b)) in edges.iter().enumerate() {
        for &(c, d) in &edges[i + 1..] {
            if let Some(x) = crossing_x(a, b, c, d) {
                xs.push(x);
            }
        }
    }
    xs.retain(|&x| x > x0 && x < x1);
    xs.push(x0);
    xs.push(x1);
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    xs
}

/// The x where segments ab and cd cross at a point interior to both, if they do.
fn crossing_x(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> Option<f64> {
    let (r, s) = (b - a, d - c);
    let den = r.x * s.y - r.y * s.x;
    if den == 0.0 {
        return None;
    }
    let w = c - a;
    let t = (w.x * s.y - w.y * s.x) / den;
    let u = (w.x * r.y - w.y * r.x) / den;
    (t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0).then(|| a.x + t * r.x)
}

/// The height at x of the line through a polygon's chain that bounds a cell, evaluated from the polygon: the
/// lower end of its cross-section (`top` false) or the upper end (`top` true), taken as the limit from inside the
/// slab (x0, x1) at the slab line x.
fn chain_at(p: &ConvexPolygon, x: f64, inside: f64, top: bool) -> f64 {
    // Inside a slab the chain is one straight edge: its height at x is the line through two inner points.
    let eps = (inside - x) * 0.5;
    let (a, b) = (x + eps, inside);
    let ya = cross_section(p, a).map(|(lo, hi)| if top { hi } else { lo });
    let yb = cross_section(p, b).map(|(lo, hi)| if top { hi } else { lo });
    match (ya, yb) {
        (Some(ya), Some(yb)) if a != b => ya + (yb - ya) * (x - a) / (b - a),
        _ => cross_section(p, x).map_or(f64::NAN, |(lo, hi)| if top { hi } else { lo }),
    }
}

impl Decomposition {
    /// The decomposition of the box `bounds` = [xmin, ymin, xmax, ymax] minus the union of closed `obstacles`.
    pub fn new(bounds: [f64; 4], obstacles: Vec<ConvexPolygon>) -> Decomposition {
        let [_, y0, _, y1] = bounds;
        let xs = slab_lines(&obstacles, bounds);
        let mut cells = Vec::new();
        for k in 0..xs.len() - 1 {
            cells.extend(slab_cells(&obstacles, k, xs[k], xs[k + 1], y0, y1));
        }
        let mut d = Decomposition {
            bounds,
            xs,
            cells,
            portals: Vec::new(),
            component: Vec::new(),
            components: 0,
            obstacles,
        };
        d.join();
        d
    }

    /// Slab k's lines.
    pub fn slab(&self, k: usize) -> (f64, f64) {
        (self.xs[k], self.xs[k + 1])
    }

    /// Portals between the cells of each pair of neighbouring slabs, and the components they make.
    fn join(&mut self) {
        let mut parent: Vec<u32> = (0..self.cells.len() as u32).collect();
        for k in 1..self.xs.len() - 1 {
            let x = self.xs[k];
            let cover = covered(&self.obstacles, x);
            let left = cells_of(&self.cells, k - 1);
            let right = cells_of(&self.cells, k);
            for &l in &left {
                for &r in &right {
                    let (cl, cr) = (self.cells[l], self.cells[r]);
                    let lo = cl.floor[1].max(cr.floor[0]);
                    let hi = cl.ceiling[1].min(cr.ceiling[0]);
                    if lo >= hi {
                        continue;
                    }
                    let widest = free_between(&cover, lo, hi)
                        .into_iter()
                        .max_by(|a, b| (a.1 - a.0).total_cmp(&(b.1 - b.0)));
                    if let Some((a, b)) = widest {
                        self.portals.push(Portal {
                            left: l,
                            right: r,
                            at: Vec2::new(x, (a + b) / 2.0),
                        });
                        union(&mut parent, l as u32, r as u32);
                    }
                }
            }
        }
        let mut label = alloc::vec![usize::MAX; self.cells.len()];
        let mut n = 0;
        self.component = (0..self.cells.len())
            .map(|i| {
                let root = find(&mut parent, i as u32) as usize;
                if label[root] == usize::MAX {
                    label[root] = n;
                    n += 1;
                }
                label[root]
            })
            .collect();
        self.components = n;
    }

    /// Whether p is free: inside the closed bounds and in no closed obstacle.
    pub fn is_free(&self, p: Vec2) -> bool {
        let [x0, y0, x1, y1] = self.bounds;
        (x0..=x1).contains(&p.x)
            && (y0..=y1).contains(&p.y)
            && !self.obstacles.iter().any(|o| o.contains(p))
    }

    /// The cell holding a free point p (a point on a slab line goes to the slab on its right, or on its left at
    /// xmax; a point on the bounds goes to the cell next to it), or `None` for a point in collision.
    pub fn cell_of(&self, p: Vec2) -> Option<usize> {
        if !self.is_free(p) {
            return None;
        }
        let n = self.xs.len() - 1;
        let k = self.xs.partition_point(|&x| x <= p.x).clamp(1, n) - 1;
        let (xa, xb) = self.slab(k);
        let t = if xb > xa { (p.x - xa) / (xb - xa) } else { 0.0 };
        let at = |e: [f64; 2]| e[0] + t * (e[1] - e[0]);
        self.cells
            .iter()
            .enumerate()
            .filter(|(_, c)| c.slab == k)
            .find(|(_, c)| at(c.floor) <= p.y && p.y <= at(c.ceiling))
            .map(|(i, _)| i)
    }

    /// The obstacles the decomposition was made around.
    pub fn obstacles(&self) -> &[ConvexPolygon] {
        &self.obstacles
    }
}

/// The indices of the cells of slab k.
fn cells_of(cells: &[Cell], k: usize) -> Vec<usize> {
    cells
        .iter()
        .enumerate()
        .filter(|(_, c)| c.slab == k)
        .map(|(i, _)| i)
        .collect()
}

/// The free cells of the slab (xa, xb): the gaps of the union at its middle line, each bounded by the chains (or
/// the bounds) that bound it there, evaluated at both slab lines.
fn slab_cells(
    obstacles: &[ConvexPolygon],
    k: usize,
    xa: f64,
    xb: f64,
    y0: f64,
    y1: f64,
) -> Vec<Cell> {
    let xm = (xa + xb) / 2.0;
    // Each polygon met by the middle line, with its cross-section there.
    let mut met: Vec<(usize, f64, f64)> = obstacles
        .iter()
        .enumerate()
        .filter_map(|(i, p)| cross_section(p, xm).map(|(lo, hi)| (i, lo, hi)))
        .collect();
    met.sort_by(|a, b| a.1.total_cmp(&b.1));
    // Merge into covered runs, remembering which polygon gives each run's bottom and top.
    let mut runs: Vec<(usize, f64, usize, f64)> = Vec::new();
    for (i, lo, hi) in met {
        match runs.last_mut() {
            Some(r) if lo <= r.3 => {
                if hi > r.3 {
                    r.2 = i;
                    r.3 = hi;
                }
            }
            _ => runs.push((i, lo, i, hi)),
        }
    }
    let height = |p: Option<usize>, top: bool, edge: f64, at_bounds: f64| match p {
        Some(i) => chain_at(&obstacles[i], edge, xm, top),
        None => at_bounds,
    };
    let mut cells = Vec::new();
    let mut below: (Option<usize>, f64) = (None, y0);
    for r in runs
        .iter()
        .map(|r| (Some(r.0), r.1, Some(r.2), r.3))
        .chain(core::iter::once((None, y1, None, y1)))
    {
        let (bottom_of, lo_mid, top_of, hi_mid) = r;
        if lo_mid > below.1 && lo_mid > y0 && below.1 < y1 {
            let floor = [height(below.0, true, xa, y0), height(below.0, true, xb, y0)];
            let ceiling = [
                height(bottom_of, false, xa, y1),
                height(bottom_of, false, xb, y1),
            ];
            cells.push(Cell {
                slab: k,
                floor: floor.map(|y| y.clamp(y0, y1)),
                ceiling: ceiling.map(|y| y.clamp(y0, y1)),
            });
        }
        if hi_mid > below.1 {
            below = (top_of, hi_mid);
        }
    }
    cells
}
