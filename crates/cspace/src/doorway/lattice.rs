//! Components of C-free on a lattice, for the widget's tints and the readout's count: free nodes joined when the
//! segment between them is free.
use alloc::rc::Rc;
use alloc::vec;
use alloc::vec::Vec;

use super::field::Field;
use super::{Room, MAX_GRID_NODES, READOUT_CELL};
use crate::inflate::sane_radius;
use crate::math::{floor, sqrt};
use crate::math::{v2, Vec2};
use crate::unionfind::{find, union};

/// Free lattice nodes labelled by 4-connected component. Node (i, j) sits at origin + (i, j)·cell and stands for the
/// cell of side `cell` centred on it; labels are row-major (index j·nx + i), 0 = not free, 1..=count otherwise,
/// numbered in scan order from the bottom-left.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LatticeComponents {
    pub origin: Vec2,
    pub cell: f64,
    pub nx: usize,
    pub ny: usize,
    pub labels: Vec<u32>,
    pub count: usize,
}

impl LatticeComponents {
    fn empty() -> LatticeComponents {
        LatticeComponents {
            origin: v2(0.0, 0.0),
            cell: 0.0,
            nx: 0,
            ny: 0,
            labels: Vec::new(),
            count: 0,
        }
    }
    /// The position of node (i, j).
    pub fn node(&self, i: usize, j: usize) -> Vec2 {
        self.origin + v2(i as f64, j as f64) * self.cell
    }
    /// The label of the node nearest to p (0 off the lattice).
    pub fn label_at(&self, p: Vec2) -> u32 {
        if self.cell <= 0.0 {
            return 0;
        }
        let f = (p - self.origin) / self.cell;
        let (i, j) = (libm::round(f.x), libm::round(f.y));
        if !(i >= 0.0 && j >= 0.0 && (i as usize) < self.nx && (j as usize) < self.ny) {
            return 0;
        }
        self.labels[j as usize * self.nx + i as usize]
    }
    /// Number of nodes in each component (index k ↔ label k + 1).
    pub fn sizes(&self) -> Vec<usize> {
        let mut s = vec![0; self.count];
        for &l in &self.labels {
            if l > 0 {
                s[l as usize - 1] += 1;
            }
        }
        s
    }
}

/// The nodes of a room's lattice: node (i, j) at origin + (i, j)·cell.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Grid {
    origin: Vec2,
    cell: f64,
    nx: usize,
    ny: usize,
}

impl Grid {
    /// From the room's corner (xmin, ymin); a non-positive or non-finite cell becomes [`READOUT_CELL`], coarsened to
    /// at most [`MAX_GRID_NODES`] nodes.
    fn of(room: &Room, cell: f64) -> Grid {
        let [x0, y0, x1, y1] = room.bounds;
        let (w, h) = (x1 - x0, y1 - y0);
        let mut cell = if cell.is_finite() && cell > 0.0 {
            cell
        } else {
            READOUT_CELL
        };
        let dims = |c: f64| (floor(w / c + 1e-9) + 1.0, floor(h / c + 1e-9) + 1.0);
        let (mut fx, mut fy) = dims(cell);
        while fx * fy > MAX_GRID_NODES as f64 {
            cell *= 1.0001 * sqrt(fx * fy / MAX_GRID_NODES as f64);
            (fx, fy) = dims(cell);
        }
        Grid {
            origin: v2(x0, y0),
            cell,
            nx: fx as usize,
            ny: fy as usize,
        }
    }
    fn at(&self, i: usize, j: usize) -> Vec2 {
        self.origin + v2(i as f64 * self.cell, j as f64 * self.cell)
    }
    /// How far a node's clearance is computed exactly: all the joins look at.
    fn reach(&self, r: f64) -> f64 {
        r + self.cell
    }
    /// The rows whose nodes lie within `reach` of the box (lo, hi) in y, with a row to spare either side.
    fn rows_near(&self, (lo, hi): (Vec2, Vec2), reach: f64) -> core::ops::Range<usize> {
        let row = |y: f64| (y - self.origin.y) / self.cell;
        let first = floor(row(lo.y - reach)) - 1.0;
        let last = floor(row(hi.y + reach)) + 2.0;
        let clamp = |v: f64| v.max(0.0).min(self.ny as f64) as usize;
        clamp(first)..clamp(last)
    }
}

/// The clearance of each node of `rows` into `clear` (exact below the grid's reach, NaN when not free).
fn fill_rows(field: &Field, g: &Grid, r: f64, rows: core::ops::Range<usize>, clear: &mut [f64]) {
    let reach = g.reach(r);
    for j in rows {
        let near = field.row_segments(g.at(0, j).y, reach);
        for i in 0..g.nx {
            clear[j * g.nx + i] = field
                .node_clearance(g.at(i, j), &near, reach)
                .unwrap_or(f64::NAN);
        }
    }
}

/// The 4-connected components of the free nodes: neighbours join when the segment between them is free.
fn label(field: &Field, g: &Grid, r: f64, clear: &[f64]) -> LatticeComponents {
    let (nx, ny, cell) = (g.nx, g.ny, g.cell);
    let mut uf: Vec<u32> = (0..(nx * ny) as u32).collect();
    let reach = g.reach(r);
    for j in 0..ny {
        let near = field.row_segments(g.at(0, j).y, reach);
        let joined = |a: usize, b: usize, pa: Vec2, pb: Vec2| {
            let m = clear[a].min(clear[b]);
            // Every point of the edge lies within cell/2 of an end, so a large clearance settles it.
            m - 0.5 * cell > r * (1.0 + 1e-12) + 1e-12 || field.lattice_edge_free(pa, pb, &near)
        };
        for i in 0..nx {
            let a = j * nx + i;
            if clear[a].is_nan() {
                continue;
            }
            let pa = g.at(i, j);
            if i + 1 < nx && !clear[a + 1].is_nan() && joined(a, a + 1, pa, g.at(i + 1, j)) {
                union(&mut uf, a as u32, (a + 1) as u32);
            }
            if j + 1 < ny && !clear[a + nx].is_nan() && joined(a, a + nx, pa, g.at(i, j + 1)) {
                union(&mut uf, a as u32, (a + nx) as u32);
            }
        }
    }
    let mut labels = vec![0u32; nx * ny];
    let mut root_label = vec![0u32; nx * ny];
    let mut count = 0u32;
    for a in 0..nx * ny {
        if clear[a].is_nan() {
            continue;
        }
        let root = find(&mut uf, a as u32) as usize;
        if root_label[root] == 0 {
            count += 1;
            root_label[root] = count;
        }
        labels[a] = root_label[root];
    }
    LatticeComponents {
        origin: g.origin,
        cell,
        nx,
        ny,
        labels,
        count: count as usize,
    }
}

/// Free lattice nodes (distance > r from crate and walls, strictly inside the shrunk room) and their 4-connected
/// components. Two neighbours are joined only when the segment between them is free (exact distances), so a
/// zero-width wall at r = 0 is not crossed. The lattice starts at the room's corner (xmin, ymin); a non-positive or
/// non-finite cell becomes 0.02 m and the lattice is coarsened to at most [`MAX_GRID_NODES`] nodes.
pub fn free_components(room: &Room, r: f64, cell: f64) -> LatticeComponents {
    let r = sane_radius(r);
    if room.validate().is_err() {
        return LatticeComponents::empty();
    }
    let g = Grid::of(room, cell);
    let field = Field::new(room, r);
    let mut clear = vec![f64::NAN; g.nx * g.ny];
    fill_rows(&field, &g, r, 0..g.ny, &mut clear);
    label(&field, &g, r, &clear)
}

/// What a lattice's clearances depend on besides the crate: the radius, the bounds and the walls.
type StaticKey = (f64, [f64; 4], Vec<(Vec2, Vec2)>);

/// [`free_components`] at [`READOUT_CELL`] for the last room and radius asked for. Moving the start or the goal
/// leaves the lattice as it is; moving the crate recomputes the clearances of the rows near its old and new places
/// only (no other row can see it), then the labels: a crate drag costs a fraction of a full lattice.
#[derive(Debug, Clone, Default)]
pub struct LatticeCache {
    /// Radius, bounds and walls of `clear`, and the crate it was computed with.
    key: Option<StaticKey>,
    crate_: Option<crate::polygon::ConvexPolygon>,
    clear: Vec<f64>,
    components: Rc<LatticeComponents>,
}

impl LatticeCache {
    /// The components for this room and radius (shared, so a caller keeps them without copying the labels).
    pub fn components(&mut self, room: &Room, r: f64) -> Rc<LatticeComponents> {
        let r = sane_radius(r);
        if room.validate().is_err() {
            *self = LatticeCache::default();
            return Rc::new(LatticeComponents::empty());
        }
        let key = (r, room.bounds, room.walls.clone());
        let g = Grid::of(room, READOUT_CELL);
        let field = Field::new(room, r);
        if self.key.as_ref() != Some(&key) || self.clear.len() != g.nx * g.ny {
            self.clear = vec![f64::NAN; g.nx * g.ny];
            fill_rows(&field, &g, r, 0..g.ny, &mut self.clear);
        } else if self.crate_.as_ref() != Some(&room.crate_) {
            let reach = g.reach(r);
            if let Some(old) = &self.crate_ {
                fill_rows(
                    &field,
                    &g,
                    r,
                    g.rows_near(old.aabb(), reach),
                    &mut self.clear,
                );
            }
            fill_rows(
                &field,
                &g,
                r,
                g.rows_near(room.crate_.aabb(), reach),
                &mut self.clear,
            );
        } else {
            return Rc::clone(&self.components);
        }
        self.key = Some(key);
        self.crate_ = Some(room.crate_.clone());
        self.components = Rc::new(label(&field, &g, r, &self.clear));
        Rc::clone(&self.components)
    }
}
