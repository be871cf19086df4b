//! Screen ↔ world maps for the canvases (pure arithmetic, so the element never does geometry): the workspace
//! window, the torus chart, and the oblique projection of the SE(2) stack.
use cspace::math::{cos, sin, PI};
use cspace::{v2, Vec2};

/// A square world window [cx − half, cx + half]² shown in a w × h CSS-pixel canvas, y up, letterboxed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    pub w: f64,
    pub h: f64,
    pub cx: f64,
    pub cy: f64,
    pub half: f64,
}

impl View {
    pub fn new(w: f64, h: f64, cx: f64, cy: f64, half: f64) -> Self {
        View {
            w: w.max(1.0),
            h: h.max(1.0),
            cx,
            cy,
            half: half.max(1e-9),
        }
    }
    /// CSS pixels per metre.
    pub fn scale(&self) -> f64 {
        self.w.min(self.h) / (2.0 * self.half)
    }
    pub fn to_screen(&self, x: f64, y: f64) -> (f64, f64) {
        let s = self.scale();
        (
            self.w / 2.0 + (x - self.cx) * s,
            self.h / 2.0 - (y - self.cy) * s,
        )
    }
    /// A CSS-pixel point in the world.
    pub fn world(&self, px: f64, py: f64) -> Vec2 {
        let (x, y) = self.to_world(px, py);
        v2(x, y)
    }
    pub fn to_world(&self, px: f64, py: f64) -> (f64, f64) {
        let s = self.scale();
        (
            self.cx + (px - self.w / 2.0) / s,
            self.cy - (py - self.h / 2.0) / s,
        )
    }
}

/// The torus chart [−180°, 180°)² in a canvas with margins for ticks: θ1 across (left → right), θ2 up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chart {
    pub w: f64,
    pub h: f64,
    pub left: f64,
    pub top: f64,
    pub size: f64,
}

impl Chart {
    pub fn new(w: f64, h: f64) -> Self {
        let (ml, mb, mt, mr) = (40.0, 22.0, 10.0, 14.0);
        let size = (w - ml - mr).min(h - mt - mb).max(10.0);
        Chart {
            w,
            h,
            left: ml,
            top: mt,
            size,
        }
    }
    /// The chart's canvas as a pixel window (its world is the canvas itself).
    pub fn canvas(&self) -> View {
        View::new(self.w, self.h, 0.0, 0.0, 1.0)
    }
    /// Degrees → CSS pixels.
    pub fn to_screen(&self, d1: f64, d2: f64) -> (f64, f64) {
        (
            self.left + (d1 + 180.0) / 360.0 * self.size,
            self.top + (180.0 - d2) / 360.0 * self.size,
        )
    }
    /// CSS pixels → degrees, or `None` outside the square.
    pub fn to_deg(&self, px: f64, py: f64) -> Option<(f64, f64)> {
        let u = (px - self.left) / self.size;
        let v = (py - self.top) / self.size;
        if !(0.0..=1.0).contains(&u) || !(0.0..=1.0).contains(&v) {
            return None;
        }
        Some((u * 360.0 - 180.0, 180.0 - v * 360.0))
    }
}

/// The two canvases of an arm widget: a workspace window about the base and a torus chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmViews {
    pub ws: View,
    pub chart: Chart,
}

impl ArmViews {
    /// A workspace showing the disc of radius `half` about the base, beside a chart.
    pub fn new(half: f64) -> ArmViews {
        ArmViews {
            ws: View::new(300.0, 300.0, 0.0, 0.0, half),
            chart: Chart::new(300.0, 300.0),
        }
    }
    /// New canvas sizes (CSS pixels), the workspace still showing `half` metres about the base.
    pub fn resize(&mut self, ws: (f64, f64), chart: (f64, f64), half: f64) {
        self.ws = View::new(ws.0, ws.1, 0.0, 0.0, half);
        self.chart = Chart::new(chart.0, chart.1);
    }
    /// The same canvases showing `half` metres.
    pub fn refit(&mut self, half: f64) {
        self.ws = View::new(self.ws.w, self.ws.h, 0.0, 0.0, half);
    }
    /// A point of canvas k's world (0: metres; 1: degrees on the chart) in CSS pixels.
    pub fn to_screen(&self, k: usize, x: f64, y: f64) -> (f64, f64) {
        if k == 0 {
            self.ws.to_screen(x, y)
        } else {
            self.chart.to_screen(x, y)
        }
    }
}

/// The stack's oblique projection: world (x, y, θ) → canvas CSS pixels, θ up a vertical axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oblique {
    /// The centre of the stack's footprint.
    pub c: Vec2,
    k: f64,
    /// CSS pixels per metre.
    pub scale: f64,
    ox: f64,
    oy: f64,
    sy: f64,
    cy: f64,
    se: f64,
    ce: f64,
}

impl Oblique {
    /// A projection fitting the points of every slice into a w × h canvas, turned by `yaw` about the θ axis and
    /// seen from `elevation` (radians).
    pub fn fit(
        points: impl Iterator<Item = Vec2> + Clone,
        yaw: f64,
        elevation: f64,
        w: f64,
        h: f64,
    ) -> Oblique {
        let (lo, hi) = match cspace::polygon::aabb(&points.clone().collect::<Vec<_>>()) {
            Some(b) => b,
            None => (Vec2::zeros(), v2(1.0, 1.0)),
        };
        let c = (lo + hi) * 0.5;
        let r = points.fold(1e-3f64, |m, p| m.max((p - c).norm()));
        let k = 1.15 * r / PI;
        let (se, ce) = (sin(elevation), cos(elevation));
        let half_w = r * 1.06;
        let half_h = r * se + PI * k * ce;
        let scale = ((w * 0.5 - 6.0) / half_w)
            .min((h * 0.5 - 22.0) / half_h)
            .max(1e-6);
        Oblique {
            c,
            k,
            scale,
            ox: w * 0.5,
            oy: h * 0.5 + 4.0,
            sy: sin(yaw),
            cy: cos(yaw),
            se,
            ce,
        }
    }
    /// The configuration (p, θ) on the canvas.
    pub fn project(&self, p: Vec2, theta: f64) -> (f64, f64) {
        let (u, v) = (p.x - self.c.x, p.y - self.c.y);
        let u2 = self.cy * u - self.sy * v;
        let v2_ = self.sy * u + self.cy * v;
        let w = theta * self.k;
        (
            self.ox + u2 * self.scale,
            self.oy - (w * self.ce + v2_ * self.se) * self.scale,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn round_trips() {
        let v = View::new(400.0, 300.0, 0.1, -0.2, 2.2);
        let (x, y) = v.to_world(123.0, 45.0);
        let (px, py) = v.to_screen(x, y);
        assert!((px - 123.0).abs() < 1e-9 && (py - 45.0).abs() < 1e-9);
        let c = Chart::new(400.0, 400.0);
        let (d1, d2) = c.to_deg(200.0, 100.0).unwrap();
        let (px, py) = c.to_screen(d1, d2);
        assert!((px - 200.0).abs() < 1e-9 && (py - 100.0).abs() < 1e-9);
        assert!(c.to_deg(1.0, 1.0).is_none());
    }
}
