//! The exact free area of the disc room by Green's theorem, from the boundary primitives of C-free (segments and
//! arcs), and the grown outlines the widget draws from the same primitives.
use alloc::vec;
use alloc::vec::Vec;

use super::field::Field;
use super::Room;
use crate::inflate::sane_radius;
use crate::math::{atan2, cos, cross, floor, norm, sin, sqrt, unit, PI, TAU};
use crate::math::{v2, Vec2};
use crate::polygon::{angle_between, ConvexPolygon};

/// A boundary primitive of F: a segment a → b or a counterclockwise arc t0 → t0 + span.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Prim {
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
    /// The point at parameter s ∈ [0, 1].
    pub fn at(&self, s: f64) -> Vec2 {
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

/// The crate's pieces at vertex i: edge i pushed out by r, and (when r > 0 and the boundary turns there) the arc
/// about vertex i from the incoming to the outgoing normal.
fn crate_pieces(poly: &ConvexPolygon, r: f64, i: usize) -> (Prim, Option<Prim>) {
    let n = poly.len();
    let (n0, n1) = (poly.normal(i + n - 1), poly.normal(i));
    let (v, w) = (poly.vertex(i), poly.vertex(i + 1));
    let span = angle_between(n0, n1);
    let arc = (r > 0.0 && span > 1e-15).then(|| Prim::Arc {
        c: v,
        rad: r,
        t0: atan2(n0.y, n0.x),
        span,
    });
    (Prim::Seg(v + n1 * r, w + n1 * r), arc)
}

/// A wall a → b grown by r > 0: its two sides and its two end caps (a full circle for a point wall).
fn wall_pieces(a: Vec2, b: Vec2, r: f64) -> Vec<Prim> {
    let d = b - a;
    let l = norm(d);
    if l == 0.0 {
        return vec![Prim::Arc {
            c: a,
            rad: r,
            t0: 0.0,
            span: TAU,
        }];
    }
    let nr = v2(d.y / l, -d.x / l);
    let cap = |c: Vec2, n: Vec2| Prim::Arc {
        c,
        rad: r,
        t0: atan2(n.y, n.x),
        span: PI,
    };
    vec![
        Prim::Seg(a + nr * r, b + nr * r),
        Prim::Seg(b - nr * r, a - nr * r),
        cap(b, nr),
        cap(a, -nr),
    ]
}

/// The boundary primitives of the shrunk room, of crate ⊕ B_r and of the wall capsules (zero-width walls at r = 0).
fn boundary_prims(room: &Room, r: f64) -> Vec<Prim> {
    let f = Field::new(room, r);
    let mut prims = room_sides(f.lo, f.hi).to_vec();
    let poly = room.crate_.without_collinear();
    for i in 0..poly.len() {
        let (seg, arc) = crate_pieces(&poly, r, i);
        prims.push(seg);
        prims.extend(arc);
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
            prims.extend(wall_pieces(a, b, r));
        }
    }
    prims
}

/// The sides of the rectangle [lo, hi], counterclockwise.
fn room_sides(lo: Vec2, hi: Vec2) -> [Prim; 4] {
    [
        Prim::Seg(lo, v2(hi.x, lo.y)),
        Prim::Seg(v2(hi.x, lo.y), hi),
        Prim::Seg(hi, v2(lo.x, hi.y)),
        Prim::Seg(v2(lo.x, hi.y), lo),
    ]
}

/// What the widget fills as the grown map (the C-obstacle) for radius r: the room shrunk by r (its inside is where
/// the centre may go), then crate ⊕ B_r and each wall capsule as closed loops of primitives, counterclockwise, end
/// to end. The same primitives as [`free_area`] integrates; nothing is approximated by chords.
pub fn grown_outlines(room: &Room, r: f64) -> Vec<Vec<Prim>> {
    let r = sane_radius(r);
    let f = Field::new(room, r);
    let mut out = vec![room_sides(f.lo, f.hi).to_vec()];
    let poly = room.crate_.without_collinear();
    out.push(
        (0..poly.len())
            .flat_map(|i| {
                let (seg, arc) = crate_pieces(&poly, r, i);
                arc.into_iter().chain(core::iter::once(seg))
            })
            .collect(),
    );
    if r > 0.0 {
        for &(a, b) in &room.walls {
            let p = wall_pieces(a, b, r);
            out.push(if p.len() == 4 {
                vec![p[0], p[2], p[1], p[3]]
            } else {
                p
            });
        }
    }
    out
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
