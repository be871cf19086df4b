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

/// A stroke labels keep clear of: its end points and half-width, CSS pixels.
pub type Segment = ((f64, f64), (f64, f64), f64);

/// What a label's place costs, compared in order: (outside the canvas and boxes covered, strokes crossed, faint
/// outlines crossed).
type Cost = (f64, usize, usize);

/// A search for a better place: how many 10 px rings out, and which cost is good enough.
type Goal = (usize, fn(&Cost) -> bool);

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
    /// Strokes labels must not cross (arrows, links): end points and half-width, CSS pixels.
    pub segments: Vec<Segment>,
    /// Outlines labels should not cross when they can help it (an ellipse's dashed edge), after the strokes.
    pub faint: Vec<Segment>,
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
    /// Keeps a stroke from a to b (CSS pixels, `half` its half-width) free of labels.
    pub fn keep_clear_segment(&mut self, a: (f64, f64), b: (f64, f64), half: f64) {
        self.segments.push((a, b, half));
    }
    /// Keeps a faint outline's piece (an ellipse's edge) free of labels where a place clear of the strokes allows.
    pub fn keep_faint_clear_segment(&mut self, a: (f64, f64), b: (f64, f64), half: f64) {
        self.faint.push((a, b, half));
    }
    /// Reserves a box (a pinned label drawn later) that every later label keeps clear of.
    pub fn reserve(&mut self, b: [f64; 4]) {
        self.placed.push(b);
    }
    /// What placing a box costs: (hard, strokes, faint). Hard: pixels outside the canvas, then boxes it covers;
    /// then the strokes it crosses; then the faint outlines it crosses.
    fn cost(&self, b: [f64; 4]) -> Cost {
        let boxes = self
            .placed
            .iter()
            .chain(&self.keep_clear)
            .filter(|o| overlaps(b, **o))
            .count();
        let crossed = |set: &[Segment]| {
            set.iter()
                .filter(|&&(p, q, half)| segment_hits_box(p, q, grow(b, half)))
                .count()
        };
        (
            1e6 * outside(b, self.w, self.h) + boxes as f64,
            crossed(&self.segments),
            crossed(&self.faint),
        )
    }
    /// How far to move box b to bring it inside the canvas with a 2 px margin (never a panic, whatever the sizes).
    fn pull_inside(&self, b: [f64; 4]) -> (f64, f64) {
        let pull = |lo: f64, len: f64, size: f64| {
            (2.0 - lo).max(0.0) - (lo + len - (size - 2.0)).max(0.0).min((lo - 2.0).max(0.0))
        };
        (pull(b[0], b[2], self.w), pull(b[1], b[3], self.h))
    }
    /// Sets the label at the best of its candidates: inside the canvas and clear of every earlier label and mark,
    /// crossing as few strokes as it can. When no candidate is clear, the nearest ring about the first candidate
    /// with a clear place is searched; failing that, the least bad place is moved inside the canvas. Returns its box.
    pub fn set(&mut self, s: &mut dyn Surface, l: &Label) -> [f64; 4] {
        let width = s.measure(l.text, l.font);
        let pick = |labels: &Labels, anchors: &mut dyn Iterator<Item = Anchor>| {
            anchors
                .map(|(x, y, align)| {
                    let b = text_box(x, y, width, l.font, align);
                    (labels.cost(b), (x, y, align), b)
                })
                .min_by(|a, b| {
                    let (x, y) = (a.0, b.0);
                    x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2))
                })
        };
        let mut best = pick(self, &mut l.at.iter().copied()).map(|(c, a, b)| {
            let (dx, dy) = self.pull_inside(b);
            ((c, a, b), (a.0 + dx, a.1 + dy, a.2))
        });
        // Not clear: search rings about the best candidate brought inside the canvas, out to 90 px for a place clear
        // of labels and marks, or to 40 px for one that also crosses no stroke (first: and no faint outline).
        if let Some(((cost, ..), inside)) = best.filter(|((c, ..), _)| *c != (0.0, 0, 0)) {
            let clear: fn(&Cost) -> bool = |c| c.0 == 0.0;
            let unstroked: fn(&Cost) -> bool = |c| c.0 == 0.0 && c.1 == 0;
            let untouched: fn(&Cost) -> bool = |c| *c == (0.0, 0, 0);
            let goals: &[Goal] = if cost.0 > 0.0 {
                &[(9, clear)]
            } else {
                &[(6, untouched), (4, unstroked)]
            };
            'search: for &(rings, good) in goals {
                for r in 0..=rings {
                    let mut around: Box<dyn Iterator<Item = Anchor>> = if r == 0 {
                        Box::new(core::iter::once(inside))
                    } else {
                        Box::new(ring(inside, r))
                    };
                    if let Some(found) = pick(self, &mut *around).filter(|(c, ..)| good(c)) {
                        best = Some((found, found.1));
                        break 'search;
                    }
                }
            }
        }
        let Some(((_, (x, y, align), b), _)) = best else {
            return [0.0; 4];
        };
        let (dx, dy) = self.pull_inside(b);
        let (x, y) = (x + dx, y + dy);
        let b = [b[0] + dx, b[1] + dy, b[2], b[3]];
        let mut style = TextStyle::new(l.font, l.color).align(align);
        style.halo = l.halo;
        s.text(l.text, x, y, &style);
        self.placed.push(b);
        b
    }
}

/// Twelve candidate anchors on the ring 10·r pixels about an anchor.
fn ring((x, y, align): Anchor, r: usize) -> impl Iterator<Item = Anchor> {
    (0..12).map(move |k| {
        let a = core::f64::consts::TAU * k as f64 / 12.0;
        let d = 10.0 * r as f64;
        (x + d * libm::cos(a), y + d * libm::sin(a), align)
    })
}

/// Box b grown by d on every side.
fn grow(b: [f64; 4], d: f64) -> [f64; 4] {
    [b[0] - d, b[1] - d, b[2] + 2.0 * d, b[3] + 2.0 * d]
}

/// Whether the segment p q meets the box [x, y, w, h] (Liang–Barsky clipping).
pub fn segment_hits_box(p: (f64, f64), q: (f64, f64), b: [f64; 4]) -> bool {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (den, num) in [
        (-dx, p.0 - b[0]),
        (dx, b[0] + b[2] - p.0),
        (-dy, p.1 - b[1]),
        (dy, b[1] + b[3] - p.1),
    ] {
        if den == 0.0 {
            if num < 0.0 {
                return false;
            }
        } else {
            let t = num / den;
            if den < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    t0 <= t1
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
