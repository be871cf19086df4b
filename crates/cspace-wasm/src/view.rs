//! Screen ↔ world maps for the canvases (pure arithmetic, so the element never does geometry).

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
        let (ml, mb, mt, mr) = (34.0, 30.0, 10.0, 18.0);
        let size = (w - ml - mr).min(h - mt - mb).max(10.0);
        Chart {
            w,
            h,
            left: ml,
            top: mt,
            size,
        }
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
