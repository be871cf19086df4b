//! A surface that writes SVG: the print figures of `cspace figure` and the widgets' "Save SVG". Text is set in
//! the page's font stack and measured by the page when there is one ([`SvgSurface::measured_by`], so labels are
//! placed as on the canvas), else at 0.56 em per character; images are embedded as PNG data URLs.
use std::fmt::Write;

use super::palette::Rgba;
use super::surface::{Align, Cap, Font, Stroke, Surface, TextStyle};

/// A text's width in CSS pixels in a font: how a page measures (a canvas context's `measureText`).
pub type Measure = Box<dyn FnMut(&str, Font) -> f64>;

/// The page's measure, when the SVG is written in one.
#[derive(Default)]
struct MeasureBy(Option<Measure>);

impl core::fmt::Debug for MeasureBy {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(if self.0.is_some() {
            "the page's measure"
        } else {
            "0.56 em per character"
        })
    }
}

/// An SVG document being written.
#[derive(Debug, Default)]
pub struct SvgSurface {
    body: String,
    path: String,
    w: f64,
    h: f64,
    alpha: f64,
    clips: usize,
    /// Clip groups opened since each unmatched save, and before any.
    open: Vec<usize>,
    base: usize,
    measure: MeasureBy,
}

fn colour(c: Rgba, alpha: f64) -> String {
    let a = c.3 as f64 / 255.0 * alpha;
    if a >= 0.999 {
        format!("fill=\"{}\"", Rgba(c.0, c.1, c.2, 255).css())
    } else {
        format!(
            "fill=\"{}\" fill-opacity=\"{a:.3}\"",
            Rgba(c.0, c.1, c.2, 255).css()
        )
    }
}

/// Text for an SVG document: XML's five specials escaped, and the characters XML 1.0 forbids (control characters
/// other than tab, newline and return; U+FFFE, U+FFFF) replaced by U+FFFD, so an obstacle named with a control
/// character still gives a valid file (issue 35.9).
fn esc(t: &str) -> String {
    t.chars()
        .map(|c| match c {
            '\t' | '\n' | '\r' => c,
            c if (c as u32) < 0x20 || c == '\u{fffe}' || c == '\u{ffff}' => '\u{fffd}',
            c => c,
        })
        .collect::<String>()
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

impl SvgSurface {
    pub fn new() -> SvgSurface {
        SvgSurface {
            alpha: 1.0,
            ..Default::default()
        }
    }
    /// A surface whose text is measured by `measure` (the page's fonts), else as [`SvgSurface::new`].
    pub fn measured_by(measure: Option<Measure>) -> SvgSurface {
        SvgSurface {
            measure: MeasureBy(measure),
            ..SvgSurface::new()
        }
    }
    /// The document: an `<svg>` of the frame's size in CSS pixels.
    pub fn finish(mut self) -> String {
        let groups = self.open.iter().sum::<usize>() + self.base;
        self.body.push_str(&"</g>".repeat(groups));
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
             font-family=\"system-ui, -apple-system, 'Segoe UI', sans-serif\">{}</svg>\n",
            self.body,
            w = self.w,
            h = self.h
        )
    }
    /// The frame's size in CSS pixels (after [`Surface::begin_frame`]).
    pub fn size(&self) -> (f64, f64) {
        (self.w, self.h)
    }
    /// Panels (whole documents from [`SvgSurface::finish`], with their widths) side by side, `gap` apart, as one
    /// document: a widget's figure for print.
    pub fn side_by_side(panels: &[(String, f64, f64)], gap: f64) -> String {
        let (body, w, h) = SvgSurface::row(panels, gap);
        SvgSurface::document(&body, w, h)
    }
    /// The panels' groups in a row, and the row's width and height.
    fn row(panels: &[(String, f64, f64)], gap: f64) -> (String, f64, f64) {
        let mut x = 0.0;
        let mut h = 0.0f64;
        let mut body = String::new();
        for (svg, w, ph) in panels {
            body.push_str(&SvgSurface::group(svg, x));
            x += w + gap;
            h = h.max(*ph);
        }
        (body, (x - gap).max(0.0), h)
    }
    fn document(body: &str, w: f64, h: f64) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
             font-family=\"system-ui, -apple-system, 'Segoe UI', sans-serif\">{body}</svg>\n"
        )
    }
    /// [`SvgSurface::side_by_side`] with the legend under the panels (issue 32: a printed figure says what its
    /// colours mean): one key a line, its swatch drawn as the legend on the page draws it.
    pub fn with_legend(
        panels: &[(String, f64, f64)],
        gap: f64,
        keys: &[super::Key],
        pal: &super::Palette,
    ) -> String {
        let (mut body, w, h) = SvgSurface::row(panels, gap);
        if keys.is_empty() {
            return SvgSurface::document(&body, w, h);
        }
        let (top, line) = (h + 10.0, 18.0);
        let _ = write!(
            body,
            "<g class=\"cs-legend\" transform=\"translate(0 {top})\" font-size=\"12\">"
        );
        for (k, key) in keys.iter().enumerate() {
            let y = line * k as f64 + 12.0;
            let c = pal.get(key.colour).unwrap_or(pal.ink).css();
            body.push_str(&swatch(key.mark, &c, y));
            let _ = write!(
                body,
                "<text x=\"30\" y=\"{}\" fill=\"{}\">{}</text>",
                y + 4.0,
                pal.ink.css(),
                esc(&key.text)
            );
        }
        body.push_str("</g>");
        SvgSurface::document(&body, w, top + line * keys.len() as f64 + 4.0)
    }
    /// The document of an image at an x offset, for combining several panels side by side.
    pub fn group(svg: &str, dx: f64) -> String {
        let inner = svg.split_once('>').map(|x| x.1).unwrap_or("");
        let inner = inner.trim_end().strip_suffix("</svg>").unwrap_or(inner);
        format!("<g transform=\"translate({dx} 0)\">{inner}</g>")
    }
}

impl Surface for SvgSurface {
    fn begin_frame(&mut self, w: f64, h: f64, bg: Rgba) {
        *self = SvgSurface::measured_by(self.measure.0.take());
        (self.w, self.h) = (w, h);
        let _ = write!(
            self.body,
            "<rect width=\"{w}\" height=\"{h}\" {}/>",
            colour(bg, 1.0)
        );
    }
    fn set_alpha(&mut self, a: f64) {
        self.alpha = a;
    }
    fn begin_path(&mut self) {
        self.path.clear();
    }
    fn move_to(&mut self, x: f64, y: f64) {
        let _ = write!(self.path, "M{} {}", Tenth(x), Tenth(y));
    }
    fn line_to(&mut self, x: f64, y: f64) {
        let _ = write!(self.path, "L{} {}", Tenth(x), Tenth(y));
    }
    fn arc(&mut self, x: f64, y: f64, r: f64, a0: f64, a1: f64, ccw: bool) {
        let sweep = if ccw { a0 - a1 } else { a1 - a0 };
        let full = sweep.abs() >= std::f64::consts::TAU - 1e-9;
        let at = |a: f64| (x + r * a.cos(), y + r * a.sin());
        let (sx, sy) = at(a0);
        let cmd = if self.path.is_empty() { 'M' } else { 'L' };
        let _ = write!(self.path, "{cmd}{sx:.2} {sy:.2}");
        let flag = u8::from(!ccw);
        if full {
            let (mx, my) = at(a0
                + if ccw {
                    -std::f64::consts::PI
                } else {
                    std::f64::consts::PI
                });
            let _ = write!(self.path, "A{r:.2} {r:.2} 0 1 {flag} {mx:.2} {my:.2}A{r:.2} {r:.2} 0 1 {flag} {sx:.2} {sy:.2}");
        } else {
            let (ex, ey) = at(a1);
            let large = u8::from(sweep.rem_euclid(std::f64::consts::TAU) > std::f64::consts::PI);
            let _ = write!(self.path, "A{r:.2} {r:.2} 0 {large} {flag} {ex:.2} {ey:.2}");
        }
    }
    fn close_path(&mut self) {
        self.path.push('Z');
    }
    fn fill(&mut self, c: Rgba, even_odd: bool) {
        let rule = if even_odd {
            " fill-rule=\"evenodd\""
        } else {
            ""
        };
        let _ = write!(
            self.body,
            "<path d=\"{}\" {}{rule}/>",
            self.path,
            colour(c, self.alpha)
        );
    }
    fn stroke(&mut self, s: &Stroke) {
        let a = s.color.3 as f64 / 255.0 * self.alpha;
        let cap = match s.cap {
            Cap::Round => "round",
            Cap::Butt => "butt",
        };
        let dash = s
            .dash
            .map(|(on, off)| format!(" stroke-dasharray=\"{on} {off}\""))
            .unwrap_or_default();
        let _ = write!(
            self.body,
            "<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-opacity=\"{a:.3}\" stroke-width=\"{}\" \
             stroke-linecap=\"{cap}\" stroke-linejoin=\"round\"{dash}/>",
            self.path,
            Rgba(s.color.0, s.color.1, s.color.2, 255).css(),
            s.width
        );
    }
    fn clip(&mut self) {
        self.clips += 1;
        let id = self.clips;
        let _ = write!(
            self.body,
            "<clipPath id=\"c{id}\"><path d=\"{}\"/></clipPath><g clip-path=\"url(#c{id})\">",
            self.path
        );
        *self.open.last_mut().unwrap_or(&mut self.base) += 1;
    }
    fn save(&mut self) {
        self.open.push(0);
    }
    fn restore(&mut self) {
        for _ in 0..self.open.pop().unwrap_or(0) {
            self.body.push_str("</g>");
        }
    }
    fn text(&mut self, t: &str, x: f64, y: f64, st: &TextStyle) {
        let anchor = match st.align {
            Align::Left => "start",
            Align::Center => "middle",
            Align::Right => "end",
        };
        let weight = if st.font.bold {
            " font-weight=\"600\""
        } else {
            ""
        };
        let rot = if st.rotate != 0.0 {
            format!(
                " transform=\"rotate({:.2} {x:.2} {y:.2})\"",
                st.rotate.to_degrees()
            )
        } else {
            String::new()
        };
        let halo = st
            .halo
            .map(|h| format!(" stroke=\"{}\" stroke-width=\"3.5\" paint-order=\"stroke\" stroke-linejoin=\"round\"", Rgba(h.0, h.1, h.2, 255).css()))
            .unwrap_or_default();
        let _ = write!(
            self.body,
            "<text x=\"{x:.2}\" y=\"{y:.2}\" font-size=\"{}\"{weight} text-anchor=\"{anchor}\" {}{halo}{rot}>{}</text>",
            st.font.size,
            colour(st.color, self.alpha),
            esc(t)
        );
    }
    fn measure(&mut self, t: &str, font: Font) -> f64 {
        match &mut self.measure.0 {
            Some(m) => m(t, font),
            None => 0.56 * font.size * t.chars().count() as f64,
        }
    }
    fn image(&mut self, pixels: &[u32], w: usize, h: usize, m: [f64; 6]) {
        if pixels.len() < w * h || w == 0 || h == 0 {
            return;
        }
        let png = super::png::base64(&super::png::encode(pixels, w, h));
        let _ = write!(
            self.body,
            "<image width=\"{w}\" height=\"{h}\" transform=\"matrix({} {} {} {} {} {})\" style=\"image-rendering:pixelated\" \
             preserveAspectRatio=\"none\" href=\"data:image/png;base64,{png}\"/>",
            m[0], m[1], m[2], m[3], m[4], m[5]
        );
    }
}

/// A legend key's swatch, 22 px wide, centred on line y.
fn swatch(mark: super::legend::Mark, c: &str, y: f64) -> String {
    use super::legend::Mark;
    let stroke = |dash: &str| {
        format!("<path d=\"M2 {y}L24 {y}\" stroke=\"{c}\" stroke-width=\"3\" fill=\"none\"{dash}/>")
    };
    match mark {
        Mark::Fill => format!("<rect x=\"2\" y=\"{}\" width=\"22\" height=\"12\" fill=\"{c}\"/>", y - 6.0),
        Mark::Line => stroke(""),
        Mark::Dash => stroke(" stroke-dasharray=\"6 3\""),
        Mark::Dots => stroke(" stroke-dasharray=\"2 3\""),
        Mark::Dot => format!("<circle cx=\"13\" cy=\"{y}\" r=\"5\" fill=\"{c}\"/>"),
        Mark::Ring => format!("<circle cx=\"13\" cy=\"{y}\" r=\"5\" fill=\"none\" stroke=\"{c}\" stroke-width=\"2\"/>"),
    }
}

/// A path coordinate to a tenth of a CSS pixel, without a trailing ".0" (a figure's paths are most of its bytes; a
/// tenth of a pixel is below what print resolves at the figure's size).
struct Tenth(f64);

impl std::fmt::Display for Tenth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = (self.0 * 10.0).round() as i64;
        let (sign, t) = if t < 0 { ("-", -t) } else { ("", t) };
        match t % 10 {
            0 => write!(f, "{sign}{}", t / 10),
            d => write!(f, "{sign}{}.{d}", t / 10),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 35.9: an obstacle named with a control character gave an SVG no XML parser would read.
    #[test]
    fn text_is_valid_xml_1_0() {
        assert_eq!(
            esc("a\u{1}b\u{7}<c> & \"d\"\t\u{ffff}"),
            "a\u{fffd}b\u{fffd}&lt;c&gt; &amp; &quot;d&quot;\t\u{fffd}"
        );
    }
}
