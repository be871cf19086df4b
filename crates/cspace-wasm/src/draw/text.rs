//! Labels that neither overlap each other nor leave the canvas, and the one number formatter every readout and
//! figure uses (the minus sign, no "−0").
use super::palette::Rgba;
use super::surface::{text_box, Align, Font, Surface, TextStyle};

/// A number with `d` decimals, with the minus sign (U+2212) and without "−0".
pub fn fmt_num(x: f64, d: usize) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "—".into()
        } else if x > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        };
    }
    let s = format!("{x:.d$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s.replace('-', "−")
    }
}

/// A number with at most `d` decimals and no trailing zeros ("0.11", "0.3", "0").
pub fn trim_num(x: f64, d: usize) -> String {
    let s = fmt_num(x, d);
    if !s.contains('.') {
        return s;
    }
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Whether two boxes [x, y, w, h] overlap (touching is not overlapping).
pub fn overlaps(a: [f64; 4], b: [f64; 4]) -> bool {
    a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3]
}

/// How much of box a lies outside a w × h canvas (0 when inside).
fn outside(a: [f64; 4], w: f64, h: f64) -> f64 {
    (-a[0]).max(0.0) + (a[0] + a[2] - w).max(0.0) + (-a[1]).max(0.0) + (a[1] + a[3] - h).max(0.0)
}

/// A baseline anchor: (x, y, alignment).
pub type Anchor = (f64, f64, Align);

/// The labels set so far in one frame, and the places they must keep clear of.
#[derive(Debug, Clone, Default)]
pub struct Labels {
    w: f64,
    h: f64,
    /// Boxes of the labels set, in order.
    pub placed: Vec<[f64; 4]>,
    /// Boxes of marks labels must not cover (handles, arrow heads).
    pub keep_clear: Vec<[f64; 4]>,
}

/// A label to place: its text and style, and the anchor positions to try, best first.
pub struct Label<'a> {
    pub text: &'a str,
    pub font: Font,
    pub color: Rgba,
    pub halo: Option<Rgba>,
    /// (x, y, alignment) of the baseline anchor.
    pub at: &'a [Anchor],
}

impl Labels {
    pub fn new(w: f64, h: f64) -> Labels {
        Labels {
            w,
            h,
            ..Default::default()
        }
    }
    /// Keeps a circle of radius r about (x, y) free of labels.
    pub fn keep_clear(&mut self, x: f64, y: f64, r: f64) {
        self.keep_clear.push([x - r, y - r, 2.0 * r, 2.0 * r]);
    }
    fn cost(&self, b: [f64; 4]) -> f64 {
        let hits = self
            .placed
            .iter()
            .chain(&self.keep_clear)
            .filter(|o| overlaps(b, **o))
            .count();
        1e6 * outside(b, self.w, self.h) + hits as f64
    }
    /// Sets the label at the first candidate that is inside the canvas and clear of every earlier label and mark;
    /// failing that, at the least bad candidate moved inside the canvas. Returns its box.
    pub fn set(&mut self, s: &mut dyn Surface, l: &Label) -> [f64; 4] {
        let width = s.measure(l.text, l.font);
        let mut best: Option<(f64, Anchor, [f64; 4])> = None;
        for &(x, y, align) in l.at {
            let b = text_box(x, y, width, l.font, align);
            let c = self.cost(b);
            if best.as_ref().is_none_or(|(bc, ..)| c < *bc) {
                best = Some((c, (x, y, align), b));
            }
            if c == 0.0 {
                break;
            }
        }
        let Some((_, (mut x, mut y, align), mut b)) = best else {
            return [0.0; 4];
        };
        // Pull a box that pokes out back inside (never a panic, whatever the sizes).
        let dx = (2.0 - b[0]).max(0.0)
            - (b[0] + b[2] - (self.w - 2.0))
                .max(0.0)
                .min((b[0] - 2.0).max(0.0));
        let dy = (2.0 - b[1]).max(0.0)
            - (b[1] + b[3] - (self.h - 2.0))
                .max(0.0)
                .min((b[1] - 2.0).max(0.0));
        (x, y) = (x + dx, y + dy);
        b = [b[0] + dx, b[1] + dy, b[2], b[3]];
        let mut style = TextStyle::new(l.font, l.color).align(align);
        style.halo = l.halo;
        s.text(l.text, x, y, &style);
        self.placed.push(b);
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::surface::Recorder;

    #[test]
    fn numbers_print_with_the_minus_sign_and_never_minus_zero() {
        assert_eq!(fmt_num(-1.0, 3), "−1.000");
        assert_eq!(fmt_num(-0.0004, 3), "0.000");
        assert_eq!(fmt_num(2.5, 0), "2");
        assert_eq!(trim_num(0.110, 3), "0.11");
        assert_eq!(trim_num(-0.0, 3), "0");
        assert_eq!(fmt_num(f64::INFINITY, 1), "∞");
    }

    #[test]
    fn labels_avoid_each_other_and_stay_inside() {
        let mut rec = Recorder::default();
        let mut l = Labels::new(200.0, 100.0);
        let font = Font::new(12.0);
        let at = [(10.0, 20.0, Align::Left), (10.0, 40.0, Align::Left)];
        let lab = |t| Label {
            text: t,
            font,
            color: Rgba::hex(0),
            halo: None,
            at: &at,
        };
        let a = l.set(&mut rec, &lab("first label"));
        let b = l.set(&mut rec, &lab("second label"));
        assert!(!overlaps(a, b), "{a:?} {b:?}");
        let far = [(190.0, 5.0, Align::Left)];
        let c = l.set(
            &mut rec,
            &Label {
                text: "edge",
                font,
                color: Rgba::hex(0),
                halo: None,
                at: &far,
            },
        );
        assert!(c[0] >= 0.0 && c[0] + c[2] <= 200.0 && c[1] >= 0.0, "{c:?}");
    }
}
