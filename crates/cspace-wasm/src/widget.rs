//! The one handle contract every widget follows, written down once (docs/handle-contract.md says the same for
//! authors of new widgets).
//!
//! A widget is a plain-Rust value that implements [`Widget`]; [`export_widget!`] gives its `#[wasm_bindgen]`
//! handle the shared methods below, so every element in `web/` drives every widget the same way. Coordinates are
//! CSS pixels relative to the canvas; canvases are numbered in the order the element lists them.
//!
//! | method | does |
//! |---|---|
//! | `readout()` | the widget's numbers as a plain object, camelCase keys; a missing value is `null` |
//! | `resize(sizes, dpr)` | `[w0, h0, w1, h1, …]` CSS pixels of every canvas, and the device pixel ratio |
//! | `paintCanvas(k, ctx)` | paints canvas k through its 2-D context (painters never build a readout) |
//! | `svg(k)`, `figure(n)` | canvas k, or the first n side by side, as SVG from the same painters (print, Save SVG) |
//! | `hit(k, x, y)` | whether something draggable is under the point (a touch there drags; elsewhere it scrolls) |
//! | `pointerDown(k, x, y)` | what the pointer grabbed (`"none"` when nothing: the page may scroll then) |
//! | `pointerMove(k, x, y)` | a drag step or a hover; `true` when the widget must repaint; a refused edit throws |
//! | `pointerLeave(k)` | the pointer left canvas k (hover ends); `true` when it must repaint |
//! | `release()` | the pointer was released, or the drag cancelled; `true` when it must repaint |
//! | `key(k, key, shift)` | a key on canvas k (`ArrowLeft`… `Home`, `End`, `PageUp`, `PageDown`, `n`, `N`); `true` when used |
//! | `setKeyboardFocus(k, on)` | canvas k gained or lost keyboard focus (its picked handle is ringed) |
//! | `setTermFocus(role)` | mute every role but `cobstacle`, `robot` or `obstacle` (`""`: none) |
//! | `setColour(property, css)` | one `--cs-…` colour of the palette; `false` for an unknown property or colour |
//! | `set(name, text)` | one property from its attribute text (`undefined`: back to its default); a bad value throws why |
//! | `properties()` | the property table: `[{name, default}]`, default the attribute text a removal restores (`null`: the widget's own) |
//! | `act(name, args)` | one action (a button, a control, a step of play) with numeric arguments; `true` when it changed something |
//! | `state()` | the state a permalink carries: JSON of property names and values that `set` takes back |
//! | `toScreen(k, x, y)` | where a point of canvas k's world (metres, or degrees on a chart) is, in CSS pixels |
//! | `legend()` | what each colour drawn now means: `[{colour, mark, text}]`, colour a `--cs-…` property |
//! | `keys()` | the keyboard help: `[{canvas, keys, does}]`, every key `key()` uses |
//! | `setOffload(on)` | whether work too long for a frame may wait for a Worker ([`crate::jobs`]) |
//! | `job()` | the work waiting for a Worker, `{seq, kind, what, input}`, or null |
//! | `finishJob(seq, bytes)` | the Worker's bytes for job `seq`: true when taken, false when superseded |
//! | `cancelJob()` | the reader stopped the job; the state on screen stays |
//! | `free()` | frees the handle (wasm-bindgen) |
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::draw::canvas::Offscreen;
use crate::draw::{Focus, Palette, Surface};

/// The look every widget shares: palette, term focus, device pixel ratio, and one offscreen image per canvas.
#[derive(Debug, Default)]
pub struct Look {
    pub palette: Palette,
    pub focus: Focus,
    pub dpr: f64,
    pub offscreen: Vec<Offscreen>,
    /// Painting for SVG (print, Save SVG): no WebGL layer draws under the picture then.
    pub svg: bool,
}

impl Look {
    pub fn new(canvases: usize) -> Look {
        Look {
            dpr: 1.0,
            offscreen: (0..canvases).map(|_| Offscreen::default()).collect(),
            ..Default::default()
        }
    }
}

/// What every widget does; [`export_widget!`] turns it into the shared `#[wasm_bindgen]` methods. A handle also
/// has a field `model` whose `readout()` is the widget's readout, and a field `look` of type [`Look`].
pub trait Widget {
    /// CSS sizes of the canvases, in order.
    fn resize(&mut self, sizes: &[(f64, f64)]);
    /// Paints canvas k.
    fn paint(&mut self, k: usize, s: &mut dyn Surface, look: &Look);
    /// Whether something draggable lies under (x, y) on canvas k, changing nothing: a touch that starts there drags
    /// it, any other touch scrolls the page (a tap still acts, as a click would).
    fn hit(&self, k: usize, x: f64, y: f64) -> bool;
    /// The pointer went down on canvas k: what it grabbed, or "none".
    fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> &'static str;
    /// A drag step or hover on canvas k; true when something changed.
    ///
    /// # Errors
    /// A refused edit, in words (the previous valid state stays).
    fn pointer_move(&mut self, k: usize, x: f64, y: f64) -> Result<bool, String>;
    /// The pointer left canvas k.
    fn pointer_leave(&mut self, k: usize) -> bool;
    /// The drag ended (released or cancelled).
    fn release(&mut self) -> bool;
    /// A key on canvas k; true when it was used.
    ///
    /// # Errors
    /// A refused edit.
    fn key(&mut self, k: usize, key: &str, shift: bool) -> Result<bool, String>;
    /// Canvas k gained or lost keyboard focus.
    fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool;
    /// Sets one property from its attribute text; `None` restores its default.
    ///
    /// # Errors
    /// An unknown name, or a value that is refused (with what is accepted); the previous state stays.
    fn set(&mut self, name: &str, value: Option<&str>) -> Result<(), String>;
    /// The property table's names and defaults ([`crate::property::info`] of the widget's `PROPS`).
    fn properties(&self) -> Vec<crate::property::PropInfo>;
    /// Runs one named action with numeric arguments; true when something changed.
    ///
    /// # Errors
    /// An unknown action or a refused value.
    fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, String>;
    /// A point of canvas k's world (metres, or degrees on a chart) in CSS pixels.
    fn to_screen(&self, k: usize, x: f64, y: f64) -> (f64, f64);
    /// The state a permalink carries: a JSON object of property names and values that [`Widget::set`] takes back.
    fn state(&self) -> String;
    /// What each colour drawn now means, in the order the legend lists them.
    fn legend(&self) -> Vec<crate::draw::Key>;
    /// The keyboard help: every key [`Widget::key`] uses, by canvas.
    fn keys(&self) -> Vec<KeyHelp>;
    /// Whether work too long for a frame may wait for a Worker ([`crate::jobs`]): the element has one.
    fn set_offload(&mut self, _on: bool) {}
    /// The work waiting for a Worker, if any (the widget shows its state before it meanwhile).
    fn job(&self) -> Option<crate::jobs::Job> {
        None
    }
    /// The Worker's result for job `seq`: true when the widget took it (false: superseded since).
    ///
    /// # Errors
    /// A result that is not the job's.
    fn finish_job(&mut self, _seq: u32, _bytes: &[u8]) -> Result<bool, String> {
        Ok(false)
    }
    /// The reader stopped the job; the state on screen stays. True when one was waiting.
    fn cancel_job(&mut self) -> bool {
        false
    }
}

/// One line of a widget's keyboard help: which keys, on which canvas, do what (the element shows it, and a test
/// presses each key to check that it does something).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KeyHelp {
    pub canvas: usize,
    pub keys: &'static [&'static str],
    pub does: &'static str,
}

/// A line of keyboard help.
pub const fn help(canvas: usize, keys: &'static [&'static str], does: &'static str) -> KeyHelp {
    KeyHelp { canvas, keys, does }
}

/// The four arrow keys, as [`Widget::key`] receives them.
pub const ARROWS: &[&str] = &["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"];

impl Look {
    /// A pen on a surface for one canvas: the frame begun on the palette's background.
    pub fn pen<'a>(
        &'a self,
        s: &'a mut dyn Surface,
        view: crate::draw::View,
    ) -> crate::draw::Pen<'a> {
        crate::draw::Pen::begin(s, view, &self.palette, self.focus, self.palette.bg)
    }
    /// A pen whose frame begins clear (transparent), for a canvas laid over another layer.
    pub fn pen_clear<'a>(
        &'a self,
        s: &'a mut dyn Surface,
        view: crate::draw::View,
    ) -> crate::draw::Pen<'a> {
        crate::draw::Pen::begin(
            s,
            view,
            &self.palette,
            self.focus,
            crate::draw::Rgba(0, 0, 0, 0),
        )
    }
}

/// The CSS size of canvas k (at least 1 × 1), or `default` when the element sent none.
pub fn size(sizes: &[(f64, f64)], k: usize, default: (f64, f64)) -> (f64, f64) {
    let (w, h) = sizes.get(k).copied().unwrap_or(default);
    (w.max(1.0), h.max(1.0))
}

/// The error for a property or action a widget does not have.
pub fn unknown(what: &str, name: &str, known: &[&str]) -> String {
    format!(
        "{what} \"{name}\" is not known; use one of: {}",
        known.join(", ")
    )
}

/// The i-th argument of an action, or an error naming the action.
///
/// # Errors
/// When it is missing or not finite.
pub fn arg(name: &str, args: &[f64], i: usize) -> Result<f64, String> {
    args.get(i)
        .copied()
        .filter(|x| x.is_finite())
        .ok_or_else(|| {
            format!(
                "{name} needs {} finite number{}",
                i + 1,
                if i == 0 { "" } else { "s" }
            )
        })
}

/// A readout as a plain JS object; missing values are `null`.
///
/// # Errors
/// Never for the widgets' readouts (they hold only numbers, strings, booleans and lists).
pub fn to_js<T: Serialize>(r: &T) -> Result<JsValue, JsError> {
    let ser = serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true);
    r.serialize(&ser).map_err(crate::js_err)
}

/// The direction of an arrow key: (dx, dy) with y up; `None` for any other key.
pub fn arrow(key: &str) -> Option<(f64, f64)> {
    match key {
        "ArrowLeft" => Some((-1.0, 0.0)),
        "ArrowRight" => Some((1.0, 0.0)),
        "ArrowUp" => Some((0.0, 1.0)),
        "ArrowDown" => Some((0.0, -1.0)),
        _ => None,
    }
}

/// The next (`n`) or previous (`N`) of `count` entries after `k`; `None` for any other key.
pub fn cycle(key: &str, k: usize, count: usize) -> Option<usize> {
    let count = count.max(1);
    match key {
        "n" => Some((k + 1) % count),
        "N" => Some((k + count - 1) % count),
        _ => None,
    }
}

/// Gives a handle type that implements [`Widget`] the shared `#[wasm_bindgen]` methods of the contract; its readout
/// is its model's `readout()`, or what a second argument (a function of the handle) returns.
#[macro_export]
macro_rules! export_widget {
    ($t:ty) => {
        $crate::export_widget!($t, |h: &$t| h.model.readout());
    };
    ($t:ty, $readout:expr) => {
        impl $t {
            /// Canvas k painted into an SVG surface: the document and its size in CSS pixels.
            fn svg_panel(
                &mut self,
                k: usize,
                measure: Option<$crate::draw::svg::Measure>,
            ) -> (String, f64, f64) {
                let mut look = core::mem::take(&mut self.look);
                look.svg = true;
                let mut s = $crate::draw::svg::SvgSurface::measured_by(measure);
                $crate::widget::Widget::paint(self, k, &mut s, &look);
                look.svg = false;
                self.look = look;
                let (w, h) = s.size();
                (s.finish(), w, h)
            }
        }

        impl $crate::registry::Figure for $t {
            fn set_sizes(&mut self, css: &[f64]) {
                self.resize(css, 1.0);
            }
            fn figure_svg(&mut self, canvases: usize) -> String {
                self.figure(canvases, None, None)
            }
        }

        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $t {
            /// The readout as a plain object (camelCase keys; missing values are null).
            pub fn readout(&self) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> {
                $crate::widget::to_js(&($readout)(self))
            }
            /// CSS sizes `[w0, h0, w1, h1, …]` of the canvases and the device pixel ratio.
            pub fn resize(&mut self, sizes: &[f64], dpr: f64) {
                let pairs: Vec<(f64, f64)> = sizes
                    .chunks(2)
                    .map(|c| (c[0], *c.get(1).unwrap_or(&c[0])))
                    .collect();
                self.look.dpr = $crate::draw::canvas::sane_dpr(dpr);
                $crate::widget::Widget::resize(self, &pairs);
            }
            /// Paints canvas k.
            #[wasm_bindgen(js_name = paintCanvas)]
            pub fn paint_canvas(
                &mut self,
                k: usize,
                ctx: &web_sys::CanvasRenderingContext2d,
            ) -> Result<(), wasm_bindgen::JsError> {
                let mut look = core::mem::take(&mut self.look);
                if look.offscreen.len() <= k {
                    look.offscreen.resize_with(k + 1, Default::default);
                }
                let dpr = look.dpr;
                let mut off = core::mem::take(&mut look.offscreen[k]);
                let mut s = $crate::draw::canvas::CanvasSurface::new(ctx, dpr, &mut off);
                $crate::widget::Widget::paint(self, k, &mut s, &look);
                let done = s.finish();
                look.offscreen[k] = off;
                self.look = look;
                done
            }
            /// Canvas k as an SVG document, painted by the same painter as the canvas (print figures); text
            /// measured by `measure` (a canvas context of the page), so labels sit where the canvas puts them.
            pub fn svg(
                &mut self,
                k: usize,
                measure: Option<web_sys::CanvasRenderingContext2d>,
            ) -> String {
                self.svg_panel(k, measure.map($crate::draw::canvas::measure_with))
                    .0
            }
            /// The first `canvases` canvases side by side as one SVG document (Save SVG, `cspace figure`), with
            /// the legend under them unless `legend` is false; text measured as in [`Self::svg`] (`None`: 0.56 em
            /// per character, as with no page).
            pub fn figure(
                &mut self,
                canvases: usize,
                measure: Option<web_sys::CanvasRenderingContext2d>,
                legend: Option<bool>,
            ) -> String {
                let panels: Vec<(String, f64, f64)> = (0..canvases)
                    .map(|k| {
                        self.svg_panel(k, measure.clone().map($crate::draw::canvas::measure_with))
                    })
                    .collect();
                let keys = if legend.unwrap_or(true) {
                    $crate::widget::Widget::legend(self)
                } else {
                    Vec::new()
                };
                $crate::draw::svg::SvgSurface::with_legend(&panels, 16.0, &keys, &self.look.palette)
            }
            /// Whether something draggable lies under (x, y) on canvas k (nothing changes).
            pub fn hit(&self, k: usize, x: f64, y: f64) -> bool {
                $crate::widget::Widget::hit(self, k, x, y)
            }
            /// The pointer went down on canvas k: what it grabbed, or "none".
            #[wasm_bindgen(js_name = pointerDown)]
            pub fn pointer_down(&mut self, k: usize, x: f64, y: f64) -> String {
                $crate::widget::Widget::pointer_down(self, k, x, y).into()
            }
            /// A drag step or hover on canvas k: true when the widget must repaint; a refused edit throws.
            #[wasm_bindgen(js_name = pointerMove)]
            pub fn pointer_move(
                &mut self,
                k: usize,
                x: f64,
                y: f64,
            ) -> Result<bool, wasm_bindgen::JsError> {
                $crate::widget::Widget::pointer_move(self, k, x, y).map_err($crate::js_err)
            }
            /// The pointer left canvas k.
            #[wasm_bindgen(js_name = pointerLeave)]
            pub fn pointer_leave(&mut self, k: usize) -> bool {
                $crate::widget::Widget::pointer_leave(self, k)
            }
            /// The drag ended (released or cancelled).
            pub fn release(&mut self) -> bool {
                $crate::widget::Widget::release(self)
            }
            /// A key on canvas k; true when it was used. A refused edit throws.
            pub fn key(
                &mut self,
                k: usize,
                key: &str,
                shift: bool,
            ) -> Result<bool, wasm_bindgen::JsError> {
                $crate::widget::Widget::key(self, k, key, shift).map_err($crate::js_err)
            }
            /// Canvas k gained or lost keyboard focus.
            #[wasm_bindgen(js_name = setKeyboardFocus)]
            pub fn set_keyboard_focus(&mut self, k: usize, on: bool) -> bool {
                $crate::widget::Widget::set_keyboard_focus(self, k, on)
            }
            /// Mute every role but one: "cobstacle", "robot", "obstacle", or "" for none.
            #[wasm_bindgen(js_name = setTermFocus)]
            pub fn set_term_focus(&mut self, role: &str) {
                self.look.focus = $crate::draw::Focus::from_role(role);
            }
            /// One property from its attribute text (`undefined`: its default); a bad value throws why.
            pub fn set(
                &mut self,
                name: &str,
                value: Option<String>,
            ) -> Result<(), wasm_bindgen::JsError> {
                $crate::widget::Widget::set(self, name, value.as_deref()).map_err($crate::js_err)
            }
            /// The property table: `[{name, default}]` in the order an element applies them.
            pub fn properties(&self) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> {
                $crate::widget::to_js(&$crate::widget::Widget::properties(self))
            }
            /// One named action with numeric arguments: true when it changed something.
            pub fn act(&mut self, name: &str, args: &[f64]) -> Result<bool, wasm_bindgen::JsError> {
                $crate::widget::Widget::act(self, name, args).map_err($crate::js_err)
            }
            /// The keyboard help: `[{canvas, keys: ["ArrowLeft", …], does}, …]`.
            pub fn keys(&self) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> {
                $crate::widget::to_js(&$crate::widget::Widget::keys(self))
            }
            /// What each colour drawn now means: `[{colour: "--cs-amber", mark: "fill", text}, …]`.
            pub fn legend(&self) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> {
                $crate::widget::to_js(&$crate::widget::Widget::legend(self))
            }
            /// Work too long for a frame may wait for a Worker (the element has one): `job()` then says what.
            #[wasm_bindgen(js_name = setOffload)]
            pub fn set_offload(&mut self, on: bool) {
                $crate::widget::Widget::set_offload(self, on)
            }
            /// The work waiting for a Worker: `{seq, kind, what, input}`, or null.
            pub fn job(&self) -> Result<wasm_bindgen::JsValue, wasm_bindgen::JsError> {
                $crate::widget::to_js(&$crate::widget::Widget::job(self))
            }
            /// The Worker's bytes for job `seq` (`runJob`'s): true when taken, false when superseded.
            #[wasm_bindgen(js_name = finishJob)]
            pub fn finish_job(
                &mut self,
                seq: u32,
                bytes: &[u8],
            ) -> Result<bool, wasm_bindgen::JsError> {
                $crate::widget::Widget::finish_job(self, seq, bytes).map_err($crate::js_err)
            }
            /// The reader stopped the job: the state on screen stays.
            #[wasm_bindgen(js_name = cancelJob)]
            pub fn cancel_job(&mut self) -> bool {
                $crate::widget::Widget::cancel_job(self)
            }
            /// The state a permalink carries (JSON: property name → value, each accepted by `set`).
            pub fn state(&self) -> String {
                $crate::widget::Widget::state(self)
            }
            /// A point of canvas k's world (metres, or degrees on a chart) in CSS pixels: [x, y].
            #[wasm_bindgen(js_name = toScreen)]
            pub fn to_screen(&self, k: usize, x: f64, y: f64) -> Vec<f64> {
                let (a, b) = $crate::widget::Widget::to_screen(self, k, x, y);
                vec![a, b]
            }
            /// One colour of the palette by its custom property (`--cs-amber`) and a CSS colour.
            #[wasm_bindgen(js_name = setColour)]
            pub fn set_colour(&mut self, property: &str, css: &str) -> bool {
                match $crate::draw::Rgba::parse(css) {
                    Some(c) => self.look.palette.set(property, c),
                    None => false,
                }
            }
        }
    };
}

/// Whether a CSS-pixel point is within `r` pixels of another: the touch target of a marker.
pub fn near_px(a: (f64, f64), b: (f64, f64), r: f64) -> bool {
    let (dx, dy) = (a.0 - b.0, a.1 - b.1);
    dx * dx + dy * dy <= r * r
}

/// Test support shared by the widgets' own tests.
#[cfg(test)]
pub(crate) mod testing {
    use super::Widget;

    /// Applies a widget's permalink state (its `state()` JSON) property by property, as the element does.
    pub fn apply_state(w: &mut impl Widget, state: &str) {
        let state: serde_json::Map<String, serde_json::Value> =
            serde_json::from_str(state).unwrap();
        for (k, v) in &state {
            let text = match v {
                serde_json::Value::String(s) => s.clone(),
                v => v.to_string(),
            };
            w.set(k, Some(&text)).unwrap_or_else(|e| panic!("{k}: {e}"));
        }
    }

    /// Sets each (name, value) and asserts it is refused with a message containing the text given, the state
    /// unchanged.
    pub fn refuses(w: &mut impl Widget, cases: &[(&str, &str, &str)]) {
        let before = w.state();
        for &(name, v, says) in cases {
            let e = w.set(name, Some(v)).expect_err(name);
            assert!(e.contains(says), "{name} = {v:?}: {e}");
            assert_eq!(w.state(), before, "{name} = {v:?} changed the state");
        }
    }
}
