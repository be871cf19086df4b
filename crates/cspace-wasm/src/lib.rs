//! The chapter's widgets over the `cspace` core: plain-Rust models (testable natively), their painting through
//! web-sys, and the `#[wasm_bindgen]` handles the custom elements of `web/` hold. Geometry happens here, never in JS.
pub mod bench;
pub mod canvas;
pub mod colors;
pub mod doorway_room;
pub mod lens;
pub mod morph;
pub mod paint;
pub mod studio;
pub mod view;

use wasm_bindgen::prelude::*;

/// Installs the panic hook once: a panic's message reaches the console before the widget layer shows its card.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// A `JsError` from any error's message.
pub(crate) fn js_err(e: impl core::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// The names of the scene presets, for the elements' validation messages.
#[wasm_bindgen(js_name = scenePresets)]
pub fn scene_presets() -> Vec<JsValue> {
    cspace::presets::SCENE_PRESETS
        .iter()
        .map(|s| JsValue::from_str(s))
        .collect()
}

/// Test hook: panics on purpose, so that the page's "this widget crashed" card can be tested end to end.
/// No widget calls it; every reachable input is handled without a panic.
#[wasm_bindgen(js_name = debugPanic)]
pub fn debug_panic() {
    panic!("debugPanic: a deliberate panic to test the crash card");
}
