//! The C-Space Morph: a Workbench scene, its torus raster kept live while the reader drags, and the readout
//! (Choset §3.2.2). [`model`] the state · [`readout`] the numbers · [`paint`] the canvases · [`certify`] whole cells decided · [`job`] a raster too long for a frame · [`handle`] the
//! `#[wasm_bindgen]` type the `<cspace-morph>` element holds.
pub mod certify;
pub mod handle;
pub mod job;
pub mod model;
pub mod paint;
pub mod paint_certify;
pub mod paint_plan;
pub mod plan;
pub mod readout;

pub use handle::{Morph, ENTRY};
pub use model::{ChartItem, End, Grab, MorphModel};
pub use readout::MorphReadout;

#[cfg(test)]
mod tests;
