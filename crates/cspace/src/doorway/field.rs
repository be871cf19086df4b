//! The free-space predicate of the disc room: q is free iff it lies strictly inside the room shrunk by r and is
//! farther than r from the crate and every wall (closed sets, §3.2.1).
use alloc::vec::Vec;

use super::Room;
use crate::inflate::sane_radius;
use crate::math::{orient, point_segment_dist_sq, segment_segment_dist_sq, sqrt};
use crate::math::{v2, Vec2};

/// Distances to the room's obstacles for one radius.
pub(crate) struct Field<'a> {
    room: &'a Room,
    pub r2: f64,
    /// The corners of the room shrunk by r.
    pub lo: Vec2,
    pub hi: Vec2,
    /// Crate edges, then walls (the lattice evaluates these 50 000 times a readout).
    segs: Vec<(Vec2, Vec2)>,
    /// The crate's bounding box.
    crate_box: (Vec2, Vec2),
}

impl<'a> Field<'a> {
    pub fn new(room: &'a Room, r: f64) -> Self {
        let [x0, y0, x1, y1] = room.bounds;
        let poly = &room.crate_;
        let mut segs: Vec<(Vec2, Vec2)> = (0..poly.len())
            .map(|i| (poly.vertex(i), poly.vertex(i + 1)))
            .collect();
        segs.extend(room.walls.iter().copied());
        Field {
            room,
            r2: r * r,
            lo: v2(x0 + r, y0 + r),
            hi: v2(x1 - r, y1 - r),
            segs,
            crate_box: poly.aabb(),
        }
    }
    /// Strictly inside the shrunk room.
    pub fn inside(&self, p: Vec2) -> bool {
        p.x > self.lo.x && p.x < self.hi.x && p.y > self.lo.y && p.y < self.hi.y
    }
    /// Squared distance to the nearest of crate (0 inside) and walls.
    pub fn obstacle_dist_sq(&self, p: Vec2) -> f64 {
        if self.room.crate_.contains(p) {
            return 0.0;
        }
        self.segs
            .iter()
            .map(|&(a, b)| point_segment_dist_sq(p, a, b))
            .fold(f64::INFINITY, f64::min)
    }
    /// The segments (crate edges and walls) whose box grown by `reach` meets the row y = `y`, with that box's x-range:
    /// the only ones a node of the row can be nearer to than `reach`.
    pub fn row_segments(&self, y: f64, reach: f64) -> Vec<(Vec2, Vec2, f64, f64)> {
        self.segs
            .iter()
            .filter(|&&(a, b)| y >= a.y.min(b.y) - reach && y <= a.y.max(b.y) + reach)
            .map(|&(a, b)| (a, b, a.x.min(b.x) - reach, a.x.max(b.x) + reach))
            .collect()
    }
    /// For a lattice node p on a row with [`Field::row_segments`] `near`: `None` when p is not free, else a lower
    /// bound on its clearance that is exact whenever the clearance is below `reach` (and `reach` otherwise).
    /// Segments outside the row's list, or whose grown x-range misses p, lie farther than `reach` (> r): they can
    /// change neither the free test nor any decision taken with the bound. The same answers as [`Field::free`] and
    /// the exact clearance, far faster on a big lattice.
    pub fn node_clearance(
        &self,
        p: Vec2,
        near: &[(Vec2, Vec2, f64, f64)],
        reach: f64,
    ) -> Option<f64> {
        if !self.inside(p) {
            return None;
        }
        let (lo, hi) = self.crate_box;
        if p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && self.room.crate_.contains(p)
        {
            return None;
        }
        if self.r2 == 0.0 && !self.free(p) {
            return None;
        }
        let mut d2 = f64::INFINITY;
        for &(a, b, x0, x1) in near {
            if p.x >= x0 && p.x <= x1 {
                d2 = d2.min(point_segment_dist_sq(p, a, b));
            }
        }
        if self.r2 > 0.0 && d2 <= self.r2 {
            return None;
        }
        Some(if d2 < reach * reach { sqrt(d2) } else { reach })
    }
    /// q ∈ C-free. For r = 0 the test is exact incidence (a rounded distance of 1e-17 must not free a point lying
    /// on a zero-width wall).
    pub fn free(&self, p: Vec2) -> bool {
        if !self.inside(p) {
            return false;
        }
        if self.r2 == 0.0 {
            !self.room.crate_.contains(p)
                && !self.room.walls.iter().any(|&(a, b)| on_segment(p, a, b))
        } else {
            self.obstacle_dist_sq(p) > self.r2
        }
    }
    /// [`Field::segment_free`] for an edge of the lattice between free nodes a and b, from the row of a with its
    /// [`Field::row_segments`] `near` at a reach of at least r + |b − a|: every other segment lies farther than r from
    /// the whole edge, and with both ends free (outside the crate) the edge meets the crate only through an edge.
    pub fn lattice_edge_free(&self, a: Vec2, b: Vec2, near: &[(Vec2, Vec2, f64, f64)]) -> bool {
        let (x0, x1) = (a.x.min(b.x), a.x.max(b.x));
        self.inside(a)
            && self.inside(b)
            && near
                .iter()
                .filter(|s| s.3 >= x0 && s.2 <= x1)
                .all(|&(p, q, _, _)| segment_segment_dist_sq(a, b, p, q) > self.r2)
    }
    /// Every point of [a, b] is free (exact segment–segment and segment–polygon distances).
    pub fn segment_free(&self, a: Vec2, b: Vec2) -> bool {
        self.inside(a)
            && self.inside(b)
            && self
                .room
                .walls
                .iter()
                .all(|&(p, q)| segment_segment_dist_sq(a, b, p, q) > self.r2)
            && self.room.crate_.segment_dist_sq(a, b) > self.r2
    }
}

/// p lies on the closed segment [a, b] (exact orientation test).
fn on_segment(p: Vec2, a: Vec2, b: Vec2) -> bool {
    orient(a, b, p) == 0.0
        && p.x >= a.x.min(b.x)
        && p.x <= a.x.max(b.x)
        && p.y >= a.y.min(b.y)
        && p.y <= a.y.max(b.y)
}

/// Whether the disc of radius r centred at q is collision-free (distance > r to the crate, every wall and the room
/// boundary).
pub fn is_free(room: &Room, r: f64, q: Vec2) -> bool {
    room.validate().is_ok() && Field::new(room, sane_radius(r)).free(q)
}

/// Whether the disc sweeping the segment [a, b] stays collision-free, by exact distances.
pub fn is_segment_free(room: &Room, r: f64, a: Vec2, b: Vec2) -> bool {
    room.validate().is_ok() && Field::new(room, sane_radius(r)).segment_free(a, b)
}

/// The largest radius a disc at q can have without collision: distance from q to the nearest obstacle or room side
/// (negative outside the room).
pub fn clearance(room: &Room, q: Vec2) -> f64 {
    let [x0, y0, x1, y1] = room.bounds;
    let side = (q.x - x0).min(x1 - q.x).min(q.y - y0).min(y1 - q.y);
    side.min(sqrt(Field::new(room, 0.0).obstacle_dist_sq(q)))
}
