//! The numbers the doorway widget and `cspace doorway` print, computed once for both.
use super::blockers::{bottleneck, connected_exact, Blockers};
use super::field::{clearance, Field};
use super::lattice::{LatticeCache, LatticeComponents};
use super::path::{tangent_graph_path, Path};
use super::{area::free_area, DoorwayError, Room, DRAWN_CHORDS_PER_TURN, MAX_RADIUS};
use crate::inflate::{inflate_chord_area, inflated_area, sane_radius};
use crate::math::PI;
use alloc::rc::Rc;
use alloc::vec;

/// The numbers the doorway widget shows for one radius.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DoorwayReadout {
    pub radius: f64,
    /// Exact area of C-free, m² ([`free_area`]).
    pub free_area: f64,
    /// Area of crate ⊕ B_r by the closed form ([`inflated_area`]), m².
    pub crate_cobstacle_area: f64,
    /// Area of the drawn chord polygon, 64 chords per turn ([`inflate_chord_area`]), m².
    pub crate_chord_area: f64,
    /// (gap − 2r)/2 with gap = [`doorway_gap`] (0.6 m for the preset); negative once the disc does not fit.
    pub clearance_per_side: f64,
    /// 4-connected components of free lattice nodes at 0.02 m ([`free_components`](super::free_components)).
    pub free_components: usize,
    /// Start and goal connected, by the exact criterion of [`closing_radius`].
    pub path_exists: bool,
    /// Length of the near-shortest polyline of [`shortest_path`], m.
    pub path_length: Option<f64>,
    /// [`closing_radius`] of the room, m.
    pub closing_radius: f64,
    /// The crate's area and perimeter, and the closed form's other two terms r·perimeter and πr², m² and m.
    pub crate_area: f64,
    pub crate_perimeter: f64,
    pub crate_strip_area: f64,
    pub crate_corner_area: f64,
    /// [`doorway_gap`](super::doorway_gap): the narrowest gap between start and goal, m, and what the grown walls
    /// leave of it for the disc's centre (gap − 2r; negative when they overlap).
    pub doorway_gap: f64,
    pub doorway_left: f64,
    /// Whether the disc at start and at goal is collision-free.
    pub start_free: bool,
    pub goal_free: bool,
}

/// The readout for radius r (NaN or negative counts as 0). An invalid room reads as empty.
pub fn readout(room: &Room, r: f64) -> DoorwayReadout {
    readout_full(room, r).readout
}

/// A readout with the pieces it was computed from, for a widget that draws them: the labelled lattice behind
/// `free_components` and the path behind `path_length` (computed once, so a repaint does not pay twice).
#[derive(Debug, Clone, PartialEq)]
pub struct DoorwayFull {
    pub readout: DoorwayReadout,
    /// [`free_components`](super::free_components) at [`READOUT_CELL`](super::READOUT_CELL), shared with the cache.
    pub components: Rc<LatticeComponents>,
    /// The polyline of [`shortest_path`] when `path_exists` (None otherwise).
    pub path: Option<Path>,
}

/// [`readout`] together with its lattice and path (NaN or negative r counts as 0; an invalid room reads as empty).
pub fn readout_full(room: &Room, r: f64) -> DoorwayFull {
    readout_full_cached(room, r, &mut LatticeCache::default())
}

/// [`readout_full`] reusing the lattice of the last call when only the start or the goal moved.
pub fn readout_full_cached(room: &Room, r: f64, cache: &mut LatticeCache) -> DoorwayFull {
    let r = sane_radius(r);
    let valid = room.validate().is_ok();
    let blockers = Blockers::new(room);
    let field = Field::new(room, r);
    let half_gap = if valid {
        bottleneck(room, &blockers, 1e-12)
    } else {
        0.0
    };
    let closing = if valid {
        half_gap
            .min(clearance(room, room.start))
            .min(clearance(room, room.goal))
            .max(0.0)
    } else {
        0.0
    };
    let path_exists = valid && connected_exact(room, &blockers, r);
    let path = if path_exists && room.start == room.goal {
        Some(Path {
            points: vec![room.start, room.goal],
            length: 0.0,
        })
    } else if path_exists {
        tangent_graph_path(room, r, 128).or_else(|| tangent_graph_path(room, r, 1024))
    } else {
        None
    };
    let components = cache.components(room, r);
    let readout = DoorwayReadout {
        radius: r,
        free_area: free_area(room, r),
        crate_cobstacle_area: inflated_area(&room.crate_, r),
        crate_chord_area: inflate_chord_area(&room.crate_, r, DRAWN_CHORDS_PER_TURN),
        clearance_per_side: half_gap - r,
        free_components: components.count,
        path_exists,
        path_length: path.as_ref().map(|p| p.length),
        closing_radius: closing,
        crate_area: room.crate_.area(),
        crate_perimeter: room.crate_.perimeter(),
        crate_strip_area: r * room.crate_.perimeter(),
        crate_corner_area: PI * r * r,
        doorway_gap: 2.0 * half_gap,
        doorway_left: 2.0 * half_gap - 2.0 * r,
        start_free: valid && field.free(room.start),
        goal_free: valid && field.free(room.goal),
    };
    DoorwayFull {
        readout,
        components,
        path,
    }
}

/// [`readout`] for a validated radius and room.
///
/// # Errors
/// [`DoorwayError::Radius`] unless 0 ≤ r ≤ [`MAX_RADIUS`]; [`DoorwayError::Room`] for an invalid room.
pub fn try_readout(room: &Room, r: f64) -> Result<DoorwayReadout, DoorwayError> {
    if !(r.is_finite() && (0.0..=MAX_RADIUS).contains(&r)) {
        return Err(DoorwayError::Radius { got: r });
    }
    room.validate()?;
    Ok(readout(room, r))
}
