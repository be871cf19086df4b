//! The disc robot in a room with a doorway (Choset §3.2.1, figure 3.5).
//!
//! A disc of radius r is configured by its centre, so C-free is the room shrunk by r minus every obstacle grown by
//! r: the crate becomes crate ⊕ B_r (edges pushed out by r, quarter-circle corners), each zero-width wall a capsule
//! of radius r. Closed sets: touching is collision, so q is free iff its distance to every obstacle is > r and it
//! lies strictly inside the shrunk room.
use alloc::collections::BinaryHeap;
use alloc::vec;
use alloc::vec::Vec;
use core::cmp::Ordering;
use core::fmt;

use crate::math::{
    atan2, ceil, closest_on_segment, cos, cross, floor, norm, orient, point_segment_dist_sq,
    segment_segment_dist_sq, segments_meet, sin, sqrt, unit, FRAC_PI_2, PI, TAU,
};
use crate::polygon::{angle_between, signed_area, ConvexPolygon};
use crate::{v2, Vec2};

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
    fn scale(&self) -> f64 {
        self.bounds.iter().fold(1.0f64, |m, v| m.max(v.abs()))
    }
}

/// NaN and negative radii become 0; radii above 1e6 m become 1e6 m.
fn sane_radius(r: f64) -> f64 {
    if r.is_nan() || r <= 0.0 {
        0.0
    } else {
        r.min(crate::polygon::MAX_COORD)
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Closed forms and chord polygons (Choset Derivation 1)
// ---------------------------------------------------------------------------------------------------------------

/// Area of poly ⊕ B_r = area + r · perimeter + π r² (Choset §3.2.1, Derivation 1). NaN or negative r counts as 0.
pub fn inflated_area(poly: &ConvexPolygon, r: f64) -> f64 {
    let r = sane_radius(r);
    poly.area() + r * poly.perimeter() + PI * r * r
}

/// The chord polygon of poly ⊕ B_r, counterclockwise: at each vertex the arc from the incoming edge's normal to the
/// outgoing edge's normal is split into ceil(turn / (2π/N)) equal chords, both arc ends included. r ≤ 0 or NaN gives
/// the polygon's own vertices; N is clamped to [1, 65536].
pub fn inflate_chords(poly: &ConvexPolygon, r: f64, chords_per_turn: usize) -> Vec<Vec2> {
    let r = sane_radius(r);
    if r == 0.0 {
        return poly.vertices().to_vec();
    }
    let n_turn = chords_per_turn.clamp(1, 1 << 16);
    let step = TAU / n_turn as f64;
    let n = poly.len();
    let mut out = Vec::new();
    for i in 0..n {
        let v = poly.vertex(i);
        let (n0, n1) = (poly.normal(i + n - 1), poly.normal(i));
        let turn = angle_between(n0, n1);
        if turn <= 1e-15 {
            out.push(v + n1 * r);
            continue;
        }
        let k = (ceil(turn / step - 1e-9) as usize).max(1);
        let (t0, dt) = (atan2(n0.y, n0.x), turn / k as f64);
        out.push(v + n0 * r);
        for j in 1..k {
            out.push(v + unit(t0 + j as f64 * dt) * r);
        }
        out.push(v + n1 * r);
    }
    out
}

/// Shoelace area of [`inflate_chords`]; below [`inflated_area`], increasing to it with N.
pub fn inflate_chord_area(poly: &ConvexPolygon, r: f64, chords_per_turn: usize) -> f64 {
    signed_area(&inflate_chords(poly, r, chords_per_turn))
}

// ---------------------------------------------------------------------------------------------------------------
// The free-space predicate
// ---------------------------------------------------------------------------------------------------------------

/// Distances to the room's obstacles for one radius.
struct Field<'a> {
    room: &'a Room,
    r2: f64,
    lo: Vec2,
    hi: Vec2,
    /// Crate edges then walls as [ax, ay, bx, by] (plain floats: the lattice evaluates this 50 000 times a readout).
    segs: Vec<[f64; 4]>,
    n_crate: usize,
}

/// Squared distance from (px, py) to the segment [a, b]; the same arithmetic as [`point_segment_dist_sq`].
#[inline]
fn pt_seg_d2(px: f64, py: f64, s: &[f64; 4]) -> f64 {
    let (abx, aby) = (s[2] - s[0], s[3] - s[1]);
    let len2 = abx * abx + aby * aby;
    let t = if len2 > 0.0 {
        (((px - s[0]) * abx + (py - s[1]) * aby) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (px - (s[0] + abx * t), py - (s[1] + aby * t));
    dx * dx + dy * dy
}

impl<'a> Field<'a> {
    fn new(room: &'a Room, r: f64) -> Self {
        let [x0, y0, x1, y1] = room.bounds;
        let poly = &room.crate_;
        let mut segs: Vec<[f64; 4]> = (0..poly.len())
            .map(|i| {
                let (a, b) = (poly.vertex(i), poly.vertex(i + 1));
                [a.x, a.y, b.x, b.y]
            })
            .collect();
        let n_crate = segs.len();
        segs.extend(room.walls.iter().map(|&(a, b)| [a.x, a.y, b.x, b.y]));
        Field {
            room,
            r2: r * r,
            lo: v2(x0 + r, y0 + r),
            hi: v2(x1 - r, y1 - r),
            segs,
            n_crate,
        }
    }
    fn inside(&self, p: Vec2) -> bool {
        p.x > self.lo.x && p.x < self.hi.x && p.y > self.lo.y && p.y < self.hi.y
    }
    /// Squared distance to the nearest of crate (0 inside) and walls.
    fn obstacle_dist_sq(&self, p: Vec2) -> f64 {
        let (px, py) = (p.x, p.y);
        let inside_crate = self.segs[..self.n_crate]
            .iter()
            .all(|s| (s[2] - s[0]) * (py - s[1]) - (s[3] - s[1]) * (px - s[0]) >= 0.0);
        if inside_crate {
            return 0.0;
        }
        self.segs
            .iter()
            .map(|s| pt_seg_d2(px, py, s))
            .fold(f64::INFINITY, f64::min)
    }
    /// q ∈ C-free: strictly inside the shrunk room and farther than r from the crate and every wall. For r = 0 the
    /// test is exact incidence (a rounded distance of 1e-17 must not free a point lying on a zero-width wall).
    fn free(&self, p: Vec2) -> bool {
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
    /// Every point of [a, b] is free (exact segment–segment and segment–polygon distances).
    fn segment_free(&self, a: Vec2, b: Vec2) -> bool {
        self.inside(a)
            && self.inside(b)
            && self
                .room
                .walls
                .iter()
                .all(|&(p, q)| segment_segment_dist_sq(a, b, p, q) > self.r2)
            && segment_polygon_dist_sq(a, b, &self.room.crate_) > self.r2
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

/// Squared distance between the closed segment [a, b] and the closed convex polygon (0 when they meet).
pub fn segment_polygon_dist_sq(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> f64 {
    if poly.contains(a) || poly.contains(b) {
        return 0.0;
    }
    (0..poly.len())
        .map(|i| segment_segment_dist_sq(a, b, poly.vertex(i), poly.vertex(i + 1)))
        .fold(f64::INFINITY, f64::min)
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

// ---------------------------------------------------------------------------------------------------------------
// Exact free area by Green's theorem
// ---------------------------------------------------------------------------------------------------------------

/// A boundary primitive of F: a segment a → b or a counterclockwise arc t0 → t0 + span.
#[derive(Debug, Clone, Copy)]
enum Prim {
    Seg(Vec2, Vec2),
    Arc {
        c: Vec2,
        rad: f64,
        t0: f64,
        span: f64,
    },
}

fn wrap_tau(t: f64) -> f64 {
    t - TAU * floor(t / TAU)
}

impl Prim {
    fn at(&self, s: f64) -> Vec2 {
        match *self {
            Prim::Seg(a, b) => a + (b - a) * s,
            Prim::Arc { c, rad, t0, span } => c + unit(t0 + s * span) * rad,
        }
    }
    fn tangent(&self, s: f64) -> Vec2 {
        match *self {
            Prim::Seg(a, b) => {
                let d = b - a;
                d / norm(d)
            }
            Prim::Arc { t0, span, .. } => {
                let t = t0 + s * span;
                v2(-sin(t), cos(t))
            }
        }
    }
    fn length(&self, s0: f64, s1: f64) -> f64 {
        match *self {
            Prim::Seg(a, b) => norm(b - a) * (s1 - s0),
            Prim::Arc { rad, span, .. } => rad * span * (s1 - s0),
        }
    }
    /// ∫ x dy along the primitive from s0 to s1.
    fn x_dy(&self, s0: f64, s1: f64) -> f64 {
        match *self {
            Prim::Seg(..) => {
                let (p, q) = (self.at(s0), self.at(s1));
                0.5 * (p.x + q.x) * (q.y - p.y)
            }
            Prim::Arc { c, rad, t0, span } => {
                let (ta, tb) = (t0 + s0 * span, t0 + s1 * span);
                c.x * rad * (sin(tb) - sin(ta))
                    + rad * rad * (0.5 * (tb - ta) + 0.25 * (sin(2.0 * tb) - sin(2.0 * ta)))
            }
        }
    }
    fn ends(&self) -> [Vec2; 2] {
        [self.at(0.0), self.at(1.0)]
    }
    /// The parameter of p if p lies on the primitive within tol.
    fn param_of(&self, p: Vec2, tol: f64) -> Option<f64> {
        match *self {
            Prim::Seg(a, b) => {
                let d = b - a;
                let l2 = d.dot(&d);
                if l2 == 0.0 {
                    return None;
                }
                let s = (p - a).dot(&d) / l2;
                let sc = s.clamp(0.0, 1.0);
                (norm(p - (a + d * sc)) <= tol).then_some(sc)
            }
            Prim::Arc { c, rad, t0, span } => {
                let q = p - c;
                if (norm(q) - rad).abs() > tol {
                    return None;
                }
                let dt = wrap_tau(atan2(q.y, q.x) - t0);
                let slack = tol / rad.max(1e-300);
                if dt <= span + slack {
                    Some((dt / span).min(1.0))
                } else if dt >= TAU - slack {
                    Some(0.0)
                } else {
                    None
                }
            }
        }
    }
}

/// Points where the supporting lines / circles of p and q cross (filtered by the caller).
fn candidate_meets(p: &Prim, q: &Prim, out: &mut Vec<Vec2>) {
    match (*p, *q) {
        (Prim::Seg(a, b), Prim::Seg(c, d)) => {
            let (e, f) = (b - a, d - c);
            let den = cross(e, f);
            if den.abs() > 1e-14 * norm(e) * norm(f) {
                let s = cross(c - a, f) / den;
                out.push(a + e * s);
            }
        }
        (Prim::Seg(a, b), Prim::Arc { c, rad, .. })
        | (Prim::Arc { c, rad, .. }, Prim::Seg(a, b)) => {
            let (d, f) = (b - a, a - c);
            let qa = d.dot(&d);
            if qa == 0.0 {
                return;
            }
            let qb = 2.0 * f.dot(&d);
            let qc = f.dot(&f) - rad * rad;
            let disc = qb * qb - 4.0 * qa * qc;
            if disc < 0.0 {
                return;
            }
            let sd = sqrt(disc);
            for s in [(-qb - sd) / (2.0 * qa), (-qb + sd) / (2.0 * qa)] {
                out.push(a + d * s);
            }
        }
        (Prim::Arc { c: c1, rad: r1, .. }, Prim::Arc { c: c2, rad: r2, .. }) => {
            let dv = c2 - c1;
            let d = norm(dv);
            if d == 0.0 || d > r1 + r2 || d < (r1 - r2).abs() {
                return;
            }
            let a = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
            let h = sqrt((r1 * r1 - a * a).max(0.0));
            let (ex, ey) = (dv / d, v2(-dv.y / d, dv.x / d));
            let base = c1 + ex * a;
            out.push(base + ey * h);
            out.push(base - ey * h);
        }
    }
}

/// The boundary primitives of the shrunk room, of crate ⊕ B_r and of the wall capsules (none for r = 0).
fn boundary_prims(room: &Room, r: f64) -> Vec<Prim> {
    let f = Field::new(room, r);
    let (lo, hi) = (f.lo, f.hi);
    let mut prims = vec![
        Prim::Seg(lo, v2(hi.x, lo.y)),
        Prim::Seg(v2(hi.x, lo.y), hi),
        Prim::Seg(hi, v2(lo.x, hi.y)),
        Prim::Seg(v2(lo.x, hi.y), lo),
    ];
    let poly = room.crate_.without_collinear();
    let n = poly.len();
    for i in 0..n {
        let (n0, n1) = (poly.normal(i + n - 1), poly.normal(i));
        let (v, w) = (poly.vertex(i), poly.vertex(i + 1));
        prims.push(Prim::Seg(v + n1 * r, w + n1 * r));
        let span = angle_between(n0, n1);
        if r > 0.0 && span > 1e-15 {
            prims.push(Prim::Arc {
                c: v,
                rad: r,
                t0: atan2(n0.y, n0.x),
                span,
            });
        }
    }
    if r == 0.0 {
        // Zero-width walls bound nothing, but they must still split the pieces they touch.
        prims.extend(
            room.walls
                .iter()
                .filter(|(a, b)| a != b)
                .map(|&(a, b)| Prim::Seg(a, b)),
        );
    } else {
        for &(a, b) in &room.walls {
            let d = b - a;
            let l = norm(d);
            if l == 0.0 {
                prims.push(Prim::Arc {
                    c: a,
                    rad: r,
                    t0: 0.0,
                    span: TAU,
                });
                continue;
            }
            let nr = v2(d.y / l, -d.x / l);
            prims.push(Prim::Seg(a + nr * r, b + nr * r));
            prims.push(Prim::Seg(b - nr * r, a - nr * r));
            prims.push(Prim::Arc {
                c: b,
                rad: r,
                t0: atan2(nr.y, nr.x),
                span: PI,
            });
            prims.push(Prim::Arc {
                c: a,
                rad: r,
                t0: atan2(-nr.y, -nr.x),
                span: PI,
            });
        }
    }
    prims
}

/// Exact area of C-free for a disc of radius r: the room shrunk by r minus the union of crate ⊕ B_r and the wall
/// capsules (Choset §3.2.1), by Green's theorem A = ∮ x dy over the boundary of F. Every primitive (segment or arc)
/// is split where it meets the others; a piece is kept, oriented with F on its left, when points just left and just
/// right of its midpoint are free and not free. Clipping by the room, overlaps of grown obstacles and r = 0
/// (zero-width walls add nothing) all follow from that one test. NaN or negative r counts as 0; an invalid room gives 0.
pub fn free_area(room: &Room, r: f64) -> f64 {
    let r = sane_radius(r);
    if room.validate().is_err() {
        return 0.0;
    }
    let field = Field::new(room, r);
    if !(field.lo.x < field.hi.x && field.lo.y < field.hi.y) {
        return 0.0;
    }
    let scale = room.scale() + r;
    let (tol, eps) = (1e-10 * scale, 1e-9 * scale);
    let prims = boundary_prims(room, r);
    let mut pts = Vec::new();
    // Kept pieces: (midpoint, oriented tangent, length) for de-duplicating coincident boundaries.
    let mut kept: Vec<(Vec2, Vec2, f64)> = Vec::new();
    let mut area = 0.0;
    for (ip, p) in prims.iter().enumerate() {
        let mut params = vec![0.0, 1.0];
        for (iq, q) in prims.iter().enumerate() {
            if ip == iq {
                continue;
            }
            pts.clear();
            candidate_meets(p, q, &mut pts);
            pts.extend_from_slice(&q.ends());
            for &x in &pts {
                if q.param_of(x, tol).is_some() {
                    if let Some(s) = p.param_of(x, tol) {
                        params.push(s);
                    }
                }
            }
        }
        params.sort_by(f64::total_cmp);
        params.dedup_by(|a, b| (*a - *b).abs() <= 1e-13);
        for w in params.windows(2) {
            let (s0, s1) = (w[0], w[1]);
            let len = p.length(s0, s1);
            if len.is_nan() || len <= 1e-13 * scale {
                continue;
            }
            let sm = 0.5 * (s0 + s1);
            let (m, t) = (p.at(sm), p.tangent(sm));
            let left = v2(-t.y, t.x);
            let (fl, fr) = (field.free(m + left * eps), field.free(m - left * eps));
            let (sign, dir) = match (fl, fr) {
                (true, false) => (1.0, t),
                (false, true) => (-1.0, -t),
                _ => continue,
            };
            let dup = kept.iter().any(|&(km, kt, kl)| {
                norm(km - m) <= 1e3 * tol && kt.dot(&dir) > 0.999 && (kl - len).abs() <= 1e3 * tol
            });
            if dup {
                continue;
            }
            kept.push((m, dir, len));
            area += sign * p.x_dy(s0, s1);
        }
    }
    area.max(0.0)
}

// ---------------------------------------------------------------------------------------------------------------
// Exact connectivity: blocker cycles
// ---------------------------------------------------------------------------------------------------------------

/// The convex blockers: the four room sides as half-planes (left, bottom, right, top), each wall, the crate; and for
/// every pair its distance with a closest pair of points (a common point when they meet).
struct Blockers {
    links: Vec<(usize, usize, f64, Vec2, Vec2)>,
    count: usize,
}

fn edges_of(v: &[Vec2]) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
    let n = v.len();
    let m = if n <= 2 { 1 } else { n };
    (0..m).map(move |i| (v[i], v[(i + 1) % n]))
}

fn poly_contains(v: &[Vec2], p: Vec2) -> bool {
    v.len() >= 3 && (0..v.len()).all(|i| orient(v[i], v[(i + 1) % v.len()], p) >= 0.0)
}

/// A point where the meeting closed segments [a, b] and [c, d] share.
fn meeting_point(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> Vec2 {
    let mut cands = vec![a, b, c, d];
    let (e, f) = (b - a, d - c);
    let den = cross(e, f);
    if den != 0.0 {
        let s = (cross(c - a, f) / den).clamp(0.0, 1.0);
        cands.push(a + e * s);
    }
    let bad = |p: Vec2| point_segment_dist_sq(p, a, b).max(point_segment_dist_sq(p, c, d));
    cands
        .into_iter()
        .min_by(|p, q| bad(*p).total_cmp(&bad(*q)))
        .unwrap_or(a)
}

/// Distance between two convex sets given as 1, 2 or ≥ 3 (counterclockwise) vertices, with a closest pair.
fn closest_pair(a: &[Vec2], b: &[Vec2]) -> (f64, Vec2, Vec2) {
    for (p0, p1) in edges_of(a) {
        for (q0, q1) in edges_of(b) {
            if segments_meet(p0, p1, q0, q1) {
                let m = meeting_point(p0, p1, q0, q1);
                return (0.0, m, m);
            }
        }
    }
    if poly_contains(a, b[0]) {
        return (0.0, b[0], b[0]);
    }
    if poly_contains(b, a[0]) {
        return (0.0, a[0], a[0]);
    }
    let mut best = (f64::INFINITY, a[0], b[0]);
    for &p in a {
        for (q0, q1) in edges_of(b) {
            let q = closest_on_segment(p, q0, q1);
            let d = norm(p - q);
            if d < best.0 {
                best = (d, p, q);
            }
        }
    }
    for &q in b {
        for (p0, p1) in edges_of(a) {
            let p = closest_on_segment(q, p0, p1);
            let d = norm(p - q);
            if d < best.0 {
                best = (d, p, q);
            }
        }
    }
    best
}

impl Blockers {
    fn new(room: &Room) -> Blockers {
        let [x0, y0, x1, y1] = room.bounds;
        let mut shapes: Vec<Vec<Vec2>> = room
            .walls
            .iter()
            .map(|&(a, b)| if a == b { vec![a] } else { vec![a, b] })
            .collect();
        shapes.push(room.crate_.vertices().to_vec());
        // Sides as half-planes {p : n·p ≥ c} with n the outward normal.
        let sides = [
            (v2(-1.0, 0.0), -x0),
            (v2(0.0, -1.0), -y0),
            (v2(1.0, 0.0), x1),
            (v2(0.0, 1.0), y1),
        ];
        let corners = [v2(x0, y0), v2(x1, y0), v2(x1, y1), v2(x0, y1)];
        let (xm, ym) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let mut links = Vec::new();
        for i in 0..4 {
            for j in i + 1..4 {
                let link = match (i, j) {
                    (0, 2) => (x1 - x0, v2(x0, ym), v2(x1, ym)),
                    (1, 3) => (y1 - y0, v2(xm, y0), v2(xm, y1)),
                    // Adjacent sides share the corner between them: left–bottom (x0,y0), bottom–right (x1,y0), ...
                    (0, 1) => (0.0, corners[0], corners[0]),
                    (1, 2) => (0.0, corners[1], corners[1]),
                    (2, 3) => (0.0, corners[2], corners[2]),
                    _ => (0.0, corners[3], corners[3]),
                };
                links.push((i, j, link.0, link.1, link.2));
            }
        }
        for (k, s) in shapes.iter().enumerate() {
            for (i, &(n, c)) in sides.iter().enumerate() {
                let v = s
                    .iter()
                    .copied()
                    .max_by(|p, q| n.dot(p).total_cmp(&n.dot(q)))
                    .unwrap_or(s[0]);
                let gap = c - n.dot(&v);
                let link = if gap <= 0.0 {
                    (0.0, v, v)
                } else {
                    (gap, v + n * gap, v)
                };
                links.push((i, 4 + k, link.0, link.1, link.2));
            }
            for (l, t) in shapes.iter().enumerate().skip(k + 1) {
                let (d, p, q) = closest_pair(s, t);
                links.push((4 + k, 4 + l, d, p, q));
            }
        }
        Blockers {
            links,
            count: 4 + shapes.len(),
        }
    }

    /// Whether the grown blockers separate p from q at radius r. Blockers i, j overlap once r ≥ d_ij / 2; by the
    /// nerve theorem every 1-cycle of their union is a sum of cycles of the overlap graph, realised as the closed
    /// polyline through the links' closest points (straight inside each convex blocker). p and q (both outside the
    /// union) are separated iff some fundamental cycle winds differently around them (Alexander duality).
    fn separate(&self, r: f64, p: Vec2, q: Vec2) -> bool {
        let n = self.count;
        let mut adj: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
        for (e, &(i, j, d, ..)) in self.links.iter().enumerate() {
            if d <= 2.0 * r {
                adj[i].push((j, e));
                adj[j].push((i, e));
            }
        }
        let mut parent: Vec<Option<(usize, usize)>> = vec![None; n];
        let mut depth = vec![usize::MAX; n];
        let mut tree_edge = vec![false; self.links.len()];
        for root in 0..n {
            if depth[root] != usize::MAX {
                continue;
            }
            depth[root] = 0;
            let mut queue = vec![root];
            let mut head = 0;
            while head < queue.len() {
                let u = queue[head];
                head += 1;
                for &(w, e) in &adj[u] {
                    if depth[w] == usize::MAX {
                        depth[w] = depth[u] + 1;
                        parent[w] = Some((u, e));
                        tree_edge[e] = true;
                        queue.push(w);
                    }
                }
            }
        }
        let point_on = |e: usize, node: usize| {
            let (i, _, _, a, b) = self.links[e];
            if node == i {
                a
            } else {
                b
            }
        };
        for (e, &(i, j, d, ..)) in self.links.iter().enumerate() {
            if d > 2.0 * r || tree_edge[e] {
                continue;
            }
            // Cycle: i → … → lca → … → j → i.
            let (mut up_i, mut up_j) = (Vec::new(), Vec::new());
            let (mut a, mut b) = (i, j);
            while a != b {
                if depth[a] >= depth[b] {
                    let Some((pa, ea)) = parent[a] else { break };
                    up_i.push((ea, a, pa));
                    a = pa;
                } else {
                    let Some((pb, eb)) = parent[b] else { break };
                    up_j.push((eb, pb, b));
                    b = pb;
                }
            }
            let mut loop_pts = Vec::new();
            for &(ed, from, to) in up_i.iter().chain(up_j.iter().rev()) {
                loop_pts.push(point_on(ed, from));
                loop_pts.push(point_on(ed, to));
            }
            loop_pts.push(point_on(e, j));
            loop_pts.push(point_on(e, i));
            if winding(&loop_pts, p) != winding(&loop_pts, q) {
                return true;
            }
        }
        false
    }

    /// The critical radii d_ij / 2 at which two blockers start to overlap.
    fn critical_radii(&self) -> impl Iterator<Item = f64> + '_ {
        self.links.iter().map(|l| 0.5 * l.2)
    }
}

/// Winding number of the closed polyline around p.
fn winding(poly: &[Vec2], p: Vec2) -> i32 {
    let n = poly.len();
    let mut w = 0;
    for k in 0..n {
        let (a, b) = (poly[k], poly[(k + 1) % n]);
        if a.y <= p.y {
            if b.y > p.y && orient(a, b, p) > 0.0 {
                w += 1;
            }
        } else if b.y <= p.y && orient(a, b, p) < 0.0 {
            w -= 1;
        }
    }
    w
}

/// Exact: start and goal are free and no chain of grown obstacles separates them.
fn connected_exact(room: &Room, blockers: &Blockers, r: f64) -> bool {
    let f = Field::new(room, r);
    f.free(room.start) && f.free(room.goal) && !blockers.separate(r, room.start, room.goal)
}

/// Half the narrowest blocker gap between start and goal: the smallest r at which grown obstacles separate them,
/// bracketed by bisection to tol and then snapped to the critical radius d_ij / 2 inside the bracket.
fn bottleneck(room: &Room, blockers: &Blockers, tol: f64) -> f64 {
    let [x0, y0, x1, y1] = room.bounds;
    let rmax = 0.5 * (x1 - x0).min(y1 - y0);
    let sep = |r: f64| blockers.separate(r, room.start, room.goal);
    if sep(0.0) {
        return 0.0;
    }
    if !sep(rmax) {
        return rmax;
    }
    let (mut lo, mut hi) = (0.0, rmax);
    let mut iter = 0;
    while hi - lo > tol && iter < 200 {
        let mid = 0.5 * (lo + hi);
        if sep(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
        iter += 1;
    }
    let slack = 1e-12 * (1.0 + hi);
    blockers
        .critical_radii()
        .filter(|&c| c >= lo - slack && c <= hi + slack && sep(c))
        .fold(hi, f64::min)
}

fn sane_tol(tol: f64) -> f64 {
    if tol.is_nan() || tol <= 0.0 {
        1e-9
    } else {
        tol.max(1e-15)
    }
}

/// The width of the doorway: twice the smallest radius at which the grown obstacles (walls, crate, room sides) close
/// a chain between start and goal; 0.6 m for the preset. An invalid room gives 0.
pub fn doorway_gap(room: &Room) -> f64 {
    if room.validate().is_err() {
        return 0.0;
    }
    2.0 * bottleneck(room, &Blockers::new(room), 1e-12)
}

/// The radius at which start and goal fall into different components of C-free (0.30 m for the preset).
///
/// Criterion (exact, not on a grid): start and goal are connected at r iff both are free and no cycle of grown
/// obstacles separates them. Grown convex obstacles i, j overlap iff r ≥ d_ij / 2; each fundamental cycle of the
/// overlap graph is realised as a closed polyline inside the union (straight through each convex obstacle, along the
/// closest-point segment between overlapping ones) and separates start from goal iff its winding numbers around them
/// differ. The predicate is monotone in r; it is bisected to `tol` and snapped to the critical radius (d_ij / 2 or the
/// clearance of start or goal) it brackets. Connected exactly for r below the returned value.
pub fn closing_radius(room: &Room, tol: f64) -> f64 {
    if room.validate().is_err() {
        return 0.0;
    }
    let b = bottleneck(room, &Blockers::new(room), sane_tol(tol));
    b.min(clearance(room, room.start))
        .min(clearance(room, room.goal))
        .max(0.0)
}

// ---------------------------------------------------------------------------------------------------------------
// Components on a lattice
// ---------------------------------------------------------------------------------------------------------------

/// Free lattice nodes labelled by 4-connected component. Node (i, j) sits at origin + (i, j)·cell and stands for the
/// cell of side `cell` centred on it; labels are row-major (index j·nx + i), 0 = not free, 1..=count otherwise,
/// numbered in scan order from the bottom-left.
#[derive(Debug, Clone, PartialEq)]
pub struct Components {
    pub origin: Vec2,
    pub cell: f64,
    pub nx: usize,
    pub ny: usize,
    pub labels: Vec<u32>,
    pub count: usize,
}

impl Components {
    fn empty() -> Components {
        Components {
            origin: v2(0.0, 0.0),
            cell: 0.0,
            nx: 0,
            ny: 0,
            labels: Vec::new(),
            count: 0,
        }
    }
    /// The position of node (i, j).
    pub fn node(&self, i: usize, j: usize) -> Vec2 {
        self.origin + v2(i as f64, j as f64) * self.cell
    }
    /// The label of the node nearest to p (0 off the lattice).
    pub fn label_at(&self, p: Vec2) -> u32 {
        if self.cell <= 0.0 {
            return 0;
        }
        let f = (p - self.origin) / self.cell;
        let (i, j) = (libm::round(f.x), libm::round(f.y));
        if !(i >= 0.0 && j >= 0.0 && (i as usize) < self.nx && (j as usize) < self.ny) {
            return 0;
        }
        self.labels[j as usize * self.nx + i as usize]
    }
    /// Number of nodes in each component (index k ↔ label k + 1).
    pub fn sizes(&self) -> Vec<usize> {
        let mut s = vec![0; self.count];
        for &l in &self.labels {
            if l > 0 {
                s[l as usize - 1] += 1;
            }
        }
        s
    }
}

fn find(uf: &mut [u32], mut x: u32) -> u32 {
    while uf[x as usize] != x {
        let p = uf[uf[x as usize] as usize];
        uf[x as usize] = p;
        x = p;
    }
    x
}

/// Free lattice nodes (distance > r from crate and walls, strictly inside the shrunk room) and their 4-connected
/// components. Two neighbours are joined only when the segment between them is free (exact distances), so a
/// zero-width wall at r = 0 is not crossed. The lattice starts at the room's corner (xmin, ymin); a non-positive or
/// non-finite cell becomes 0.02 m and the lattice is coarsened to at most [`MAX_GRID_NODES`] nodes.
pub fn free_components(room: &Room, r: f64, cell: f64) -> Components {
    let r = sane_radius(r);
    if room.validate().is_err() {
        return Components::empty();
    }
    let [x0, y0, x1, y1] = room.bounds;
    let (w, h) = (x1 - x0, y1 - y0);
    let mut cell = if cell.is_finite() && cell > 0.0 {
        cell
    } else {
        READOUT_CELL
    };
    let dims = |c: f64| (floor(w / c + 1e-9) + 1.0, floor(h / c + 1e-9) + 1.0);
    let (mut fx, mut fy) = dims(cell);
    while fx * fy > MAX_GRID_NODES as f64 {
        cell *= 1.0001 * sqrt(fx * fy / MAX_GRID_NODES as f64);
        (fx, fy) = dims(cell);
    }
    let (nx, ny) = (fx as usize, fy as usize);
    let field = Field::new(room, r);
    let origin = v2(x0, y0);
    let at = |i: usize, j: usize| origin + v2(i as f64 * cell, j as f64 * cell);
    // Clearance of each free node, NaN when not free.
    let mut clear = vec![f64::NAN; nx * ny];
    for j in 0..ny {
        for i in 0..nx {
            let p = at(i, j);
            if field.free(p) {
                clear[j * nx + i] = sqrt(field.obstacle_dist_sq(p));
            }
        }
    }
    let mut uf: Vec<u32> = (0..(nx * ny) as u32).collect();
    let joined = |a: usize, b: usize, pa: Vec2, pb: Vec2| {
        let m = clear[a].min(clear[b]);
        // Every point of the edge lies within cell/2 of an end, so a large clearance settles it.
        m - 0.5 * cell > r * (1.0 + 1e-12) + 1e-12 || field.segment_free(pa, pb)
    };
    for j in 0..ny {
        for i in 0..nx {
            let a = j * nx + i;
            if clear[a].is_nan() {
                continue;
            }
            let pa = at(i, j);
            if i + 1 < nx && !clear[a + 1].is_nan() && joined(a, a + 1, pa, at(i + 1, j)) {
                let (ra, rb) = (find(&mut uf, a as u32), find(&mut uf, (a + 1) as u32));
                uf[ra.max(rb) as usize] = ra.min(rb);
            }
            if j + 1 < ny && !clear[a + nx].is_nan() && joined(a, a + nx, pa, at(i, j + 1)) {
                let (ra, rb) = (find(&mut uf, a as u32), find(&mut uf, (a + nx) as u32));
                uf[ra.max(rb) as usize] = ra.min(rb);
            }
        }
    }
    let mut labels = vec![0u32; nx * ny];
    let mut root_label = vec![0u32; nx * ny];
    let mut count = 0u32;
    for a in 0..nx * ny {
        if clear[a].is_nan() {
            continue;
        }
        let root = find(&mut uf, a as u32) as usize;
        if root_label[root] == 0 {
            count += 1;
            root_label[root] = count;
        }
        labels[a] = root_label[root];
    }
    Components {
        origin,
        cell,
        nx,
        ny,
        labels,
        count: count as usize,
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Shortest path
// ---------------------------------------------------------------------------------------------------------------

/// A collision-free polyline from start to goal and its Euclidean length, m.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    pub points: Vec<Vec2>,
    pub length: f64,
}

struct Node {
    p: Vec2,
    /// (ring, index on the ring), or None for start and goal.
    ring: Option<(usize, usize)>,
    /// Outward radial direction and the allowed |cos| between an edge and it (near-tangent edges only).
    u: Vec2,
    tol: f64,
}

#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// Shortest path in a tangent graph: nodes circumscribe every grown corner (crate vertices, wall ends) with
/// `per_turn` chords per turn at radius r / cos(Δ/2) + η, so each chord keeps distance > r; edges are ring chords and
/// near-tangent segments, all checked by exact distances.
fn tangent_graph_path(room: &Room, r: f64, per_turn: usize) -> Option<Path> {
    let field = Field::new(room, r);
    let eta = 1e-7 * room.scale();
    // Rings: (centre, t0, span, closed).
    let mut rings: Vec<(Vec2, f64, f64, bool)> = Vec::new();
    let poly = room.crate_.without_collinear();
    let n = poly.len();
    for i in 0..n {
        let (n0, n1) = (poly.normal(i + n - 1), poly.normal(i));
        let span = angle_between(n0, n1);
        if span > 1e-15 {
            rings.push((poly.vertex(i), atan2(n0.y, n0.x), span, false));
        }
    }
    for &(a, b) in &room.walls {
        let d = b - a;
        let l = norm(d);
        if l == 0.0 {
            rings.push((a, 0.0, TAU, true));
        } else {
            let nr = v2(d.y / l, -d.x / l);
            rings.push((b, atan2(nr.y, nr.x), PI, false));
            rings.push((a, atan2(-nr.y, -nr.x), PI, false));
        }
    }
    let mut nodes = vec![
        Node {
            p: room.start,
            ring: None,
            u: v2(0.0, 0.0),
            tol: 1.0,
        },
        Node {
            p: room.goal,
            ring: None,
            u: v2(0.0, 0.0),
            tol: 1.0,
        },
    ];
    let step = TAU / per_turn.max(4) as f64;
    // Per ring: (k, closed) for consecutive-node edges; node index of (ring, j).
    let mut ring_nodes: Vec<Vec<Option<usize>>> = Vec::new();
    for (ri, &(c, t0, span, closed)) in rings.iter().enumerate() {
        let k = (ceil(span / step - 1e-9) as usize).max(if closed { 3 } else { 1 });
        let dt = span / k as f64;
        let rho = r / cos(0.5 * dt) + eta;
        let tol = sin((2.0 * dt).min(FRAC_PI_2));
        let count = if closed { k } else { k + 1 };
        let mut idx = Vec::with_capacity(count);
        for j in 0..count {
            let u = unit(t0 + j as f64 * dt);
            let p = c + u * rho;
            if field.free(p) {
                idx.push(Some(nodes.len()));
                nodes.push(Node {
                    p,
                    ring: Some((ri, j)),
                    u,
                    tol,
                });
            } else {
                idx.push(None);
            }
        }
        ring_nodes.push(idx);
    }
    let nn = nodes.len();
    let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); nn];
    let add = |a: usize, b: usize, adj: &mut Vec<Vec<(usize, f64)>>| {
        let w = norm(nodes[b].p - nodes[a].p);
        adj[a].push((b, w));
        adj[b].push((a, w));
    };
    for (ri, idx) in ring_nodes.iter().enumerate() {
        let m = idx.len();
        let pairs = if rings[ri].3 { m } else { m.saturating_sub(1) };
        for j in 0..pairs {
            if let (Some(a), Some(b)) = (idx[j], idx[(j + 1) % m]) {
                if field.segment_free(nodes[a].p, nodes[b].p) {
                    add(a, b, &mut adj);
                }
            }
        }
    }
    for a in 0..nn {
        for b in a + 1..nn {
            let (na, nb) = (&nodes[a], &nodes[b]);
            if let (Some((ra, _)), Some((rb, _))) = (na.ring, nb.ring) {
                if ra == rb {
                    continue;
                }
            }
            let d = nb.p - na.p;
            let l = norm(d);
            if l.is_nan() || l <= 0.0 {
                continue;
            }
            let dir = d / l;
            if na.ring.is_some() && dir.dot(&na.u).abs() > na.tol + 1e-12 {
                continue;
            }
            if nb.ring.is_some() && dir.dot(&nb.u).abs() > nb.tol + 1e-12 {
                continue;
            }
            if field.segment_free(na.p, nb.p) {
                add(a, b, &mut adj);
            }
        }
    }
    // Dijkstra from start (0) to goal (1).
    let mut dist = vec![f64::INFINITY; nn];
    let mut prev = vec![usize::MAX; nn];
    let mut heap = BinaryHeap::new();
    dist[0] = 0.0;
    heap.push(Item(0.0, 0));
    while let Some(Item(d, u)) = heap.pop() {
        if d > dist[u] {
            continue;
        }
        if u == 1 {
            break;
        }
        for &(v, w) in &adj[u] {
            let nd = d + w;
            if nd < dist[v] {
                dist[v] = nd;
                prev[v] = u;
                heap.push(Item(nd, v));
            }
        }
    }
    if !dist[1].is_finite() {
        return None;
    }
    let mut points = vec![nodes[1].p];
    let mut u = 1;
    while u != 0 {
        u = prev[u];
        points.push(nodes[u].p);
    }
    points.reverse();
    let length = points.windows(2).map(|w| norm(w[1] - w[0])).sum();
    Some(Path { points, length })
}

/// A near-shortest collision-free path from start to goal for a disc of radius r, or None when start or goal is not
/// free or they lie in different components (the exact criterion of [`closing_radius`]).
///
/// The path is the shortest polyline of a tangent graph: 128 chords per turn circumscribe each grown corner, so
/// every point keeps distance > r (exact segment distances) and the length is an upper bound on the true geodesic
/// (tangent segments and arcs of radius r), exceeding it by about r·(1/cos(π/128) − 1) per radian wrapped plus
/// sub-micrometre offsets. Within ~3e-4·r of the closing radius the graph may find nothing (then a 1024-chord graph
/// is tried before giving up with None).
pub fn shortest_path(room: &Room, r: f64) -> Option<Path> {
    let r = sane_radius(r);
    if room.validate().is_err() || !connected_exact(room, &Blockers::new(room), r) {
        return None;
    }
    if room.start == room.goal {
        return Some(Path {
            points: vec![room.start, room.goal],
            length: 0.0,
        });
    }
    tangent_graph_path(room, r, 128).or_else(|| tangent_graph_path(room, r, 1024))
}

// ---------------------------------------------------------------------------------------------------------------
// Readout
// ---------------------------------------------------------------------------------------------------------------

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
    /// 4-connected components of free lattice nodes at 0.02 m ([`free_components`]).
    pub free_components: usize,
    /// Start and goal connected, by the exact criterion of [`closing_radius`].
    pub path_exists: bool,
    /// Length of the near-shortest polyline of [`shortest_path`], m.
    pub path_length: Option<f64>,
    /// [`closing_radius`] of the room, m.
    pub closing_radius: f64,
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
    /// [`free_components`] at [`READOUT_CELL`].
    pub components: Components,
    /// The polyline of [`shortest_path`] when `path_exists` (None otherwise).
    pub path: Option<Path>,
}

/// [`readout`] together with its lattice and path (NaN or negative r counts as 0; an invalid room reads as empty).
pub fn readout_full(room: &Room, r: f64) -> DoorwayFull {
    let r = sane_radius(r);
    let valid = room.validate().is_ok();
    let blockers = Blockers::new(room);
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
    let components = free_components(room, r, READOUT_CELL);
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
            assert_eq!(full.components, free_components(&room, r, READOUT_CELL));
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
