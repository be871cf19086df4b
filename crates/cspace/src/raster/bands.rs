//! The θ1 bands link 1 fills, exactly (§3.2.2, the chapter's Exercise 3). A thin first link of length L1 from the
//! base meets a convex obstacle P at shoulder angle θ1 exactly when some point of P lies on that ray within L1, so
//! the band is the angular extent of P ∩ D, D the disc of radius L1 about the base. The raster's full rows sample
//! the same band at cell centres.
use alloc::vec::Vec;

use crate::math::{atan2, sqrt, wrap_pi};
use crate::math::{v2, Vec2};
use crate::polygon::ConvexPolygon;

/// The closed θ1 interval [from, to] (radians, from ≤ to, from in [−π, π)) at which a zero-thickness link of length
/// `l1` from the origin meets `poly`; None when the obstacle is out of reach, or holds the base (then every θ1 hits).
pub fn link1_band(poly: &ConvexPolygon, l1: f64) -> Option<[f64; 2]> {
    if !(l1 > 0.0) || poly.contains(v2(0.0, 0.0)) {
        return None;
    }
    let points = reachable_boundary(poly, l1);
    // Angles measured from the direction of one reachable point, so that the band (narrower than π: P ∩ D is
    // convex and misses the base) never straddles the cut.
    let base = *points.first()?;
    let mid = atan2(base.y, base.x);
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for p in &points {
        let a = wrap_pi(atan2(p.y, p.x) - mid);
        lo = lo.min(a);
        hi = hi.max(a);
    }
    let from = wrap_pi(mid + lo);
    Some([from, from + (hi - lo)])
}

/// The corners of P ∩ D: P's vertices within the disc and the points where the circle crosses P's edges (the arcs
/// between them add no new extreme angle, since an arc's angles lie between its ends).
fn reachable_boundary(poly: &ConvexPolygon, r: f64) -> Vec<Vec2> {
    let mut out: Vec<Vec2> = poly
        .vertices()
        .iter()
        .copied()
        .filter(|v| v.norm_squared() <= r * r)
        .collect();
    for i in 0..poly.len() {
        let (a, b) = (poly.vertex(i), poly.vertex(i + 1));
        out.extend(circle_crossings(a, b, r));
    }
    out
}

/// One obstacle's exact link-1 band, in degrees, for a readout.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Link1Band {
    pub obstacle: alloc::string::String,
    /// [from, to] in degrees (to − from is the width; from in [−180°, 180°)).
    pub deg: [f64; 2],
    pub width_deg: f64,
}

/// The exact link-1 band of every obstacle the first link reaches, for a scene whose links are thin (radius 0);
/// empty otherwise (a capsule's band has no polygonal closed form, and the raster's full rows are then the measure).
pub fn link1_bands(scene: &crate::scene::Scene) -> Vec<Link1Band> {
    let l1 = scene.arm.lengths().first().copied().unwrap_or(0.0);
    if scene.arm.radius() != 0.0 {
        return Vec::new();
    }
    scene
        .obstacles
        .iter()
        .filter_map(|o| {
            let [a, b] = link1_band(&o.polygon, l1)?;
            Some(Link1Band {
                obstacle: o.name.clone(),
                deg: [crate::math::deg(a), crate::math::deg(b)],
                width_deg: crate::math::deg(b - a),
            })
        })
        .collect()
}

/// Where the segment [a, b] crosses the circle |p| = r (zero, one or two points).
fn circle_crossings(a: Vec2, b: Vec2, r: f64) -> impl Iterator<Item = Vec2> {
    let d = b - a;
    let (qa, qb, qc) = (d.norm_squared(), 2.0 * a.dot(&d), a.norm_squared() - r * r);
    let disc = qb * qb - 4.0 * qa * qc;
    let roots = if qa > 0.0 && disc >= 0.0 {
        let s = sqrt(disc);
        [(-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa)]
    } else {
        [f64::NAN; 2]
    };
    roots
        .into_iter()
        .filter(|t| (0.0..=1.0).contains(t))
        .map(move |t| a + d * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{atan, deg};

    #[test]
    fn the_micro_square_slid_to_0_95_gives_a_band_of_twice_atan_0_1_over_0_85() {
        let sq = ConvexPolygon::try_rect(0.85, -0.1, 1.05, 0.1).unwrap();
        let [a, b] = link1_band(&sq, 1.0).unwrap();
        let half = atan(0.1 / 0.85);
        assert!(
            (a + half).abs() < 1e-12 && (b - half).abs() < 1e-12,
            "{} {}",
            deg(a),
            deg(b)
        );
    }

    #[test]
    fn out_of_reach_is_no_band_and_the_circle_can_set_the_ends() {
        let far = ConvexPolygon::try_rect(1.4, -0.1, 1.6, 0.1).unwrap();
        assert_eq!(link1_band(&far, 1.0), None);
        // A wide slab straddling the circle: the band ends where the circle leaves the slab.
        let slab = ConvexPolygon::try_rect(0.9, -1.0, 2.0, 1.0).unwrap();
        let [a, b] = link1_band(&slab, 1.0).unwrap();
        let end = atan2(sqrt(1.0 - 0.81), 0.9);
        assert!((b - end).abs() < 1e-12 && (a + end).abs() < 1e-12);
        // Behind the base, across θ1 = ±180°: from stays in [−π, π) and the band is contiguous.
        let back = ConvexPolygon::try_rect(-0.9, -0.1, -0.7, 0.1).unwrap();
        let [a, b] = link1_band(&back, 1.0).unwrap();
        assert!(
            (-crate::math::PI..crate::math::PI).contains(&a) && b > a && b - a < 0.3,
            "{a} {b}"
        );
    }
}
