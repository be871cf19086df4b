//! The Minkowski Studio: a convex robot and a convex obstacle, QO(θ) = WO ⊖ R(0,0,θ) built by the star algorithm
//! one merge step at a time (Choset App. F.3), the exact SE(2) slices stacked along θ (App. F.4), GJK on the
//! Minkowski difference with its certificate (App. F.5) and the live Type A / Type B contact table (App. F.2).
//! [`model`] the state · [`stepper`] the three steppers · [`edit`] reshaping the bodies · [`readout`] the numbers ·
//! [`paint_plane`] and [`paint_aux`] the canvases · [`handle`] the `#[wasm_bindgen]` type.
pub mod edit;
pub mod handle;
pub mod model;
pub mod paint_aux;
pub mod paint_plane;
pub mod readout;
pub mod stepper;

pub use handle::{Studio, ENTRY};
pub use model::{Body, Grab, Mode, Pick, Preset, StudioModel};
pub use readout::StudioReadout;

#[cfg(test)]
mod tests;
