//! The chapter's widgets over the `cspace` core. Every widget has the same shape, a folder with its `model`
//! (plain Rust, tested natively), its `readout` (the serde types the element receives), its painting over the
//! [`draw`] kit, and its `handle` (the `#[wasm_bindgen]` type, forwarding in a few lines). [`widget`] writes the
//! handle contract down once, [`property`] the shape of a widget's property table; [`input`] parses attribute
//! text. Geometry happens in the core, never here or in JS.
#[cfg(feature = "bench")]
pub mod bench;
pub mod check;
pub mod doorway;
pub mod draw;
pub mod editor;
pub mod input;
pub mod jobs;
pub mod lens;
pub mod linkage;
pub mod morph;
pub mod planner;
pub mod property;
pub mod registry;
pub mod slices;
pub mod studio;
pub mod widget;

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

/// Runs a widget's job (`handle.job()`: its kind and input) where it is called, a Worker: the result as bytes for
/// `handle.finishJob`. `progress(done, total)` is called as it goes.
///
/// # Errors
/// An unknown kind or an input that is not that kind's.
#[wasm_bindgen(js_name = runJob)]
pub fn run_job(kind: &str, input: &str, progress: &js_sys::Function) -> Result<Vec<u8>, JsError> {
    let mut report = |done: usize, total: usize| {
        let _ = progress.call2(
            &JsValue::NULL,
            &(done as f64).into(),
            &(total as f64).into(),
        );
    };
    jobs::run(kind, input, &mut report).map_err(js_err)
}

/// The names of the scene presets, for the elements' validation messages.
#[wasm_bindgen(js_name = scenePresets)]
pub fn scene_presets() -> Vec<JsValue> {
    cspace::presets::SCENE_PRESETS
        .iter()
        .map(|s| JsValue::from_str(s))
        .collect()
}

/// The palette's custom properties (`--cs-amber`, …), for the element that reads them from CSS.
#[wasm_bindgen(js_name = colourProperties)]
pub fn colour_properties() -> Vec<JsValue> {
    draw::Palette::PROPERTIES
        .iter()
        .map(|s| JsValue::from_str(s))
        .collect()
}

/// The exact contact test (the capsule test every raster is built from) of a scene at joint angles in degrees:
/// each (link, obstacle) that meet, 0-based, flattened into pairs. Tests and authors check a configuration with it.
///
/// # Errors
/// The scene parser's message, or a configuration that is not one angle per joint.
#[wasm_bindgen(js_name = contactsAt)]
pub fn contacts_at(scene_json: &str, q_deg: Vec<f64>) -> Result<Vec<u32>, JsError> {
    let scene = cspace::Scene::from_json(scene_json).map_err(js_err)?;
    if q_deg.len() != scene.arm.links() || !q_deg.iter().all(|x| x.is_finite()) {
        return Err(js_err(format!(
            "give {} finite joint angles in degrees, not {q_deg:?}",
            scene.arm.links()
        )));
    }
    let q: Vec<f64> = q_deg.iter().map(|d| d.to_radians()).collect();
    Ok(scene
        .contacts_at(&q)
        .into_iter()
        .flat_map(|(l, o)| [l as u32, o as u32])
        .collect())
}
