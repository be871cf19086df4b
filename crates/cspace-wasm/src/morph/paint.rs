//! The Morph's two canvases as short layers over a [`Pen`]: the workspace (grid, reach, obstacles, arm) and the
//! torus chart (cells, frame, query ends, q). Painters read the model; they never build a readout.
use cspace::math::TAU;
use cspace::raster::TorusGrid;
use cspace::v2;

use super::model::{Grab, MorphModel};
use super::paint_certify as certified;
use super::paint_plan as planned;
use crate::draw::cells::{chart_image_map, CellColours, Cells, Tints};
use crate::draw::glued::GluedView;
use crate::draw::grid::{chart_frame, metre_grid};
use crate::draw::workbench;
use crate::draw::{key, Align, Chart, Focus, Font, Key, Mark, Pen, Stroke};

/// The workspace: grid, reach annulus, obstacles, the ghost arm at the hovered configuration, the arm, and a
/// collision said in words as well as in colour.
pub fn workspace(m: &MorphModel, pen: &mut Pen) {
    metre_grid(pen, 0.5, false);
    pen.caption("grid: 0.5 m");
    workbench::collision_banner(pen, &m.scene, &m.contacts(m.q));
    reach(m, pen);
    obstacles_and_arm(m, pen);
    certified::collision_arm(m, pen);
    pen.role(Focus::All);
}

/// What the Morph's colours mean now.
pub fn legend(m: &MorphModel, torus_shown: bool) -> Vec<Key> {
    let mut keys = vec![
        key("--cs-slate", Mark::Fill, "block (a workspace obstacle)"),
        key(
            "--cs-robot",
            Mark::Line,
            "the arm Reach; on the chart, its configuration q",
        ),
        workbench::base_key(),
    ];
    let highlight = highlighted(m).is_some();
    if highlight {
        keys.push(workbench::hot_block_key());
    }
    if !m.contacts(m.q).is_empty() {
        keys.push(key(
            "--cs-danger",
            Mark::Line,
            "a link in collision; q inside the C-obstacle",
        ));
    }
    if let Some(h) = m.hover {
        let (c, text) = if m.contacts(h).is_empty() {
            (
                "--cs-robot",
                "dashed: the arm at the cell under the pointer (free)",
            )
        } else {
            (
                "--cs-danger",
                "dashed: the arm at the cell under the pointer (in collision)",
            )
        };
        keys.push(key(c, Mark::Dash, text));
    }
    if m.keyboard {
        keys.push(workbench::picked_block_key());
    }
    let proof = certified::showing(m);
    match proof {
        Some(p) => keys.extend(certified::keys(m, p)),
        None => keys.push(key(
            "--cs-amber",
            Mark::Fill,
            "C-obstacle: every (θ1, θ2) at which the arm meets a block",
        )),
    }
    if highlight && proof.is_none() {
        keys.push(key(
            "--cs-amber-hot",
            Mark::Fill,
            "the C-obstacle of the block under the pointer",
        ));
    }
    keys.extend(edge_test_keys(m));
    if proof.is_none() {
        keys.extend(free_keys(m));
    }
    keys.extend(certified::pocket_key(m));
    keys.extend(planned::keys(m));
    if m.scene.query.is_some() {
        keys.push(key("--cs-start", Mark::Dot, "start"));
        keys.push(key("--cs-goal", Mark::Dot, "goal"));
    }
    if m.path().is_some() {
        keys.push(key(
            "--cs-ink",
            Mark::Line,
            "a shortest path over free cells from start to goal (an arrowhead where it leaves by a glued edge)",
        ));
    }
    if m.chart_pick != super::model::ChartItem::Q {
        keys.push(key(
            "--cs-amber-ink",
            Mark::Ring,
            "ring: the end of the query the chart's arrow keys move",
        ));
    }
    keys.push(key(
        "--cs-seam",
        Mark::Line,
        "chevrons: edges glued together (the chart is a torus)",
    ));
    keys.extend(torus_keys(torus_shown));
    keys
}

/// With the buried preset: the cells a naive edge-crossing test gets wrong.
fn edge_test_keys(m: &MorphModel) -> Option<Key> {
    m.misses().map(|_| {
        key(
            "--cs-ink",
            Mark::Fill,
            "C-obstacle cells an edge-crossing test calls free: a block wholly inside a link, no edge crossed",
        )
    })
}

/// With the torus panel: its dashed glued edges, and which circle is which.
fn torus_keys(shown: bool) -> Option<Key> {
    shown.then(|| {
        key(
            "--cs-ink",
            Mark::Dash,
            "on the torus, dashed: the chart's edges, glued (θ1 runs around the axis, θ2 around the tube)",
        )
    })
}

/// The free space's keys: one fill, or one tint per kind of component when it falls in pieces.
fn free_keys(m: &MorphModel) -> Vec<Key> {
    let n = m.free_components().count();
    if n < 2 {
        return vec![key("--cs-free", Mark::Fill, "free configurations")];
    }
    let mut keys = match m.scene.query {
        Some(_) => vec![
            key(
                "--cs-tint-start",
                Mark::Fill,
                "the free component holding the start",
            ),
            key(
                "--cs-tint-goal",
                Mark::Fill,
                "the free component holding the goal",
            ),
        ],
        None => vec![
            key("--cs-tint-start", Mark::Fill, "one free component"),
            key("--cs-tint-goal", Mark::Fill, "another free component"),
        ],
    };
    if n > 2 {
        keys.push(key(
            "--cs-tint-other",
            Mark::Fill,
            "any other free component",
        ));
    }
    keys
}

/// The obstacle under the pointer or being dragged.
fn highlighted(m: &MorphModel) -> Option<usize> {
    m.hovered_obstacle.or(match m.grab {
        Grab::Obstacle(k, _) => Some(k),
        _ => None,
    })
}

/// The annulus the tip can reach, lightly filled, its outer circle dashed.
fn reach(m: &MorphModel, pen: &mut Pen) {
    let ls = m.scene.arm.lengths();
    let (outer, inner) = (
        m.scene.arm.reach(),
        (ls[0] - ls[1..].iter().sum::<f64>()).abs(),
    );
    pen.role(Focus::Robot);
    let s = pen.scale();
    let (cx, cy) = pen.px(v2(0.0, 0.0));
    pen.s.begin_path();
    pen.s.arc(cx, cy, outer * s, 0.0, TAU, false);
    pen.s.move_to(cx + inner * s, cy);
    pen.s.arc(cx, cy, inner * s, 0.0, TAU, false);
    pen.s.fill(pen.pal.robot.a(0.06), true);
    pen.circle_px(cx, cy, outer * s);
    pen.s
        .stroke(&Stroke::new(pen.pal.robot.a(0.35), 1.0).dashed(3.0, 4.0));
}

/// The obstacles (the hovered or dragged one darker, the picked one ringed while the keyboard has the canvas) and
/// the arm with its ghost at the hovered configuration.
fn obstacles_and_arm(m: &MorphModel, pen: &mut Pen) {
    let ringed = m.keyboard.then_some(m.pick);
    workbench::obstacles(pen, &m.scene, highlighted(m), ringed);
    let width = (2.0 * m.thickness * pen.scale()).max(3.0);
    let ghost = m.hover.map(|h| (m.joints(h), !m.contacts(h).is_empty()));
    let colliding: Vec<usize> = m.contacts(m.q).iter().map(|c| c.0).collect();
    let ghost = ghost.as_ref().map(|(j, hits)| (j.as_slice(), *hits));
    workbench::arm(pen, &m.joints(m.q), &colliding, width, ghost);
    workbench::obstacle_names(pen, &m.scene);
}

/// The chart: the raster (one pixel per cell), its frame and glued edges, start and goal, q and the hover.
pub fn chart(m: &MorphModel, ch: &Chart, pen: &mut Pen, pixels: &mut Cells) {
    cells(m, ch, pen, pixels);
    chart_frame(pen, ch);
    if let Some(p) = certified::showing(m) {
        certified::lens(m, p, ch, pen);
    }
    certified::pockets(m, ch, pen);
    pen.role(Focus::Robot);
    torus_path(m, ch, pen);
    certified::certified_path(m, ch, pen);
    certified::sampled_collision(m, ch, pen);
    planned::marks(m, ch, pen);
    query_ends(m, ch, pen);
    marker(m, ch, pen);
    pen.role(Focus::All);
}

/// The raster's cells: amber where QO is (the hovered or dragged obstacle's own cells darker), muted when a term
/// focuses another role.
fn cells(m: &MorphModel, ch: &Chart, pen: &mut Pen, cells: &mut Cells) {
    let g = m.grid();
    // A certificate for an older scene is drawn faded until the new one holds.
    let stale = certified::showing(m).is_some() && m.certify.stale();
    pen.s.set_alpha(if stale { 0.45 } else { 1.0 });
    let px = raster_pixels(m, pen, cells);
    pen.s.image(px, g.n2, g.n1, chart_image_map(ch, g.n1, g.n2));
    pen.s.set_alpha(1.0);
}

/// The raster's colours, one pixel a cell (rows θ1, columns θ2): what the chart shows and the torus wears.
fn raster_pixels<'c>(m: &MorphModel, pen: &Pen, cells: &'c mut Cells) -> &'c [u32] {
    if let Some(p) = certified::showing(m) {
        return certified::cell_pixels(p, pen, cells);
    }
    let muted = pen.focus != Focus::All && pen.focus != Focus::CObstacle;
    let colours = CellColours::of(pen);
    let hl = highlighted(m).and_then(|k| m.raster().obstacle_grid(k));
    cells.paint(m.raster().combined(), hl, colours, tints(m, pen, muted));
    if let Some(misses) = m.misses() {
        cells.overlay(misses, if muted { pen.pal.muted } else { pen.pal.ink });
    }
    planned::overlay(m, pen, cells);
    cells.pixels()
}

/// The glued torus (§3.2.2): the raster on the surface (unless a WebGL2 layer under the canvas draws it), the
/// glued edges, the path, the query's ends, q and the hovered cell, each drawn where it faces the viewer.
pub fn torus(m: &MorphModel, v: &GluedView, pen: &mut Pen, cells: &mut Cells, surface: bool) {
    if surface {
        let g = m.grid();
        let px = raster_pixels(m, pen, cells);
        v.paint_surface(pen, px, g.n1, g.n2);
    }
    v.paint_outline(pen);
    seams(v, pen);
    pen.role(Focus::Robot);
    if let Some(path) = m.path() {
        let g = m.grid();
        let uv: Vec<(f64, f64)> = path
            .cells
            .iter()
            .map(|&[i, j]| cspace::glued::chart_uv(g.theta1(i), g.theta2(j)))
            .collect();
        for run in v.visible_runs(&uv) {
            pen.trace_px(&run, false);
            pen.s.stroke(&Stroke::new(pen.pal.ink, 2.0));
        }
    }
    torus_points(m, v, pen);
    pen.role(Focus::All);
    pen.caption(&format!(
        "θ1 around the axis · θ2 around the tube · dashed: the glued edges · {}",
        stage(v.roll)
    ));
}

/// The roll in words.
fn stage(roll: f64) -> &'static str {
    match cspace::glued::stage(roll) {
        "square" => "the square chart",
        "cylinder" => "a cylinder",
        "torus" => "the torus",
        _ if roll < 1.0 => "gluing θ2's edges",
        _ => "gluing θ1's edges",
    }
}

/// The chart's edges on the surface, dashed: where the square was cut open (they close up as it rolls).
fn seams(v: &crate::draw::glued::GluedView, pen: &mut Pen) {
    let st = Stroke::new(pen.pal.ink, 1.3).dashed(5.0, 4.0);
    for run in v.seams() {
        pen.trace_px(run, false);
        pen.s.stroke(&st);
    }
}

/// The query's ends, q and the hovered cell on the torus; a point hidden behind the surface is a dashed ring.
fn torus_points(m: &MorphModel, v: &crate::draw::glued::GluedView, pen: &mut Pen) {
    let g = m.grid();
    let centre = |t: cspace::T2| {
        let (i, j) = g.nearest_cell(t);
        (g.theta1(i), g.theta2(j))
    };
    let dot =
        |pen: &mut Pen, (t1, t2): (f64, f64), r: f64, c: crate::draw::Rgba, label: Option<&str>| {
            let (x, y, _) = v.project_angles(t1, t2);
            pen.circle_px(x, y, r);
            if v.visible(t1, t2) {
                pen.s.fill(c, false);
                pen.s.stroke(&Stroke::new(pen.pal.bg, 1.5));
            } else {
                pen.s.stroke(&Stroke::new(c, 1.5).dashed(3.0, 2.0));
            }
            pen.labels.keep_clear(x, y, r + 2.0);
            if let Some(t) = label {
                let ink = pen.pal.ink;
                pen.label(
                    t,
                    Font::new(11.0),
                    ink,
                    &[
                        (x + 8.0, y - 6.0, Align::Left),
                        (x - 8.0, y - 6.0, Align::Right),
                    ],
                );
            }
        };
    if let Some(q) = m.scene.query {
        dot(pen, centre(q.start), 5.0, pen.pal.start, Some("start"));
        dot(pen, centre(q.goal), 5.0, pen.pal.goal, Some("goal"));
    }
    let c = if m.contacts(m.q).is_empty() {
        pen.pal.robot
    } else {
        pen.pal.danger
    };
    dot(pen, centre(m.q), 4.5, c, None);
    if let Some(h) = m.hover {
        let (x, y, _) = v.project_angles(h.th1(), h.th2());
        pen.circle_px(x, y, 5.0);
        pen.s.stroke(&Stroke::new(pen.pal.ink, 1.0));
    }
}

/// When free space falls in pieces, each piece in a tint: the start's, the goal's, any other (the legend names
/// them). Without a query the first two pieces take the first two tints.
fn tints<'a>(m: &'a MorphModel, pen: &Pen, muted: bool) -> Option<Tints<'a>> {
    let free = m.free_components();
    if free.count() < 2 {
        return None;
    }
    let p = pen.pal;
    let colours = if muted {
        [p.free_muted; 3]
    } else {
        [p.tint_start, p.tint_goal, p.tint_other]
    };
    let (start, goal) = match m.scene.query {
        Some(q) => {
            let g = m.grid();
            let at = |t| {
                let (i, j) = g.nearest_cell(t);
                free.label_at(i, j)
            };
            (at(q.start), at(q.goal))
        }
        None => (Some(0), Some(1)),
    };
    Some(Tints {
        components: free,
        start,
        goal,
        colours,
    })
}

/// The shortest path through cell centres, merged into straight runs; where it crosses a glued edge it is drawn to
/// that edge with an arrowhead and goes on from the opposite edge (the same place on the torus).
fn torus_path(m: &MorphModel, ch: &Chart, pen: &mut Pen) {
    let Some(path) = m.path() else { return };
    let g = m.grid();
    let pieces = path_pieces(g, &path.cells);
    // Ink, not the doorway's violet: on the chart the path must stand apart from the arm's blue for every reader.
    let (c, halo) = (pen.pal.ink, pen.pal.bg);
    for piece in &pieces {
        let px: Vec<(f64, f64)> = piece.iter().map(|&(a, b)| ch.to_screen(a, b)).collect();
        pen.trace_px(&px, false);
        pen.s.stroke(&Stroke::new(halo, 4.5));
        pen.trace_px(&px, false);
        pen.s.stroke(&Stroke::new(c, 2.0));
    }
    // An arrowhead on the edge it leaves by, and one just inside the edge it comes back through.
    for w in pieces.windows(2) {
        let (exit, before) = (w[0][w[0].len() - 1], w[0][w[0].len().saturating_sub(2)]);
        pen.arrow_head_px(
            ch.to_screen(before.0, before.1),
            ch.to_screen(exit.0, exit.1),
            c,
            7.0,
        );
        let (entry, next) = (
            ch.to_screen(w[1][0].0, w[1][0].1),
            ch.to_screen(w[1][1].0, w[1][1].1),
        );
        let len = ((next.0 - entry.0).hypot(next.1 - entry.1)).max(1e-9);
        let step = 9.0_f64.min(len);
        let tip = (
            entry.0 + (next.0 - entry.0) / len * step,
            entry.1 + (next.1 - entry.1) / len * step,
        );
        pen.arrow_head_px(entry, tip, c, 7.0);
    }
}

/// A path of cells as pieces of chart polyline in degrees, split where a move crosses a glued edge (each piece
/// ends on the edge it leaves by and the next starts on the edge opposite), with straight runs merged.
pub fn path_pieces(g: TorusGrid, cells: &[[usize; 2]]) -> Vec<Vec<(f64, f64)>> {
    let deg = |c: [usize; 2]| {
        (
            cspace::math::deg_clean(g.theta1(c[0])),
            cspace::math::deg_clean(g.theta2(c[1])),
        )
    };
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut piece = match cells.first() {
        Some(&c) => vec![deg(c)],
        None => return pieces,
    };
    for s in cells.windows(2) {
        let (a, b) = (deg(s[0]), deg(s[1]));
        let wrap1 = s[0][0].abs_diff(s[1][0]) > 1;
        let wrap2 = s[0][1].abs_diff(s[1][1]) > 1;
        if wrap1 || wrap2 {
            // Leaving toward +180° when the move goes to index 0, toward −180° when it leaves index 0.
            let out = |wrap: bool, from: usize, v: f64| {
                if !wrap {
                    v
                } else if from == 0 {
                    -180.0
                } else {
                    180.0
                }
            };
            let exit = (out(wrap1, s[0][0], a.0), out(wrap2, s[0][1], a.1));
            let entry = (
                if wrap1 { -exit.0 } else { b.0 },
                if wrap2 { -exit.1 } else { b.1 },
            );
            push_point(&mut piece, exit);
            pieces.push(core::mem::replace(&mut piece, vec![entry]));
        }
        push_point(&mut piece, b);
    }
    pieces.push(piece);
    pieces.retain(|p| p.len() > 1);
    pieces
}

/// Appends p to a polyline, replacing the last point when the last two and p are on one axis-parallel line.
fn push_point(piece: &mut Vec<(f64, f64)>, p: (f64, f64)) {
    let n = piece.len();
    if n >= 2 {
        let (a, b) = (piece[n - 2], piece[n - 1]);
        let same_line = (a.0 == b.0 && b.0 == p.0) || (a.1 == b.1 && b.1 == p.1);
        if same_line {
            piece[n - 1] = p;
            return;
        }
    }
    if piece.last() != Some(&p) {
        piece.push(p);
    }
}

/// The query's start and goal cells, named.
fn query_ends(m: &MorphModel, ch: &Chart, pen: &mut Pen) {
    let Some(q) = m.scene.query else { return };
    let g = m.grid();
    for (t, name, c) in [
        (q.start, "start", pen.pal.start),
        (q.goal, "goal", pen.pal.goal),
    ] {
        let (i, j) = g.nearest_cell(t);
        let (x, y) = ch.to_screen(
            cspace::math::deg_clean(g.theta1(i)),
            cspace::math::deg_clean(g.theta2(j)),
        );
        pen.circle_px(x, y, 6.0);
        pen.s.fill(c, false);
        if m.chart_pick.name() == name {
            pen.circle_px(x, y, 9.5);
            pen.s.stroke(&Stroke::new(pen.pal.amber_ink, 2.0));
        }
        pen.labels.keep_clear(x, y, 9.5);
        let ink = pen.pal.ink;
        pen.label(
            name,
            Font::new(11.0),
            ink,
            &[
                (x + 8.0, y - 6.0, Align::Left),
                (x - 8.0, y - 6.0, Align::Right),
                (x + 8.0, y + 14.0, Align::Left),
            ],
        );
    }
}

/// q as a cross and a dot; the hovered cell as a ring.
fn marker(m: &MorphModel, ch: &Chart, pen: &mut Pen) {
    let deg = cspace::math::deg_clean;
    let (x, y) = ch.to_screen(deg(m.q.th1()), deg(m.q.th2()));
    let c = if m.contacts(m.q).is_empty() {
        pen.pal.robot
    } else {
        pen.pal.danger
    };
    pen.cross_px(x, y, 9.0, Stroke::new(c, 1.0).butt());
    pen.circle_px(x, y, 4.5);
    pen.s.fill(c, false);
    pen.s.stroke(&Stroke::new(pen.pal.bg, 1.5));
    pen.labels.keep_clear(x, y, 6.0);
    if let Some(h) = m.hover {
        let (hx, hy) = ch.to_screen(deg(h.th1()), deg(h.th2()));
        pen.circle_px(hx, hy, 5.0);
        pen.s.stroke(&Stroke::new(pen.pal.ink, 1.0));
    }
}
