//! The geometry core of Chapter 4, "Configuration Space I".
//!
//! # Conventions (every module relies on them; `docs/conventions.md` states them, `docs/numbers.md` pins them)
//! - Radians inside the code; degrees only at the display edge.
//! - y points up. Polygons are convex and counterclockwise; edge i runs from vertex i to vertex i+1 and its
//!   outward normal is the edge direction turned clockwise by 90°.
//! - Closed sets: touching is collision. A link is a capsule (segment + radius r) and meets a convex obstacle iff
//!   their distance is ≤ r.
//! - Torus raster: cell (i, j) *is* its centre θ1 = −π + i·2π/n1, θ2 = −π + j·2π/n2; row i ↔ θ1, column j ↔ θ2.
//! - Components are 4-connected with the periodic axes glued (row n1−1 touches row 0, column n2−1 column 0).
//! - All transcendental functions go through `libm` ([`math`]), so native, node and the browser print one bit pattern.
//!
//! # Modules
//! [`polygon`] convex polygons (App. F.1) · [`contact`] Type A/B contacts (App. F.2) · [`star`] the star algorithm
//! (App. F.3–F.4) · [`gjk`] distance from support functions (App. F.5) · [`inflate`] growing by a disc (§3.2.1) ·
//! [`robot`] the arm Reach and the disc · [`scene`] the Workbench and its JSON · [`raster`] torus rasters and
//! components (§3.2.2) · [`raster3`] the three-link arm on T³ · [`jacobian`] J(q) (§3.8) · [`linkage`] the four-bar's C-space on T² and Grübler's formula (§3.3) · [`doorway`] the disc room
//! (§3.2.1, figure 3.5) · [`plan`] the planners the chapter names, on the torus raster · [`presets`] the chapter's scenes · [`math`], [`rng`], [`unionfind`] the shared plumbing.
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
// Index loops over parallel per-row arrays read better than zipped iterators here; `!(x > 0.0)` deliberately
// rejects NaN too.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

extern crate alloc;

pub mod certify;
pub mod contact;
pub mod cost;
pub mod doorway;
pub mod gjk;
pub mod glued;
pub mod inflate;
pub mod jacobian;
pub mod linkage;
pub mod math;
pub mod naive;
pub mod plan;
pub mod polygon;
pub mod presets;
pub mod raster;
pub mod raster3;
pub mod rng;
pub mod robot;
pub mod scene;
pub mod star;
pub mod translate;
pub mod unionfind;

pub use polygon::{ConvexPolygon, PolygonError};

pub use raster::{BitGrid, Components, TorusGrid};
pub use robot::{Arm, T2};
pub use scene::{Obstacle, Scene, SceneError};

pub use math::{v2, Vec2};
