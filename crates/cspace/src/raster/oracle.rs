//! The exact contact test and the per-cell rasterizer: one capsule–polygon query per cell centre, the oracle the
//! fast rasterizer is held to bit for bit.
use super::grid::{BitGrid, TorusGrid};
use crate::math::Vec2;
use crate::polygon::{capsule_hits, ConvexPolygon};
use crate::robot::{link_end, Arm};
use crate::scene::Scene;

/// The exact per-cell test for one obstacle: does any link of the arm (radius r) meet it at joint angles
/// (θ1, θ2, 0, …)? Later joints of a longer arm are held at 0 on the T² chart.
pub fn cell_hits(arm: &Arm, r: f64, poly: &ConvexPolygon, th1: f64, th2: f64) -> bool {
    cell_hits_q(arm, r, poly, &[th1, th2])
}

/// The exact test at joint angles q (missing angles are 0): any link capsule meets the polygon.
pub fn cell_hits_q(arm: &Arm, r: f64, poly: &ConvexPolygon, q: &[f64]) -> bool {
    let mut p = Vec2::zeros();
    let mut heading = 0.0;
    for (k, &l) in arm.lengths().iter().enumerate() {
        heading += q.get(k).copied().unwrap_or(0.0);
        let e = link_end(p, l, heading);
        if capsule_hits(p, e, r, poly) {
            return true;
        }
        p = e;
    }
    false
}

/// Choset's pixel method over any checker: cell (i, j) is set iff `collides(θ1_i, θ2_j)`.
pub fn rasterize_cells(
    grid: TorusGrid,
    out: &mut BitGrid,
    mut collides: impl FnMut(f64, f64) -> bool,
) {
    for i in 0..grid.n1 {
        let t1 = grid.theta1(i);
        for j in 0..grid.n2 {
            out.set(i, j, collides(t1, grid.theta2(j)));
        }
    }
}

/// The per-cell rasterizer: one exact capsule-vs-polygon query per cell centre and obstacle, with the links
/// thickened by `thicken` (§3.2.2: a thickened link makes a free cell certify a neighbourhood).
pub fn rasterize_per_cell(scene: &Scene, thicken: f64) -> BitGrid {
    let grid = TorusGrid::new(scene.n1, scene.n2);
    let mut out = BitGrid::new(scene.n1, scene.n2);
    let r = scene.arm.radius() + thicken;
    rasterize_cells(grid, &mut out, |t1, t2| {
        scene
            .polygons()
            .any(|p| cell_hits(&scene.arm, r, p, t1, t2))
    });
    out
}
