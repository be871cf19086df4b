//! `<heading-planner>`: the chapter's Exercise 6 live. A convex robot translating at a fixed heading among convex
//! obstacles: the QO_i(θ) and their union, the start's free component, a path, and the strip of every heading at
//! which a path exists. [`model`] the state · [`readout`] the numbers · [`paint`] the canvases · [`handle`] the
//! `#[wasm_bindgen]` type.
pub mod handle;
pub mod model;
pub mod paint;
pub mod readout;
#[cfg(test)]
mod tests;

pub use handle::{HeadingPlanner, ENTRY};
pub use model::PlannerModel;
pub use readout::PlannerReadout;
