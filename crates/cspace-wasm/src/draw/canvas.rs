//! The browser's surface: a `CanvasRenderingContext2d` scaled for the device pixel ratio, with an offscreen canvas
//! for images. A failed canvas call is kept and reported once, by [`CanvasSurface::finish`].
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d as Ctx, HtmlCanvasElement};

use super::palette::Rgba;
use super::surface::{Align, Cap, Font, Stroke, Surface, TextStyle};

/// A finite, positive device pixel ratio, at most 4 (anything else counts as 1).
pub fn sane_dpr(dpr: f64) -> f64 {
    if dpr.is_finite() && dpr > 0.0 {
        dpr.min(4.0)
    } else {
        1.0
    }
}

/// Offscreen canvases holding the last uploaded RGBA image of each size, with their contexts; created on first use.
/// A frame may draw images of two sizes (the stack's faint and strong slices): a canvas per size, since resizing
/// one reallocates it.
#[derive(Debug, Default)]
pub struct Offscreen {
    canvases: Vec<(HtmlCanvasElement, Ctx)>,
}

/// Sizes kept at once; beyond them the oldest canvas is resized.
const OFFSCREEN_SIZES: usize = 3;

impl Offscreen {
    /// Uploads `w × h` pixels (row-major, packed RGBA) and returns the canvas to draw from.
    ///
    /// # Errors
    /// When there is no document or the buffer is shorter than `w × h`.
    pub fn upload(
        &mut self,
        pixels: &[u32],
        w: usize,
        h: usize,
    ) -> Result<HtmlCanvasElement, JsValue> {
        if pixels.len() < w * h || w == 0 || h == 0 {
            return Err("image buffer smaller than its size".into());
        }
        let (canvas, ctx) = self.sized(w as u32, h as u32)?;
        let bytes: &[u8] = bytemuck::cast_slice(&pixels[..w * h]);
        let img = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
            wasm_bindgen::Clamped(bytes),
            w as u32,
            h as u32,
        )?;
        ctx.put_image_data(&img, 0.0, 0.0)?;
        Ok(canvas.clone())
    }
    /// The canvas of size w × h and its context, made (or an old one resized) when there is none.
    fn sized(&mut self, w: u32, h: u32) -> Result<&(HtmlCanvasElement, Ctx), JsValue> {
        let found = self
            .canvases
            .iter()
            .position(|(c, _)| c.width() == w && c.height() == h);
        let k = match found {
            Some(k) => k,
            None if self.canvases.len() >= OFFSCREEN_SIZES => {
                let (c, _) = &self.canvases[0];
                c.set_width(w);
                c.set_height(h);
                self.canvases.rotate_left(1);
                self.canvases.len() - 1
            }
            None => {
                let doc = web_sys::window()
                    .and_then(|win| win.document())
                    .ok_or("no document")?;
                let c: HtmlCanvasElement = doc.create_element("canvas")?.dyn_into()?;
                c.set_width(w);
                c.set_height(h);
                let ctx: Ctx = c.get_context("2d")?.ok_or("no 2d context")?.dyn_into()?;
                self.canvases.push((c, ctx));
                self.canvases.len() - 1
            }
        };
        Ok(&self.canvases[k])
    }
}

/// Text measured by a canvas context (its `measureText`, in the surface's fonts): an SVG written in the page places
/// its labels exactly where the canvas does.
pub fn measure_with(ctx: Ctx) -> super::svg::Measure {
    Box::new(move |t: &str, font: Font| {
        ctx.set_font(&font.css());
        ctx.measure_text(t)
            .map(|m| m.width())
            .unwrap_or(0.56 * font.size * t.chars().count() as f64)
    })
}

/// A canvas 2-D context as a [`Surface`], in CSS pixels.
pub struct CanvasSurface<'a> {
    ctx: &'a Ctx,
    dpr: f64,
    offscreen: &'a mut Offscreen,
    set: Set,
    /// Widths measured in this frame: a chart's tick labels repeat on every chart.
    widths: Vec<(String, Font, f64)>,
    error: Option<JsValue>,
}

/// What the context was last given, so a repeated style is not sent again (every call crosses into JS, and a
/// colour is a string to decode). `restore` returns the context to an earlier state, so it forgets everything.
#[derive(Debug, Default)]
struct Set {
    font: Option<Font>,
    fill: Option<Rgba>,
    stroke: Option<Rgba>,
    width: Option<f64>,
    cap: Option<Cap>,
    dash: Option<Option<(f64, f64)>>,
    align: Option<Align>,
}

impl<'a> CanvasSurface<'a> {
    pub fn new(ctx: &'a Ctx, dpr: f64, offscreen: &'a mut Offscreen) -> Self {
        CanvasSurface {
            ctx,
            dpr: sane_dpr(dpr),
            offscreen,
            set: Set::default(),
            widths: Vec::new(),
            error: None,
        }
    }
    /// The first canvas call that failed, if any.
    ///
    /// # Errors
    /// That call's error.
    pub fn finish(self) -> Result<(), JsError> {
        match self.error {
            None => Ok(()),
            Some(e) => Err(JsError::new(&format!("canvas: {e:?}"))),
        }
    }
    fn keep(&mut self, r: Result<(), JsValue>) {
        if let (Err(e), None) = (r, &self.error) {
            self.error = Some(e);
        }
    }
    fn set_font(&mut self, f: Font) {
        if self.set.font != Some(f) {
            self.ctx.set_font(&f.css());
            self.set.font = Some(f);
        }
    }
    fn fill_style(&mut self, c: Rgba) {
        if self.set.fill != Some(c) {
            self.ctx.set_fill_style_str(&c.css());
            self.set.fill = Some(c);
        }
    }
    fn stroke_style(&mut self, c: Rgba, width: f64) {
        if self.set.stroke != Some(c) {
            self.ctx.set_stroke_style_str(&c.css());
            self.set.stroke = Some(c);
        }
        if self.set.width != Some(width) {
            self.ctx.set_line_width(width);
            self.set.width = Some(width);
        }
    }
    fn dash(&mut self, d: Option<(f64, f64)>) {
        if self.set.dash == Some(d) {
            return;
        }
        self.set.dash = Some(d);
        let r = match d {
            Some((on, off)) => self
                .ctx
                .set_line_dash(&js_sys::Array::of2(&on.into(), &off.into())),
            None => self.ctx.set_line_dash(&js_sys::Array::new()),
        };
        self.keep(r);
    }
}

impl Surface for CanvasSurface<'_> {
    fn begin_frame(&mut self, w: f64, h: f64, bg: Rgba) {
        let d = self.dpr;
        let r = self.ctx.set_transform(d, 0.0, 0.0, d, 0.0, 0.0);
        self.keep(r);
        self.ctx.set_global_alpha(1.0);
        self.ctx.set_image_smoothing_enabled(false);
        self.set = Set::default();
        self.dash(None);
        self.ctx.set_line_join("round");
        // Always cleared, opaque background or not: a full clear lets the browser drop the last frame's recorded
        // drawing (without it the T³ stack's paint went from 1.4 to 5.2 ms a drag step, measured).
        self.ctx.clear_rect(0.0, 0.0, w, h);
        self.fill_style(bg);
        self.ctx.fill_rect(0.0, 0.0, w, h);
    }
    fn set_alpha(&mut self, a: f64) {
        self.ctx.set_global_alpha(a);
    }
    fn begin_path(&mut self) {
        self.ctx.begin_path();
    }
    fn move_to(&mut self, x: f64, y: f64) {
        self.ctx.move_to(x, y);
    }
    fn line_to(&mut self, x: f64, y: f64) {
        self.ctx.line_to(x, y);
    }
    fn arc(&mut self, x: f64, y: f64, r: f64, a0: f64, a1: f64, ccw: bool) {
        let res = self
            .ctx
            .arc_with_anticlockwise(x, y, r.max(0.0), a0, a1, ccw);
        self.keep(res);
    }
    fn close_path(&mut self) {
        self.ctx.close_path();
    }
    fn fill(&mut self, color: Rgba, even_odd: bool) {
        self.fill_style(color);
        if even_odd {
            self.ctx
                .fill_with_canvas_winding_rule(web_sys::CanvasWindingRule::Evenodd);
        } else {
            self.ctx.fill();
        }
    }
    fn stroke(&mut self, s: &Stroke) {
        self.stroke_style(s.color, s.width);
        if self.set.cap != Some(s.cap) {
            self.ctx.set_line_cap(match s.cap {
                Cap::Round => "round",
                Cap::Butt => "butt",
            });
            self.set.cap = Some(s.cap);
        }
        self.dash(s.dash);
        self.ctx.stroke();
    }
    fn clip(&mut self) {
        self.ctx.clip();
    }
    fn save(&mut self) {
        self.ctx.save();
    }
    fn restore(&mut self) {
        self.ctx.restore();
        self.set = Set::default();
    }
    fn text(&mut self, t: &str, x: f64, y: f64, st: &TextStyle) {
        self.set_font(st.font);
        if self.set.align != Some(st.align) {
            self.ctx.set_text_align(match st.align {
                Align::Left => "left",
                Align::Center => "center",
                Align::Right => "right",
            });
            self.set.align = Some(st.align);
        }
        let rotated = st.rotate != 0.0;
        let (mut x, mut y) = (x, y);
        let mut r = Ok(());
        if rotated {
            self.ctx.save();
            r = self
                .ctx
                .translate(x, y)
                .and_then(|_| self.ctx.rotate(st.rotate));
            (x, y) = (0.0, 0.0);
        }
        if let Some(h) = st.halo {
            self.stroke_style(h, 3.5);
            self.dash(None);
            r = r.and_then(|_| self.ctx.stroke_text(t, x, y));
        }
        self.fill_style(st.color);
        r = r.and_then(|_| self.ctx.fill_text(t, x, y));
        if rotated {
            self.restore();
        }
        self.keep(r);
    }
    fn measure(&mut self, t: &str, font: Font) -> f64 {
        if let Some(&(_, _, w)) = self.widths.iter().find(|m| m.1 == font && m.0 == t) {
            return w;
        }
        self.set_font(font);
        match self.ctx.measure_text(t) {
            Ok(m) => {
                self.widths.push((t.to_string(), font, m.width()));
                m.width()
            }
            Err(e) => {
                self.keep(Err(e));
                0.0
            }
        }
    }
    fn image(&mut self, pixels: &[u32], w: usize, h: usize, m: [f64; 6]) {
        let off = match self.offscreen.upload(pixels, w, h) {
            Ok(c) => c,
            Err(e) => return self.keep(Err(e)),
        };
        // No save and restore: a restore forgets every style the frame has sent. Smoothing is off for the whole
        // frame (begin_frame), and the transform goes back to the pixel ratio's, the only other one the surface sets.
        let d = self.dpr;
        let mut r =
            self.ctx
                .set_transform(m[0] * d, m[1] * d, m[2] * d, m[3] * d, m[4] * d, m[5] * d);
        r = r.and_then(|_| self.ctx.draw_image_with_html_canvas_element(&off, 0.0, 0.0));
        r = r.and_then(|_| self.ctx.set_transform(d, 0.0, 0.0, d, 0.0, 0.0));
        self.keep(r);
    }
}
