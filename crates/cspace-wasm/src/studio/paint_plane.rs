//! The Studio's plane: the bodies at their pose and, by mode, the star construction so far, the exact slice, or
//! GJK's support points and answer; the separating line of the contact table and the handles.
use cspace::contact::{most_violated, ContactKind};
use cspace::star::differences;
use cspace::{ConvexPolygon, Vec2};

use super::model::{Body, Mode, Pick, StudioModel};
use crate::draw::grid::metre_grid;
use crate::draw::{fmt_num, key, Align, Focus, Font, Key, Mark, Pen, Stroke};

/// The whole plane.
pub fn plane(m: &StudioModel, pen: &mut Pen) {
    let big = pen.view.half > 3.0;
    let step = if big { 1.0 } else { 0.5 };
    metre_grid(pen, step, true);
    // The step drawn: the grid thins out in a huge view (far coordinates).
    let drawn = crate::draw::grid::grid_step(
        step,
        2.0 * pen.view.half * pen.view.w.max(pen.view.h) / pen.view.w.min(pen.view.h),
    );
    let text = format!(
        "grid {} m · robot heading θ = {}°",
        fmt_num(drawn, 1),
        fmt_num(m.theta_deg(), 1)
    );
    pen.caption(&text);
    if m.mode == Mode::Star && m.show_brute {
        let n = m.robot().len() * m.obstacle().len();
        pen.caption_in(
            &format!("magenta dotted: hull of all {n} differences o_j − r_i"),
            pen.pal.difference,
        );
    }
    if let Some(c) = most_violated(m.contacts()) {
        let text = format!(
            "red dashed: {} > 0, a separating line (apart)",
            c.kind.label()
        );
        pen.caption_in(&text, pen.pal.separating);
    }
    for &p in m.obstacle().vertices().iter().chain(m.placed().vertices()) {
        let (x, y) = pen.px(p);
        pen.labels.keep_clear(x, y, 6.0);
    }
    match m.mode {
        Mode::Star => star(m, pen),
        Mode::Stack => slice(m, pen),
        Mode::Gjk => gjk(m, pen),
    }
    separating(m, pen);
    // The captions read over the separating line, which runs across the whole plane (on a phone it struck its own
    // caption).
    pen.plate_pinned();
    handles(m, pen);
    reference_point(m, pen);
}

/// The robot's reference point, the point that lies in QO(θ) exactly when the robot meets the obstacle: an ×
/// drawn over the vertex handles (in the star preset it is vertex r1, whose handle hid it), haloed so it reads on
/// the robot's fill and on the amber C-obstacle.
fn reference_point(m: &StudioModel, pen: &mut Pen) {
    pen.role(Focus::Robot);
    let (x, y) = pen.px(m.pose());
    pen.cross_px(x, y, 8.0, Stroke::new(pen.pal.bg, 4.0).butt());
    pen.cross_px(x, y, 8.0, Stroke::new(pen.pal.ink, 1.8).butt());
}

/// What the Studio's colours mean now, on both canvases.
pub fn legend(m: &StudioModel) -> Vec<Key> {
    // The normal circle is drawn in star mode only: the bodies' lines name their normals there alone.
    let star = m.mode == Mode::Star;
    let mut keys = vec![
        key(
            "--cs-slate",
            Mark::Fill,
            if star {
                "obstacle WO, vertices o1, o2, …; on the circle, its normals n_jW"
            } else {
                "obstacle WO, vertices o1, o2, …"
            },
        ),
        key(
            "--cs-robot",
            Mark::Fill,
            if star {
                "robot R at its pose p (× is its reference point), vertices r1, …; its normals −n_iR"
            } else {
                "robot R at its pose p (× is its reference point), vertices r1, …"
            },
        ),
    ];
    keys.extend(mode_keys(m));
    if most_violated(m.contacts()).is_some() {
        keys.push(key(
            "--cs-separating",
            Mark::Dash,
            "a separating line: a contact whose value is > 0",
        ));
    }
    keys.push(key(
        "--cs-slate-hot",
        Mark::Dot,
        "handles: drag a vertex to reshape a body, or the robot to move it",
    ));
    if m.keyboard {
        keys.push(key(
            "--cs-amber",
            Mark::Ring,
            "ring: what the arrow keys move",
        ));
    }
    keys
}

/// The legend lines of the mode shown: the star's steps, the stack's slices, or GJK's Z and simplex.
fn mode_keys(m: &StudioModel) -> Vec<Key> {
    let mut keys = Vec::new();
    match m.mode {
        Mode::Star => {
            keys.push(key(
                "--cs-amber",
                Mark::Fill,
                "QO(θ) = WO ⊖ R(θ): built so far, the whole slice dashed",
            ));
            keys.push(key("--cs-amber-ink", Mark::Line, "the current step: its edge, the vertex it slides along, the edge it emits; points numbered by step"));
            keys.push(key(
                "--cs-robot",
                Mark::Dash,
                "the robot halfway along the current step",
            ));
            if m.show_brute {
                keys.push(key(
                    "--cs-difference",
                    Mark::Dots,
                    "dotted, brute force: the hull of every difference o_j − r_i",
                ));
            }
        }
        Mode::Stack => {
            keys.push(key(
                "--cs-amber",
                Mark::Fill,
                "QO(θ), the exact slice at this heading; on the right, the stack of slices",
            ));
            keys.push(key(
                "--cs-amber-ink",
                Mark::Line,
                "in the stack: the slice at the current heading",
            ));
        }
        Mode::Gjk => {
            keys.push(key(
                "--cs-difference",
                Mark::Fill,
                "Z = robot ⊖ obstacle = p − QO(θ): the C-obstacle mirrored through the origin and moved by p; the bodies meet exactly when Z holds the origin",
            ));
            keys.push(key(
                "--cs-robot",
                Mark::Line,
                "GJK's simplex (at most three points of Z)",
            ));
            keys.push(key(
                "--cs-amber-ink",
                Mark::Dot,
                "the support point z_k of the iteration shown",
            ));
            keys.push(key(
                "--cs-start",
                Mark::Line,
                "the nearest pair, and the certificate line ⟂ x",
            ));
            if m.gjk_output().intersecting {
                keys.push(key(
                    "--cs-separating",
                    Mark::Dot,
                    "a point the bodies share: they overlap",
                ));
            }
        }
    }
    keys
}

/// The obstacle in slate, the robot at its pose with its reference point, and the vertex names: obstacle vertices
/// inside the obstacle, robot vertices outside the robot.
fn bodies(m: &StudioModel, pen: &mut Pen) {
    pen.role(Focus::Obstacle);
    let ob = m.obstacle();
    pen.fill_poly(ob.vertices(), pen.pal.slate);
    pen.role(Focus::Robot);
    let rb = m.placed();
    let robot = pen.pal.robot;
    pen.fill_poly(rb.vertices(), robot.a(0.22));
    pen.stroke_poly(rb.vertices(), true, Stroke::new(robot, 2.0));
    let (x, y) = pen.px(m.pose());
    pen.labels.keep_clear(x, y, 9.0);
    pen.keep_clear_path(&closed(ob.vertices()), 1.0);
    pen.keep_clear_path(&closed(rb.vertices()), 1.0);
    pen.role(Focus::Obstacle);
    vertex_names(pen, ob, 'o', pen.pal.slate, -1.0);
    pen.role(Focus::Robot);
    vertex_names(pen, rb, 'r', robot, 1.0);
}

/// A polygon's vertices with the first repeated at the end.
fn closed(v: &[Vec2]) -> Vec<Vec2> {
    v.iter().chain(v.first()).copied().collect()
}

/// Names v1… of a polygon's vertices, haloed: just outside the vertex away from the centroid (`side` 1) or just
/// inside towards it (−1: the obstacle's, so that a QO vertex's number at the same corner, outside, does not read
/// as part of the name, "o2 2"), or beside it.
fn vertex_names(
    pen: &mut Pen,
    poly: &ConvexPolygon,
    letter: char,
    c: crate::draw::Rgba,
    side: f64,
) {
    let centre = poly.centroid();
    for k in 0..poly.len() {
        let d = (poly.vertex(k) - centre) * side;
        let l = d.norm().max(1e-12);
        let (x, y) = pen.px(poly.vertex(k));
        let (ux, uy) = (d.x / l, -d.y / l);
        let at = [
            (x + ux * 12.0, y + uy * 12.0 + 4.0, Align::Center),
            (x + ux * 20.0, y + uy * 20.0 + 4.0, Align::Center),
            (x + uy * 14.0, y - ux * 14.0 + 4.0, Align::Center),
            (x - uy * 14.0, y + ux * 14.0 + 4.0, Align::Center),
        ];
        pen.label(&format!("{letter}{}", k + 1), Font::new(11.0), c, &at);
    }
}

/// Star mode: the final QO(θ) faint, the part built so far, the steps done, the current step (the robot copy half
/// way along the slid edge, the edge and the vertex that slide), the emitted points numbered, and optionally the
/// brute-force hull of all n_R · n_W differences.
fn star(m: &StudioModel, pen: &mut Pen) {
    let s = m.star_result();
    let k = m.step();
    pen.role(Focus::CObstacle);
    pen.stroke_poly(
        s.polygon.vertices(),
        true,
        Stroke::new(pen.pal.amber.a(0.55), 1.0).dashed(6.0, 4.0),
    );
    let upto = (k + 1).min(s.emitted.len());
    if upto >= 3 {
        pen.fill_poly(&s.emitted[..upto], pen.pal.amber.a(0.30));
    }
    // The vertex names keep off QO's edges too ("r2" sat on one).
    pen.keep_clear_path(&closed(s.polygon.vertices()), 1.0);
    bodies(m, pen);
    pen.role(Focus::CObstacle);
    for st in &s.steps[..k] {
        pen.seg(st.from, st.to, Stroke::new(pen.pal.amber, 3.0));
    }
    if m.show_brute {
        brute_force(m, pen);
    }
    if let Some(h) = m.hover_step.filter(|&h| h != k) {
        step_scene(m, pen, h, 1.0, false);
    }
    if k > 0 {
        step_scene(m, pen, k, m.tween, true);
    }
    emitted_points(m, pen, upto);
}

/// The points emitted so far, numbered as the steps that reach them: step k ends on point k, and the scan starts
/// (and, at its last step, closes) on point 0.
fn emitted_points(m: &StudioModel, pen: &mut Pen, upto: usize) {
    pen.role(Focus::CObstacle);
    let s = m.star_result();
    let c = s.polygon.centroid();
    for (i, &p) in s.emitted[..upto].iter().enumerate() {
        pen.dot(p, 3.2, pen.pal.ink);
        let d = p - c;
        let l = d.norm().max(1e-12);
        let (x, y) = pen.px(p);
        let (ux, uy) = (d.x / l, -d.y / l);
        let ink = pen.pal.amber_ink;
        let at = [
            (x + ux * 11.0, y + uy * 11.0 + 4.0, Align::Center),
            (x + ux * 20.0, y + uy * 20.0 + 4.0, Align::Center),
        ];
        pen.label(&format!("{i}"), Font::new(10.0), ink, &at);
    }
}

/// The brute-force hull of all the differences, dotted in magenta (the separating line is dashed in red: a dotted
/// line cannot be taken for it), and the differences themselves.
fn brute_force(m: &StudioModel, pen: &mut Pen) {
    let v = pen.pal.difference;
    if let Some(b) = m.brute() {
        pen.stroke_poly(b.vertices(), true, Stroke::new(v, 2.6).dashed(0.1, 5.0));
    }
    let pts = differences(m.robot(), m.theta(), m.obstacle());
    for &p in &pts {
        pen.ring(p, 3.5, Stroke::new(v, 1.4));
    }
}

/// Step k (1-based) as one scene: the robot copy slid a fraction `t` of the way along the step, the edge and the
/// vertex that slide along each other, the edge emitted so far, and (for the current step) its label. A hovered row
/// of the step list is drawn the same way, lighter and unlabelled.
fn step_scene(m: &StudioModel, pen: &mut Pen, k: usize, t: f64, current: bool) {
    let s = m.star_result();
    let Some(st) = k.checked_sub(1).and_then(|i| s.steps.get(i)) else {
        return;
    };
    let hot = pen.pal.amber_ink;
    let alpha = if current { 1.0 } else { 0.55 };
    let at = st.from + (st.to - st.from) * t;
    let ghost = m.robot().transformed(at.x, at.y, m.theta());
    pen.role(Focus::Robot);
    pen.stroke_poly(
        ghost.vertices(),
        true,
        Stroke::new(pen.pal.robot.a(alpha), 1.4).dashed(6.0, 4.0),
    );
    pen.role(Focus::CObstacle);
    let (a, b, dot) = match st.contact {
        ContactKind::A {
            robot_edge,
            obstacle_vertex,
        } => (
            ghost.vertex(robot_edge),
            ghost.vertex(robot_edge + 1),
            m.obstacle().vertex(obstacle_vertex),
        ),
        ContactKind::B {
            obstacle_edge,
            robot_vertex,
        } => (
            m.obstacle().vertex(obstacle_edge),
            m.obstacle().vertex(obstacle_edge + 1),
            ghost.vertex(robot_vertex),
        ),
    };
    pen.seg(a, b, Stroke::new(hot.a(alpha), 4.0));
    pen.dot(dot, 4.5, hot.a(alpha));
    pen.seg(st.from, at, Stroke::new(hot.a(alpha), 4.0));
    pen.dot(at, 3.5, hot.a(alpha));
    if current {
        let text = format!("step {k}: {}", st.contact.label());
        pen.label_near(st.to, &text, Font::bold(12.0), hot);
    }
}

/// Stack mode: the exact slice at the current heading, named at its top vertex.
fn slice(m: &StudioModel, pen: &mut Pen) {
    let poly = &m.star_result().polygon;
    pen.role(Focus::CObstacle);
    pen.fill_poly(poly.vertices(), pen.pal.amber.a(0.30));
    pen.stroke_poly(poly.vertices(), true, Stroke::new(pen.pal.amber, 2.0));
    pen.keep_clear_path(&closed(poly.vertices()), 1.0);
    bodies(m, pen);
    pen.role(Focus::CObstacle);
    let top = (0..poly.len())
        .max_by(|&a, &b| poly.vertex(a).y.total_cmp(&poly.vertex(b).y))
        .unwrap_or(0);
    let text = format!("QO({}°), exact", fmt_num(m.theta_deg(), 1));
    pen.label_near(poly.vertex(top), &text, Font::bold(12.0), pen.pal.amber_ink);
}

/// GJK mode: the support points of the iteration on display, or the answer: the nearest pair and its distance, or
/// a common point.
fn gjk(m: &StudioModel, pen: &mut Pen) {
    bodies(m, pen);
    pen.role(Focus::All);
    let o = m.gjk_output();
    let shown = m.gjk_shown();
    let last = shown == m.gjk_trace().len();
    let magenta = pen.pal.difference;
    if let (false, Some(st)) = (
        last,
        shown.checked_sub(1).and_then(|k| m.gjk_trace().get(k)),
    ) {
        for (p, name) in [(st.support_a, "s_A(−x_k)"), (st.support_b, "s_B(x_k)")] {
            pen.ring(p, 7.0, Stroke::new(magenta, 2.0));
            pen.label_near(p, name, Font::new(12.0), magenta);
        }
    }
    if !last {
        return;
    }
    if o.intersecting {
        let c = pen.pal.separating;
        pen.dot(o.witness_a, 5.0, c);
        pen.label_near(o.witness_a, "overlap: a common point", Font::bold(12.0), c);
        return;
    }
    let c = pen.pal.start;
    pen.seg(o.witness_a, o.witness_b, Stroke::new(c, 2.5));
    pen.dot(o.witness_a, 4.5, c);
    pen.dot(o.witness_b, 4.5, c);
    let mid: Vec2 = (o.witness_a + o.witness_b) * 0.5;
    pen.label_near(
        mid,
        &format!("d = {} m", fmt_num(o.distance, 3)),
        Font::bold(12.0),
        c,
    );
}

/// The most violated contact's supporting line, dashed, and what it proves.
fn separating(m: &StudioModel, pen: &mut Pen) {
    let Some(c) = most_violated(m.contacts()) else {
        return;
    };
    let (p, d) = match c.kind {
        ContactKind::A { robot_edge, .. } => {
            (m.placed().vertex(robot_edge), m.placed().edge(robot_edge))
        }
        ContactKind::B { obstacle_edge, .. } => (
            m.obstacle().vertex(obstacle_edge),
            m.obstacle().edge(obstacle_edge),
        ),
    };
    pen.role(Focus::All);
    let sep = pen.pal.separating;
    pen.line(p, d, Stroke::new(sep, 1.6).dashed(6.0, 4.0));
}

/// Every vertex as a handle (larger under the pointer, or picked while the keyboard has the plane), and a ring
/// around what the arrow keys move.
fn handles(m: &StudioModel, pen: &mut Pen) {
    pen.role(Focus::All);
    let hot = |p: Pick| m.hover == Some(p) || (m.pick == p && m.keyboard);
    for k in 0..m.obstacle().len() {
        pen.handle(
            m.obstacle().vertex(k),
            pen.pal.slate_hot,
            hot(Pick::Vertex(Body::Obstacle, k)),
        );
    }
    for k in 0..m.placed().len() {
        pen.handle(
            m.placed().vertex(k),
            pen.pal.robot,
            hot(Pick::Vertex(Body::Robot, k)),
        );
    }
    if m.keyboard {
        let at = match m.pick {
            Pick::Pose => m.pose(),
            Pick::Vertex(b, k) => m.vertex_world(b, k),
        };
        pen.ring(at, 10.0, Stroke::new(pen.pal.amber, 2.5));
    }
}
