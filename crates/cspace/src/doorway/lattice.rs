//! Components of C-free on a lattice, for the widget's tints and the readout's count: free nodes joined when the
//! segment between them is free.
use alloc::vec;
use alloc::vec::Vec;

use super::field::Field;
use super::{Room, MAX_GRID_NODES, READOUT_CELL};
use crate::inflate::sane_radius;
use crate::math::{floor, sqrt};
use crate::unionfind::{find, union};
use crate::{v2, Vec2};

/// Free lattice nodes labelled by 4-connected component. Node (i, j) sits at origin + (i, j)·cell and stands for the
/// cell of side `cell` centred on it; labels are row-major (index j·nx + i), 0 = not free, 1..=count otherwise,
/// numbered in scan order from the bottom-left.
#[derive(Debug, Clone, PartialEq)]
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

/// Free lattice nodes (distance > r from crate and walls, strictly inside the shrunk room) and their 4-connected
/// components. Two neighbours are joined only when the segment between them is free (exact distances), so a
/// zero-width wall at r = 0 is not crossed. The lattice starts at the room's corner (xmin, ymin); a non-positive or
/// non-finite cell becomes 0.02 m and the lattice is coarsened to at most [`MAX_GRID_NODES`] nodes.
pub fn free_components(room: &Room, r: f64, cell: f64) -> LatticeComponents {
    let r = sane_radius(r);
    if room.validate().is_err() {
        return LatticeComponents::empty();
    }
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
    let (nx, ny) = (fx as usize, fy as usize);
    let field = Field::new(room, r);
    let origin = v2(x0, y0);
    let at = |i: usize, j: usize| origin + v2(i as f64 * cell, j as f64 * cell);
    // Clearance of each free node, NaN when not free.
    let mut clear = vec![f64::NAN; nx * ny];
    for j in 0..ny {
        for i in 0..nx {
            let p = at(i, j);
            if field.free(p) {
                clear[j * nx + i] = sqrt(field.obstacle_dist_sq(p));
            }
        }
    }
    let mut uf: Vec<u32> = (0..(nx * ny) as u32).collect();
    let joined = |a: usize, b: usize, pa: Vec2, pb: Vec2| {
        let m = clear[a].min(clear[b]);
        // Every point of the edge lies within cell/2 of an end, so a large clearance settles it.
        m - 0.5 * cell > r * (1.0 + 1e-12) + 1e-12 || field.segment_free(pa, pb)
    };
    for j in 0..ny {
        for i in 0..nx {
            let a = j * nx + i;
            if clear[a].is_nan() {
                continue;
            }
            let pa = at(i, j);
            if i + 1 < nx && !clear[a + 1].is_nan() && joined(a, a + 1, pa, at(i + 1, j)) {
                union(&mut uf, a as u32, (a + 1) as u32);
            }
            if j + 1 < ny && !clear[a + nx].is_nan() && joined(a, a + nx, pa, at(i, j + 1)) {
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
        origin,
        cell,
        nx,
        ny,
        labels,
        count: count as usize,
    }
}
