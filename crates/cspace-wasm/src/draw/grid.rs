//! Grids and frames: the metre grid of a workspace, and the frame of a torus chart with its ticks, axis names and
//! the arrows that say which edges are glued.
use cspace::v2;

use super::pen::Pen;
use super::surface::{Align, Font, Stroke};
use super::text::fmt_num;
use super::view::Chart;

/// Grid lines every `step` metres across the whole canvas; the axes through the origin slightly heavier if asked.
pub fn metre_grid(pen: &mut Pen, step: f64, heavy_axes: bool) {
    let v = pen.view;
    let (x0, y1) = v.to_world(0.0, 0.0);
    let (x1, y0) = v.to_world(v.w, v.h);
    let step = grid_step(step, (x1 - x0).max(y1 - y0));
    let st = Stroke::new(pen.pal.grid, 1.0).butt();
    // Vertical lines at x = g, then horizontal ones at y = g.
    for (lo, hi, vertical) in [(x0, x1, true), (y0, y1, false)] {
        let mut g = (lo / step).floor() * step;
        while g <= hi + 1e-9 {
            let (a, b) = if vertical {
                (v2(g, y0), v2(g, y1))
            } else {
                (v2(x0, g), v2(x1, g))
            };
            let width = if heavy_axes && g == 0.0 { 1.6 } else { 1.0 };
            pen.seg(a, b, Stroke { width, ..st });
            g += step;
        }
    }
}

/// The grid's step for a view `span` metres wide: `step`, or ten times it as often as needed to keep at most 100
/// lines a side (issue 35.1: a scene with coordinates near 1e6 m drew millions of half-metre lines and froze the page).
pub fn grid_step(step: f64, span: f64) -> f64 {
    let mut s = step.max(1e-9);
    while span.is_finite() && span / s > GRID_LINES_MAX {
        s *= 10.0;
    }
    s
}

/// The most grid lines drawn along a side.
pub const GRID_LINES_MAX: f64 = 100.0;

/// The chart's frame, ticks every 90° with their degrees, the axis names between two ticks, and the glued edges:
/// single arrows mark left ≡ right (θ1 wraps), double arrows bottom ≡ top (θ2 wraps). Every text goes through the
/// label placer, so later labels keep clear of it.
pub fn chart_frame(pen: &mut Pen, ch: &Chart) {
    chart_frame_named(pen, ch, ["θ1 →", "θ2 ↑"]);
}

/// [`chart_frame`] with other names for the axes (across, up): a four-bar's chart is (θ2, θ4).
pub fn chart_frame_named(pen: &mut Pen, ch: &Chart, names: [&str; 2]) {
    let (ink, seam) = (pen.pal.ink, pen.pal.seam);
    pen.trace_px(
        &[
            (ch.left, ch.top),
            (ch.left + ch.size, ch.top),
            (ch.left + ch.size, ch.top + ch.size),
            (ch.left, ch.top + ch.size),
        ],
        true,
    );
    pen.s.stroke(&Stroke::new(ink, 1.0).butt());
    let font = Font::new(11.0);
    let bottom = ch.top + ch.size;
    // The ten ticks in one path, one stroke.
    pen.s.begin_path();
    for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
        let (x, _) = ch.to_screen(d, 0.0);
        let (_, y) = ch.to_screen(0.0, d);
        pen.s.move_to(x, bottom);
        pen.s.line_to(x, bottom + 4.0);
        pen.s.move_to(ch.left - 4.0, y);
        pen.s.line_to(ch.left, y);
    }
    pen.s.stroke(&Stroke::new(ink, 1.0).butt());
    for d in [-180.0, -90.0, 0.0, 90.0, 180.0] {
        let (x, _) = ch.to_screen(d, 0.0);
        pen.label(
            &format!("{}°", fmt_num(d, 0)),
            font,
            ink,
            &[(x, bottom + 16.0, Align::Center)],
        );
        let (_, y) = ch.to_screen(0.0, d);
        pen.label(
            &fmt_num(d, 0),
            font,
            ink,
            &[(ch.left - 6.0, y + 4.0, Align::Right)],
        );
    }
    let (x, _) = ch.to_screen(45.0, 0.0);
    pen.label(names[0], font, ink, &[(x, bottom + 16.0, Align::Center)]);
    let (_, y) = ch.to_screen(0.0, 135.0);
    pen.label(
        names[1],
        font,
        ink,
        &[(ch.left - 6.0, y + 4.0, Align::Right)],
    );
    glue_arrows(pen, ch, seam);
}

/// The glue marks on the chart's edges.
fn glue_arrows(pen: &mut Pen, ch: &Chart, c: super::palette::Rgba) {
    let st = Stroke::new(c, 1.6);
    let chevron = |pen: &mut Pen, x: f64, y: f64, dx: f64, dy: f64| {
        pen.trace_px(
            &[
                (x - 5.0 * dx + 4.0 * dy, y - 5.0 * dy - 4.0 * dx),
                (x, y),
                (x - 5.0 * dx - 4.0 * dy, y - 5.0 * dy + 4.0 * dx),
            ],
            false,
        );
        pen.s.stroke(&st);
    };
    let mid = ch.top + ch.size / 2.0;
    chevron(pen, ch.left, mid - 4.0, 0.0, -1.0);
    chevron(pen, ch.left + ch.size, mid - 4.0, 0.0, -1.0);
    let midx = ch.left + ch.size / 2.0;
    for off in [0.0, 7.0] {
        chevron(pen, midx + off, ch.top, 1.0, 0.0);
        chevron(pen, midx + off, ch.top + ch.size, 1.0, 0.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_thins_out_for_a_huge_view() {
        assert_eq!(grid_step(0.5, 4.0), 0.5);
        assert_eq!(grid_step(0.5, 2e6), 50_000.0);
        assert!(2e6 / grid_step(0.5, 2e6) <= GRID_LINES_MAX);
        assert_eq!(grid_step(0.5, f64::INFINITY), 0.5);
    }
}
