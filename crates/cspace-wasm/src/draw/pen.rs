//! The pen every painter draws with: a surface, the world window it draws into, the palette, the term focus and
//! the labels set so far. Painting functions are short named layers over it (egui's `Painter`: one pen, many
//! small layers).
use cspace::math::{norm, TAU};
use cspace::{v2, Vec2};

use super::palette::{Palette, Rgba};
use super::surface::{Align, Font, Stroke, Surface, TextStyle};
use super::text::{Label, Labels};
use super::view::View;

/// Which role a hovered term on the page (`term-cobstacle`, `term-robot`, `term-obstacle`) keeps at full strength;
/// the other roles are muted in every figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Focus {
    #[default]
    All,
    CObstacle,
    Robot,
    Obstacle,
}

impl Focus {
    /// "cobstacle", "robot" or "obstacle"; anything else means no muting.
    pub fn from_role(role: &str) -> Focus {
        match role {
            "cobstacle" => Focus::CObstacle,
            "robot" => Focus::Robot,
            "obstacle" => Focus::Obstacle,
            _ => Focus::All,
        }
    }
    /// The opacity for drawing `role` while `self` is focused.
    pub fn alpha(self, role: Focus) -> f64 {
        if self == Focus::All || self == role {
            1.0
        } else {
            0.18
        }
    }
}

/// A surface with a world window, a palette and the labels of this frame.
pub struct Pen<'a> {
    pub s: &'a mut dyn Surface,
    pub view: View,
    pub pal: &'a Palette,
    pub focus: Focus,
    pub labels: Labels,
    /// Pinned texts (captions, status lines): placed when pinned, drawn on top when the frame ends.
    pinned: Vec<(String, f64, f64, TextStyle)>,
    /// Caption lines pinned so far, stacked up from the bottom.
    caption_lines: usize,
}

/// The pinned texts go on last, over everything the frame drew.
impl Drop for Pen<'_> {
    fn drop(&mut self) {
        for (t, x, y, st) in core::mem::take(&mut self.pinned) {
            self.s.text(&t, x, y, &st);
        }
    }
}

impl<'a> Pen<'a> {
    /// Starts a frame of the view's size on the palette's background.
    pub fn begin(
        s: &'a mut dyn Surface,
        view: View,
        pal: &'a Palette,
        focus: Focus,
        bg: Rgba,
    ) -> Pen<'a> {
        s.begin_frame(view.w, view.h, bg);
        Pen {
            s,
            view,
            pal,
            focus,
            labels: Labels::new(view.w, view.h),
            pinned: Vec::new(),
            caption_lines: 0,
        }
    }
    /// Draws what follows as `role` (muted unless the page focuses it); `Focus::All` draws at full strength.
    pub fn role(&mut self, role: Focus) {
        let a = if role == Focus::All {
            1.0
        } else {
            self.focus.alpha(role)
        };
        self.s.set_alpha(a);
    }
    /// A world point in CSS pixels.
    pub fn px(&self, p: Vec2) -> (f64, f64) {
        self.view.to_screen(p.x, p.y)
    }
    /// Pixels per metre.
    pub fn scale(&self) -> f64 {
        self.view.scale()
    }
    /// A path through world points.
    pub fn trace(&mut self, pts: &[Vec2], close: bool) {
        let px: Vec<(f64, f64)> = pts.iter().map(|&p| self.px(p)).collect();
        self.trace_px(&px, close);
    }
    /// A path through CSS-pixel points.
    pub fn trace_px(&mut self, pts: &[(f64, f64)], close: bool) {
        self.s.begin_path();
        self.extend_px(pts, close);
    }
    /// Another subpath of the current path, through world points.
    pub fn extend(&mut self, pts: &[Vec2], close: bool) {
        let px: Vec<(f64, f64)> = pts.iter().map(|&p| self.px(p)).collect();
        self.extend_px(&px, close);
    }
    /// Another subpath of the current path, through CSS-pixel points.
    pub fn extend_px(&mut self, pts: &[(f64, f64)], close: bool) {
        for (k, &(x, y)) in pts.iter().enumerate() {
            if k == 0 {
                self.s.move_to(x, y);
            } else {
                self.s.line_to(x, y);
            }
        }
        if close {
            self.s.close_path();
        }
    }
    pub fn fill_poly(&mut self, pts: &[Vec2], c: Rgba) {
        self.trace(pts, true);
        self.s.fill(c, false);
    }
    pub fn stroke_poly(&mut self, pts: &[Vec2], close: bool, st: Stroke) {
        self.trace(pts, close);
        self.s.stroke(&st);
    }
    pub fn seg(&mut self, a: Vec2, b: Vec2, st: Stroke) {
        self.stroke_poly(&[a, b], false, st);
    }
    pub fn seg_px(&mut self, a: (f64, f64), b: (f64, f64), st: Stroke) {
        self.trace_px(&[a, b], false);
        self.s.stroke(&st);
    }
    /// The whole line through p along d, well past the canvas.
    pub fn line(&mut self, p: Vec2, d: Vec2, st: Stroke) {
        let l = norm(d);
        if l.is_nan() || l <= 0.0 {
            return;
        }
        let u = d * (8.0 * self.view.half / l);
        self.seg(p - u, p + u, st);
    }
    /// A circle of r CSS pixels about a world point, as the current path.
    pub fn circle(&mut self, p: Vec2, r: f64) {
        let (x, y) = self.px(p);
        self.circle_px(x, y, r);
    }
    pub fn circle_px(&mut self, x: f64, y: f64, r: f64) {
        self.s.begin_path();
        self.s.arc(x, y, r, 0.0, TAU, false);
    }
    pub fn dot(&mut self, p: Vec2, r: f64, c: Rgba) {
        self.circle(p, r);
        self.s.fill(c, false);
    }
    pub fn ring(&mut self, p: Vec2, r: f64, st: Stroke) {
        self.circle(p, r);
        self.s.stroke(&st);
    }
    /// A draggable vertex: a white disc with a coloured rim, larger when hot.
    pub fn handle(&mut self, p: Vec2, c: Rgba, big: bool) {
        let r = if big { 6.0 } else { 4.0 };
        self.dot(p, r, self.pal.bg);
        self.ring(p, r, Stroke::new(c, 1.6));
        let (x, y) = self.px(p);
        self.labels.keep_clear(x, y, r + 1.0);
    }
    /// A cross of half-size r pixels at a CSS-pixel point.
    pub fn cross_px(&mut self, x: f64, y: f64, r: f64, st: Stroke) {
        self.s.begin_path();
        self.s.move_to(x - r, y);
        self.s.line_to(x + r, y);
        self.s.move_to(x, y - r);
        self.s.line_to(x, y + r);
        self.s.stroke(&st);
    }
    /// An arrow between CSS-pixel points with a filled head of `head` pixels.
    pub fn arrow_px(&mut self, a: (f64, f64), b: (f64, f64), c: Rgba, width: f64, head: f64) {
        self.seg_px(a, b, Stroke::new(c, width));
        self.labels.keep_clear_segment(a, b, width / 2.0 + 1.0);
        self.arrow_head_px(a, b, c, head);
    }
    /// A filled arrow head of `head` pixels at b, pointing away from a.
    pub fn arrow_head_px(&mut self, a: (f64, f64), b: (f64, f64), c: Rgba, head: f64) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 1.0 {
            return;
        }
        let (ux, uy) = (dx / len, dy / len);
        let h = head.min(len * 0.6);
        self.trace_px(
            &[
                b,
                (b.0 - h * ux + 0.45 * h * uy, b.1 - h * uy - 0.45 * h * ux),
                (b.0 - h * ux - 0.45 * h * uy, b.1 - h * uy + 0.45 * h * ux),
            ],
            true,
        );
        self.s.fill(c, false);
        self.labels.keep_clear(b.0, b.1, h * 0.5);
    }
    /// A text at a CSS-pixel anchor, set where it is (for captions whose place is fixed).
    pub fn text_px(&mut self, t: &str, x: f64, y: f64, font: Font, c: Rgba, align: Align) {
        self.s.text(t, x, y, &TextStyle::new(font, c).align(align));
    }
    /// A haloed label tried at each anchor in turn (CSS pixels), placed clear of earlier labels and marks.
    pub fn label(&mut self, t: &str, font: Font, c: Rgba, at: &[(f64, f64, Align)]) -> [f64; 4] {
        let l = Label {
            text: t,
            font,
            color: c,
            halo: Some(self.pal.halo.a(0.92)),
            at,
        };
        self.labels.set(&mut *self.s, &l)
    }
    /// A text whose place is fixed (a status line): its box is reserved now, so labels set later keep clear of
    /// it, and it is drawn over the finished frame. Pin before the layers whose labels must avoid it.
    pub fn pin(
        &mut self,
        t: &str,
        font: Font,
        c: Rgba,
        (x, y, align): (f64, f64, Align),
    ) -> [f64; 4] {
        let w = self.s.measure(t, font);
        let b = super::surface::text_box(x, y, w, font, align);
        let dx = (2.0 - b[0]).max(0.0)
            - (b[0] + b[2] - (self.view.w - 2.0))
                .max(0.0)
                .min((b[0] - 2.0).max(0.0));
        self.labels.reserve([b[0] + dx, b[1], b[2], b[3]]);
        let st = TextStyle::new(font, c)
            .align(align)
            .halo(self.pal.halo.a(0.92));
        self.pinned.push((t.to_string(), x + dx, y, st));
        [b[0] + dx, b[1], b[2], b[3]]
    }
    /// A plate of the background behind every text pinned so far, for a picture drawn to the canvas's edges (the
    /// planner's walls): its caption then reads as a label on the figure, not as ink on a wall.
    pub fn plate_pinned(&mut self) {
        let plate = self.pal.bg.a(0.9);
        for (t, x, y, st) in self.pinned.clone() {
            let w = self.s.measure(&t, st.font);
            let b = super::surface::text_box(x, y, w, st.font, st.align);
            let (x0, y0, x1, y1) = (b[0] - 4.0, b[1] - 3.0, b[0] + b[2] + 4.0, b[1] + b[3] + 3.0);
            self.trace_px(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1)], true);
            self.s.fill(plate, false);
        }
    }
    /// A caption along the bottom left in the muted ink (the scale, or what the picture shows), pinned. A caption
    /// wider than the canvas breaks at its " · " separators into lines stacked upward.
    pub fn caption(&mut self, t: &str) {
        self.caption_in(t, self.pal.muted);
    }
    /// A caption in colour c (what a coloured mark means), stacked above the captions before it.
    pub fn caption_in(&mut self, t: &str, c: Rgba) {
        let font = Font::new(12.0);
        let room = self.view.w - 16.0;
        let mut lines: Vec<String> = Vec::new();
        for part in t.split(" · ") {
            // A part too wide for a line of its own breaks between words.
            let pieces: Vec<&str> = if self.s.measure(part, font) <= room {
                vec![part]
            } else {
                part.split(' ').collect()
            };
            for (i, piece) in pieces.iter().enumerate() {
                let sep = if i == 0 { " · " } else { " " };
                match lines.last_mut() {
                    Some(l)
                        if (i > 0 || !l.is_empty())
                            && self.s.measure(&format!("{l}{sep}{piece}"), font) <= room =>
                    {
                        l.push_str(sep);
                        l.push_str(piece);
                    }
                    _ => lines.push(piece.to_string()),
                }
            }
        }
        let h = self.view.h;
        for line in lines.iter().rev() {
            let y = h - 8.0 - 15.0 * self.caption_lines as f64;
            self.pin(line, font, c, (8.0, y, Align::Left));
            self.caption_lines += 1;
        }
    }
    /// A filled square of half-size r pixels at a CSS-pixel point.
    pub fn square_px(&mut self, x: f64, y: f64, r: f64, c: Rgba) {
        self.trace_px(
            &[
                (x - r, y - r),
                (x + r, y - r),
                (x + r, y + r),
                (x - r, y + r),
            ],
            true,
        );
        self.s.fill(c, false);
    }
    /// An arm's base, drawn as the mechanism symbol for a fixed pivot (not a filled square, which read as one more
    /// obstacle): a triangle in the robot's colour under the joint, on a hatched ground line.
    pub fn base(&mut self, p: Vec2) {
        let (x, y) = self.px(p);
        let (robot, ink) = (self.pal.robot, self.pal.ink);
        self.trace_px(&[(x, y), (x + 7.0, y + 11.0), (x - 7.0, y + 11.0)], true);
        self.s.fill(self.pal.bg, false);
        self.s.stroke(&Stroke::new(robot, 2.0));
        self.seg_px(
            (x - 10.0, y + 11.0),
            (x + 10.0, y + 11.0),
            Stroke::new(ink, 1.5),
        );
        for k in 0..4 {
            let hx = x - 8.0 + 5.0 * k as f64;
            self.seg_px((hx, y + 11.0), (hx - 3.5, y + 15.0), Stroke::new(ink, 1.0));
        }
        self.dot(p, 3.5, robot);
        self.labels.keep_clear(x, y + 6.0, 11.0);
    }
    /// A label beside a world point: to its upper right, else lower right, upper left, lower left.
    pub fn label_near(&mut self, p: Vec2, t: &str, font: Font, c: Rgba) -> [f64; 4] {
        let (x, y) = self.px(p);
        self.label(
            t,
            font,
            c,
            &[
                (x + 8.0, y - 8.0, Align::Left),
                (x + 8.0, y + 16.0, Align::Left),
                (x - 8.0, y - 8.0, Align::Right),
                (x - 8.0, y + 16.0, Align::Right),
                (x, y - 12.0, Align::Center),
                (x, y + 20.0, Align::Center),
            ],
        )
    }
    /// Keeps a world polyline (a link, an edge) free of labels, with `half` pixels either side.
    pub fn keep_clear_path(&mut self, pts: &[Vec2], half: f64) {
        for w in pts.windows(2) {
            let (a, b) = (self.px(w[0]), self.px(w[1]));
            self.labels.keep_clear_segment(a, b, half);
        }
    }
    /// A world point offset from p by (dx, dy) pixels, back in world coordinates.
    pub fn offset(&self, p: Vec2, dx: f64, dy: f64) -> Vec2 {
        let s = self.scale();
        p + v2(dx / s, -dy / s)
    }
}
