//! The T³ widget's three canvases as short layers over a [`Pen`]: the workspace (grid, obstacles, the three-link
//! arm), the K θ3-slices as torus charts side by side, and the stacked oblique view of T³ with the arm's slice
//! strong. Painters read the model; they never build a readout.
use cspace::math::{deg_clean, rad, PI, TAU};
use cspace::raster::{cell_angle, BitGrid};
use cspace::{v2, Vec2};

use super::model::{Grab, SlicesModel, STACK};
use crate::draw::cells::{chart_image_map, CellColours, Cells};
use crate::draw::grid::{chart_frame, metre_grid};
use crate::draw::text::fmt_num;
use crate::draw::view::Oblique;
use crate::draw::workbench;
use crate::draw::{key, Align, Chart, Focus, Font, Key, Mark, Pen, Rgba, Stroke};

/// The stacked view is seen from this elevation, degrees.
pub const ELEVATION_DEG: f64 = 24.0;

/// Where the K slice charts sit on their canvas: a grid of `columns`, each chart with room above for its title.
#[derive(Debug, Clone, PartialEq)]
pub struct SliceLayout {
    pub columns: usize,
    pub charts: Vec<Chart>,
}

impl SliceLayout {
    /// As many charts per row as fit at about 220 px each (at least one, at most K).
    pub fn new(w: f64, h: f64, k: usize) -> SliceLayout {
        let k = k.max(1);
        let columns = ((w / 220.0).floor() as usize).clamp(1, k);
        let rows = k.div_ceil(columns);
        let (cw, ch) = (w / columns as f64, h / rows as f64);
        let charts = (0..k)
            .map(|s| {
                let mut c = Chart::new(cw, ch - 18.0);
                c.left += (s % columns) as f64 * cw;
                c.top += 18.0 + (s / columns) as f64 * ch;
                c.w = w;
                c.h = h;
                c
            })
            .collect();
        SliceLayout { columns, charts }
    }
    /// The slice chart under a CSS-pixel point and the configuration (degrees) there.
    pub fn at(&self, x: f64, y: f64) -> Option<(usize, (f64, f64))> {
        self.charts
            .iter()
            .enumerate()
            .find_map(|(s, c)| c.to_deg(x, y).map(|d| (s, d)))
    }
}

/// The workspace: grid, obstacles, the ghost arm at the hovered configuration, the arm, and a collision said in
/// words as well as in colour.
pub fn workspace(m: &SlicesModel, pen: &mut Pen) {
    metre_grid(pen, 0.5, false);
    pen.caption("grid: 0.5 m");
    workbench::collision_banner(pen, &m.scene, &m.contacts(m.q));
    obstacles_and_arm(m, pen);
    pen.role(Focus::All);
}

fn hot(m: &SlicesModel) -> Option<usize> {
    m.hovered_obstacle.or(match m.grab {
        Grab::Obstacle(k, _) => Some(k),
        _ => None,
    })
}

/// The obstacles (the picked one ringed while the keyboard has the canvas) and the three-link arm with its ghost.
fn obstacles_and_arm(m: &SlicesModel, pen: &mut Pen) {
    let ringed = (m.keyboard == Some(0)).then_some(m.pick);
    workbench::obstacles(pen, &m.scene, hot(m), ringed);
    let width = (2.0 * m.scene.arm.radius() * pen.scale()).max(3.0);
    let ghost = m.hover.map(|h| (m.joints(h), !m.contacts(h).is_empty()));
    let ghost = ghost.as_ref().map(|(j, hits)| (j.as_slice(), *hits));
    let colliding: Vec<usize> = m.contacts(m.q).iter().map(|c| c.0).collect();
    workbench::arm(pen, &m.joints(m.q), &colliding, width, ghost);
    workbench::obstacle_names(pen, &m.scene);
}

/// The K slices side by side: each a torus chart of (θ1, θ2) at its θ3, titled, the one holding the arm's θ3
/// framed in the arm's colour with q on it; on the others q's (θ1, θ2) as a hollow ring.
pub fn slices(m: &SlicesModel, layout: &SliceLayout, pen: &mut Pen, cells: &mut Cells) {
    let n = m.n();
    let colours = CellColours::of(pen);
    for (s, ch) in layout.charts.iter().enumerate() {
        let Some(g) = m.slice_grid(s) else { continue };
        let px = cells.paint(g, None, colours, None);
        pen.s.image(px, n, n, chart_image_map(ch, n, n));
        chart_frame(pen, ch);
        let t3 = deg_clean(m.slice_theta3(s));
        let here = m.on_slice() == Some(s);
        let title = format!("θ3 = {}°", fmt_num(t3, 0));
        let (ink, font) = (pen.pal.ink, Font::bold(12.0));
        pen.label(
            &title,
            font,
            ink,
            &[(ch.left + ch.size / 2.0, ch.top - 6.0, Align::Center)],
        );
        if here {
            let (x0, y0, z) = (ch.left - 2.5, ch.top - 2.5, ch.size + 5.0);
            pen.trace_px(
                &[(x0, y0), (x0 + z, y0), (x0 + z, y0 + z), (x0, y0 + z)],
                true,
            );
            pen.s.stroke(&Stroke::new(pen.pal.robot, 2.0));
        }
        marker(m, ch, pen, here);
        hover_ring(m, ch, pen, s);
    }
    pen.role(Focus::All);
}

/// q on a slice chart: a cross and a dot on the arm's own slice, a hollow ring on the others.
fn marker(m: &SlicesModel, ch: &Chart, pen: &mut Pen, here: bool) {
    pen.role(Focus::Robot);
    let (x, y) = ch.to_screen(deg_clean(m.q[0]), deg_clean(m.q[1]));
    let c = if m.contacts(m.q).is_empty() {
        pen.pal.robot
    } else {
        pen.pal.danger
    };
    if here {
        pen.cross_px(x, y, 9.0, Stroke::new(c, 1.0).butt());
        pen.circle_px(x, y, 4.5);
        pen.s.fill(c, false);
        pen.s.stroke(&Stroke::new(pen.pal.bg, 1.5));
    } else {
        pen.circle_px(x, y, 4.5);
        pen.s.stroke(&Stroke::new(pen.pal.robot, 1.5));
    }
    pen.labels.keep_clear(x, y, 6.0);
}

fn hover_ring(m: &SlicesModel, ch: &Chart, pen: &mut Pen, s: usize) {
    let Some(h) = m.hover else { return };
    if m.cell_of(h[2]) != m.slice_k(s) {
        return;
    }
    let (x, y) = ch.to_screen(deg_clean(h[0]), deg_clean(h[1]));
    pen.circle_px(x, y, 5.0);
    pen.s.stroke(&Stroke::new(pen.pal.ink, 1.0));
}

/// The stacked view's projection for a canvas: the (θ1, θ2) square as the footprint, θ3 up.
pub fn oblique(m: &SlicesModel, w: f64, h: f64) -> Oblique {
    let corners = [v2(-PI, -PI), v2(PI, -PI), v2(PI, PI), v2(-PI, PI)];
    Oblique::fit(
        corners.into_iter(),
        rad(m.yaw_deg),
        rad(ELEVATION_DEG),
        w,
        h,
    )
}

/// The stacked view: [`STACK`] slices of T³ from θ3 = −180° up, the C-obstacle translucent in each, the arm's own
/// slice strong and framed, q as a point of T³, and the θ3 axis with its ticks.
pub fn stack(m: &SlicesModel, pen: &mut Pen, cells: &mut Cells) {
    pen.caption(&format!("{STACK} slices, 20° apart · drag to turn"));
    let ob = oblique(m, pen.view.w, pen.view.h);
    let n = m.n();
    let kq = m.cell_of(m.q[2]);
    let mut ks: Vec<usize> = (0..STACK).map(|s| s * n / STACK).collect();
    if !ks.contains(&kq) {
        ks.push(kq);
        ks.sort_unstable();
    }
    // Bottom to top: the faint slices below the arm's, their outlines in one stroke, the arm's slice, then the
    // faint ones above it and theirs.
    let colours = CellColours::of(pen);
    let split = ks.partition_point(|&k| k < kq);
    for (layer, strong) in [
        (&ks[..split], false),
        (&ks[split..=split], true),
        (&ks[split + 1..], false),
    ] {
        for &k in layer {
            if let Some(g) = m.slice_at(k) {
                stack_slice(pen, cells, &ob, (n, k, g), colours, strong);
            }
        }
        let t3s: Vec<f64> = layer.iter().map(|&k| cell_angle(n, k)).collect();
        stack_frames(pen, &ob, &t3s, strong);
    }
    stack_axis(pen, &ob);
    pen.role(Focus::Robot);
    let (x, y) = ob.project(v2(m.q[0], m.q[1]), m.q[2]);
    let c = if m.contacts(m.q).is_empty() {
        pen.pal.robot
    } else {
        pen.pal.danger
    };
    pen.circle_px(x, y, 4.5);
    pen.s.fill(c, false);
    pen.s.stroke(&Stroke::new(pen.pal.bg, 1.5));
    pen.labels.keep_clear(x, y, 6.0);
    pen.role(Focus::All);
}

/// The affine map that draws an n × n pixel image of a slice (x = θ2 column, y = θ1 row) onto the stack's slice at
/// height θ3.
fn stack_image_map(ob: &Oblique, n: usize, t3: f64) -> [f64; 6] {
    let d = TAU / n as f64;
    let o = ob.project(v2(-PI, -PI), t3);
    let e1 = ob.project(v2(-PI + d, -PI), t3);
    let e2 = ob.project(v2(-PI, -PI + d), t3);
    [e2.0 - o.0, e2.1 - o.1, e1.0 - o.0, e1.1 - o.1, o.0, o.1]
}

/// One slice's cells in the stack (slice k of n, grid g): faint, at half the resolution (a thin band on screen looks
/// the same for a quarter of the upload), or strong for the arm's slice.
fn stack_slice(
    pen: &mut Pen,
    cells: &mut Cells,
    ob: &Oblique,
    (n, k, g): (usize, usize, &BitGrid),
    colours: CellColours,
    strong: bool,
) {
    let c = CellColours {
        occupied: colours.occupied.a(if strong { 0.9 } else { 0.22 }),
        free: if strong {
            colours.free.a(0.9)
        } else {
            Rgba(0, 0, 0, 0)
        },
        hot: colours.occupied,
    };
    let t3 = cell_angle(n, k);
    match (!strong)
        .then(|| cells.paint_halved(g, c.occupied))
        .flatten()
    {
        Some((px, w, h)) => pen.s.image(px, w, h, stack_image_map(ob, w, t3)),
        None => {
            let px = cells.paint(g, None, c, None);
            pen.s.image(px, n, n, stack_image_map(ob, n, t3));
        }
    }
}

/// The outlines of slices at the heights `t3s` in one stroke: faint, or in the arm's colour for the arm's slice.
fn stack_frames(pen: &mut Pen, ob: &Oblique, t3s: &[f64], strong: bool) {
    if t3s.is_empty() {
        return;
    }
    pen.s.begin_path();
    for &t3 in t3s {
        let px: Vec<(f64, f64)> = [v2(-PI, -PI), v2(PI, -PI), v2(PI, PI), v2(-PI, PI)]
            .iter()
            .map(|&p| ob.project(p, t3))
            .collect();
        pen.extend_px(&px, true);
    }
    let st = if strong {
        Stroke::new(pen.pal.robot, 2.0)
    } else {
        Stroke::new(pen.pal.ink.a(0.25), 1.0)
    };
    pen.s.stroke(&st);
}

/// The θ3 axis at the footprint's (−180°, −180°) corner with ticks every 90°, and the names of the base axes.
fn stack_axis(pen: &mut Pen, ob: &Oblique) {
    let ink = pen.pal.ink;
    let corner = v2(-PI, -PI);
    let (a0, a1) = (ob.project(corner, -PI), ob.project(corner, PI));
    pen.seg_px(a0, a1, Stroke::new(ink, 1.2));
    for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
        let (x, y) = ob.project(corner, rad(d));
        pen.seg_px((x - 4.0, y), (x, y), Stroke::new(ink, 1.2));
        pen.label(
            &format!("{}°", fmt_num(d, 0)),
            Font::new(11.0),
            ink,
            &[
                (x - 6.0, y + 4.0, Align::Right),
                (x + 6.0, y + 4.0, Align::Left),
            ],
        );
    }
    pen.label(
        "θ3 ↑",
        Font::new(11.0),
        ink,
        &[(a1.0, a1.1 - 8.0, Align::Center)],
    );
    // The base axes' names beside the middle of the bottom slice's edges from the θ3 axis.
    let mid = |p: Vec2| ob.project(p, -PI);
    for (a, b, name) in [
        (v2(-PI, -PI), v2(PI, -PI), "θ1"),
        (v2(-PI, -PI), v2(-PI, PI), "θ2"),
    ] {
        let (pa, pb) = (mid(a), mid(b));
        let (x, y) = ((pa.0 + pb.0) / 2.0, (pa.1 + pb.1) / 2.0);
        let muted = pen.pal.muted;
        pen.label(
            name,
            Font::new(11.0),
            muted,
            &[
                (x, y + 16.0, Align::Center),
                (x - 10.0, y + 12.0, Align::Right),
                (x + 10.0, y + 12.0, Align::Left),
            ],
        );
    }
}

/// What the colours mean now.
pub fn legend(m: &SlicesModel) -> Vec<Key> {
    let mut keys = vec![
        key("--cs-slate", Mark::Fill, "block (a workspace obstacle)"),
        key(
            "--cs-robot",
            Mark::Line,
            "the three-link arm; on the charts, its configuration q and its θ3-slice",
        ),
        workbench::base_key(),
    ];
    if hot(m).is_some() {
        keys.push(workbench::hot_block_key());
    }
    let colliding = !m.contacts(m.q).is_empty();
    let hover_hits = m.hover.is_some_and(|h| !m.contacts(h).is_empty());
    if colliding || hover_hits {
        keys.push(key(
            "--cs-danger",
            Mark::Line,
            "a link in collision; q inside the C-obstacle",
        ));
    }
    if m.hover.is_some() {
        keys.push(key(
            "--cs-robot",
            Mark::Dash,
            "dashed: the arm at the cell under the pointer",
        ));
    }
    if m.keyboard == Some(0) {
        keys.push(workbench::picked_block_key());
    }
    keys.push(key(
        "--cs-amber",
        Mark::Fill,
        "C-obstacle: every (θ1, θ2, θ3) at which the arm meets a block",
    ));
    keys.push(key("--cs-free", Mark::Fill, "free configurations"));
    keys.push(key(
        "--cs-seam",
        Mark::Line,
        "chevrons: edges glued together (each slice is a torus)",
    ));
    keys
}
