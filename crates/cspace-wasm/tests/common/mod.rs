//! Helpers the wasm tests share: the handle contract's `set` and `act`, a canvas in the document and its pixels.
#![allow(dead_code)]
use cspace_wasm::widget::Widget;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// A w × w canvas appended to the document, and its 2-D context.
pub fn canvas(w: u32) -> (HtmlCanvasElement, CanvasRenderingContext2d) {
    let doc = web_sys::window().unwrap().document().unwrap();
    let c: HtmlCanvasElement = doc.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_width(w);
    c.set_height(w);
    doc.body().unwrap().append_child(&c).unwrap();
    let ctx: CanvasRenderingContext2d = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    (c, ctx)
}

/// The RGBA pixel at (x, y) CSS pixels (with a device pixel ratio of 1).
pub fn pixel(ctx: &CanvasRenderingContext2d, x: f64, y: f64) -> [u8; 4] {
    let d = ctx
        .get_image_data(x.floor(), y.floor(), 1.0, 1.0)
        .unwrap()
        .data();
    [d[0], d[1], d[2], d[3]]
}

/// The share of a w × w canvas's pixels that are not (nearly) white.
pub fn inked(ctx: &CanvasRenderingContext2d, w: u32) -> f64 {
    let d = ctx
        .get_image_data(0.0, 0.0, w as f64, w as f64)
        .unwrap()
        .data();
    let n = d
        .chunks(4)
        .filter(|p| p[0] < 240 || p[1] < 240 || p[2] < 240)
        .count();
    n as f64 / (w * w) as f64
}

/// Sets one property of a widget from its text, as an attribute would.
pub fn set(w: &mut impl Widget, name: &str, value: &str) -> Result<(), String> {
    w.set(name, Some(value))
}

/// Runs one named action of a widget.
pub fn act(w: &mut impl Widget, name: &str, args: &[f64]) -> Result<bool, String> {
    w.act(name, args)
}

/// A point of canvas k's world in CSS pixels, as a pair.
pub fn screen(w: &impl Widget, k: usize, x: f64, y: f64) -> [f64; 2] {
    let (a, b) = w.to_screen(k, x, y);
    [a, b]
}
