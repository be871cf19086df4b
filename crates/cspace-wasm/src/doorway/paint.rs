//! The doorway's canvas as layers: the floor and (when free space falls apart) its components in tints, the metre
//! grid, the grown map drawn from the core's exact outlines (segments and arcs), the room, the crate with its closed
//! form, the path, the disc at start and goal, and a status line.
use cspace::doorway::{grown_outlines, Prim};
use cspace::math::TAU;
use cspace::v2;

use super::model::{DoorwayModel, Item};
use crate::draw::{key, trim_num, Align, Focus, Font, Key, Mark, Pen, Rgba, Stroke};

/// The whole room.
pub fn room(m: &DoorwayModel, pen: &mut Pen, pixels: &mut Vec<u32>) {
    status(m, pen);
    floor(m, pen, pixels);
    grid(m, pen);
    pen.role(Focus::CObstacle);
    grown(m, pen);
    pen.role(Focus::Obstacle);
    walls_and_crate(m, pen);
    pen.role(Focus::All);
    closed_form(m, pen);
    pen.role(Focus::Robot);
    path(m, pen);
    discs(m, pen);
    pen.role(Focus::All);
}

/// What the doorway's colours mean now.
pub fn legend(m: &DoorwayModel) -> Vec<Key> {
    let c = m.core();
    let mut keys = vec![key(
        "--cs-slate",
        Mark::Fill,
        "the room's walls and the crate",
    )];
    if m.hovered == Some(Item::Crate) || m.dragging() == Some(Item::Crate) {
        keys.push(key(
            "--cs-slate-hot",
            Mark::Fill,
            "the crate under the pointer",
        ));
    }
    if c.radius > 0.0 {
        keys.push(key(
            "--cs-grown",
            Mark::Fill,
            "grown map: where the disc's centre cannot go (its C-obstacles)",
        ));
        keys.push(key(
            "--cs-amber-ink",
            Mark::Line,
            "the crate's C-obstacle, with its area in closed form",
        ));
    }
    keys.push(key(
        "--cs-robot",
        Mark::Fill,
        "the disc at its start and at its goal",
    ));
    if !(c.start_free && c.goal_free) {
        keys.push(key("--cs-danger", Mark::Fill, "a disc in collision"));
    }
    if c.path_exists {
        keys.push(key(
            "--cs-path",
            Mark::Line,
            "the shortest path of the disc's centre",
        ));
    }
    if c.free_components >= 2 {
        keys.push(key(
            "--cs-tint-start",
            Mark::Fill,
            "the free component holding the start",
        ));
        keys.push(key(
            "--cs-tint-goal",
            Mark::Fill,
            "the free component holding the goal",
        ));
        if c.free_components > 2 {
            keys.push(key(
                "--cs-tint-other",
                Mark::Fill,
                "any other free component",
            ));
        }
    }
    if m.keyboard && m.selected == Item::Crate {
        keys.push(key(
            "--cs-robot",
            Mark::Ring,
            "outline: the crate the arrow keys move",
        ));
    }
    keys
}

/// The room's rectangle [x0, x1] × [y0, y1] as the current path.
fn rect(pen: &mut Pen, [x0, y0, x1, y1]: [f64; 4]) {
    pen.trace(&[v2(x0, y0), v2(x1, y0), v2(x1, y1), v2(x0, y1)], true);
}

/// The floor, then the lattice's components in tints (start's, goal's, any other) when free space is in pieces.
fn floor(m: &DoorwayModel, pen: &mut Pen, pixels: &mut Vec<u32>) {
    rect(pen, m.room.bounds);
    pen.s.fill(pen.pal.floor, false);
    let comp = m.components();
    if m.core().free_components < 2 || comp.nx == 0 || comp.ny == 0 {
        return;
    }
    pen.role(Focus::CObstacle);
    let (ls, lg) = (
        m.component_at(m.room.start).unwrap_or(0),
        m.component_at(m.room.goal).unwrap_or(0),
    );
    let (nx, ny, cell) = (comp.nx, comp.ny, comp.cell);
    let (ts, tg, to) = (
        pen.pal.tint_start.packed(),
        pen.pal.tint_goal.packed(),
        pen.pal.tint_other.packed(),
    );
    pixels.clear();
    pixels.resize(nx * ny, 0);
    for j in 0..ny {
        for i in 0..nx {
            pixels[(ny - 1 - j) * nx + i] = match comp.labels[j * nx + i] {
                0 => 0,
                l if l == ls => ts,
                l if l == lg => tg,
                _ => to,
            };
        }
    }
    // Node (i, j) stands for the cell of side `cell` centred on it; clip to the room.
    pen.s.save();
    rect(pen, m.room.bounds);
    pen.s.clip();
    let o = comp.origin;
    let (ax, ay) = pen.px(v2(o.x - 0.5 * cell, o.y + (ny as f64 - 0.5) * cell));
    let (bx, by) = pen.px(v2(o.x + (nx as f64 - 0.5) * cell, o.y - 0.5 * cell));
    pen.s.image(
        pixels,
        nx,
        ny,
        [
            (bx - ax) / nx as f64,
            0.0,
            0.0,
            (by - ay) / ny as f64,
            ax,
            ay,
        ],
    );
    pen.s.restore();
    pen.role(Focus::All);
}

/// The metre grid over the room, labelled along the bottom and the left.
fn grid(m: &DoorwayModel, pen: &mut Pen) {
    let [x0, y0, x1, y1] = m.room.bounds;
    let (g, muted) = (Stroke::new(pen.pal.grid, 1.0).butt(), pen.pal.muted);
    let font = Font::new(11.0);
    let mut gx = x0.ceil();
    while gx <= x1 + 1e-9 {
        pen.seg(v2(gx, y0), v2(gx, y1), g);
        let (a, b) = pen.px(v2(gx, y0));
        if gx + 1.0 > x1 + 1e-9 {
            pen.text_px(
                &format!("{gx} m"),
                a + 4.0,
                b + 15.0,
                font,
                muted,
                Align::Right,
            );
        } else {
            pen.text_px(&format!("{gx}"), a, b + 15.0, font, muted, Align::Center);
        }
        gx += 1.0;
    }
    let mut gy = y0.ceil();
    while gy <= y1 + 1e-9 {
        pen.seg(v2(x0, gy), v2(x1, gy), g);
        let (a, b) = pen.px(v2(x0, gy));
        pen.text_px(
            &format!("{gy}"),
            a - 6.0,
            b + 4.0,
            font,
            muted,
            Align::Right,
        );
        gy += 1.0;
    }
}

/// A closed outline of the core's boundary primitives as the current path (world arcs turn counterclockwise, which
/// is anticlockwise on the y-down canvas).
fn outline(pen: &mut Pen, prims: &[Prim]) {
    pen.s.begin_path();
    let s = pen.scale();
    for (k, p) in prims.iter().enumerate() {
        match *p {
            Prim::Seg(a, b) => {
                let ((ax, ay), (bx, by)) = (pen.px(a), pen.px(b));
                if k == 0 {
                    pen.s.move_to(ax, ay);
                }
                pen.s.line_to(bx, by);
            }
            Prim::Arc { c, rad, t0, span } => {
                let (cx, cy) = pen.px(c);
                pen.s.arc(cx, cy, rad * s, -t0, -(t0 + span.min(TAU)), true);
            }
        }
    }
    pen.s.close_path();
}

/// The grown map for radius r: the band between the room and the room shrunk by r, the crate ⊕ B_r and each wall
/// capsule, clipped to the room.
fn grown(m: &DoorwayModel, pen: &mut Pen) {
    let r = m.radius();
    if r <= 0.0 {
        return;
    }
    let outlines = grown_outlines(&m.room, r);
    let c = pen.pal.grown;
    pen.s.save();
    rect(pen, m.room.bounds);
    pen.s.clip();
    let [x0, y0, x1, y1] = m.room.bounds;
    let (lo, hi) = (
        v2(x0 + r, y0 + r),
        v2((x1 - r).max(x0 + r), (y1 - r).max(y0 + r)),
    );
    rect(pen, m.room.bounds);
    pen.extend(&[lo, v2(hi.x, lo.y), hi, v2(lo.x, hi.y)], true);
    pen.s.fill(c, true);
    for (k, o) in outlines.iter().enumerate().skip(1) {
        outline(pen, o);
        pen.s.fill(c, false);
        if k == 1 {
            pen.s.stroke(&Stroke::new(pen.pal.amber_ink, 1.0));
        }
    }
    pen.s.restore();
}

/// The room's sides, the walls and the crate in slate; the crate darker under the pointer and outlined while the
/// keyboard has it.
fn walls_and_crate(m: &DoorwayModel, pen: &mut Pen) {
    let slate = pen.pal.slate;
    rect(pen, m.room.bounds);
    pen.s.stroke(&Stroke::new(slate, 3.0).butt());
    for &(a, b) in &m.room.walls {
        pen.seg(a, b, Stroke::new(slate, 3.0).butt());
    }
    let hot = m.hovered == Some(Item::Crate) || m.dragging() == Some(Item::Crate);
    pen.trace(m.room.crate_.vertices(), true);
    pen.s
        .fill(if hot { pen.pal.slate_hot } else { slate }, false);
    if m.keyboard && m.selected == Item::Crate {
        pen.s.stroke(&Stroke::new(pen.pal.robot, 2.5));
    }
}

/// The closed form of the crate's C-obstacle, above the grown crate (below it when there is no room above).
fn closed_form(m: &DoorwayModel, pen: &mut Pen) {
    let c = m.core();
    let r = c.radius;
    let (lo, hi) = m.room.crate_.aabb();
    let centre = m.position(Item::Crate);
    let terms = format!(
        "{:.2} + {}·{:.2} + π·{}²",
        c.crate_area,
        trim_num(r, 3),
        c.crate_perimeter,
        trim_num(r, 3)
    );
    let total = format!("= {:.4} m²", c.crate_cobstacle_area);
    let (x, above) = pen.px(v2(centre.x, hi.y + r));
    let (_, below) = pen.px(v2(centre.x, lo.y - r));
    let ink = pen.pal.amber_ink;
    let font = Font::new(12.0);
    let first = pen.label(
        &terms,
        font,
        ink,
        &[
            (x, above - 23.0, Align::Center),
            (x, below + 18.0, Align::Center),
        ],
    );
    let y = first[1] + 0.8 * 12.0 + 15.0;
    pen.label(&total, font, ink, &[(x, y, Align::Center)]);
}

/// The shortest path in purple on a white casing.
fn path(m: &DoorwayModel, pen: &mut Pen) {
    let Some(p) = m.path() else { return };
    if p.points.len() < 2 {
        return;
    }
    pen.stroke_poly(&p.points, false, Stroke::new(pen.pal.bg, 6.0));
    pen.stroke_poly(&p.points, false, Stroke::new(pen.pal.path, 3.0));
}

/// The disc at start and at goal (red when in collision), ringed while the keyboard has it, and named on the side
/// away from the path.
fn discs(m: &DoorwayModel, pen: &mut Pen) {
    let c = m.core();
    let (r, s) = (c.radius, pen.scale());
    for (it, p, free) in [
        (Item::Start, m.room.start, c.start_free),
        (Item::Goal, m.room.goal, c.goal_free),
    ] {
        let (x, y) = pen.px(p);
        let hot = m.hovered == Some(it) || m.dragging() == Some(it);
        let ink: Rgba = if free { pen.pal.robot } else { pen.pal.danger };
        if r > 0.0 {
            pen.circle_px(x, y, r * s);
            pen.s.fill(ink.a(0.30), false);
            pen.s.stroke(&Stroke::new(ink, if hot { 3.0 } else { 2.0 }));
        }
        pen.circle_px(x, y, 3.5);
        pen.s.fill(ink, false);
        if m.keyboard && m.selected == it {
            pen.circle_px(x, y, r * s + 5.0);
            pen.s
                .stroke(&Stroke::new(pen.pal.ink, 1.5).dashed(4.0, 3.0));
        }
        pen.labels.keep_clear(x, y, r * s + 2.0);
        let next = m.path().and_then(|pa| match it {
            Item::Start => pa.points.get(1).copied(),
            _ => pa.points.iter().rev().nth(1).copied(),
        });
        let (above, below) = (
            (x, y - r * s - 8.0, Align::Center),
            (x, y + r * s + 16.0, Align::Center),
        );
        let at = if next.is_some_and(|q| q.y > p.y) {
            [below, above]
        } else {
            [above, below]
        };
        let font = if hot {
            Font::bold(12.0)
        } else {
            Font::new(12.0)
        };
        let ink = pen.pal.ink;
        pen.label(it.name(), font, ink, &at);
    }
}

/// The status line above the room: the path's length, or why there is none (the first wording that fits).
fn status(m: &DoorwayModel, pen: &mut Pen) {
    let c = m.core();
    let (texts, ink) = if c.path_exists {
        let t = format!(
            "Path: {:.3} m, drawn in purple",
            c.path_length.unwrap_or(0.0)
        );
        (vec![t], pen.pal.path_ink)
    } else {
        let why = match (c.start_free, c.goal_free) {
            (false, false) => vec!["No path: start and goal are both in collision".to_string()],
            (false, true) => vec!["No path: the start is in collision".to_string()],
            (true, false) => vec!["No path: the goal is in collision".to_string()],
            (true, true) => vec![
                format!(
                    "No path: start and goal lie in different components ({})",
                    c.free_components
                ),
                format!(
                    "No path: start and goal in different components ({})",
                    c.free_components
                ),
                "No path: start and goal are not connected".to_string(),
            ],
        };
        (why, pen.pal.danger_ink)
    };
    let room = pen.view.w - 12.0;
    let fits = |pen: &mut Pen, t: &str, f: Font| pen.s.measure(t, f) <= room;
    let (text, font) = [Font::bold(13.0), Font::bold(11.0)]
        .iter()
        .flat_map(|&f| texts.iter().map(move |t| (t, f)))
        .find(|&(t, f)| fits(pen, t, f))
        .unwrap_or((&texts[texts.len() - 1], Font::bold(11.0)));
    let (_, top) = pen.px(v2(0.0, m.room.bounds[3]));
    let w = pen.view.w;
    pen.pin(text, font, ink, (w / 2.0, top - 10.0, Align::Center));
}
