//! Colouring a torus raster into pixels for the chart: one pixel per cell, filled run by run by copying from
//! template rows (bulk memory copies, fast whatever the optimisation level).
use cspace::raster::{BitGrid, Components};

use super::palette::Rgba;
use super::view::Chart;

/// The colours of a raster: QO, Qfree, and the cells of one highlighted obstacle's own C-obstacle.
#[derive(Debug, Clone, Copy)]
pub struct CellColours {
    pub occupied: Rgba,
    pub free: Rgba,
    pub hot: Rgba,
}

impl CellColours {
    /// The raster's colours for a pen: muted when a term focuses a role other than the C-obstacle.
    pub fn of(pen: &super::Pen) -> CellColours {
        let p = pen.pal;
        if pen.focus != super::Focus::All && pen.focus != super::Focus::CObstacle {
            CellColours {
                occupied: p.amber_muted,
                free: p.free_muted,
                hot: p.amber_muted,
            }
        } else {
            CellColours {
                occupied: p.amber,
                free: p.free,
                hot: p.amber_hot,
            }
        }
    }
}

/// Free space in pieces: its components, which of them hold the query's start and goal, and their tints (the
/// start's, the goal's, any other).
#[derive(Debug, Clone, Copy)]
pub struct Tints<'a> {
    pub components: &'a Components,
    pub start: Option<u32>,
    pub goal: Option<u32>,
    pub colours: [Rgba; 3],
}

/// The pixel buffer of a raster and the template rows it is copied from; reused from frame to frame.
#[derive(Debug, Clone, Default)]
pub struct Cells {
    pixels: Vec<u32>,
    rows: [Vec<u32>; 6],
}

impl Cells {
    /// Paints the cells of `grid` over the last painted pixels in one colour (a mark on top of the raster).
    pub fn overlay(&mut self, grid: &BitGrid, colour: Rgba) -> &[u32] {
        let n2 = grid.n2();
        if self.pixels.len() == grid.n1() * n2 {
            let c = colour.packed();
            for (i, row) in self.pixels.chunks_exact_mut(n2.max(1)).enumerate() {
                grid.for_each_run(i, true, |a, b| row[a..=b].fill(c));
            }
        }
        &self.pixels
    }

    /// The pixels last painted (empty before the first paint).
    pub fn pixels(&self) -> &[u32] {
        &self.pixels
    }
    /// One packed RGBA pixel per cell, row i of the image = row i of the grid (θ1), column j = θ2; free cells in
    /// their component's tint when `tints` is given.
    pub fn paint(
        &mut self,
        grid: &BitGrid,
        highlight: Option<&BitGrid>,
        c: CellColours,
        tints: Option<Tints>,
    ) -> &[u32] {
        self.pixels.resize(grid.n1() * grid.n2(), 0);
        paint_into(&mut self.pixels, &mut self.rows, grid, highlight, c, tints);
        &self.pixels
    }
}

/// [`Cells::paint`] into `out` (n1 × n2 pixels), copying runs from the template `rows`.
fn paint_into(
    out: &mut [u32],
    rows: &mut [Vec<u32>; 6],
    grid: &BitGrid,
    highlight: Option<&BitGrid>,
    c: CellColours,
    tints: Option<Tints>,
) {
    let (n1, n2) = (grid.n1(), grid.n2());
    let t = tints.map(|t| t.colours).unwrap_or([c.free; 3]);
    for (row, colour) in rows
        .iter_mut()
        .zip([c.free, c.occupied, c.hot, t[0], t[1], t[2]])
    {
        row.clear();
        row.resize(n2, colour.packed());
    }
    let [free, occ, hot, ts, tg, to] = &*rows;
    for (i, row) in out.chunks_exact_mut(n2.max(1)).enumerate().take(n1) {
        row.copy_from_slice(free);
        if let Some(t) = tints {
            for run in t.components.row_runs(i) {
                let tint = if Some(run.label) == t.start {
                    ts
                } else if Some(run.label) == t.goal {
                    tg
                } else {
                    to
                };
                let (a, b) = (run.j0 as usize, run.j1 as usize);
                row[a..=b].copy_from_slice(&tint[a..=b]);
            }
        }
        grid.for_each_run(i, true, |a, b| row[a..=b].copy_from_slice(&occ[a..=b]));
        if let Some(h) = highlight {
            h.for_each_run(i, true, |a, b| row[a..=b].copy_from_slice(&hot[a..=b]));
        }
    }
}

/// The affine map that draws an n1 × n2 cell image (x = column j, y = row i) onto the chart square with θ1 across
/// and θ2 up: the image is turned rather than transposed, so the upload costs nothing extra.
pub fn chart_image_map(ch: &Chart, n1: usize, n2: usize) -> [f64; 6] {
    let (sx, sy) = (ch.size / n1 as f64, ch.size / n2 as f64);
    [0.0, -sy, sx, 0.0, ch.left, ch.top + ch.size]
}
