//! The Lens's two canvases as layers: the workspace (grid, reach, the force and velocity ellipses, the arm, the
//! columns of J, ẋ, the force and its torques, the status) and the torus chart with the singular lines.
use cspace::jacobian::{det, jacobian2, velocity_ellipse, SingularKind};
use cspace::math::{cos, rad, sin, unit, FRAC_PI_2, PI, TAU};
use cspace::{v2, Vec2};
use nalgebra::Vector2;

use super::model::LensModel;
use crate::draw::grid::chart_frame;
use crate::draw::{fmt_num, key, Align, Chart, Focus, Font, Key, Mark, Pen, Stroke};

/// The workspace.
pub fn workspace(m: &LensModel, pen: &mut Pen) {
    let step = grid(pen);
    status(m, pen, step);
    keep_arrows_clear(m, pen);
    pen.role(Focus::Robot);
    reach(m, pen);
    if m.transpose {
        force_ellipse(m, pen);
    }
    velocity_ellipse_layer(m, pen);
    arm(m, pen);
    columns(m, pen);
    if m.transpose {
        force(m, pen);
    }
    pen.role(Focus::All);
}

/// What the Lens's colours mean now.
pub fn legend(m: &LensModel) -> Vec<Key> {
    let singular = m.singular();
    let mut keys = vec![
        key(
            "--cs-robot",
            Mark::Line,
            "the arm; on the chart, its configuration q",
        ),
        crate::draw::workbench::base_key(),
        key(
            "--cs-teal",
            Mark::Fill,
            "velocity ellipse: J applied to every unit q̇, semi-axes σ1 ≥ σ2",
        ),
        key(
            "--cs-col1",
            Mark::Line,
            "J·e1, column 1: the tip's velocity when only θ1 turns",
        ),
        key(
            "--cs-col2",
            Mark::Dash,
            "J·e2, column 2: the tip's velocity when only θ2 turns",
        ),
        key(
            "--cs-ink",
            Mark::Dash,
            "ẋ = J q̇ for the joint speeds set below",
        ),
    ];
    if m.transpose {
        keys.push(key(
            "--cs-force",
            Mark::Line,
            "unit tip force f (drag its head) and the torques τ = Jᵀ f as arcs",
        ));
        keys.push(key(
            "--cs-force",
            Mark::Dash,
            "force ellipse: the forces one unit of torque can hold",
        ));
    }
    let danger = if singular {
        "singular: the arm (red) and, on the chart, θ2 = 0 and ±180°"
    } else {
        "on the chart: the singular lines θ2 = 0 and ±180°, shaded where J is nearly singular"
    };
    keys.push(key("--cs-danger", Mark::Line, danger));
    keys.push(key(
        "--cs-seam",
        Mark::Line,
        "chevrons: edges of the chart glued together (a torus)",
    ));
    keys
}

/// Half-metre grid lines (coarser on a large arm); returns the step.
fn grid(pen: &mut Pen) -> f64 {
    let half = pen.view.half;
    let step = if half > 6.0 { (half / 6.0).ceil() } else { 0.5 };
    crate::draw::grid::metre_grid(pen, step, false);
    step
}

/// Every label keeps clear of the links, the columns of J, ẋ and (in Jᵀ mode) the force, whichever layer sets it.
fn keep_arrows_clear(m: &LensModel, pen: &mut Pen) {
    let [base, elbow, tip] = m.joints();
    pen.keep_clear_path(&[base, elbow, tip], 4.0);
    let j = m.jacobian();
    let qd = m.qdot();
    let k = m.velocity_scale();
    let v = j * Vector2::new(qd[0], qd[1]);
    let mut ends = vec![tip + j.column(0) * k, tip + j.column(1) * k, tip + v * k];
    if m.transpose {
        ends.push(m.force_head());
        let (q, tau) = (m.q(), cspace::jacobian::torques(&j, m.force()));
        for (c, a0, t, r) in [
            (base, q.th1(), tau.x, 26.0),
            (elbow, q.th1() + q.th2(), tau.y, 20.0),
        ] {
            let pts = arc_px(pen, c, a0, torque_sweep(m, t), r);
            for w in pts.windows(2) {
                pen.labels.keep_clear_segment(w[0], w[1], 3.0);
            }
        }
    }
    for e in ends {
        pen.keep_clear_path(&[tip, e], 3.0);
    }
}

/// The workspace annulus: where the tip can be.
fn reach(m: &LensModel, pen: &mut Pen) {
    let [l1, l2] = m.lengths();
    let s = pen.scale();
    let (cx, cy) = pen.px(v2(0.0, 0.0));
    let st = Stroke::new(pen.pal.robot.a(0.4), 1.0).dashed(3.0, 4.0);
    for r in [l1 + l2, (l1 - l2).abs()] {
        if r * s > 1.0 {
            pen.circle_px(cx, cy, r * s);
            pen.s.stroke(&st);
        }
    }
}

/// The force ellipse {f : ‖Jᵀ f‖ = 1}, long axis 1/σ2 along the velocity ellipse's short axis, capped off-canvas.
fn force_ellipse(m: &LensModel, pen: &mut Pen) {
    let j = m.jacobian();
    let (s1, s2, ang) = velocity_ellipse(&j);
    let (u1, u2) = (unit(ang), unit(ang + FRAC_PI_2));
    let (kf, cap, tip) = (m.force_scale(), 3.0 * pen.view.half, m.joints()[2]);
    let a = (kf / s1).min(cap);
    let b = if s2 > 0.0 { (kf / s2).min(cap) } else { cap };
    let pts: Vec<Vec2> = (0..120)
        .map(|i| {
            let t = TAU * i as f64 / 120.0;
            tip + u1 * (a * cos(t)) + u2 * (b * sin(t))
        })
        .collect();
    pen.trace(&pts, true);
    pen.s.fill(pen.pal.force.a(0.06), false);
    pen.s
        .stroke(&Stroke::new(pen.pal.force, 1.5).dashed(7.0, 5.0));
    // Labels keep off its edge where they can (issue 33.12: it ran through "σ2 = 0.618").
    let px: Vec<(f64, f64)> = pts.iter().map(|&p| pen.px(p)).collect();
    for k in 0..px.len() {
        pen.labels
            .keep_faint_clear_segment(px[k], px[(k + 1) % px.len()], 1.5);
    }
}

/// The velocity ellipse, the image of the unit circle of joint speeds under J, with its semi-axes σ1 (solid) and
/// σ2 (dashed), each labelled at the end of its axis that is clearer of the other marks.
fn velocity_ellipse_layer(m: &LensModel, pen: &mut Pen) {
    let teal = pen.pal.teal;
    pen.trace(&m.velocity_ellipse_points(120), true);
    pen.s.fill(pen.pal.teal.a(0.12), false);
    pen.s.stroke(&Stroke::new(teal, 2.0));
    let j = m.jacobian();
    let (s1, s2, ang) = velocity_ellipse(&j);
    let (k, s, tip) = (m.velocity_scale(), pen.scale(), m.joints()[2]);
    // A σ2 axis too short to carry its own label (near a singularity) shares σ1's.
    let thin = s2 * k * s < 10.0;
    for (u, sg, name, dashed) in [
        (unit(ang), s1, "σ1", false),
        (unit(ang + FRAC_PI_2), s2, "σ2", true),
    ] {
        let st = Stroke::new(teal, 1.5);
        let st = if dashed { st.dashed(4.0, 3.0) } else { st };
        let (a, b) = (tip - u * (sg * k), tip + u * (sg * k));
        pen.seg(a, b, st);
        let text = match (dashed, thin) {
            (false, true) => format!("σ1 = {s1:.3}, σ2 = {s2:.3}"),
            (true, true) => continue,
            _ => format!("{name} = {sg:.3}"),
        };
        // Beyond either end of the axis, then a little to each side of those places (the force ellipse's edge often
        // runs through the first two).
        let at: Vec<(f64, f64, Align)> = [(b, u), (a, -u)]
            .iter()
            .map(|&(e, d)| axis_anchor(pen, e, d))
            .flat_map(|(x, y, al)| [(x, y, al), (x, y - 14.0, al), (x, y + 14.0, al)])
            .collect();
        pen.label(&text, Font::new(12.0), teal, &at);
    }
}

/// A label anchor just beyond an axis end e, pushed out along the axis direction d and aligned away from it.
fn axis_anchor(pen: &Pen, e: Vec2, d: Vec2) -> (f64, f64, Align) {
    let (ex, ey) = pen.px(e);
    let align = if d.x > 0.3 {
        Align::Left
    } else if d.x < -0.3 {
        Align::Right
    } else {
        Align::Center
    };
    let off = if d.x.abs() > 0.3 { 8.0 } else { 14.0 };
    (ex + d.x * off, ey - d.y * off + 4.0, align)
}

/// The arm (red when singular), its elbow and tip, and the base.
fn arm(m: &LensModel, pen: &mut Pen) {
    let [base, elbow, tip] = m.joints();
    let c = if m.singular() {
        pen.pal.danger
    } else {
        pen.pal.robot
    };
    pen.stroke_poly(&[base, elbow, tip], false, Stroke::new(c, 6.0));
    for (p, r) in [(elbow, 6.0), (tip, 7.0)] {
        pen.dot(p, r, pen.pal.bg);
        pen.ring(p, r, Stroke::new(pen.pal.ink, 2.0));
        let (x, y) = pen.px(p);
        pen.labels.keep_clear(x, y, r + 1.0);
    }
    pen.base(base);
}

/// The columns of J at the tip (what each joint alone does at 1 rad/s) and the tip velocity ẋ = J q̇; a column that
/// coincides with ẋ says so in its label.
fn columns(m: &LensModel, pen: &mut Pen) {
    let j = m.jacobian();
    let (k, s, tip) = (m.velocity_scale(), pen.scale(), m.joints()[2]);
    let qd = m.qdot();
    let v = j * Vector2::new(qd[0], qd[1]);
    let t = pen.px(tip);
    // Column 2 is dashed, so the two columns differ in form as well as in colour.
    let cols = [
        (j.column(0).into_owned(), pen.pal.col1, "J·e1", false),
        (j.column(1).into_owned(), pen.pal.col2, "J·e2", true),
    ];
    let mut v_named = false;
    for (c, colour, name, dashed) in cols {
        let e = pen.px(tip + c * k);
        if dashed {
            pen.seg_px(t, e, Stroke::new(colour, 2.5).dashed(7.0, 4.0));
            pen.arrow_head_px(t, e, colour, 11.0);
        } else {
            pen.arrow_px(t, e, colour, 2.5, 11.0);
        }
        let same = (v - c).norm() * k * s < 1.0;
        v_named |= same;
        if c.norm() * k * s >= 2.0 {
            let text = if same {
                format!("{name} = ẋ")
            } else {
                name.to_string()
            };
            let at = arrow_anchors(e, c);
            pen.label(&text, Font::new(12.0), colour, &at);
        }
    }
    if v.norm() * k * s > 2.0 {
        let e = pen.px(tip + v * k);
        pen.seg_px(t, e, Stroke::new(pen.pal.ink, 1.5).dashed(5.0, 3.0));
        pen.arrow_head_px(t, e, pen.pal.ink, 9.0);
        if !v_named {
            let at = arrow_anchors(e, v);
            pen.label("ẋ = J q̇", Font::new(12.0), pen.pal.ink, &at);
        }
    }
}

/// Anchors just beyond an arrow head at e along the arrow's direction d, then to either side of it.
fn arrow_anchors(e: (f64, f64), d: Vector2<f64>) -> [(f64, f64, Align); 4] {
    let n = d.norm().max(1e-12);
    let (ax, ay) = (d.x / n, -d.y / n);
    let align = if ax > 0.3 {
        Align::Left
    } else if ax < -0.3 {
        Align::Right
    } else {
        Align::Center
    };
    let lift = if ax.abs() <= 0.3 { 6.0 * ay } else { 0.0 };
    let (x, y) = (e.0 + 8.0 * ax, e.1 + 8.0 * ay + 4.0 + lift);
    [
        (x, y, align),
        (x + 16.0 * ay, y - 16.0 * ax, align),
        (x - 16.0 * ay, y + 16.0 * ax, align),
        (x, y + 16.0, align),
    ]
}

/// Jᵀ mode: the unit force at the tip (its head is a handle) and the torques that balance it, as arcs.
fn force(m: &LensModel, pen: &mut Pen) {
    let [base, elbow, tip] = m.joints();
    let (t, h) = (pen.px(tip), pen.px(m.force_head()));
    let fc = pen.pal.force;
    pen.arrow_px(t, h, fc, 3.0, 12.0);
    pen.circle_px(h.0, h.1, 7.0);
    pen.s.fill(pen.pal.bg, false);
    pen.s.stroke(&Stroke::new(fc, 2.0));
    pen.labels.keep_clear(h.0, h.1, 8.0);
    let f = m.force();
    let align = if f.x >= 0.0 {
        Align::Left
    } else {
        Align::Right
    };
    pen.label(
        "f (1 N)",
        Font::new(12.0),
        fc,
        &[
            (h.0 + 10.0 * f.x, h.1 - 10.0 * f.y - 8.0, align),
            (h.0 + 10.0 * f.x, h.1 - 10.0 * f.y + 20.0, align),
        ],
    );
    let q = m.q();
    let tau = cspace::jacobian::torques(&m.jacobian(), f);
    let labels = [
        torque_arc(m, pen, base, q.th1(), tau.x, 26.0, "τ1"),
        torque_arc(m, pen, elbow, q.th1() + q.th2(), tau.y, 20.0, "τ2"),
    ];
    for (text, at) in labels {
        pen.label(&text, Font::new(12.0), fc, &at);
    }
}

/// How far a torque arc turns for torque τ: in proportion, up to 1.6π at the arm's reach (counterclockwise > 0).
fn torque_sweep(m: &LensModel, tau: f64) -> f64 {
    (tau / m.arm().reach()).clamp(-1.0, 1.0) * 1.6 * PI
}

/// The arc of radius r pixels about world point c from heading a0 through `sweep`, as 41 CSS-pixel points.
fn arc_px(pen: &Pen, c: Vec2, a0: f64, sweep: f64, r: f64) -> Vec<(f64, f64)> {
    let (cx, cy) = pen.px(c);
    (0..=40)
        .map(|i| {
            let a = a0 + sweep * i as f64 / 40.0;
            (cx + r * cos(a), cy - r * sin(a))
        })
        .collect()
}

/// A torque arc about joint c starting at world heading a0: its sweep is proportional to τ (counterclockwise
/// positive), with an arrowhead at the end. Returns its value label and the anchors to try, set once both arcs are
/// drawn (labels keep clear of every arc).
fn torque_arc(
    m: &LensModel,
    pen: &mut Pen,
    c: Vec2,
    a0: f64,
    tau: f64,
    r: f64,
    name: &str,
) -> (String, [(f64, f64, Align); 3]) {
    let sweep = torque_sweep(m, tau);
    let (cx, cy) = pen.px(c);
    let at = |a: f64| (cx + r * cos(a), cy - r * sin(a));
    let pts = arc_px(pen, c, a0, sweep, r);
    let fc = pen.pal.force;
    pen.trace_px(&pts, false);
    pen.s.stroke(&Stroke::new(fc, 3.0));
    let a1 = a0 + sweep;
    if sweep.abs() > 0.05 {
        let (ex, ey) = at(a1);
        let sg = sweep.signum();
        // Screen tangent of a counterclockwise (world) turn at angle a: (−sin a, −cos a).
        let (tx, ty) = (-sg * sin(a1), -sg * cos(a1));
        pen.arrow_px((ex - 9.0 * tx, ey - 9.0 * ty), (ex, ey), fc, 3.0, 10.0);
    }
    let (lx, ly) = at(a0 + sweep / 2.0 + PI);
    let (lx, ly) = (cx + 1.9 * (lx - cx), cy + 1.9 * (ly - cy));
    let text = format!("{name} = {}", fmt_num(tau, 3));
    let at = [
        (lx, ly + 4.0, Align::Center),
        (lx, ly + 20.0, Align::Center),
        (lx, ly - 12.0, Align::Center),
    ];
    (text, at)
}

/// The status line (singular, nearly singular or det J) and the scales.
fn status(m: &LensModel, pen: &mut Pen, step: f64) {
    let j = m.numbers();
    let (text, c) = match (j.singular_kind, j.near_singular) {
        (Some(SingularKind::Straight), _) => {
            ("singular: the arm is straight".to_string(), pen.pal.danger)
        }
        (Some(SingularKind::Folded), _) => {
            ("singular: the arm is folded".to_string(), pen.pal.danger)
        }
        (None, true) => ("nearly singular".to_string(), pen.pal.danger),
        _ => (format!("det J = {}", fmt_num(j.det, 3)), pen.pal.ink),
    };
    pen.pin(&text, Font::bold(13.0), c, (10.0, 20.0, Align::Left));
    let mut legend = format!(
        "grid {step} m · ellipse: 1 m/s drawn as {:.2} m",
        m.velocity_scale()
    );
    if m.transpose {
        legend.push_str(&format!(" · force: 1 N drawn as {:.2} m", m.force_scale()));
    }
    pen.caption(&legend);
}

/// The chart: bands shaded by how near each θ2 is to singular, the frame, the singular lines and q.
pub fn chart(m: &LensModel, ch: &Chart, pen: &mut Pen) {
    bands(m, ch, pen);
    chart_frame(pen, ch);
    singular_lines(ch, pen);
    pen.role(Focus::Robot);
    let q = m.q();
    let (x, y) = ch.to_screen(
        cspace::math::deg_clean(q.th1()),
        cspace::math::deg_clean(q.th2()),
    );
    pen.cross_px(x, y, 9.0, Stroke::new(pen.pal.robot, 1.0).butt());
    pen.circle_px(x, y, 5.0);
    pen.s.fill(
        if m.singular() {
            pen.pal.danger
        } else {
            pen.pal.robot
        },
        false,
    );
    pen.s.stroke(&Stroke::new(pen.pal.bg, 1.5));
}

/// 90 bands of θ2 shaded by 1 − |det J| / max |det J| (det J depends on θ2 alone).
fn bands(m: &LensModel, ch: &Chart, pen: &mut Pen) {
    let [l1, l2] = m.lengths();
    let n = 90;
    for b in 0..n {
        let d0 = -180.0 + 360.0 * b as f64 / n as f64;
        let d1 = d0 + 360.0 / n as f64;
        let man = det(&jacobian2(m.arm(), [0.0, rad(0.5 * (d0 + d1))])).abs() / (l1 * l2);
        let a = 0.4 * (1.0 - man).powi(3);
        let (_, y0) = ch.to_screen(0.0, d1);
        let (_, y1) = ch.to_screen(0.0, d0);
        pen.trace_px(
            &[
                (ch.left, y0),
                (ch.left + ch.size, y0),
                (ch.left + ch.size, y1),
                (ch.left, y1),
            ],
            true,
        );
        pen.s.fill(pen.pal.danger.a(a), false);
    }
}

/// θ2 = 0 (straight) and θ2 = ±180° (folded: the top and bottom edges, glued), labelled.
fn singular_lines(ch: &Chart, pen: &mut Pen) {
    let c = pen.pal.danger;
    for d in [0.0, 180.0, -180.0] {
        let (_, y) = ch.to_screen(0.0, d);
        pen.seg_px(
            (ch.left, y),
            (ch.left + ch.size, y),
            Stroke::new(c, 2.5).butt(),
        );
    }
    let (_, y0) = ch.to_screen(0.0, 0.0);
    pen.label(
        "θ2 = 0: straight",
        Font::new(11.0),
        c,
        &[(ch.left + 4.0, y0 - 5.0, Align::Left)],
    );
    pen.label(
        "θ2 = ±180°: folded",
        Font::new(11.0),
        c,
        &[(ch.left + 4.0, ch.top + 14.0, Align::Left)],
    );
}
