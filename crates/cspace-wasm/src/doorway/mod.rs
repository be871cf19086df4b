//! The disc doorway: Choset's figure 3.5 with numbers (§3.2.1). A 4 × 5 m room, a 0.6 m doorway, one crate and
//! three discs (a point, Rusty, and one whose radius the reader sets). [`model`] the state · [`readout`] the numbers
//! · [`paint`] the canvas · [`handle`] the `#[wasm_bindgen]` type the `<disc-doorway>` element holds.
pub mod handle;
pub mod model;
pub mod paint;
pub mod readout;

pub use handle::{Doorway, ENTRY};
pub use model::{Disc, DoorwayModel, Item, RADIUS_MAX};
pub use readout::RoomReadout;
