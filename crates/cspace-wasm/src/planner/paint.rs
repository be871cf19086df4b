//! The heading planner's two canvases over a [`Pen`]: the plane (the start's free component tinted, the QO_i(θ) in
//! amber, the obstacles, the path, the robot at start, goal, under the pointer and playing) and the heading strip
//! (every whole-degree heading with a path marked, the exact boundaries labelled, the current heading).
use cspace::v2;

use super::model::{Grab, Item, PlannerModel};
use crate::draw::text::fmt_num;
use crate::draw::{key, Align, Focus, Font, Key, Mark, Pen, Rgba, Stroke};

/// The strip's layout on its canvas: the bar's left, right, top and bottom in CSS pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Strip {
    pub left: f64,
    pub right: f64,
    pub top: f64,
    pub bottom: f64,
}

impl Strip {
    pub fn new(w: f64, h: f64) -> Strip {
        Strip {
            left: 24.0,
            right: (w - 24.0).max(25.0),
            top: 22.0,
            bottom: (h - 26.0).max(23.0),
        }
    }
    /// Degrees → x.
    pub fn x(&self, d: f64) -> f64 {
        self.left + (d + 180.0) / 360.0 * (self.right - self.left)
    }
    /// x → degrees (clamped to the strip).
    pub fn deg(&self, x: f64) -> f64 {
        ((x - self.left) / (self.right - self.left) * 360.0 - 180.0).clamp(-180.0, 180.0)
    }
}

/// The plane: bounds, the start's component, the C-obstacles, the obstacles, the path and the robots.
pub fn plane(m: &PlannerModel, pen: &mut Pen) {
    let [x0, y0, x1, y1] = m.scene.bounds;
    let frame = [v2(x0, y0), v2(x1, y0), v2(x1, y1), v2(x0, y1)];
    pen.stroke_poly(&frame, true, Stroke::new(pen.pal.ink, 1.0));
    pen.caption(&format!(
        "θ = {}° · bounds {} × {} m",
        fmt_num(m.theta_deg(), 1),
        fmt_num(x1 - x0, 1),
        fmt_num(y1 - y0, 1)
    ));
    // The C-obstacles and the free space are sets of reference points, which range over the bounds: drawn
    // inside them only (the room's walls, outside, keep their own shape).
    pen.s.save();
    pen.trace(&frame, true);
    pen.s.clip();
    start_component(m, pen);
    pen.role(Focus::CObstacle);
    for q in &m.verdict().cobstacles {
        pen.fill_poly(q.vertices(), pen.pal.amber.a(0.55));
    }
    pen.s.restore();
    pen.role(Focus::Obstacle);
    for (k, o) in m.scene.obstacles.iter().enumerate() {
        let hot = m.hovered == Some(Item::Obstacle(k))
            || matches!(m.grab, Grab::Item(Item::Obstacle(g), _) if g == k);
        pen.fill_poly(
            o.polygon.vertices(),
            if hot {
                pen.pal.slate_hot
            } else {
                pen.pal.slate
            },
        );
        if m.keyboard == Some(0) && m.pick == Item::Obstacle(k) {
            pen.stroke_poly(
                o.polygon.vertices(),
                true,
                Stroke::new(pen.pal.amber_ink, 2.5),
            );
        }
    }
    path(m, pen);
    robots(m, pen);
    pen.plate_pinned();
    pen.role(Focus::All);
}

/// The free component holding the start, as the union of its trapezoids, tinted.
fn start_component(m: &PlannerModel, pen: &mut Pen) {
    let d = m.decomposition();
    let Some(c) = d.cell_of(m.scene.start) else {
        return;
    };
    let comp = d.component[c];
    let tint = pen.pal.tint_start.a(0.6);
    for cell in d
        .cells
        .iter()
        .enumerate()
        .filter(|(i, _)| d.component[*i] == comp)
        .map(|(_, c)| c)
    {
        let (xa, xb) = d.slab(cell.slab);
        let quad = [
            v2(xa, cell.floor[0]),
            v2(xb, cell.floor[1]),
            v2(xb, cell.ceiling[1]),
            v2(xa, cell.ceiling[0]),
        ];
        pen.fill_poly(&quad, tint);
    }
}

fn path(m: &PlannerModel, pen: &mut Pen) {
    let Some(p) = m.verdict().path.as_ref() else {
        return;
    };
    pen.role(Focus::Robot);
    pen.stroke_poly(p, false, Stroke::new(pen.pal.ink, 2.5));
    pen.keep_clear_path(p, 2.0);
}

/// The robot outlined at start and goal (in their colours), dashed under the pointer, filled where it plays.
fn robots(m: &PlannerModel, pen: &mut Pen) {
    pen.role(Focus::Robot);
    for (it, c, name) in [
        (Item::Start, pen.pal.start, "start"),
        (Item::Goal, pen.pal.goal, "goal"),
    ] {
        let p = m.position(it).unwrap_or_default();
        pen.stroke_poly(&m.robot_at(p), true, Stroke::new(c, 2.0));
        pen.dot(p, 4.5, c);
        if m.keyboard == Some(0) && m.pick == it {
            pen.ring(p, 9.0, Stroke::new(pen.pal.amber_ink, 2.0));
        }
        let (x, y) = pen.px(p);
        pen.labels.keep_clear(x, y, 6.0);
        let ink = pen.pal.ink;
        pen.label(
            name,
            Font::new(12.0),
            ink,
            &[
                (x + 10.0, y - 8.0, Align::Left),
                (x - 10.0, y - 8.0, Align::Right),
                (x + 10.0, y + 16.0, Align::Left),
            ],
        );
    }
    if let Some(g) = m.ghost {
        let c = if m.decomposition().is_free(g) {
            pen.pal.robot.a(0.6)
        } else {
            pen.pal.danger.a(0.8)
        };
        pen.stroke_poly(&m.robot_at(g), true, Stroke::new(c, 1.5).dashed(5.0, 4.0));
    }
    if let Some(p) = m.play_point() {
        pen.fill_poly(&m.robot_at(p), pen.pal.robot.a(0.85));
    }
}

/// The strip's outline.
fn strip_frame(st: &Strip, pen: &mut Pen) {
    let (top, bottom) = (st.top, st.bottom);
    let corners = [
        (st.left, top),
        (st.right, top),
        (st.right, bottom),
        (st.left, bottom),
    ];
    pen.trace_px(&corners, true);
    pen.s.stroke(&Stroke::new(pen.pal.ink, 1.0));
}

/// The strip while a predict box asks for its boundaries: a frame and a note, no verdicts.
fn concealed_strip(st: &Strip, pen: &mut Pen) {
    let (top, bottom) = (st.top, st.bottom);
    strip_frame(st, pen);
    let ink = pen.pal.muted;
    pen.text_px(
        "predict first: the strip shows once you answer Exercise 6",
        (st.left + st.right) / 2.0,
        (top + bottom) / 2.0 + 4.0,
        Font::new(11.0),
        ink,
        Align::Center,
    );
}

/// The strip: −180° … 180°, the headings with a path filled, the boundary headings labelled, θ marked.
pub fn strip(m: &PlannerModel, st: &Strip, pen: &mut Pen) {
    let (top, bottom) = (st.top, st.bottom);
    let bar = |pen: &mut Pen, a: f64, b: f64, c: Rgba| {
        pen.trace_px(&[(a, top), (b, top), (b, bottom), (a, bottom)], true);
        pen.s.fill(c, false);
    };
    bar(pen, st.left, st.right, pen.pal.free);
    if m.strip_concealed {
        return concealed_strip(st, pen);
    }
    // Each run of whole-degree headings with a path, as one bar half a degree beyond its first and last heading;
    // faded while a drag has the strip being redone (it shows the last complete sweep).
    let step = m.strip().step_deg / 2.0;
    pen.s.set_alpha(if m.strip_pending() { 0.45 } else { 1.0 });
    for &[a, b] in &m.strip().intervals {
        bar(
            pen,
            st.x((a - step).max(-180.0)),
            st.x((b + step).min(180.0)),
            pen.pal.tint_start,
        );
    }
    pen.s.set_alpha(1.0);
    strip_frame(st, pen);
    let ink = pen.pal.ink;
    for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
        let x = st.x(d);
        pen.seg_px((x, bottom), (x, bottom + 4.0), Stroke::new(ink, 1.0));
        pen.label(
            &format!("{}°", fmt_num(d, 0)),
            Font::new(11.0),
            ink,
            &[(x, bottom + 16.0, Align::Center)],
        );
    }
    let x = st.x(m.theta_deg());
    pen.seg_px(
        (x, top - 6.0),
        (x, bottom + 2.0),
        Stroke::new(pen.pal.robot, 2.5),
    );
    pen.labels.keep_clear(x, top - 6.0, 5.0);
    for &b in &m.strip().boundaries {
        let x = st.x(b);
        pen.seg_px(
            (x, top),
            (x, bottom),
            Stroke::new(ink, 1.0).dashed(2.0, 2.0),
        );
        pen.label(
            &format!("{}°", fmt_num(b, 2)),
            Font::new(11.0),
            ink,
            &[
                (x, top - 6.0, Align::Center),
                (x + 3.0, top - 6.0, Align::Left),
                (x - 3.0, top - 6.0, Align::Right),
            ],
        );
    }
}

/// What the colours mean now.
pub fn legend(m: &PlannerModel) -> Vec<Key> {
    let mut keys = vec![
        key("--cs-slate", Mark::Fill, "obstacle"),
        key(
            "--cs-amber",
            Mark::Fill,
            "QO(θ): where the robot's reference point makes it touch an obstacle",
        ),
        key("--cs-start", Mark::Dot, "the robot at the start"),
        key("--cs-goal", Mark::Dot, "the robot at the goal"),
        key("--cs-free", Mark::Fill, "strip: no path at that heading"),
        key(
            "--cs-robot",
            Mark::Line,
            "the current heading; the robot under the pointer or playing",
        ),
    ];
    if m.verdict().path.is_some() {
        keys.push(key("--cs-ink", Mark::Line, "the path at this heading"));
    }
    keys.push(key(
        "--cs-tint-start",
        Mark::Fill,
        "plane: the free space the start can reach at this heading; strip: the headings at which a path exists",
    ));
    if m.hovered.is_some() || matches!(m.grab, Grab::Item(Item::Obstacle(_), _)) {
        keys.push(key(
            "--cs-slate-hot",
            Mark::Fill,
            "the obstacle under the pointer",
        ));
    }
    if m.ghost.is_some_and(|g| !m.decomposition().is_free(g)) {
        keys.push(key(
            "--cs-danger",
            Mark::Dash,
            "dashed: the robot under the pointer collides",
        ));
    }
    if m.keyboard == Some(0) {
        keys.push(key(
            "--cs-amber-ink",
            Mark::Ring,
            "outline: what the arrow keys move",
        ));
    }
    keys
}
