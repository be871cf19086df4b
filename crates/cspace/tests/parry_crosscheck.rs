//! Our GJK (App. F.5) against parry2d-f64 0.31 on seeded random poses of convex pairs, capsules and discs.
use cspace::gjk::{gjk, polygon_distance, polygons_intersect_sat, Rounded};
use cspace::math::{cos, rotate, sin, PI, TAU};
use cspace::rng::SplitMix64;
use cspace::{v2, ConvexPolygon, Vec2};
use parry2d_f64::math::{Pose, Vector};
use parry2d_f64::query;
use parry2d_f64::shape::{Ball, Capsule, ConvexPolygon as PConvex, Segment};

/// A convex CCW polygon of 3–8 vertices near the origin (local frame): sorted random angles on a random ellipse.
fn random_local_polygon(rng: &mut SplitMix64) -> Option<ConvexPolygon> {
    let n = rng.int(3, 8);
    let mut angles: Vec<f64> = (0..n).map(|_| rng.range(0.0, TAU)).collect();
    angles.sort_by(f64::total_cmp);
    let (rx, ry) = (rng.range(0.2, 2.0), rng.range(0.2, 2.0));
    let phi = rng.range(0.0, TAU);
    let c = v2(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
    ConvexPolygon::try_new(
        angles
            .iter()
            .map(|&t| c + rotate(v2(rx * cos(t), ry * sin(t)), phi))
            .collect(),
    )
    .ok()
}

/// Parry's polygon with exactly our vertices (no collinear-vertex removal, which would move the shape).
fn to_parry(p: &ConvexPolygon) -> PConvex {
    PConvex::from_convex_polyline_unmodified(
        p.vertices().iter().map(|v| Vector::new(v.x, v.y)).collect(),
    )
    .expect("a valid polygon")
}

fn pose(x: f64, y: f64, theta: f64) -> Pose {
    Pose::new(Vector::new(x, y), theta)
}

/// Penetration depth of two intersecting convex polygons: the least projection overlap over all unit edge normals.
fn sat_depth(a: &ConvexPolygon, b: &ConvexPolygon) -> f64 {
    let range = |p: &ConvexPolygon, n: Vec2| {
        p.vertices()
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v.dot(&n)), hi.max(v.dot(&n)))
            })
    };
    let mut depth = f64::INFINITY;
    for p in [a, b] {
        for i in 0..p.len() {
            let n = p.normal(i);
            let ((alo, ahi), (blo, bhi)) = (range(a, n), range(b, n));
            depth = depth.min(ahi.min(bhi) - alo.max(blo));
        }
    }
    depth
}

#[test]
fn polygons_agree_with_parry() {
    let mut rng = SplitMix64::new(0x9A11_2D64);
    let (mut cases, mut skipped, mut n_int, mut max_err, mut max_iter) =
        (0usize, 0usize, 0usize, 0.0f64, 0u32);
    while cases < 12_000 {
        let (Some(la), Some(lb)) = (
            random_local_polygon(&mut rng),
            random_local_polygon(&mut rng),
        ) else {
            continue;
        };
        let (xa, ya, ta) = (
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
            rng.range(-PI, PI),
        );
        let (xb, yb, tb) = (
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
            rng.range(-PI, PI),
        );
        let (a, b) = (la.transformed(xa, ya, ta), lb.transformed(xb, yb, tb));
        let ours = polygon_distance(&a, &b);
        max_iter = max_iter.max(ours.iterations);
        let (pa, pb) = (pose(xa, ya, ta), pose(xb, yb, tb));
        let (ga, gb) = (to_parry(&la), to_parry(&lb));
        let theirs = query::distance(&pa, &ga, &pb, &gb)
            .expect("supported pair")
            .distance;
        let their_int = query::intersection_test(&pa, &ga, &pb, &gb)
            .expect("supported pair")
            .intersecting;
        cases += 1;
        let near_touching = if ours.intersecting {
            sat_depth(&a, &b) < 1e-9
        } else {
            ours.distance < 1e-9
        };
        if near_touching {
            skipped += 1;
            continue;
        }
        let err = (ours.distance - theirs).abs();
        max_err = max_err.max(err);
        assert!(
            err <= 1e-9,
            "case {cases}: ours {} parry {theirs} (err {err:e})",
            ours.distance
        );
        assert_eq!(
            ours.intersecting, their_int,
            "case {cases}: verdict ours {ours:?} parry {their_int}"
        );
        assert_eq!(ours.intersecting, polygons_intersect_sat(&a, &b));
        n_int += usize::from(ours.intersecting);
    }
    eprintln!(
        "parry polygons: {cases} poses, {skipped} skipped as near-touching, {n_int} intersecting, \
         max |Δdistance| {max_err:e}, max iterations {max_iter}"
    );
    assert!(n_int > 1000 && n_int < cases - 1000);
}

/// Capsules and discs vs polygons. Parry's `Capsule` goes through its GJK on the curved support map, which stops
/// up to ~2e-7 off (e.g. 4.9203338051 vs the exact 4.9203336053), so the 1e-9 comparison is on the cores (parry
/// `Segment` / radius-0 `Ball`, minus r) plus a brute-force oracle; the full `Capsule`/`Ball` distances are compared
/// at 1e-6 and their intersection verdicts exactly.
#[test]
fn rounded_agree_with_parry() {
    let mut rng = SplitMix64::new(0xCA95_0001);
    let (mut cases, mut skipped, mut n_int) = (0usize, 0usize, 0usize);
    let (mut max_core_err, mut max_full_err, mut max_bf_err) = (0.0f64, 0.0f64, 0.0f64);
    while cases < 4_000 {
        let Some(lp) = random_local_polygon(&mut rng) else {
            continue;
        };
        let (x, y, t) = (
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
            rng.range(-PI, PI),
        );
        let poly = lp.transformed(x, y, t);
        let (p, q) = (
            v2(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)),
            v2(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)),
        );
        let r = rng.range(0.0, 1.0);
        let disc = cases % 2 == 1;
        let q = if disc { p } else { q };
        cases += 1;
        let ours = gjk(&Rounded::capsule(p, q, r), &Rounded::polygon(&poly));
        let core = gjk(&Rounded::capsule(p, q, 0.0), &Rounded::polygon(&poly));
        assert!(
            (core.distance - r).max(0.0) == ours.distance
                && (core.distance <= r) == ours.intersecting
        );
        let (gp, pp, id) = (to_parry(&lp), pose(x, y, t), Pose::identity());
        let (pv, qv) = (Vector::new(p.x, p.y), Vector::new(q.x, q.y));
        let (their_core, theirs, their_int) = if disc {
            let (g0, g) = (Ball::new(0.0), Ball::new(r));
            let ps = pose(p.x, p.y, 0.0);
            (
                query::distance(&ps, &g0, &pp, &gp).unwrap().distance,
                query::distance(&ps, &g, &pp, &gp).unwrap().distance,
                query::intersection_test(&ps, &g, &pp, &gp)
                    .unwrap()
                    .intersecting,
            )
        } else {
            let (g0, g) = (Segment::new(pv, qv), Capsule::new(pv, qv, r));
            (
                query::distance(&id, &g0, &pp, &gp).unwrap().distance,
                query::distance(&id, &g, &pp, &gp).unwrap().distance,
                query::intersection_test(&id, &g, &pp, &gp)
                    .unwrap()
                    .intersecting,
            )
        };
        // Brute force on the cores: segment (or point) vs every edge, 0 when it has a point inside.
        let bf_core = if poly.contains(p) {
            0.0
        } else {
            (0..poly.len())
                .map(|i| {
                    cspace::math::segment_segment_dist_sq(p, q, poly.vertex(i), poly.vertex(i + 1))
                })
                .fold(f64::INFINITY, f64::min)
                .sqrt()
        };
        let bf_err = (core.distance - bf_core).abs();
        max_bf_err = max_bf_err.max(bf_err);
        assert!(
            bf_err <= 1e-12,
            "case {cases} (disc {disc}): core {} brute force {bf_core}",
            core.distance
        );
        let core_err = (core.distance - their_core).abs();
        max_core_err = max_core_err.max(core_err);
        assert!(
            core_err <= 1e-9,
            "case {cases} (disc {disc}): core {} parry {their_core}",
            core.distance
        );
        // Skip near-touching: the core distance within 1e-9 of the radius (or of 0).
        if (core.distance - r).abs() < 1e-9 || (core.distance > 0.0 && core.distance < 1e-9) {
            skipped += 1;
            continue;
        }
        let full_err = (ours.distance - theirs).abs();
        max_full_err = max_full_err.max(full_err);
        assert!(
            full_err <= 1e-6,
            "case {cases} (disc {disc}): ours {} parry {theirs}",
            ours.distance
        );
        assert_eq!(
            ours.intersecting, their_int,
            "case {cases} (disc {disc}): {ours:?}"
        );
        n_int += usize::from(ours.intersecting);
    }
    eprintln!(
        "parry capsules/discs: {cases} cases, {skipped} skipped, {n_int} intersecting; max |Δcore distance| vs parry \
         {max_core_err:e}, vs brute force {max_bf_err:e}; max |Δdistance| vs parry Capsule/Ball {max_full_err:e}"
    );
    assert!(n_int > 200 && n_int < cases - 200);
}
