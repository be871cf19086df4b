//! Colouring a torus raster into pixels for the chart: one pixel per cell, filled run by run.
use cspace::raster::BitGrid;

use super::palette::Rgba;

/// The colours of a raster: QO, Qfree, and the cells of one highlighted obstacle's own C-obstacle.
#[derive(Debug, Clone, Copy)]
pub struct CellColours {
    pub occupied: Rgba,
    pub free: Rgba,
    pub hot: Rgba,
}

/// One packed RGBA pixel per cell, row i of the image = row i of the grid (θ1), column j = θ2.
pub fn paint_cells(grid: &BitGrid, highlight: Option<&BitGrid>, c: CellColours, out: &mut [u32]) {
    let (n1, n2) = (grid.n1(), grid.n2());
    if out.len() < n1 * n2 {
        return;
    }
    let (occ, free, hot) = (c.occupied.packed(), c.free.packed(), c.hot.packed());
    for i in 0..n1 {
        let row = &mut out[i * n2..(i + 1) * n2];
        row.fill(free);
        grid.for_each_run(i, true, |a, b| row[a..=b].fill(occ));
        if let Some(h) = highlight {
            h.for_each_run(i, true, |a, b| row[a..=b].fill(hot));
        }
    }
}

/// The affine map that draws an n1 × n2 cell image (x = column j, y = row i) onto the chart square with θ1 across
/// and θ2 up: the image is turned rather than transposed, so the upload costs nothing extra.
pub fn chart_image_map(ch: &super::view::Chart, n1: usize, n2: usize) -> [f64; 6] {
    let (sx, sy) = (ch.size / n1 as f64, ch.size / n2 as f64);
    [0.0, -sy, sx, 0.0, ch.left, ch.top + ch.size]
}
