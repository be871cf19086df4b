//! Colouring a torus raster into pixels for the chart: one pixel per cell, filled run by run by copying from
//! template rows (bulk memory copies, fast whatever the optimisation level).
use cspace::raster::BitGrid;

use super::palette::Rgba;
use super::view::Chart;

/// The colours of a raster: QO, Qfree, and the cells of one highlighted obstacle's own C-obstacle.
#[derive(Debug, Clone, Copy)]
pub struct CellColours {
    pub occupied: Rgba,
    pub free: Rgba,
    pub hot: Rgba,
}

/// The pixel buffer of a raster and the template rows it is copied from; reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub struct Cells {
    pixels: Vec<u32>,
    rows: [Vec<u32>; 3],
}

impl Cells {
    /// One packed RGBA pixel per cell, row i of the image = row i of the grid (θ1), column j = θ2.
    pub fn paint(&mut self, grid: &BitGrid, highlight: Option<&BitGrid>, c: CellColours) -> &[u32] {
        let (n1, n2) = (grid.n1(), grid.n2());
        self.pixels.resize(n1 * n2, 0);
        for (row, colour) in self.rows.iter_mut().zip([c.free, c.occupied, c.hot]) {
            row.clear();
            row.resize(n2, colour.packed());
        }
        let [free, occ, hot] = &self.rows;
        for (i, row) in self.pixels.chunks_exact_mut(n2.max(1)).enumerate().take(n1) {
            row.copy_from_slice(free);
            grid.for_each_run(i, true, |a, b| row[a..=b].copy_from_slice(&occ[a..=b]));
            if let Some(h) = highlight {
                h.for_each_run(i, true, |a, b| row[a..=b].copy_from_slice(&hot[a..=b]));
            }
        }
        &self.pixels
    }
}

/// The affine map that draws an n1 × n2 cell image (x = column j, y = row i) onto the chart square with θ1 across
/// and θ2 up: the image is turned rather than transposed, so the upload costs nothing extra.
pub fn chart_image_map(ch: &Chart, n1: usize, n2: usize) -> [f64; 6] {
    let (sx, sy) = (ch.size / n1 as f64, ch.size / n2 as f64);
    [0.0, -sy, sx, 0.0, ch.left, ch.top + ch.size]
}
