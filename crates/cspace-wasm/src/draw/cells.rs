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

    /// One pixel per cell of an n1 × n2 grid in the colour `colour(i, j)` gives (packed).
    pub fn paint_each(
        &mut self,
        n1: usize,
        n2: usize,
        mut colour: impl FnMut(usize, usize) -> u32,
    ) -> &[u32] {
        self.pixels.clear();
        self.pixels.reserve(n1 * n2);
        for i in 0..n1 {
            self.pixels.extend((0..n2).map(|j| colour(i, j)));
        }
        &self.pixels
    }

    /// The pixels last painted (empty before the first paint).
    pub fn pixels(&self) -> &[u32] {
        &self.pixels
    }
    /// A faint layer at half the resolution, for a grid of even sides: one pixel per 2 × 2 cells in `colour`, its
    /// alpha scaled by the share of the four that are occupied (a box filter: free cells are transparent, so the
    /// pixel is their average). Returns the pixels and their width and height; `None` for an odd side.
    pub fn paint_halved(&mut self, grid: &BitGrid, colour: Rgba) -> Option<(&[u32], usize, usize)> {
        let (n1, n2) = (grid.n1(), grid.n2());
        if n1 % 2 == 1 || n2 % 2 == 1 {
            return None;
        }
        let (h, w) = (n1 / 2, n2 / 2);
        let shades: [u32; 5] = core::array::from_fn(|c| colour.a(c as f64 / 4.0).packed());
        self.pixels.clear();
        self.pixels.resize(w * h, 0);
        let mut count = vec![0usize; w];
        for (r, out) in self.pixels.chunks_exact_mut(w.max(1)).enumerate() {
            count.fill(0);
            for i in [2 * r, 2 * r + 1] {
                grid.for_each_run(i, true, |a, b| (a..=b).for_each(|j| count[j / 2] += 1));
            }
            for (px, &c) in out.iter_mut().zip(&count) {
                *px = shades[c];
            }
        }
        Some((&self.pixels, w, h))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Each pixel of the halved layer is the average of its 2 × 2 cells: the colour at a quarter of its alpha per
    /// occupied cell, transparent where all four are free; an odd side is refused.
    #[test]
    fn a_halved_layer_is_the_box_filter_of_its_cells() {
        let mut g = BitGrid::new(4, 6);
        for (i, j) in [
            (0, 0),
            (0, 1),
            (1, 0),
            (1, 1),
            (2, 3),
            (0, 5),
            (1, 4),
            (1, 5),
        ] {
            g.set(i, j, true);
        }
        let amber = Rgba(200, 120, 20, 200);
        let mut cells = Cells::default();
        let (px, w, h) = cells.paint_halved(&g, amber).unwrap();
        assert_eq!((w, h), (3, 2));
        let alpha: Vec<u8> = px.iter().map(|p| (p >> 24) as u8).collect();
        assert_eq!(alpha, [200, 0, 150, 0, 50, 0]);
        assert!(px
            .iter()
            .filter(|&&p| p != 0)
            .all(|p| p & 0xff_ffff == amber.packed() & 0xff_ffff));
        assert!(cells.paint_halved(&BitGrid::new(5, 6), amber).is_none());
    }
}
