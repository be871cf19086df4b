//! The Jacobian Lens: Reach at q with its velocity ellipse (the image of the unit circle of joint speeds under J),
//! the columns of J, the force map τ = Jᵀ f, and a torus chart with the singular lines (Choset §3.8).
//! [`model`] the state · [`readout`] the numbers · [`paint`] the canvases · [`handle`] the `#[wasm_bindgen]` type.
pub mod handle;
pub mod model;
pub mod paint;
pub mod readout;

pub use handle::{Lens, ENTRY};
pub use model::{chart_q, LensGrab, LensModel};
pub use readout::LensReadout;

#[cfg(test)]
mod tests;
