//! The four-bar's three panels: the mechanism in its workspace, the (θ2, θ4) chart with the C-space curve (each
//! circuit its colour, the block's arcs in the C-obstacle's amber, the toggles marked), and that chart glued into
//! the torus (§3.2.2), where a circuit goes round the tube or does not.
use cspace::glued::chart_uv;
use cspace::linkage::Config;
use cspace::math::deg;
use cspace::{v2, Vec2};

use super::model::{LinkageModel, Piece, BLOCK_HALF};
use crate::draw::glued::GluedView;
use crate::draw::grid::{chart_frame_named, metre_grid};
use crate::draw::legend::{key, Key, Mark};
use crate::draw::surface::{Align, Font, Stroke};
use crate::draw::view::Chart;
use crate::draw::{Pen, Rgba};

/// The colour of circuit c (two circuits at most).
fn circuit_colour(pen: &Pen, c: usize) -> Rgba {
    if c == 0 {
        pen.pal.start
    } else {
        pen.pal.col1
    }
}

/// The workspace: the metre grid, the coupler point's path on this circuit, the other assembly's ghost, the block,
/// the links (red where one meets the block) and the handles.
pub fn workspace(m: &LinkageModel, pen: &mut Pen) {
    metre_grid(pen, 0.5, true);
    let piece = &m.pieces()[m.circuit];
    let trace: Vec<Vec2> = piece
        .curve
        .iter()
        .map(|&q| LinkageModel::coupler_point(&m.bar().joints(q)))
        .collect();
    pen.stroke_poly(
        &trace,
        false,
        Stroke::new(pen.pal.muted, 1.0).dashed(2.0, 3.0),
    );
    if let Some(b) = m.block_polygon() {
        let hot = m.hovered == Some(super::model::Item::Block) || m.keys_move_block && m.keyboard;
        pen.fill_poly(
            b.vertices(),
            if hot {
                pen.pal.slate_hot
            } else {
                pen.pal.slate
            },
        );
    }
    if let Some(ghost) = m.mirror() {
        links(
            m,
            pen,
            ghost,
            Stroke::new(pen.pal.muted, 2.0).dashed(6.0, 4.0),
        );
    }
    let colour = if m.in_collision() {
        pen.pal.danger
    } else {
        pen.pal.robot
    };
    links(m, pen, m.config(), Stroke::new(colour, 6.0));
    let j = m.joints();
    pen.base(j.o2);
    pen.base(j.o4);
    handles(m, pen);
    let font = Font::new(11.0);
    for (p, t) in [(j.o2, "O2"), (j.o4, "O4"), (j.a, "A"), (j.b, "B")] {
        pen.label_near(p, t, font, pen.pal.ink);
    }
    if m.concealed {
        pen.caption("0.5 m grid");
    } else {
        pen.caption(&format!(
            "{} · circuit {} of {} · 0.5 m grid",
            m.bar().class().name(),
            m.circuit + 1,
            m.pieces().len()
        ));
    }
}

/// The three moving links of configuration q as strokes.
fn links(m: &LinkageModel, pen: &mut Pen, q: Config, st: Stroke) {
    let j = m.bar().joints(q);
    pen.stroke_poly(&[j.o2, j.a, j.b, j.o4], false, st);
    pen.keep_clear_path(&[j.o2, j.a, j.b, j.o4], st.width / 2.0 + 1.0);
}

/// The draggable joints: A, the coupler's midpoint, B and the pivot O4, larger when hovered or held.
fn handles(m: &LinkageModel, pen: &mut Pen) {
    use super::model::Item;
    let j = m.joints();
    let held = m.dragging.or(m.hovered);
    for (it, p) in [
        (Item::Crank, j.a),
        (Item::Coupler, LinkageModel::coupler_point(&j)),
        (Item::Rocker, j.b),
        (Item::Pivot, j.o4),
    ] {
        let ringed = m.keyboard && !m.keys_move_block && it != Item::Pivot;
        pen.handle(p, pen.pal.robot, held == Some(it) || ringed);
    }
}

/// The chart: the frame named θ2 across and θ4 up, every circuit in its colour (cut where it crosses a glued
/// edge), its blocked arcs in amber over it, the toggles as diamonds, the other assembly and the configuration.
pub fn chart(m: &LinkageModel, ch: &Chart, pen: &mut Pen) {
    chart_frame_named(pen, ch, ["θ2 →", "θ4 ↑"]);
    if m.concealed {
        return hidden(pen, ch.left + ch.size / 2.0, ch.top + ch.size / 2.0);
    }
    for (c, piece) in m.pieces().iter().enumerate() {
        let colour = circuit_colour(pen, c);
        for run in chart_runs(ch, &piece.curve) {
            pen.trace_px(&run, false);
            pen.s.stroke(&Stroke::new(colour, 3.0));
        }
        for run in blocked_runs(piece, ch) {
            pen.trace_px(&run, false);
            pen.s.stroke(&Stroke::new(pen.pal.slate, 5.0).butt());
        }
    }
    toggles(m, ch, pen);
    if let Some(g) = m.mirror() {
        let (x, y) = ch.to_screen(deg(g.theta2), deg(g.theta4));
        pen.circle_px(x, y, 5.0);
        pen.s
            .stroke(&Stroke::new(pen.pal.muted, 1.5).dashed(3.0, 2.0));
    }
    let q = m.config();
    let (x, y) = ch.to_screen(deg(q.theta2), deg(q.theta4));
    let c = if m.in_collision() {
        pen.pal.danger
    } else {
        pen.pal.ink
    };
    pen.circle_px(
        x,
        y,
        if m.dragging_chart || m.keyboard {
            7.0
        } else {
            5.5
        },
    );
    pen.s.fill(c, false);
    pen.s.stroke(&Stroke::new(pen.pal.bg, 1.5));
    pen.labels.keep_clear(x, y, 8.0);
    pen.label(
        "q",
        Font::new(12.0),
        pen.pal.ink,
        &[
            (x + 9.0, y - 7.0, Align::Left),
            (x - 9.0, y - 7.0, Align::Right),
        ],
    );
}

/// The crank's limits on the chart: a diamond at each, where the two assemblies meet.
fn toggles(m: &LinkageModel, ch: &Chart, pen: &mut Pen) {
    for &(t2, _) in m.limits() {
        let t4 = m.bar().rocker_on(t2, 0);
        let (x, y) = ch.to_screen(deg(t2), deg(t4));
        pen.trace_px(
            &[(x, y - 6.0), (x + 6.0, y), (x, y + 6.0), (x - 6.0, y)],
            true,
        );
        pen.s.fill(pen.pal.bg, false);
        pen.s.stroke(&Stroke::new(pen.pal.ink, 1.6));
        pen.labels.keep_clear(x, y, 7.0);
    }
}

/// A curve of configurations as chart polylines in CSS pixels, cut where a step crosses a glued edge.
fn chart_runs(ch: &Chart, curve: &[Config]) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut last: Option<(f64, f64)> = None;
    for q in curve {
        let d = (deg(q.theta2), deg(q.theta4));
        let jump = last.is_none_or(|l| (l.0 - d.0).abs() > 180.0 || (l.1 - d.1).abs() > 180.0);
        let p = ch.to_screen(d.0, d.1);
        match runs.last_mut() {
            Some(run) if !jump => run.push(p),
            _ => runs.push(vec![p]),
        }
        last = Some(d);
    }
    runs.retain(|r| r.len() > 1);
    runs
}

fn blocked_runs(piece: &Piece, ch: &Chart) -> Vec<Vec<(f64, f64)>> {
    piece
        .blocked_curves
        .iter()
        .flat_map(|c| chart_runs(ch, c))
        .collect()
}

/// The glued torus: the surface, its glued edges dashed, every circuit where it faces the viewer (θ2 round the
/// axis, θ4 round the tube), the blocked arcs, and the configuration (a dashed ring when behind).
pub fn torus(m: &LinkageModel, v: &GluedView, pen: &mut Pen) {
    // The grid's grey, not the chart's free colour: in the dark set that is almost the background.
    let surface = pen.pal.grid.packed();
    v.paint_surface(pen, &[surface], 1, 1);
    v.paint_outline(pen);
    if m.concealed {
        let (w, h) = v.size();
        return hidden(pen, w / 2.0, h / 2.0);
    }
    let st = Stroke::new(pen.pal.ink, 1.0).dashed(5.0, 4.0);
    for run in v.seams() {
        pen.trace_px(run, false);
        pen.s.stroke(&st);
    }
    let uv = |q: &Config| chart_uv(q.theta2, q.theta4);
    for (c, piece) in m.pieces().iter().enumerate() {
        let pts: Vec<(f64, f64)> = piece.curve.iter().map(uv).collect();
        let colour = circuit_colour(pen, c);
        for run in v.visible_runs(&pts) {
            pen.trace_px(&run, false);
            pen.s.stroke(&Stroke::new(colour, 3.0));
        }
        for arc in &piece.blocked_curves {
            let pts: Vec<(f64, f64)> = arc.iter().map(uv).collect();
            for run in v.visible_runs(&pts) {
                pen.trace_px(&run, false);
                pen.s.stroke(&Stroke::new(pen.pal.slate, 5.0).butt());
            }
        }
    }
    let q = m.config();
    let (x, y, _) = v.project_angles(q.theta2, q.theta4);
    pen.circle_px(x, y, 5.5);
    if v.visible(q.theta2, q.theta4) {
        pen.s.fill(pen.pal.ink, false);
        pen.s.stroke(&Stroke::new(pen.pal.bg, 1.5));
    } else {
        pen.s
            .stroke(&Stroke::new(pen.pal.ink, 1.5).dashed(3.0, 2.0));
    }
    pen.caption("θ2 around the axis · θ4 around the tube · dashed: the glued edges");
}

/// The note a panel shows instead of the curve while a prediction asks for its pieces.
fn hidden(pen: &mut Pen, x: f64, y: f64) {
    let font = Font::new(13.0);
    pen.label(
        "Predict first: how many pieces?",
        font,
        pen.pal.ink,
        &[(x, y, Align::Center)],
    );
}

/// What the panels draw now.
pub fn legend(m: &LinkageModel) -> Vec<Key> {
    let mut keys = vec![
        key("--cs-robot", Mark::Line, "the linkage: crank O2A, coupler AB, rocker O4B (drag A, B, the coupler's midpoint or O4)"),
        key("--cs-muted", Mark::Dash, "the other assembly at this crank angle, and the coupler midpoint's path"),
    ];
    if !m.concealed {
        keys.push(key("--cs-start", Mark::Line, "circuit 1 of the C-space"));
    }
    if m.pieces().len() > 1 && !m.concealed {
        keys.push(key(
            "--cs-col1",
            Mark::Line,
            "circuit 2: the other assembly's circuit",
        ));
    }
    keys.push(key(
        "--cs-seam",
        Mark::Line,
        "chevrons: the chart's edges glued together (it is a torus)",
    ));
    keys.push(key(
        "--cs-ink",
        Mark::Dot,
        "q, the configuration; ◇ the crank's limits (toggles)",
    ));
    if m.block().is_some() {
        keys.push(key("--cs-slate", Mark::Fill, "the block (drag it)"));
        keys.push(key("--cs-slate", Mark::Line, "blocked arcs: configurations where a link meets the block (the C-obstacle cuts the curve there)"));
    }
    if m.in_collision() {
        keys.push(key(
            "--cs-danger",
            Mark::Line,
            "a link meeting the block; q on a blocked arc",
        ));
    }
    keys
}

/// The workspace window: the mechanism's reach (both pivots and every joint position on every circuit) with a
/// margin, centred.
pub fn fit(m: &LinkageModel, w: f64, h: f64) -> crate::draw::View {
    let mut lo = v2(0.0, 0.0);
    let mut hi = v2(m.bar().r[0], 0.0);
    for piece in m.pieces() {
        for &q in piece.curve.iter().step_by(8) {
            let j = m.bar().joints(q);
            for p in [j.a, j.b] {
                lo = v2(lo.x.min(p.x), lo.y.min(p.y));
                hi = v2(hi.x.max(p.x), hi.y.max(p.y));
            }
        }
    }
    let margin = 0.25 + BLOCK_HALF;
    let (hw, hh) = (0.5 * (hi.x - lo.x) + margin, 0.5 * (hi.y - lo.y) + margin);
    let scale = (w / (2.0 * hw)).min(h / (2.0 * hh));
    let (cx, cy) = (0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y));
    crate::draw::View::new(w, h, cx, cy, w.min(h) / (2.0 * scale))
}
