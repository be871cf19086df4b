//! Convex counterclockwise polygons as intersections of half-planes (Choset App. F.1).
use alloc::vec::Vec;
use core::fmt;

use crate::math::Vec2;
use crate::math::{atan2, cross, norm, rotate, PI, TAU};

/// Why a vertex list is not a convex counterclockwise polygon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PolygonError {
    /// Fewer than 3 distinct vertices.
    TooFewVertices { distinct: usize },
    /// A coordinate is NaN or ±∞.
    NonFinite { vertex: usize },
    /// A coordinate beyond ±1e6 m.
    Absurd { vertex: usize },
    /// The vertices enclose no area (all collinear).
    ZeroArea,
    /// The vertices run clockwise.
    Clockwise,
    /// A right turn at this vertex.
    NotConvex { vertex: usize },
    /// All turns are left turns but the boundary winds around more than once.
    SelfIntersecting,
}

impl fmt::Display for PolygonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            PolygonError::TooFewVertices { distinct } => write!(
                f,
                "has {distinct} distinct vertices; a polygon needs at least 3 distinct [x, y] vertices"
            ),
            PolygonError::NonFinite { vertex } => {
                write!(f, "vertex {vertex} is not a finite number; coordinates must be finite metres")
            }
            PolygonError::Absurd { vertex } => {
                write!(f, "vertex {vertex} lies beyond ±1e6 m; coordinates must be within ±1e6 m")
            }
            PolygonError::ZeroArea => write!(f, "encloses no area (its vertices are collinear); give a polygon with positive area"),
            PolygonError::Clockwise => write!(
                f,
                "runs clockwise; list the vertices counterclockwise (y up), e.g. reverse the list"
            ),
            PolygonError::NotConvex { vertex } => write!(
                f,
                "is not convex: it turns right at vertex {vertex}; give a convex counterclockwise polygon"
            ),
            PolygonError::SelfIntersecting => write!(
                f,
                "crosses itself (two of its edges cross, or its boundary winds round more than once); give a simple convex polygon"
            ),
        }
    }
}

/// Whether every vertex lies on the line through the first vertex and the one farthest from it.
fn collinear(vs: &[Vec2], scale: f64) -> bool {
    let a = vs[0];
    let b = vs
        .iter()
        .copied()
        .max_by(|p, q| norm(*p - a).total_cmp(&norm(*q - a)))
        .unwrap_or(a);
    let len = norm(b - a).max(1e-300);
    vs.iter()
        .all(|&p| (cross(b - a, p - a) / len).abs() <= 1e-12 * scale)
}

/// Whether two edges that do not share a vertex cross properly (each straddles the other's line): the test run
/// only on a polygon already refused, to name a bow tie as one (at most 1,000 vertices: half a million pairs).
fn crosses_itself(vs: &[Vec2]) -> bool {
    let n = vs.len();
    let straddles = |a: Vec2, b: Vec2, c: Vec2, d: Vec2| {
        let (d1, d2) = (cross(b - a, c - a), cross(b - a, d - a));
        (d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)
    };
    (0..n).any(|i| {
        let (a, b) = (vs[i], vs[(i + 1) % n]);
        (i + 2..n).filter(|&j| (j + 1) % n != i).any(|j| {
            let (c, d) = (vs[j], vs[(j + 1) % n]);
            straddles(a, b, c, d) && straddles(c, d, a, b)
        })
    })
}

/// Coordinates beyond this are rejected as absurd (docs/scene-format.md).
pub const MAX_COORD: f64 = 1e6;

/// A convex polygon stored as its counterclockwise vertices. Edge i runs v_i → v_{i+1}; normals are derived.
/// Collinear vertices are allowed (the star algorithm emits them); [`ConvexPolygon::without_collinear`] drops them.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvexPolygon {
    verts: Vec<Vec2>,
}

impl ConvexPolygon {
    /// The one validating constructor. Consecutive repeated vertices are merged (they add no edge).
    ///
    /// # Errors
    /// A [`PolygonError`] naming what is wrong.
    pub fn try_new(verts: Vec<Vec2>) -> Result<Self, PolygonError> {
        for (k, v) in verts.iter().enumerate() {
            if !v.x.is_finite() || !v.y.is_finite() {
                return Err(PolygonError::NonFinite { vertex: k });
            }
            if v.x.abs() > MAX_COORD || v.y.abs() > MAX_COORD {
                return Err(PolygonError::Absurd { vertex: k });
            }
        }
        let mut vs: Vec<Vec2> = Vec::with_capacity(verts.len());
        for v in verts {
            if vs.last() != Some(&v) {
                vs.push(v);
            }
        }
        while vs.len() > 1 && vs.first() == vs.last() {
            vs.pop();
        }
        if vs.len() < 3 {
            return Err(PolygonError::TooFewVertices { distinct: vs.len() });
        }
        let scale = vs
            .iter()
            .fold(0.0f64, |m, v| m.max(v.x.abs()).max(v.y.abs()))
            .max(1e-300);
        let area = signed_area(&vs);
        if area.abs() <= 1e-14 * scale * scale {
            // A bow tie's two lobes cancel: no area, but not a line either.
            return Err(if collinear(&vs, scale) {
                PolygonError::ZeroArea
            } else {
                PolygonError::SelfIntersecting
            });
        }
        if area < 0.0 {
            return Err(if crosses_itself(&vs) {
                PolygonError::SelfIntersecting
            } else {
                PolygonError::Clockwise
            });
        }
        let n = vs.len();
        let mut turning = 0.0;
        for k in 0..n {
            let a = vs[(k + n - 1) % n];
            let b = vs[k];
            let c = vs[(k + 1) % n];
            let (e0, e1) = (b - a, c - b);
            let z = cross(e0, e1);
            if z < -1e-12 * norm(e0) * norm(e1) {
                return Err(if crosses_itself(&vs) {
                    PolygonError::SelfIntersecting
                } else {
                    PolygonError::NotConvex { vertex: k }
                });
            }
            turning += atan2(z, e0.dot(&e1));
        }
        if (turning - TAU).abs() > 1e-6 {
            return Err(PolygonError::SelfIntersecting);
        }
        Ok(ConvexPolygon { verts: vs })
    }

    /// The axis-aligned rectangle [xmin, xmax] × [ymin, ymax], counterclockwise from (xmin, ymin).
    ///
    /// # Errors
    /// When xmin ≥ xmax or ymin ≥ ymax, or a coordinate is not finite.
    pub fn try_rect(xmin: f64, ymin: f64, xmax: f64, ymax: f64) -> Result<Self, PolygonError> {
        Self::try_new(alloc::vec![
            Vec2::new(xmin, ymin),
            Vec2::new(xmax, ymin),
            Vec2::new(xmax, ymax),
            Vec2::new(xmin, ymax)
        ])
    }

    /// Number of vertices (= number of edges).
    pub fn len(&self) -> usize {
        self.verts.len()
    }
    /// Never true: a polygon has at least three vertices.
    pub fn is_empty(&self) -> bool {
        self.verts.is_empty()
    }
    /// The vertices, counterclockwise.
    pub fn vertices(&self) -> &[Vec2] {
        &self.verts
    }
    /// Vertex i, cyclically.
    pub fn vertex(&self, i: usize) -> Vec2 {
        self.verts[i % self.verts.len()]
    }
    /// Edge i as a vector v_{i+1} − v_i.
    pub fn edge(&self, i: usize) -> Vec2 {
        self.vertex(i + 1) - self.vertex(i)
    }
    /// Outward unit normal of edge i: the edge direction turned clockwise by 90° (App. F.1).
    pub fn normal(&self, i: usize) -> Vec2 {
        let e = self.edge(i);
        let l = norm(e);
        Vec2::new(e.y / l, -e.x / l)
    }
    /// h_i(p) = n_i · (p − v_i): ≤ 0 on the polygon's side of edge i (App. F.1).
    pub fn half_plane(&self, i: usize, p: Vec2) -> f64 {
        self.normal(i).dot(&(p - self.vertex(i)))
    }
    /// Whether p lies in the closed polygon (every half-plane value ≤ 0).
    pub fn contains(&self, p: Vec2) -> bool {
        (0..self.len()).all(|i| cross(self.edge(i), p - self.vertex(i)) >= 0.0)
    }
    /// Area by the shoelace formula.
    pub fn area(&self) -> f64 {
        signed_area(&self.verts)
    }
    /// Perimeter.
    pub fn perimeter(&self) -> f64 {
        (0..self.len()).map(|i| norm(self.edge(i))).sum()
    }
    /// Centroid of the area.
    pub fn centroid(&self) -> Vec2 {
        let n = self.len();
        let (mut cx, mut cy, mut a2) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let (p, q) = (self.verts[i], self.verts[(i + 1) % n]);
            let c = cross(p, q);
            a2 += c;
            cx += (p.x + q.x) * c;
            cy += (p.y + q.y) * c;
        }
        Vec2::new(cx / (3.0 * a2), cy / (3.0 * a2))
    }
    /// The polygon moved by the pose (x, y, θ): v ↦ R(θ) v + (x, y). Rotation keeps it convex and CCW.
    pub fn transformed(&self, x: f64, y: f64, theta: f64) -> ConvexPolygon {
        let t = Vec2::new(x, y);
        ConvexPolygon {
            verts: self.verts.iter().map(|&v| rotate(v, theta) + t).collect(),
        }
    }
    /// The polygon translated by t.
    pub fn translated(&self, t: Vec2) -> ConvexPolygon {
        ConvexPolygon {
            verts: self.verts.iter().map(|&v| v + t).collect(),
        }
    }
    /// The same polygon without vertices that lie on the segment between their neighbours.
    pub fn without_collinear(&self) -> ConvexPolygon {
        ConvexPolygon {
            verts: remove_collinear(&self.verts),
        }
    }
    /// The support point: a vertex maximizing d · v.
    pub fn support(&self, d: Vec2) -> Vec2 {
        let mut best = self.verts[0];
        let mut bd = best.dot(&d);
        for &v in &self.verts[1..] {
            let x = v.dot(&d);
            if x > bd {
                bd = x;
                best = v;
            }
        }
        best
    }
    /// Squared distance from p to the closed polygon (0 inside).
    pub fn dist_sq_to_point(&self, p: Vec2) -> f64 {
        if self.contains(p) {
            return 0.0;
        }
        (0..self.len())
            .map(|i| crate::math::point_segment_dist_sq(p, self.vertex(i), self.vertex(i + 1)))
            .fold(f64::INFINITY, f64::min)
    }
    /// Squared distance between the closed segment [a, b] and the closed polygon (0 when they meet).
    pub fn segment_dist_sq(&self, a: Vec2, b: Vec2) -> f64 {
        if self.contains(a) || self.contains(b) {
            return 0.0;
        }
        let mut best = f64::INFINITY;
        for k in 0..self.len() {
            let d = crate::math::segment_segment_dist_sq(a, b, self.vertex(k), self.vertex(k + 1));
            if d < best {
                best = d;
                if d == 0.0 {
                    break;
                }
            }
        }
        best
    }
    /// The axis-aligned bounding box of the vertices: (min corner, max corner).
    pub fn aabb(&self) -> (Vec2, Vec2) {
        aabb(&self.verts).unwrap_or((Vec2::zeros(), Vec2::zeros()))
    }
    /// The polygon rotated so that its lexicographically smallest (y, then x) vertex comes first:
    /// a canonical form for comparing polygons vertex by vertex.
    pub fn canonical(&self) -> ConvexPolygon {
        let k = (0..self.len())
            .min_by(|&a, &b| {
                let (p, q) = (self.verts[a], self.verts[b]);
                p.y.total_cmp(&q.y).then(p.x.total_cmp(&q.x))
            })
            .unwrap_or(0);
        let mut v = self.verts.clone();
        v.rotate_left(k);
        ConvexPolygon { verts: v }
    }
}

/// A capsule (axis [a, b], radius r) meets a convex polygon iff distance(segment, polygon) ≤ r (closed sets).
#[inline]
pub fn capsule_hits(a: Vec2, b: Vec2, r: f64, poly: &ConvexPolygon) -> bool {
    poly.segment_dist_sq(a, b) <= r * r
}

/// The axis-aligned bounding box of some points: (min corner, max corner), or `None` for none.
pub fn aabb(points: &[Vec2]) -> Option<(Vec2, Vec2)> {
    let first = *points.first()?;
    Some(points.iter().fold((first, first), |(lo, hi), p| {
        (
            Vec2::new(lo.x.min(p.x), lo.y.min(p.y)),
            Vec2::new(hi.x.max(p.x), hi.y.max(p.y)),
        )
    }))
}

/// Twice-signed area / 2 of a closed vertex loop (positive when counterclockwise).
pub fn signed_area(vs: &[Vec2]) -> f64 {
    let n = vs.len();
    let mut a = 0.0;
    for i in 0..n {
        a += cross(vs[i], vs[(i + 1) % n]);
    }
    0.5 * a
}

/// Drops every vertex collinear with its neighbours (and repeated vertices), cyclically.
pub fn remove_collinear(vs: &[Vec2]) -> Vec<Vec2> {
    let mut out: Vec<Vec2> = vs.to_vec();
    let mut changed = true;
    while changed && out.len() >= 3 {
        changed = false;
        let n = out.len();
        for k in 0..n {
            let (a, b, c) = (out[(k + n - 1) % n], out[k], out[(k + 1) % n]);
            let (e0, e1) = (b - a, c - b);
            let tol = 1e-12 * (norm(e0) * norm(e1)).max(1e-300);
            if b == a || b == c || (cross(e0, e1).abs() <= tol && e0.dot(&e1) > 0.0) {
                out.remove(k);
                changed = true;
                break;
            }
        }
    }
    out
}

/// Convex hull by Andrew's monotone chain, counterclockwise, without collinear points (nor points within rounding
/// of an edge, as [`remove_collinear`] judges them).
/// Returns fewer than 3 points when the input is degenerate.
pub fn convex_hull_points(points: &[Vec2]) -> Vec<Vec2> {
    let mut pts: Vec<Vec2> = points
        .iter()
        .copied()
        .filter(|p| p.x.is_finite() && p.y.is_finite())
        .collect();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<Vec2> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: alloc::boxed::Box<dyn Iterator<Item = &Vec2>> = if pass == 0 {
            alloc::boxed::Box::new(pts.iter())
        } else {
            alloc::boxed::Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2 {
                let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
                if cross(b - a, p - b) <= 0.0 {
                    hull.pop();
                } else {
                    break;
                }
            }
            hull.push(p);
        }
        hull.pop();
    }
    // Points within rounding of an edge go too, by the one test of collinearity every polygon here uses.
    remove_collinear(&hull)
}

/// The convex hull as a polygon.
///
/// # Errors
/// When the points are fewer than 3 or collinear.
pub fn convex_hull(points: &[Vec2]) -> Result<ConvexPolygon, PolygonError> {
    ConvexPolygon::try_new(convex_hull_points(points))
}

/// Signed angle from a to b in (−π, π].
pub fn angle_between(a: Vec2, b: Vec2) -> f64 {
    let t = atan2(cross(a, b), a.dot(&b));
    if t <= -PI {
        t + TAU
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::v2;

    /// A bow tie is named as one (issue 32: it was reported "collinear"), whichever way its lobes run; a flat
    /// polygon is still collinear.
    #[test]
    fn a_bow_tie_crosses_itself() {
        let bow = |pts: &[(f64, f64)]| {
            ConvexPolygon::try_new(pts.iter().map(|&(x, y)| v2(x, y)).collect())
        };
        for pts in [
            &[(0., 0.), (1., 1.), (1., 0.), (0., 1.)][..],
            &[(0., 0.), (2., 2.), (2., 0.), (0., 1.)][..],
            &[(0., 0.), (1., 0.), (0., 1.), (1., 1.)][..],
        ] {
            assert_eq!(bow(pts), Err(PolygonError::SelfIntersecting), "{pts:?}");
        }
        assert_eq!(
            bow(&[(0., 0.), (1., 0.), (2., 0.)]),
            Err(PolygonError::ZeroArea)
        );
        assert_eq!(
            bow(&[(0., 0.), (1., 1.), (2., 2.), (3., 3.)]),
            Err(PolygonError::ZeroArea)
        );
    }

    #[test]
    fn constructor_reasons() {
        assert_eq!(
            ConvexPolygon::try_new(alloc::vec![v2(0., 0.), v2(1., 0.)]),
            Err(PolygonError::TooFewVertices { distinct: 2 })
        );
        assert_eq!(
            ConvexPolygon::try_new(alloc::vec![v2(0., 0.), v2(0., 1.), v2(1., 0.)]),
            Err(PolygonError::Clockwise)
        );
        assert_eq!(
            ConvexPolygon::try_new(alloc::vec![
                v2(0., 0.),
                v2(2., 0.),
                v2(1., 0.2),
                v2(2., 2.),
                v2(0., 2.)
            ]),
            Err(PolygonError::NotConvex { vertex: 2 })
        );
        assert_eq!(
            ConvexPolygon::try_new(alloc::vec![v2(0., 0.), v2(1., 0.), v2(2., 0.)]),
            Err(PolygonError::ZeroArea)
        );
        assert_eq!(
            ConvexPolygon::try_new(alloc::vec![v2(0., f64::NAN), v2(1., 0.), v2(2., 1.)]),
            Err(PolygonError::NonFinite { vertex: 0 })
        );
        // A pentagram's vertex order turns left at every vertex but winds twice.
        let star: Vec<Vec2> = (0..5)
            .map(|k| crate::math::unit(k as f64 * 4.0 * PI / 5.0))
            .collect();
        assert_eq!(
            ConvexPolygon::try_new(star),
            Err(PolygonError::SelfIntersecting)
        );
    }

    #[test]
    fn square_measures() {
        let s = ConvexPolygon::try_rect(1.0, 1.0, 2.0, 2.0).unwrap();
        assert_eq!(s.area(), 1.0);
        assert_eq!(s.perimeter(), 4.0);
        assert_eq!(s.normal(0), v2(0.0, -1.0));
        assert!(s.contains(v2(1.0, 1.5)) && !s.contains(v2(0.99, 1.5)));
        assert!(s.half_plane(1, v2(3.0, 1.5)) > 0.0);
        let h = convex_hull(&[
            v2(0., 0.),
            v2(1., 0.),
            v2(0.5, 0.5),
            v2(1., 1.),
            v2(0., 1.),
            v2(0.5, 0.),
        ])
        .unwrap();
        assert_eq!(h.len(), 4);
        let c = ConvexPolygon::try_new(alloc::vec![v2(0., 0.), v2(1., 0.), v2(2., 0.), v2(2., 2.)])
            .unwrap();
        assert_eq!(c.without_collinear().len(), 3);
    }
}
