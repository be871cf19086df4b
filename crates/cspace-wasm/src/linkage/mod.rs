//! The four-bar linkage (issue 31, Choset problem 3.7): a closed chain whose C-space is a curve on the torus of
//! (θ2, θ4), one closed curve or two by Grashof's rule. [`model`] the state · [`readout`] the numbers · [`paint`]
//! the three panels · [`handle`] the `#[wasm_bindgen]` type the `<four-bar-linkage>` element holds.
pub mod handle;
pub mod model;
pub mod paint;
pub mod readout;

pub use handle::{Linkage, ENTRY};
pub use model::{Item, LinkageModel, PRESETS};
pub use readout::LinkageReadout;

#[cfg(test)]
mod tests;
