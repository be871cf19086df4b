//! The disc robot in a room with a doorway (Choset §3.2.1, figure 3.5).
//!
//! A disc of radius r is configured by its centre, so C-free is the room shrunk by r minus every obstacle grown by
//! r: the crate becomes crate ⊕ B_r (edges pushed out by r, quarter-circle corners), each zero-width wall a capsule
//! of radius r. Closed sets: touching is collision, so q is free iff its distance to every obstacle is > r and it
//! lies strictly inside the shrunk room.
//!
//! [`field`] the free-space predicate · [`area`] the exact free area and the grown outlines · [`blockers`] exact
//! connectivity and the closing radius · [`lattice`] components on a lattice · [`path`] a near-shortest path ·
//! [`readout`] the widget's and the command's numbers.
use alloc::vec;
use alloc::vec::Vec;
use core::fmt;

use crate::math::{v2, Vec2};
use crate::polygon::ConvexPolygon;

pub mod area;
pub mod blockers;
pub mod field;
pub mod lattice;
pub mod path;
pub mod readout;

pub use crate::inflate::{inflate_chord_area, inflate_chords, inflated_area};
pub use area::{free_area, grown_outlines, Prim};
pub use blockers::{closing_radius, doorway_gap};
pub use field::{clearance, is_free, is_segment_free};
pub use lattice::{free_components, LatticeCache, LatticeComponents};
pub use path::{shortest_path, Path};
pub use readout::{
    readout, readout_full, readout_full_cached, try_readout, DoorwayFull, DoorwayReadout,
};

/// Rusty's radius, m.
pub const RUSTY_RADIUS: f64 = 0.11;
/// The adjustable disc's default radius, m.
pub const DEFAULT_RADIUS: f64 = 0.35;
/// The largest radius [`try_readout`] accepts, m.
pub const MAX_RADIUS: f64 = 2.0;
/// Chords per full turn of the crate's drawn C-obstacle.
pub const DRAWN_CHORDS_PER_TURN: usize = 64;
/// Lattice spacing of [`readout`]'s component count, m.
pub const READOUT_CELL: f64 = 0.02;
/// At most this many lattice nodes in [`free_components`]; a finer request is coarsened.
pub const MAX_GRID_NODES: usize = 1_000_000;

/// Why a readout was refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DoorwayError {
    /// The radius is NaN, negative, infinite or above [`MAX_RADIUS`].
    Radius { got: f64 },
    /// The room is unusable (the message says why).
    Room(&'static str),
}

impl fmt::Display for DoorwayError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            DoorwayError::Radius { got } => {
                write!(
                    f,
                    "radius must be a finite number between 0 and {MAX_RADIUS} m (got {got})"
                )
            }
            DoorwayError::Room(why) => write!(f, "room {why}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for DoorwayError {}

/// The room of figure 3.5: walls are zero-width segments, the crate one convex polygon.
#[derive(Debug, Clone, PartialEq)]
pub struct Room {
    /// [xmin, ymin, xmax, ymax], m.
    pub bounds: [f64; 4],
    pub walls: Vec<(Vec2, Vec2)>,
    pub crate_: ConvexPolygon,
    pub start: Vec2,
    pub goal: Vec2,
}

impl Room {
    /// The 4 × 5 m room, dividing wall at y = 2.5 with a 0.6 m doorway at x ∈ [1.7, 2.3], crate [1.6, 2.4] × [3.5, 4.0],
    /// start (1, 1), goal (3, 4).
    pub fn preset() -> Room {
        Room {
            bounds: [0.0, 0.0, 4.0, 5.0],
            walls: vec![(v2(0.0, 2.5), v2(1.7, 2.5)), (v2(2.3, 2.5), v2(4.0, 2.5))],
            crate_: ConvexPolygon::try_rect(1.6, 3.5, 2.4, 4.0)
                .expect("the preset crate is a valid rectangle"),
            start: v2(1.0, 1.0),
            goal: v2(3.0, 4.0),
        }
    }
    /// The crate's area centroid.
    pub fn crate_centre(&self) -> Vec2 {
        self.crate_.centroid()
    }
    /// The same room with the crate translated so that its centroid is `centre` (a non-finite centre changes nothing).
    pub fn with_crate_at(&self, centre: Vec2) -> Room {
        let mut room = self.clone();
        let t = centre - self.crate_centre();
        if t.x.is_finite() && t.y.is_finite() {
            room.crate_ = self.crate_.translated(t);
        }
        room
    }
    /// The same room with another crate.
    pub fn with_crate(&self, crate_: ConvexPolygon) -> Room {
        Room {
            crate_,
            ..self.clone()
        }
    }
    /// The centroid nearest to c at which the crate (translated) lies wholly inside the bounds.
    pub fn clamp_crate_centre(&self, c: Vec2) -> Vec2 {
        let [bx0, by0, bx1, by1] = self.bounds;
        let (mut x0, mut y0, mut x1, mut y1) = (bx0, by0, bx1, by1);
        let centre = self.crate_centre();
        for q in self.crate_.vertices() {
            x0 = x0.max(bx0 + centre.x - q.x);
            x1 = x1.min(bx1 + centre.x - q.x);
            y0 = y0.max(by0 + centre.y - q.y);
            y1 = y1.min(by1 + centre.y - q.y);
        }
        v2(c.x.max(x0).min(x1.max(x0)), c.y.max(y0).min(y1.max(y0)))
    }
    /// The point of the bounds nearest to p.
    pub fn clamp_to_bounds(&self, p: Vec2) -> Vec2 {
        let [x0, y0, x1, y1] = self.bounds;
        v2(p.x.max(x0).min(x1.max(x0)), p.y.max(y0).min(y1.max(y0)))
    }
    pub fn set_start(&mut self, p: Vec2) {
        self.start = p;
    }
    pub fn set_goal(&mut self, p: Vec2) {
        self.goal = p;
    }
    /// Checks that every coordinate is finite and within ±1e6 m and the bounds are a proper rectangle.
    ///
    /// # Errors
    /// [`DoorwayError::Room`] naming the problem.
    pub fn validate(&self) -> Result<(), DoorwayError> {
        let ok = |v: f64| v.is_finite() && v.abs() <= crate::polygon::MAX_COORD;
        let okv = |p: &Vec2| ok(p.x) && ok(p.y);
        let [x0, y0, x1, y1] = self.bounds;
        if !(ok(x0) && ok(y0) && ok(x1) && ok(y1)) {
            return Err(DoorwayError::Room(
                "bounds must be finite numbers within ±1e6 m",
            ));
        }
        if !(x0 < x1 && y0 < y1) {
            return Err(DoorwayError::Room(
                "bounds must satisfy xmin < xmax and ymin < ymax",
            ));
        }
        if !self.walls.iter().all(|(a, b)| okv(a) && okv(b)) {
            return Err(DoorwayError::Room(
                "walls must have finite endpoints within ±1e6 m",
            ));
        }
        if !self.crate_.vertices().iter().all(okv) {
            return Err(DoorwayError::Room(
                "crate must have finite vertices within ±1e6 m",
            ));
        }
        if !(okv(&self.start) && okv(&self.goal)) {
            return Err(DoorwayError::Room(
                "start and goal must be finite points within ±1e6 m",
            ));
        }
        Ok(())
    }
    pub(crate) fn scale(&self) -> f64 {
        self.bounds.iter().fold(1.0f64, |m, v| m.max(v.abs()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doorway_preset_numbers() {
        let room = Room::preset();
        assert!((free_area(&room, 0.0) - 19.6).abs() < 1e-9);
        assert!((inflated_area(&room.crate_, RUSTY_RADIUS) - 0.7240).abs() < 1e-4);
        assert!((closing_radius(&room, 1e-9) - 0.3).abs() < 1e-9);
        assert_eq!(free_components(&room, 0.35, 0.02).count, 2);
        assert!(shortest_path(&room, 0.29).is_some() && shortest_path(&room, 0.31).is_none());
    }

    #[test]
    fn doorway_readout_full_is_its_pieces() {
        let room = Room::preset().with_crate_at(v2(2.0, 3.0));
        for r in [0.0, 0.11, 0.13, 0.35] {
            let full = readout_full(&room, r);
            assert_eq!(*full.components, free_components(&room, r, READOUT_CELL));
            assert_eq!(full.path, shortest_path(&room, r));
            assert_eq!(
                full.readout.path_length,
                full.path.as_ref().map(|p| p.length)
            );
            assert_eq!(full.readout.free_components, full.components.count);
        }
    }

    #[test]
    fn doorway_bad_inputs_do_not_panic() {
        let room = Room::preset();
        for r in [f64::NAN, -1.0, f64::INFINITY, 1e300, 0.0] {
            let _ = readout(&room, r);
        }
        assert!(try_readout(&room, f64::NAN).is_err());
        let mut bad = room.clone();
        bad.bounds = [0.0, 0.0, f64::NAN, 1.0];
        assert!(try_readout(&bad, 0.1).is_err());
        let _ = readout(&bad, 0.1);
        let _ = free_components(&room, 0.1, 0.0);
        let _ = free_components(&room, 0.1, 1e-9);
    }
}
