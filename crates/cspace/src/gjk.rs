//! Distance between convex sets given by support functions: GJK (Choset App. F.5, Algorithm 23, eqs. F.10–F.14;
//! Gilbert, Johnson & Keerthi 1988), on the Minkowski difference Z = A ⊖ B, with rounded shapes
//! (capsule = segment + radius, disc = point + radius) and a brute-force oracle for polygons.
use alloc::vec::Vec;

use crate::math::Vec2;
use crate::math::{cross, norm};
use crate::polygon::ConvexPolygon;

/// Relative termination tolerance: stop when ‖x‖² − x·z ≤ `GAP_REL_TOL`·‖x‖².
pub const GAP_REL_TOL: f64 = 1e-12;

/// ‖x‖ ≤ `OVERLAP_REL`·max‖w_i‖ counts as the origin lying in Z (roundoff level).
const OVERLAP_REL: f64 = 4.0 * f64::EPSILON;

/// A convex core given by its support function s(d) = argmax_{x ∈ core} d·x (App. F.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape<'a> {
    /// The convex hull of these vertices (any order; an empty slice acts as the origin).
    Polygon(&'a [Vec2]),
    /// The closed segment between the two points (they may coincide).
    Segment(Vec2, Vec2),
    /// A single point.
    Point(Vec2),
}

impl<'a> Shape<'a> {
    /// A point of the core maximizing d·x; ties go to the first vertex. d = 0 gives the first vertex.
    #[inline]
    pub fn support(&self, d: Vec2) -> Vec2 {
        match *self {
            Shape::Polygon(vs) => {
                let Some((&first, rest)) = vs.split_first() else {
                    return Vec2::zeros();
                };
                let (mut best, mut bd) = (first, first.dot(&d));
                for &v in rest {
                    let x = v.dot(&d);
                    if x > bd {
                        bd = x;
                        best = v;
                    }
                }
                best
            }
            Shape::Segment(p, q) => {
                if (q - p).dot(&d) > 0.0 {
                    q
                } else {
                    p
                }
            }
            Shape::Point(p) => p,
        }
    }

    /// Number of vertices (polygon: slice length, at least 1; segment 2; point 1).
    pub fn vertex_count(&self) -> usize {
        match *self {
            Shape::Polygon(vs) => vs.len().max(1),
            Shape::Segment(..) => 2,
            Shape::Point(_) => 1,
        }
    }

    fn first(&self) -> Vec2 {
        match *self {
            Shape::Polygon(vs) => vs.first().copied().unwrap_or_else(Vec2::zeros),
            Shape::Segment(p, _) | Shape::Point(p) => p,
        }
    }
}

impl<'a> From<&'a ConvexPolygon> for Shape<'a> {
    fn from(p: &'a ConvexPolygon) -> Self {
        Shape::Polygon(p.vertices())
    }
}

/// A core grown by a radius: the Minkowski sum core ⊕ disc(radius). Negative or NaN radii act as 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rounded<'a> {
    pub core: Shape<'a>,
    pub radius: f64,
}

impl<'a> Rounded<'a> {
    pub fn new(core: Shape<'a>, radius: f64) -> Self {
        Rounded { core, radius }
    }
    /// A polygon with radius 0.
    pub fn polygon(p: &'a ConvexPolygon) -> Self {
        Rounded {
            core: Shape::Polygon(p.vertices()),
            radius: 0.0,
        }
    }
    /// The capsule segment [p, q] ⊕ disc(r).
    pub fn capsule(p: Vec2, q: Vec2, r: f64) -> Self {
        Rounded {
            core: Shape::Segment(p, q),
            radius: r,
        }
    }
    /// The closed disc of radius r about c.
    pub fn disc(c: Vec2, r: f64) -> Self {
        Rounded {
            core: Shape::Point(c),
            radius: r,
        }
    }
    /// A single point.
    pub fn point(p: Vec2) -> Self {
        Rounded {
            core: Shape::Point(p),
            radius: 0.0,
        }
    }
    /// The radius actually used: max(radius, 0), NaN → 0.
    pub fn effective_radius(&self) -> f64 {
        self.radius.max(0.0)
    }
    /// Support of the rounded shape: s_core(d) + r·d/‖d‖.
    pub fn support(&self, d: Vec2) -> Vec2 {
        let s = self.core.support(d);
        let l = norm(d);
        let r = self.effective_radius();
        if l > 0.0 && r > 0.0 {
            s + d * (r / l)
        } else {
            s
        }
    }
}

/// The result of [`gjk`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GjkOutput {
    /// Distance between the rounded shapes: max(core distance − r_A − r_B, 0).
    pub distance: f64,
    /// Core distance ≤ r_A + r_B (closed sets: touching is intersecting).
    pub intersecting: bool,
    /// Nearest point of A: the core witness moved by r_A towards B; the common point when the cores overlap.
    pub witness_a: Vec2,
    /// Nearest point of B: the core witness moved by r_B towards A; equals `witness_a` when the cores overlap.
    pub witness_b: Vec2,
    /// Iterations performed (= steps recorded by [`gjk_traced`]).
    pub iterations: u32,
}

/// One GJK iteration k (App. F.5, Algorithm 23), for a stepper.
#[derive(Debug, Clone, PartialEq)]
pub struct GjkStep {
    /// The simplex W_k (1–3 points of Z, before the sub-simplex reduction).
    pub simplex: Vec<Vec2>,
    /// x_k: the point of hull(W_k) nearest the origin.
    pub nearest: Vec2,
    /// z_k = s_Z(−x_k) = s_A(−x_k) − s_B(x_k).
    pub support: Vec2,
    pub support_a: Vec2,
    pub support_b: Vec2,
    /// ‖x_k‖² − x_k·z_k, compared with `GAP_REL_TOL`·‖x_k‖². 0 when the origin is in hull(W_k).
    pub gap: f64,
}

/// The allocation-free view of one iteration handed to the hook.
struct StepView {
    simplex: [Vec2; 3],
    len: usize,
    nearest: Vec2,
    support_a: Vec2,
    support_b: Vec2,
    gap: f64,
}

impl StepView {
    fn to_step(&self) -> GjkStep {
        GjkStep {
            simplex: self.simplex[..self.len].to_vec(),
            nearest: self.nearest,
            support: self.support_a - self.support_b,
            support_a: self.support_a,
            support_b: self.support_b,
            gap: self.gap,
        }
    }
}

/// Up to three support pairs (a_i, b_i), w_i = a_i − b_i, with barycentric weights λ_i of x = Σ λ_i w_i.
#[derive(Clone, Copy)]
struct Simplex {
    w: [Vec2; 3],
    a: [Vec2; 3],
    b: [Vec2; 3],
    lambda: [f64; 3],
    n: usize,
}

/// Which part of a segment [w0, w1] is nearest the origin.
#[derive(Clone, Copy)]
enum SegPart {
    First,
    Second,
    /// Interior, at w0 + t (w1 − w0).
    Interior(f64),
}

/// Nearest point of the segment [w0, w1] to the origin. The interior case projects onto the
/// edge normal, x = (e × w0 / ‖e‖²) e⊥, which keeps the error ~ε‖w0‖ even for short edges.
#[inline]
fn nearest_on_segment(w0: Vec2, w1: Vec2) -> (Vec2, SegPart) {
    let e = w1 - w0;
    let ee = e.dot(&e);
    if ee.is_nan() || ee <= 0.0 {
        return (w1, SegPart::Second);
    }
    let t = -w0.dot(&e) / ee;
    if t <= 0.0 {
        (w0, SegPart::First)
    } else if t >= 1.0 {
        (w1, SegPart::Second)
    } else {
        let c = cross(e, w0) / ee;
        (Vec2::new(-e.y * c, e.x * c), SegPart::Interior(t))
    }
}

impl Simplex {
    fn single(a: Vec2, b: Vec2) -> Self {
        let z = Vec2::zeros();
        Simplex {
            w: [a - b, z, z],
            a: [a, z, z],
            b: [b, z, z],
            lambda: [1.0, 0.0, 0.0],
            n: 1,
        }
    }

    fn push(&mut self, a: Vec2, b: Vec2) {
        let k = self.n.min(2);
        self.w[k] = a - b;
        self.a[k] = a;
        self.b[k] = b;
        self.lambda[k] = 0.0;
        self.n = k + 1;
    }

    fn contains(&self, w: Vec2) -> bool {
        self.w[..self.n].contains(&w)
    }

    fn scale_sq(&self) -> f64 {
        self.w[..self.n].iter().fold(0.0f64, |m, v| m.max(v.dot(v)))
    }

    /// Keeps the vertices i (and j) with weights (1 − t, t), in their original order.
    fn keep_segment(&mut self, i: usize, j: usize, part: SegPart) {
        let (idx, lam): ([usize; 2], [f64; 2]) = match part {
            SegPart::First => ([i, i], [1.0, 0.0]),
            SegPart::Second => ([j, j], [1.0, 0.0]),
            SegPart::Interior(t) => ([i, j], [1.0 - t, t]),
        };
        let m = if matches!(part, SegPart::Interior(_)) {
            2
        } else {
            1
        };
        let old = *self;
        for k in 0..m {
            self.w[k] = old.w[idx[k]];
            self.a[k] = old.a[idx[k]];
            self.b[k] = old.b[idx[k]];
            self.lambda[k] = lam[k];
        }
        self.n = m;
    }

    /// x = point of hull(W) nearest the origin; reduces W to the smallest sub-simplex whose hull holds x and sets
    /// the weights (Johnson's sub-algorithm in the plane). Returns (x, origin ∈ hull(W)).
    fn reduce(&mut self) -> (Vec2, bool) {
        match self.n {
            0 | 1 => {
                self.n = 1;
                self.lambda[0] = 1.0;
                (self.w[0], false)
            }
            2 => {
                let (x, part) = nearest_on_segment(self.w[0], self.w[1]);
                self.keep_segment(0, 1, part);
                (x, false)
            }
            _ => {
                let [w0, w1, w2] = self.w;
                let (u, v, w) = (cross(w1, w2), cross(w2, w0), cross(w0, w1));
                let s = u + v + w;
                if (s > 0.0 && u >= 0.0 && v >= 0.0 && w >= 0.0)
                    || (s < 0.0 && u <= 0.0 && v <= 0.0 && w <= 0.0)
                {
                    self.lambda = [u / s, v / s, w / s];
                    return (Vec2::zeros(), true);
                }
                // Outside (or a degenerate triangle): the nearest point lies on an edge. Edges with the newest
                // point first, so ties keep it.
                let mut best = (
                    f64::INFINITY,
                    Vec2::zeros(),
                    1usize,
                    2usize,
                    SegPart::Second,
                );
                for (i, j) in [(1usize, 2usize), (0, 2), (0, 1)] {
                    let (x, part) = nearest_on_segment(self.w[i], self.w[j]);
                    let xx = x.dot(&x);
                    if xx < best.0 {
                        best = (xx, x, i, j, part);
                    }
                }
                let (_, x, i, j, part) = best;
                self.keep_segment(i, j, part);
                (x, false)
            }
        }
    }

    fn witnesses(&self) -> (Vec2, Vec2) {
        let (mut pa, mut pb) = (Vec2::zeros(), Vec2::zeros());
        for k in 0..self.n {
            pa += self.a[k] * self.lambda[k];
            pb += self.b[k] * self.lambda[k];
        }
        (pa, pb)
    }
}

fn overlap_output(s: &Simplex, iterations: u32) -> GjkOutput {
    let (pa, _) = s.witnesses();
    GjkOutput {
        distance: 0.0,
        intersecting: true,
        witness_a: pa,
        witness_b: pa,
        iterations,
    }
}

fn separated_output(s: &Simplex, x: Vec2, ra: f64, rb: f64, iterations: u32) -> GjkOutput {
    let (pa, pb) = s.witnesses();
    let d = norm(x);
    let (wa, wb) = if d > 0.0 {
        let n = x / d;
        (pa - n * ra, pb + n * rb)
    } else {
        (pa, pb)
    };
    let r = ra + rb;
    GjkOutput {
        distance: (d - r).max(0.0),
        intersecting: d <= r,
        witness_a: wa,
        witness_b: wb,
        iterations,
    }
}

/// GJK on the cores (App. F.5, Algorithm 23), calling `hook` once per iteration. Written once for [`gjk`] and
/// [`gjk_traced`].
fn run<F: FnMut(&StepView)>(a: &Rounded, b: &Rounded, mut hook: F) -> GjkOutput {
    let (ra, rb) = (a.effective_radius(), b.effective_radius());
    let max_iter = (a.core.vertex_count() + b.core.vertex_count() + 16) as u32;
    let v0 = a.core.first() - b.core.first();
    let d0 = if v0.x != 0.0 || v0.y != 0.0 {
        -v0
    } else {
        Vec2::new(1.0, 0.0)
    };
    let mut s = Simplex::single(a.core.support(d0), b.core.support(-d0));
    // The previous iterate (simplex, x, ‖x‖²), kept to fall back on when ‖x‖ fails to decrease.
    let mut prev: Option<(Simplex, Vec2, f64)> = None;
    let mut iterations = 0u32;
    loop {
        let pre = s;
        let (x, inside) = s.reduce();
        let xx = x.dot(&x);
        let overlap = inside || xx <= OVERLAP_REL * OVERLAP_REL * pre.scale_sq();
        if !overlap {
            if let Some((ps, px, pxx)) = prev {
                // ‖x‖ must strictly decrease (it does in exact arithmetic); otherwise roundoff has taken over.
                if xx.is_nan() || xx >= pxx {
                    return separated_output(&ps, px, ra, rb, iterations);
                }
            }
        }
        iterations += 1;
        let (za, zb) = (a.core.support(-x), b.core.support(x));
        let z = za - zb;
        let gap = if inside { 0.0 } else { xx - x.dot(&z) };
        hook(&StepView {
            simplex: pre.w,
            len: pre.n,
            nearest: x,
            support_a: za,
            support_b: zb,
            gap,
        });
        if overlap {
            return overlap_output(&s, iterations);
        }
        if gap <= GAP_REL_TOL * xx || pre.contains(z) || iterations >= max_iter || !gap.is_finite()
        {
            return separated_output(&s, x, ra, rb, iterations);
        }
        prev = Some((s, x, xx));
        s.push(za, zb);
    }
}

/// Distance, intersection verdict and witnesses of two rounded convex shapes by GJK (Choset App. F.5,
/// Algorithm 23, eqs. F.10–F.14). Allocation-free; at most n_A + n_B + 16 iterations.
pub fn gjk(a: &Rounded, b: &Rounded) -> GjkOutput {
    run(a, b, |_| {})
}

/// [`gjk`], recording every iteration into `trace` (cleared first); `trace.len()` equals `iterations`.
pub fn gjk_traced(a: &Rounded, b: &Rounded, trace: &mut Vec<GjkStep>) -> GjkOutput {
    trace.clear();
    run(a, b, |s| trace.push(s.to_step()))
}

/// GJK distance between two convex polygons.
pub fn polygon_distance(a: &ConvexPolygon, b: &ConvexPolygon) -> GjkOutput {
    gjk(&Rounded::polygon(a), &Rounded::polygon(b))
}

/// Range of p·d over the vertices.
fn project(vs: &[Vec2], d: Vec2) -> (f64, f64) {
    vs.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            let t = v.dot(&d);
            (lo.min(t), hi.max(t))
        })
}

/// Separating-axis test on every edge normal of both polygons; closed sets, so touching intersects.
pub fn polygons_intersect_sat(a: &ConvexPolygon, b: &ConvexPolygon) -> bool {
    let separated_by = |p: &ConvexPolygon| {
        (0..p.len()).any(|i| {
            let e = p.edge(i);
            let n = Vec2::new(e.y, -e.x);
            let (alo, ahi) = project(a.vertices(), n);
            let (blo, bhi) = project(b.vertices(), n);
            ahi < blo || bhi < alo
        })
    };
    !(separated_by(a) || separated_by(b))
}

/// Brute-force oracle: 0 when [`polygons_intersect_sat`], else the least vertex–edge distance both ways.
pub fn polygon_distance_bruteforce(a: &ConvexPolygon, b: &ConvexPolygon) -> f64 {
    if polygons_intersect_sat(a, b) {
        return 0.0;
    }
    let one_way = |p: &ConvexPolygon, q: &ConvexPolygon| {
        let mut best = f64::INFINITY;
        for &v in p.vertices() {
            for j in 0..q.len() {
                best = best.min(crate::math::point_segment_dist_sq(
                    v,
                    q.vertex(j),
                    q.vertex(j + 1),
                ));
            }
        }
        best
    };
    crate::math::sqrt(one_way(a, b).min(one_way(b, a)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::v2;

    fn unit_square() -> ConvexPolygon {
        ConvexPolygon::try_rect(0.0, 0.0, 1.0, 1.0).unwrap()
    }

    #[test]
    fn gjk_disc_vs_square() {
        let sq = unit_square();
        let o = gjk(&Rounded::disc(v2(3.0, 0.0), 0.5), &Rounded::polygon(&sq));
        assert!((o.distance - 1.5).abs() < 1e-15, "{o:?}");
        assert!(!o.intersecting);
        assert!(
            (o.witness_a - v2(2.5, 0.0)).norm() < 1e-15
                && (o.witness_b - v2(1.0, 0.0)).norm() < 1e-15,
            "{o:?}"
        );
    }

    #[test]
    fn gjk_square_pair_edge_face() {
        let a = unit_square();
        let b = ConvexPolygon::try_rect(2.0, 0.25, 3.0, 0.75).unwrap();
        let o = polygon_distance(&a, &b);
        assert_eq!(o.distance, 1.0);
        assert!(!o.intersecting);
        assert!((o.witness_a.x - 1.0).abs() < 1e-15 && (o.witness_b.x - 2.0).abs() < 1e-15);
        assert_eq!(polygon_distance_bruteforce(&a, &b), 1.0);
    }

    #[test]
    fn gjk_overlap_common_point() {
        let a = unit_square();
        let b = ConvexPolygon::try_rect(0.5, 0.5, 2.0, 2.0).unwrap();
        let o = polygon_distance(&a, &b);
        assert!(o.intersecting && o.distance == 0.0 && o.witness_a == o.witness_b);
        assert!(a.dist_sq_to_point(o.witness_a) < 1e-24 && b.dist_sq_to_point(o.witness_a) < 1e-24);
        assert!(polygons_intersect_sat(&a, &b));
    }

    #[test]
    fn gjk_segment_cases() {
        // Nearest point interior to a segment of Z.
        let (x, part) = nearest_on_segment(v2(-1.0, 2.0), v2(3.0, 2.0));
        assert_eq!(x, v2(0.0, 2.0));
        assert!(matches!(part, SegPart::Interior(t) if (t - 0.25).abs() < 1e-16));
        // Zero-length segment: no division by zero.
        let (x, _) = nearest_on_segment(v2(1.0, 1.0), v2(1.0, 1.0));
        assert_eq!(x, v2(1.0, 1.0));
    }

    #[test]
    fn gjk_nan_terminates() {
        let o = gjk(
            &Rounded::point(v2(f64::NAN, 0.0)),
            &Rounded::capsule(v2(0.0, 0.0), v2(1.0, 0.0), 0.1),
        );
        assert!(o.iterations <= 19);
        let empty: [Vec2; 0] = [];
        let o = gjk(
            &Rounded::new(Shape::Polygon(&empty), 0.0),
            &Rounded::point(v2(3.0, 4.0)),
        );
        assert_eq!(o.distance, 5.0);
    }
}
