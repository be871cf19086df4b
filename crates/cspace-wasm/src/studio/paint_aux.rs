//! The Studio's second canvas, by mode: the normal circle of the star merge, the SE(2) stack of exact slices seen
//! obliquely, or GJK's Minkowski difference Z with the iteration on display.
use cspace::math::{cos, rad, sin, PI};
use cspace::star::{NormalEntry, Source};
use cspace::{v2, Vec2};

use super::model::StudioModel;
use super::readout::label_entry;
use crate::draw::{fmt_num, Align, Font, Oblique, Pen, Rgba, Stroke, View};

/// Star mode: one arrow per merged entry around the circle (negated robot normals reach the rim, obstacle normals
/// stop short), the current one highlighted, each labelled with its step.
pub fn normal_circle(m: &StudioModel, pen: &mut Pen) {
    let (w, h) = (pen.view.w, pen.view.h);
    let (cx, cy) = (w * 0.5, h * 0.5 + 4.0);
    let r = (w.min(h) * 0.33).max(10.0);
    pen.circle_px(cx, cy, r);
    pen.s.stroke(&Stroke::new(pen.pal.grid, 1.2));
    circle_ticks(pen, (cx, cy), r);
    let ink = pen.pal.ink;
    pen.label(
        "the normal circle, merged by angle",
        Font::bold(12.0),
        ink,
        &[(cx, 16.0, Align::Center)],
    );
    let s = m.star_result();
    let text = format!(
        "blue −n_iR (robot) · grey n_jW (obstacle) · step {}/{}",
        m.step(),
        s.steps.len()
    );
    pen.caption(&text);
    for labels in [false, true] {
        for (t, e) in s.merged.iter().enumerate() {
            normal_arrow(m, pen, (cx, cy), r, t, e, labels);
        }
    }
    pen.s.set_alpha(1.0);
    scan_hand(m, pen, (cx, cy), r);
}

/// While a step plays, a hand sweeps from the previous entry's angle to the current one, in step with the robot
/// copy sliding on the plane.
fn scan_hand(m: &StudioModel, pen: &mut Pen, (cx, cy): (f64, f64), r: f64) {
    let (k, merged) = (m.step(), &m.star_result().merged);
    if m.tween >= 1.0 || k == 0 || k > merged.len() {
        return;
    }
    let cur = merged[k - 1].angle;
    let prev = if k >= 2 { merged[k - 2].angle } else { cur };
    let a = prev + (cur - prev) * m.tween;
    let hand = (cx + r * cos(a), cy - r * sin(a));
    pen.seg_px(
        (cx, cy),
        hand,
        Stroke::new(pen.pal.amber_ink, 2.0).dashed(4.0, 3.0),
    );
}

/// Ticks at 0°, 90°, 180° and 270°, labelled just inside the rim on the side no arrow label uses.
fn circle_ticks(pen: &mut Pen, (cx, cy): (f64, f64), r: f64) {
    let at = |a: f64, rr: f64| (cx + rr * cos(a), cy - rr * sin(a));
    for (d, dx, dy, align) in [
        (0.0, -8.0, 16.0, Align::Right),
        (90.0, 8.0, 16.0, Align::Left),
        (180.0, 8.0, -8.0, Align::Left),
        (270.0, -8.0, -8.0, Align::Right),
    ] {
        let a = rad(d);
        pen.seg_px(
            at(a, r - 4.0),
            at(a, r + 4.0),
            Stroke::new(pen.pal.grid, 1.2),
        );
        let (tx, ty) = at(a, r);
        let muted = pen.pal.muted;
        pen.label(
            &format!("{d}°"),
            Font::new(11.0),
            muted,
            &[(tx + dx, ty + dy, align)],
        );
    }
}

/// Entry t of the merged list: its arrow (first pass) or its label (second pass).
fn normal_arrow(
    m: &StudioModel,
    pen: &mut Pen,
    c: (f64, f64),
    r: f64,
    t: usize,
    e: &NormalEntry,
    labels: bool,
) {
    let k = m.step();
    let robot = e.source == Source::Robot;
    let len = if robot { r } else { r * 0.72 };
    let (current, done) = (t + 1 == k, t < k);
    let current = current || m.hover_step == Some(t + 1);
    let colour = if current {
        pen.pal.amber_ink
    } else if robot {
        pen.pal.robot
    } else {
        pen.pal.slate
    };
    pen.s.set_alpha(if done || current { 1.0 } else { 0.35 });
    let at = |rr: f64| (c.0 + rr * cos(e.angle), c.1 - rr * sin(e.angle));
    if !labels {
        let width = if current { 3.5 } else { 1.8 };
        pen.arrow_px(c, at(len), colour, width, 5.0 + width);
        return;
    }
    let (ca, sa) = (cos(e.angle), sin(e.angle));
    let text = format!("{}·{}", t + 1, label_entry(e.source, e.edge));
    let font = if current {
        Font::bold(12.0)
    } else {
        Font::new(11.0)
    };
    let side = |v: f64| {
        if v > 0.35 {
            Align::Left
        } else if v < -0.35 {
            Align::Right
        } else {
            Align::Center
        }
    };
    let anchor = if robot {
        let (x, y) = at(r + 9.0);
        let dy = if sa > 0.35 {
            -2.0
        } else if sa < -0.35 {
            12.0
        } else {
            4.0
        };
        (x, y + dy, side(ca))
    } else {
        // Beside the obstacle arrow's tip, on its counterclockwise side.
        let (x, y) = at(r * 0.72);
        let (px, py) = (-sa, -ca);
        (x + 9.0 * px, y + 9.0 * py + 4.0, side(px))
    };
    pen.label(
        &text,
        font,
        colour,
        &[
            anchor,
            (anchor.0, anchor.1 + 13.0, anchor.2),
            (anchor.0, anchor.1 - 13.0, anchor.2),
        ],
    );
}

/// Stack mode: the 24 exact slices along a vertical θ axis, the current heading's exact slice in its place, the
/// robot's configuration as a point of SE(2), and the θ ticks.
pub fn stack(m: &StudioModel, pen: &mut Pen) {
    let (w, h) = (pen.view.w, pen.view.h);
    let pts = m
        .slices()
        .iter()
        .flat_map(|(_, s)| s.vertices().iter().copied());
    let ob = Oblique::fit(pts, m.yaw(), m.elevation(), w, h);
    stack_axes(pen, &ob);
    let cur = m.theta();
    let mut drawn = false;
    for (t, s) in m.slices() {
        // Painter's order: bottom to top, the current heading's exact slice in its place.
        if !drawn && cur <= *t {
            stack_slice(pen, &ob, m.star_result().polygon.vertices(), cur, true);
            drawn = true;
        }
        if !m.on_slice_at(*t) {
            stack_slice(pen, &ob, s.vertices(), *t, false);
        }
    }
    if !drawn {
        stack_slice(pen, &ob, m.star_result().polygon.vertices(), cur, true);
    }
    let (qx, qy) = ob.project(m.pose(), cur);
    let robot = pen.pal.robot;
    pen.circle_px(qx, qy, 4.5);
    pen.s.fill(robot, false);
    pen.labels.keep_clear(qx, qy, 5.0);
    pen.label(
        "q",
        Font::new(11.0),
        robot,
        &[
            (qx + 6.0, qy - 4.0, Align::Left),
            (qx - 6.0, qy - 4.0, Align::Right),
        ],
    );
    let text = format!(
        "{} exact slices, 15° apart · drag to rotate ({}°, {}°)",
        m.slices().len(),
        fmt_num(m.yaw_deg(), 0),
        fmt_num(m.elevation_deg(), 0)
    );
    pen.caption(&text);
}

/// The θ axis through the stack's centre with its ticks, and the base directions x and y (to see the rotation); the
/// ticks' labels are pinned, so they are drawn over the slices.
fn stack_axes(pen: &mut Pen, ob: &Oblique) {
    let ink = pen.pal.ink;
    let (a0, a1) = (ob.project(ob.c, -PI), ob.project(ob.c, PI));
    pen.seg_px(
        (a0.0, a0.1 + 10.0),
        (a1.0, a1.1 - 10.0),
        Stroke::new(ink, 1.2),
    );
    let span = 40.0 / ob.scale;
    for (d, name) in [(v2(span, 0.0), "x"), (v2(0.0, span), "y")] {
        let e = ob.project(ob.c + d, -PI);
        let muted = pen.pal.muted;
        pen.seg_px(a0, e, Stroke::new(muted, 1.2));
        pen.text_px(
            name,
            e.0 + 3.0,
            e.1 + 4.0,
            Font::new(11.0),
            muted,
            Align::Left,
        );
    }
    for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
        let (x, y) = ob.project(ob.c, rad(d));
        pen.seg_px((x - 4.0, y), (x + 4.0, y), Stroke::new(ink, 1.2));
        // Pinned: drawn haloed over the finished stack, not under its translucent slices (issue 33.5).
        pen.pin(
            &format!("{d}°"),
            Font::new(11.0),
            ink,
            (x - 6.0, y + 4.0, Align::Right),
        );
        pen.labels.keep_clear(x - 20.0, y, 12.0);
    }
    pen.pin(
        "θ",
        Font::new(11.0),
        ink,
        (a1.0 + 6.0, a1.1 - 6.0, Align::Left),
    );
}

/// One slice of the stack at height θ: faint, or strong for the current heading.
fn stack_slice(pen: &mut Pen, ob: &Oblique, vs: &[Vec2], theta: f64, current: bool) {
    let px: Vec<(f64, f64)> = vs.iter().map(|&v| ob.project(v, theta)).collect();
    pen.trace_px(&px, true);
    let (amber, ink) = (pen.pal.amber, pen.pal.amber_ink);
    if current {
        pen.s.fill(amber.a(0.62), false);
        pen.s.stroke(&Stroke::new(ink, 2.6));
    } else {
        pen.s.fill(amber.a(0.16), false);
        pen.s.stroke(&Stroke::new(ink.a(0.55), 1.0));
    }
}

/// GJK mode: Z = A ⊖ B with the origin, the simplex, the nearest point x_k and the support point z_k of the
/// iteration on display; at the end, the certificate line (or the overlap).
pub fn difference(m: &StudioModel, pen: &mut Pen) {
    let Some(z) = m.minkowski_difference() else {
        return;
    };
    let (w, h) = (pen.view.w, pen.view.h);
    let extent = z
        .vertices()
        .iter()
        .fold(0.1f64, |e, p| e.max(p.x.abs()).max(p.y.abs()));
    // Half-size in steps of 0.25 m, so the view does not breathe on every drag.
    pen.view = View::new(w, h, 0.0, 0.0, (extent * 1.12 / 0.25).ceil() * 0.25);
    let half = pen.view.half;
    let grid = Stroke::new(pen.pal.grid, 1.0);
    pen.seg(v2(-2.0 * half, 0.0), v2(2.0 * half, 0.0), grid);
    pen.seg(v2(0.0, -2.0 * half), v2(0.0, 2.0 * half), grid);
    let magenta = pen.pal.difference;
    pen.fill_poly(z.vertices(), magenta.a(0.13));
    pen.stroke_poly(z.vertices(), true, Stroke::new(magenta, 1.6));
    for &p in z.vertices() {
        pen.dot(p, 2.2, magenta);
    }
    iteration(m, pen);
    let ink = pen.pal.ink;
    let (ox, oy) = pen.px(v2(0.0, 0.0));
    pen.cross_px(ox, oy, 7.0, Stroke::new(ink, 1.8).butt());
    pen.label(
        "origin",
        Font::new(12.0),
        ink,
        &[
            (ox + 6.0, oy + 14.0, Align::Left),
            (ox - 6.0, oy + 14.0, Align::Right),
        ],
    );
    pen.label(
        "Z = robot ⊖ obstacle",
        Font::bold(12.0),
        ink,
        &[(8.0, 16.0, Align::Left)],
    );
    let (shown, o) = (m.gjk_shown(), m.gjk_output());
    let note = if shown != m.gjk_trace().len() {
        format!(
            "iteration {shown} of {}: simplex, nearest point x{shown}, support z{shown}",
            o.iterations
        )
    } else if o.intersecting {
        "the origin lies in Z: the bodies overlap".to_string()
    } else {
        format!(
            "green line: certificate · ‖x{shown}‖ = {} m",
            fmt_num(o.distance, 3)
        )
    };
    pen.caption(&note);
}

/// The iteration on display: the certificate (last, separated) or the bound through z_k, the simplex, x_k, z_k.
fn iteration(m: &StudioModel, pen: &mut Pen) {
    let (o, shown) = (m.gjk_output(), m.gjk_shown());
    let last = shown == m.gjk_trace().len();
    let Some(st) = shown.checked_sub(1).and_then(|k| m.gjk_trace().get(k)) else {
        return;
    };
    let x = st.nearest;
    let xl = x.norm();
    let perp = v2(-x.y, x.x);
    if last && !o.intersecting && xl > 0.0 {
        // The certificate: the supporting line through x ⟂ x; no point of Z lies on the origin's side.
        let (d, u, far) = (perp / xl, x / xl, 4.0 * pen.view.half);
        let band = [
            x - d * far,
            x + d * far,
            x + d * far - u * far,
            x - d * far - u * far,
        ];
        pen.fill_poly(&band, pen.pal.start.a(0.08));
        pen.line(x, perp, Stroke::new(pen.pal.start, 2.5));
    } else if xl > 0.0 {
        // The line through z_k ⟂ x_k bounds how far Z reaches toward the origin.
        pen.line(
            st.support,
            perp,
            Stroke::new(pen.pal.amber_ink, 1.2).dashed(6.0, 4.0),
        );
        pen.line(x, perp, Stroke::new(pen.pal.muted, 1.0).dashed(6.0, 4.0));
    }
    simplex(pen, &st.simplex);
    let ink = pen.pal.ink;
    pen.seg(Vec2::zeros(), x, Stroke::new(ink, 1.4).dashed(6.0, 4.0));
    pen.dot(x, 4.5, ink);
    pen.label_near(x, &format!("x{shown}"), Font::bold(12.0), ink);
    if !(last && o.intersecting) {
        let hot = pen.pal.amber_ink;
        pen.dot(st.support, 4.5, hot);
        pen.label_near(st.support, &format!("z{shown}"), Font::bold(12.0), hot);
    }
}

/// GJK's simplex: a point, a segment or a filled triangle.
fn simplex(pen: &mut Pen, pts: &[Vec2]) {
    let robot: Rgba = pen.pal.robot;
    if pts.len() == 1 {
        pen.dot(pts[0], 5.0, robot);
        return;
    }
    if pts.len() == 3 {
        pen.fill_poly(pts, robot.a(0.15));
    }
    pen.stroke_poly(pts, pts.len() == 3, Stroke::new(robot, 2.4));
    for &p in pts {
        pen.dot(p, 3.5, robot);
    }
}
