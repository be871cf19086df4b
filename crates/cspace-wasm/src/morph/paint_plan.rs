//! The planner panel's layers (issue 30): on the raster's own pixels (so the glued torus wears them too) the cells a
//! search has expanded, lightly, and its frontier, strongly; over the chart the current cell, the field's walk, the
//! roadmap's or tree's nodes and edges, and at the end the path, each split where it crosses a glued edge.
use cspace::math::deg_clean;
use cspace::raster::{BitGrid, TorusGrid};

use super::model::MorphModel;
use super::plan::Run;
use crate::draw::cells::Cells;
use crate::draw::{key, Chart, Key, Mark, Pen, Rgba, Stroke};

/// a, mixed with `t` of b (opaque).
fn mix(a: Rgba, b: Rgba, t: f64) -> Rgba {
    let m = |x: u8, y: u8| (x as f64 + (y as f64 - x as f64) * t).round() as u8;
    Rgba(m(a.0, b.0), m(a.1, b.1), m(a.2, b.2), 0xff)
}

/// The searches' expanded cells and frontier, painted over the raster's pixels.
pub fn overlay(m: &MorphModel, pen: &Pen, cells: &mut Cells) {
    let Some(Run::Search(s)) = m.plan.current() else {
        return;
    };
    let g = m.grid();
    let step = m.plan.shown();
    let mut done = BitGrid::new(g.n1, g.n2);
    for &k in &s.expanded[..step] {
        done.set(k as usize / g.n2, k as usize % g.n2, true);
    }
    cells.overlay(&done, mix(pen.pal.free, pen.pal.path, 0.3));
    let mut open = BitGrid::new(g.n1, g.n2);
    for c in s.frontier_at(step) {
        open.set(c[0], c[1], true);
    }
    cells.overlay(&open, pen.pal.path);
}

/// A polyline in degrees cut where a step jumps across a glued edge (more than 180° on an axis), in screen points.
fn pieces(ch: &Chart, pts: &[[f64; 2]]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (k, p) in pts.iter().enumerate() {
        if k > 0 && ((p[0] - pts[k - 1][0]).abs() > 180.0 || (p[1] - pts[k - 1][1]).abs() > 180.0) {
            out.push(Vec::new());
        }
        if let Some(v) = out.last_mut() {
            v.push(ch.to_screen(p[0], p[1]));
        }
    }
    out.retain(|v| v.len() > 1);
    out
}

fn cell_deg(g: TorusGrid, c: [usize; 2]) -> [f64; 2] {
    [deg_clean(g.theta1(c[0])), deg_clean(g.theta2(c[1]))]
}

/// A path drawn in the path colour over a halo.
fn stroke_path(pen: &mut Pen, ch: &Chart, pts: &[[f64; 2]], width: f64) {
    for piece in pieces(ch, pts) {
        pen.trace_px(&piece, false);
        pen.s.stroke(&Stroke::new(pen.pal.bg, width + 2.5));
        pen.trace_px(&piece, false);
        pen.s.stroke(&Stroke::new(pen.pal.path_ink, width));
    }
}

/// The run's marks over the chart.
pub fn marks(m: &MorphModel, ch: &Chart, pen: &mut Pen) {
    let g = m.grid();
    let step = m.plan.shown();
    match m.plan.current() {
        Some(Run::Search(s)) => {
            if let Some(&k) = step.checked_sub(1).and_then(|i| s.expanded.get(i)) {
                let [a, b] = cell_deg(g, [k as usize / g.n2, k as usize % g.n2]);
                let (x, y) = ch.to_screen(a, b);
                pen.circle_px(x, y, 6.0);
                pen.s.stroke(&Stroke::new(pen.pal.path_ink, 2.0));
            }
            if let (Some(p), true) = (&s.path, step == s.expanded.len()) {
                let pts: Vec<[f64; 2]> = p.cells.iter().map(|&c| cell_deg(g, c)).collect();
                stroke_path(pen, ch, &pts, 2.5);
            }
        }
        Some(Run::Field(d)) => {
            let pts: Vec<[f64; 2]> = d.cells[..=step.min(d.cells.len() - 1)]
                .iter()
                .map(|&c| cell_deg(g, c))
                .collect();
            stroke_path(pen, ch, &pts, 2.5);
            if let Some(&[a, b]) = pts.last() {
                let (x, y) = ch.to_screen(a, b);
                pen.cross_px(x, y, 6.0, Stroke::new(pen.pal.path_ink, 2.0).butt());
            }
        }
        Some(Run::Roadmap(r)) => roadmap(r, step, ch, pen),
        None => {}
    }
}

/// A roadmap's or tree's first `step` nodes and the edges between them; at the end, the path of nodes.
fn roadmap(r: &cspace::plan::Roadmap, step: usize, ch: &Chart, pen: &mut Pen) {
    let deg = |k: u32| {
        let q = r.nodes[k as usize];
        [deg_clean(q.th1()), deg_clean(q.th2())]
    };
    let shown = |e: &[u32; 2]| (e[0] as usize) < step && (e[1] as usize) < step;
    let edge = Stroke::new(pen.pal.path.a(0.85), 1.2);
    for e in r.edges.iter().filter(|e| shown(e)) {
        let (a, b) = (deg(e[0]), deg(e[1]));
        // The short way round: an edge across a glued edge is drawn as its two halves.
        let d = [
            cspace::math::wrap_pi((b[0] - a[0]).to_radians()).to_degrees(),
            cspace::math::wrap_pi((b[1] - a[1]).to_radians()).to_degrees(),
        ];
        for (from, sign) in [(a, 1.0), (b, -1.0)] {
            let to = [from[0] + sign * d[0] / 2.0, from[1] + sign * d[1] / 2.0];
            pen.seg_px(
                ch.to_screen(from[0], from[1]),
                ch.to_screen(to[0], to[1]),
                edge,
            );
        }
    }
    for k in 0..step.min(r.nodes.len()) {
        let [a, b] = deg(k as u32);
        let (x, y) = ch.to_screen(a, b);
        pen.circle_px(x, y, 1.6);
        pen.s.fill(pen.pal.path_ink, false);
    }
    if step >= r.nodes.len() && r.joined {
        let pts: Vec<[f64; 2]> = r.path.iter().map(|&k| deg(k)).collect();
        stroke_path(pen, ch, &pts, 2.5);
    }
}

/// The panel's keys.
pub fn keys(m: &MorphModel) -> Vec<Key> {
    match m.plan.current() {
        Some(Run::Search(_)) => vec![
            key(
                "--cs-path",
                Mark::Fill,
                "the search's frontier (open cells); expanded cells lightly",
            ),
            key(
                "--cs-path-ink",
                Mark::Ring,
                "ring: the cell expanded last; at the end, the path it found",
            ),
        ],
        Some(Run::Field(_)) => vec![key(
            "--cs-path-ink",
            Mark::Line,
            "the potential field's descent; a cross where it stands",
        )],
        Some(Run::Roadmap(_)) => vec![key(
            "--cs-path",
            Mark::Dot,
            "the roadmap's (or tree's) nodes and edges; at the end, its path",
        )],
        None => Vec::new(),
    }
}
