//! The Certify control's layers (§3.2.2, issue 29): the chart's cells as certified free, mixed or certified
//! occupied, a magnifier over the refined cells, the path through certified-free cells, the place the sampled path
//! collides between cell centres (on the chart and as the arm in the workspace), and the pockets a raster may have
//! sealed. Painters read the model; the certificate is computed elsewhere ([`super::certify`]).
use super::certify::{Proof, Shown};
use super::model::MorphModel;
use crate::draw::cells::Cells;
use crate::draw::{key, Align, Chart, Font, Key, Mark, Pen, Stroke};

/// The four looks of a cell, packed: free, occupied, mixed, and split (decided, part free and part occupied: the
/// C-obstacle's muted amber, as the legend shows it).
fn colours(pen: &Pen) -> [u32; 4] {
    let p = pen.pal;
    [
        p.free.packed(),
        p.amber.packed(),
        p.mixed.packed(),
        p.amber_muted.packed(),
    ]
}

fn colour_of(c: &[u32; 4], s: Shown) -> u32 {
    match s {
        Shown::Free => c[0],
        Shown::Occupied => c[1],
        Shown::Mixed => c[2],
        Shown::Split => c[3],
    }
}

/// The chart's pixels in the certified view, one a coarse cell (the torus wears the same ones).
pub fn cell_pixels<'c>(p: &Proof, pen: &Pen, cells: &'c mut Cells) -> &'c [u32] {
    let c = colours(pen);
    let shown = p.shown();
    let n2 = p.coarse.free.n2();
    cells.paint_each(p.coarse.free.n1(), n2, |i, j| {
        colour_of(&c, shown[i * n2 + j])
    })
}

/// Whether the chart paints the certified view (the control is on and a certificate has been finished).
pub fn showing(m: &MorphModel) -> Option<&Proof> {
    m.certify.proof()
}

/// Coarse cells the magnifier shows on a side.
const LENS_CELLS: usize = 4;

/// Where the magnifier looks: the first pocket, else where the sampled path collides, else q (coarse cell).
fn lens_focus(m: &MorphModel) -> (usize, usize) {
    let g = m.grid();
    if let Some(p) = m.pockets().first() {
        let [i, j] = p[p.len() / 2];
        return (i, j);
    }
    match m.sampled_hit().map(|h| h.0) {
        Some(q) => g.nearest_cell(q),
        None => g.nearest_cell(m.q),
    }
}

/// The magnifier: the fine cells of a 4 × 4 window of coarse cells around the focus, in a corner of the chart away
/// from it, with the window outlined on the chart, and the sampled path and its collision inside it.
pub fn lens(m: &MorphModel, p: &Proof, ch: &Chart, pen: &mut Pen) {
    let depth = p.refined.depth;
    let g = m.grid();
    let (fi, fj) = lens_focus(m);
    let (n1, n2) = (g.n1, g.n2);
    let (i0, j0) = (
        (fi + n1 - LENS_CELLS / 2) % n1,
        (fj + n2 - LENS_CELLS / 2) % n2,
    );
    let s = 1usize << depth;
    let side = LENS_CELLS * s;
    let c = colours(pen);
    let (fn1, fn2) = p.refined.n();
    // Its own pixels: the chart's buffer is the texture the glued torus wears.
    let mut cells = Cells::default();
    let px = cells.paint_each(side, side, |a, b| {
        colour_of(&c, p.fine((i0 * s + a) % fn1, (j0 * s + b) % fn2))
    });
    // The inset in the corner diagonally away from the focus.
    let size = (ch.size * 0.36).min(140.0);
    let at = ch.to_screen(
        cspace::math::deg_clean(g.theta1(fi)),
        cspace::math::deg_clean(g.theta2(fj)),
    );
    let left = if at.0 < ch.left + ch.size / 2.0 {
        ch.left + ch.size - size - 6.0
    } else {
        ch.left + 6.0
    };
    // A plate above the cells names the magnifier.
    let head = 16.0;
    let top = head
        + if at.1 < ch.top + ch.size / 2.0 {
            ch.top + ch.size - size - head - 6.0
        } else {
            ch.top + 6.0
        };
    let k = size / side as f64;
    pen.s
        .image(px, side, side, [0.0, -k, k, 0.0, left, top + size]);
    let frame = [
        (left, top),
        (left + size, top),
        (left + size, top + size),
        (left, top + size),
    ];
    pen.trace_px(&frame, true);
    pen.s.stroke(&Stroke::new(pen.pal.ink, 1.5));
    pen.labels.keep_clear(
        left + size / 2.0,
        top + size / 2.0 - head / 2.0,
        size * 0.75,
    );
    let ink = pen.pal.ink;
    let text = format!("magnified: {}° cells", fine_degrees(g.n1, depth));
    let plate = [
        (left, top - head),
        (left + size, top - head),
        (left + size, top),
        (left, top),
    ];
    pen.trace_px(&plate, true);
    pen.s.fill(pen.pal.bg, false);
    pen.trace_px(&plate, true);
    pen.s.stroke(&Stroke::new(pen.pal.ink, 1.5));
    pen.text_px(
        &text,
        left + 4.0,
        top - 4.0,
        Font::bold(10.0),
        ink,
        Align::Left,
    );
    window_outline(g, ch, pen, (i0, j0));
    let lens = Lens {
        origin: (g.theta1(i0).to_degrees(), g.theta2(j0).to_degrees()),
        cell: 360.0 / n1 as f64,
        box_: [left, top, size],
    };
    lens_marks(m, &lens, pen);
}

/// Where the magnifier shows the chart: its first cell's centre (degrees), a cell's width, its box on screen.
struct Lens {
    origin: (f64, f64),
    cell: f64,
    box_: [f64; 3],
}

impl Lens {
    /// A configuration (degrees) in the magnifier, or None outside its window.
    fn at(&self, t1: f64, t2: f64) -> Option<(f64, f64)> {
        let [left, top, size] = self.box_;
        let w = LENS_CELLS as f64;
        let u = (t1 - self.origin.0 + self.cell / 2.0).rem_euclid(360.0) / self.cell;
        let v = (t2 - self.origin.1 + self.cell / 2.0).rem_euclid(360.0) / self.cell;
        (u <= w && v <= w).then(|| (left + u * size / w, top + size - v * size / w))
    }
}

/// The sampled path through the magnifier (solid, cell centre to cell centre) and the cross where it collides.
fn lens_marks(m: &MorphModel, lens: &Lens, pen: &mut Pen) {
    let g = m.grid();
    if let Some(path) = m.path() {
        let pts: Vec<Option<(f64, f64)>> = path
            .cells
            .iter()
            .map(|&[i, j]| lens.at(g.theta1(i).to_degrees(), g.theta2(j).to_degrees()))
            .collect();
        for w in pts.windows(2) {
            if let [Some(a), Some(b)] = w {
                pen.seg_px(*a, *b, Stroke::new(pen.pal.bg, 4.5));
                pen.seg_px(*a, *b, Stroke::new(pen.pal.ink, 2.0));
            }
        }
    }
    if let Some((x, y)) = m
        .sampled_hit()
        .and_then(|(q, _)| lens.at(q.th1().to_degrees(), q.th2().to_degrees()))
    {
        pen.cross_px(x, y, 6.0, Stroke::new(pen.pal.bg, 4.5).butt());
        pen.cross_px(x, y, 6.0, Stroke::new(pen.pal.danger, 2.0).butt());
    }
}

/// The fine cell's width in degrees, as text.
fn fine_degrees(n: usize, depth: u32) -> String {
    crate::draw::text::trim_num(360.0 / (n << depth) as f64, 4)
}

/// The magnified window's outline on the chart.
fn window_outline(
    g: cspace::raster::TorusGrid,
    ch: &Chart,
    pen: &mut Pen,
    (i0, j0): (usize, usize),
) {
    let d = 360.0 / g.n1 as f64;
    let a = cspace::math::deg_clean(g.theta1(i0)) - d / 2.0;
    let b = cspace::math::deg_clean(g.theta2(j0)) - d / 2.0;
    let w = LENS_CELLS as f64 * d;
    let pts = [(a, b), (a + w, b), (a + w, b + w), (a, b + w)].map(|(x, y)| ch.to_screen(x, y));
    pen.trace_px(&pts, true);
    pen.s.stroke(&Stroke::new(pen.pal.ink, 1.5));
}

/// The path through certified-free cells: dashed, in the path colour, split where it crosses a glued edge.
pub fn certified_path(m: &MorphModel, ch: &Chart, pen: &mut Pen) {
    let pts = m.certify.proof().map(|p| p.path_deg()).unwrap_or_default();
    for piece in split_at_seams(&pts) {
        let px: Vec<(f64, f64)> = piece.iter().map(|&(a, b)| ch.to_screen(a, b)).collect();
        pen.trace_px(&px, false);
        pen.s.stroke(&Stroke::new(pen.pal.bg, 4.5));
        pen.trace_px(&px, false);
        pen.s
            .stroke(&Stroke::new(pen.pal.path, 2.5).dashed(6.0, 3.0));
    }
}

/// A polyline in degrees cut where a step jumps across a glued edge (more than 180° on an axis).
fn split_at_seams(pts: &[[f64; 2]]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut piece: Vec<(f64, f64)> = Vec::new();
    for w in pts {
        if let Some(&(a, b)) = piece.last() {
            if (w[0] - a).abs() > 180.0 || (w[1] - b).abs() > 180.0 {
                out.push(core::mem::take(&mut piece));
            }
        }
        piece.push((w[0], w[1]));
    }
    out.push(piece);
    out.retain(|p| p.len() > 1);
    out
}

/// Where the sampled path collides between its cell centres: a cross on the chart, labelled.
pub fn sampled_collision(m: &MorphModel, ch: &Chart, pen: &mut Pen) {
    let Some((q, _)) = m.sampled_hit() else {
        return;
    };
    let (x, y) = ch.to_screen(
        cspace::math::deg_clean(q.th1()),
        cspace::math::deg_clean(q.th2()),
    );
    pen.cross_px(x, y, 7.0, Stroke::new(pen.pal.bg, 5.0).butt());
    pen.cross_px(x, y, 7.0, Stroke::new(pen.pal.danger, 2.5).butt());
    pen.labels.keep_clear(x, y, 8.0);
    let ink = pen.pal.danger_ink;
    beside(pen, "collides", Font::new(11.0), ink, (x, y), 9.0);
}

/// A label to the right of a mark, or to its left when that side is taken.
fn beside(
    pen: &mut Pen,
    text: &str,
    font: Font,
    ink: crate::draw::Rgba,
    (x, y): (f64, f64),
    gap: f64,
) {
    pen.label(
        text,
        font,
        ink,
        &[
            (x + gap, y + 4.0, Align::Left),
            (x - gap, y + 4.0, Align::Right),
        ],
    );
}

/// The arm where the sampled path collides, dashed in the collision colour.
pub fn collision_arm(m: &MorphModel, pen: &mut Pen) {
    let Some((q, _)) = m.sampled_hit() else {
        return;
    };
    let width = (2.0 * m.thickness * pen.scale()).max(3.0);
    let joints = m.joints(q);
    pen.stroke_poly(
        &joints,
        false,
        Stroke::new(pen.pal.danger.a(0.8), width).dashed(4.0, 3.0),
    );
    let tip = joints[joints.len() - 1];
    let ink = pen.pal.danger_ink;
    pen.label_near(tip, "sampled path: collides here", Font::new(11.0), ink);
}

/// Rings around the sampled raster's pockets.
pub fn pockets(m: &MorphModel, ch: &Chart, pen: &mut Pen) {
    let g = m.grid();
    for cells in m.pockets() {
        let [i, j] = cells[0];
        let (x, y) = ch.to_screen(
            cspace::math::deg_clean(g.theta1(i)),
            cspace::math::deg_clean(g.theta2(j)),
        );
        pen.circle_px(x, y, 9.0);
        pen.s.stroke(&Stroke::new(pen.pal.bg, 4.0));
        pen.circle_px(x, y, 9.0);
        pen.s.stroke(&Stroke::new(pen.pal.amber_ink, 2.0));
        pen.labels.keep_clear(x, y, 10.0);
        let ink = pen.pal.amber_ink;
        beside(pen, "pocket", Font::bold(11.0), ink, (x, y), 12.0);
    }
}

/// The certified view's keys (they replace the sampled raster's C-obstacle and free-space keys).
pub fn keys(m: &MorphModel, p: &Proof) -> Vec<Key> {
    let mut keys = vec![
        key(
            "--cs-free",
            Mark::Fill,
            "certified free: every configuration in the cell is free",
        ),
        key("--cs-mixed", Mark::Fill, "mixed: not decided at this size"),
        key(
            "--cs-amber",
            Mark::Fill,
            "certified occupied: every configuration in the cell collides",
        ),
    ];
    if p.refined.depth > 0 {
        keys.push(key(
            "--cs-amber-muted",
            Mark::Fill,
            "decided by refinement, part free and part occupied (the magnifier shows the finer cells)",
        ));
    }
    if !p.path_deg().is_empty() {
        keys.push(key(
            "--cs-path",
            Mark::Dash,
            "a path through certified-free cells: proved free",
        ));
    }
    if m.sampled_hit().is_some() {
        keys.push(key(
            "--cs-danger",
            Mark::Line,
            "cross: where the sampled path collides between cell centres",
        ));
    }
    keys
}

/// The pocket's key, shown with or without the certificate.
pub fn pocket_key(m: &MorphModel) -> Option<Key> {
    (!m.pockets().is_empty()).then(|| {
        key(
            "--cs-amber-ink",
            Mark::Ring,
            "ring: a pocket, a few free cells apart from the rest at this resolution",
        )
    })
}
