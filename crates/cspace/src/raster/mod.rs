//! Torus rasters of C-obstacles (Choset §3.2.2, the pixel method).
//!
//! [`grid`] the cells and one bit per cell · [`bands`] the θ1 bands link 1 fills, exactly · [`oracle`] the exact per-cell test · [`fast`] the row-by-row
//! rasterizer held bit-identical to it · [`components`] 4-connected components on the torus · [`path`] the
//! shortest path over free cells on the components' graph · [`readout`] the
//! numbers the Morph and `cspace raster` print.
pub mod bands;
pub mod components;
pub mod fast;
pub mod grid;
pub mod oracle;
pub mod path;
pub mod readout;

pub use crate::polygon::capsule_hits;
pub use bands::{link1_band, link1_bands, Link1Band};
pub use components::{components_flood, Components, Run};
pub(crate) use fast::{apply_sweep, sweep, Prepared};
pub use fast::{rasterize_fast, rasterize_obstacle_fast, Engine, Rasterizer, RowTrig, Scratch};
pub use grid::{cell_angle, BitGrid, TorusGrid};
pub use oracle::{cell_hits, cell_hits_q, rasterize_cells, rasterize_per_cell};
pub use path::{PathSearch, TorusPath};
pub use readout::{QueryEnd, RasterReadout};
