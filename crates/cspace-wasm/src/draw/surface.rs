//! The drawing backend behind every pen: a 2-D path-and-text surface in CSS pixels (y down). The browser paints
//! through [`super::canvas::CanvasSurface`]; native tests record through [`Recorder`]; print figures are written
//! by [`super::svg::SvgSurface`]. Painters never see which one they hold.
use super::palette::Rgba;

/// Line ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Cap {
    #[default]
    Round,
    Butt,
}

/// How a path is stroked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    pub color: Rgba,
    pub width: f64,
    /// On and off lengths in CSS pixels, or `None` for a solid line.
    pub dash: Option<(f64, f64)>,
    pub cap: Cap,
}

impl Stroke {
    /// A solid line with round ends.
    pub fn new(color: Rgba, width: f64) -> Stroke {
        Stroke {
            color,
            width,
            dash: None,
            cap: Cap::Round,
        }
    }
    /// The same line dashed.
    pub fn dashed(self, on: f64, off: f64) -> Stroke {
        Stroke {
            dash: Some((on, off)),
            ..self
        }
    }
    /// The same line with flat ends.
    pub fn butt(self) -> Stroke {
        Stroke {
            cap: Cap::Butt,
            ..self
        }
    }
}

/// One font family everywhere (the page's system UI font); a size in CSS pixels and a weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Font {
    pub size: f64,
    pub bold: bool,
}

impl Font {
    pub const fn new(size: f64) -> Font {
        Font { size, bold: false }
    }
    pub const fn bold(size: f64) -> Font {
        Font { size, bold: true }
    }
    /// The CSS `font` shorthand.
    pub fn css(self) -> String {
        format!(
            "{}{}px system-ui, sans-serif",
            if self.bold { "600 " } else { "" },
            self.size
        )
    }
}

/// Where a text's anchor sits on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Align {
    #[default]
    Left,
    Center,
    Right,
}

/// How a text is set: font, colour, an optional halo behind it and a rotation (radians, clockwise on screen).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextStyle {
    pub font: Font,
    pub color: Rgba,
    pub align: Align,
    pub halo: Option<Rgba>,
    pub rotate: f64,
}

impl TextStyle {
    pub fn new(font: Font, color: Rgba) -> TextStyle {
        TextStyle {
            font,
            color,
            align: Align::Left,
            halo: None,
            rotate: 0.0,
        }
    }
    pub fn align(self, align: Align) -> TextStyle {
        TextStyle { align, ..self }
    }
    pub fn halo(self, halo: Rgba) -> TextStyle {
        TextStyle {
            halo: Some(halo),
            ..self
        }
    }
    pub fn rotated(self, rotate: f64) -> TextStyle {
        TextStyle { rotate, ..self }
    }
}

/// A 2-D surface in CSS pixels, y down. Paths are built, then filled or stroked (both may follow one path).
pub trait Surface {
    /// Starts a frame of `w × h` CSS pixels filled with `bg`.
    fn begin_frame(&mut self, w: f64, h: f64, bg: Rgba);
    /// The opacity every later drawing is multiplied by.
    fn set_alpha(&mut self, a: f64);
    fn begin_path(&mut self);
    fn move_to(&mut self, x: f64, y: f64);
    fn line_to(&mut self, x: f64, y: f64);
    /// A circular arc about (x, y) from screen angle a0 to a1 (radians, clockwise on screen, as a canvas has it),
    /// joined to the current point by a line; `ccw` sweeps the other way.
    fn arc(&mut self, x: f64, y: f64, r: f64, a0: f64, a1: f64, ccw: bool);
    fn close_path(&mut self);
    fn fill(&mut self, color: Rgba, even_odd: bool);
    fn stroke(&mut self, s: &Stroke);
    /// Clips every later drawing to the current path, until [`Surface::restore`].
    fn clip(&mut self);
    fn save(&mut self);
    fn restore(&mut self);
    /// A text with its anchor at (x, y) on the baseline.
    fn text(&mut self, t: &str, x: f64, y: f64, style: &TextStyle);
    /// The advance width of a text in CSS pixels.
    fn measure(&mut self, t: &str, font: Font) -> f64;
    /// An RGBA image of `w × h` pixels (row-major, [`Rgba::packed`]) mapped onto the surface by the affine map
    /// m = [a, b, c, d, e, f] (x' = a x + c y + e, y' = b x + d y + f) without smoothing.
    fn image(&mut self, pixels: &[u32], w: usize, h: usize, m: [f64; 6]);
}

/// A text as it was set on a surface, with its box in CSS pixels (x, y of the top left, width, height).
#[derive(Debug, Clone, PartialEq)]
pub struct SetText {
    pub text: String,
    pub rect: [f64; 4],
    pub color: Rgba,
}

/// The box a text occupies when its anchor is at (x, y) on the baseline: cap height above, descent below.
pub fn text_box(x: f64, y: f64, width: f64, font: Font, align: Align) -> [f64; 4] {
    let left = match align {
        Align::Left => x,
        Align::Center => x - width / 2.0,
        Align::Right => x - width,
    };
    [left, y - 0.8 * font.size, width, 1.05 * font.size]
}

/// A surface that draws nothing and remembers what it was asked: texts with their boxes, fills and strokes by
/// colour, images. Native tests paint a widget into it; widths are measured at 0.56 em per character.
#[derive(Debug, Clone, Default)]
pub struct Recorder {
    pub size: (f64, f64),
    pub texts: Vec<SetText>,
    pub fills: Vec<Rgba>,
    pub strokes: Vec<Stroke>,
    pub images: usize,
    /// The distinct colours of every image drawn.
    pub image_colours: Vec<Rgba>,
    pub paths: usize,
    /// Every stroked polyline (arcs left out) in CSS pixels, with its stroke.
    pub lines: Vec<(Vec<(f64, f64)>, Stroke)>,
    current: Vec<Vec<(f64, f64)>>,
}

impl Surface for Recorder {
    fn begin_frame(&mut self, w: f64, h: f64, _bg: Rgba) {
        *self = Recorder {
            size: (w, h),
            ..Default::default()
        };
    }
    fn set_alpha(&mut self, _a: f64) {}
    fn begin_path(&mut self) {
        self.paths += 1;
        self.current.clear();
    }
    fn move_to(&mut self, x: f64, y: f64) {
        self.current.push(vec![(x, y)]);
    }
    fn line_to(&mut self, x: f64, y: f64) {
        match self.current.last_mut() {
            Some(p) => p.push((x, y)),
            None => self.current.push(vec![(x, y)]),
        }
    }
    fn arc(&mut self, _x: f64, _y: f64, _r: f64, _a0: f64, _a1: f64, _ccw: bool) {}
    fn close_path(&mut self) {}
    fn fill(&mut self, color: Rgba, _even_odd: bool) {
        self.fills.push(color);
    }
    fn stroke(&mut self, s: &Stroke) {
        self.strokes.push(*s);
        for p in &self.current {
            self.lines.push((p.clone(), *s));
        }
    }
    fn clip(&mut self) {}
    fn save(&mut self) {}
    fn restore(&mut self) {}
    fn text(&mut self, t: &str, x: f64, y: f64, style: &TextStyle) {
        let w = self.measure(t, style.font);
        self.texts.push(SetText {
            text: t.to_string(),
            rect: text_box(x, y, w, style.font, style.align),
            color: style.color,
        });
    }
    fn measure(&mut self, t: &str, font: Font) -> f64 {
        0.56 * font.size * t.chars().count() as f64
    }
    fn image(&mut self, pixels: &[u32], _w: usize, _h: usize, _m: [f64; 6]) {
        self.images += 1;
        let mut seen: Vec<u32> = self.image_colours.iter().map(|c| c.packed()).collect();
        for &p in pixels {
            if !seen.contains(&p) {
                seen.push(p);
                self.image_colours.push(Rgba(
                    p as u8,
                    (p >> 8) as u8,
                    (p >> 16) as u8,
                    (p >> 24) as u8,
                ));
            }
        }
    }
}
