//! `<torus-slices>`: the chapter's Exercise 5 live. The Workbench arm with a third capsule link on
//! T³ = (θ1, θ2, θ3): K θ3-slices as torus charts side by side and a stacked view of T³ that turns.
//! [`model`] the state · [`readout`] the numbers · [`paint`] the canvases · [`handle`] the `#[wasm_bindgen]` type.
pub mod handle;
pub mod model;
pub mod paint;
pub mod readout;
#[cfg(test)]
mod tests;

pub use handle::{TorusSlices, ENTRY};
pub use model::SlicesModel;
pub use readout::SlicesReadout;
