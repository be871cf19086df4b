//! GJK (App. F.5) against the brute-force oracle, hand-computed rounded cases, degenerate input and the trace.
use cspace::gjk::{
    gjk, gjk_traced, polygon_distance, polygon_distance_bruteforce, polygons_intersect_sat,
    GjkOutput, Rounded, Shape, GAP_REL_TOL,
};
use cspace::math::{cos, norm, rotate, sin, TAU};
use cspace::rng::SplitMix64;
use cspace::{v2, ConvexPolygon, Vec2};

/// A convex CCW polygon of 3–8 vertices: sorted random angles on a random rotated ellipse about `centre`.
fn random_polygon(rng: &mut SplitMix64, centre_range: f64) -> Option<ConvexPolygon> {
    let n = rng.int(3, 8);
    let mut angles: Vec<f64> = (0..n).map(|_| rng.range(0.0, TAU)).collect();
    angles.sort_by(f64::total_cmp);
    let (rx, ry) = (rng.range(0.2, 2.0), rng.range(0.2, 2.0));
    let phi = rng.range(0.0, TAU);
    let c = v2(
        rng.range(-centre_range, centre_range),
        rng.range(-centre_range, centre_range),
    );
    let verts = angles
        .iter()
        .map(|&t| c + rotate(v2(rx * cos(t), ry * sin(t)), phi))
        .collect();
    ConvexPolygon::try_new(verts).ok()
}

fn random_pairs(seed: u64, count: usize) -> Vec<(ConvexPolygon, ConvexPolygon)> {
    let mut rng = SplitMix64::new(seed);
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        if let (Some(a), Some(b)) = (random_polygon(&mut rng, 3.0), random_polygon(&mut rng, 3.0)) {
            out.push((a, b));
        }
    }
    out
}

fn in_or_on(p: &ConvexPolygon, x: Vec2, tol: f64) -> bool {
    p.dist_sq_to_point(x) <= tol * tol
}

#[test]
fn random_pairs_match_bruteforce() {
    let pairs = random_pairs(0x6A4B_1988, 2000);
    let (mut max_iter, mut n_int, mut max_err, mut max_wit_err) = (0u32, 0usize, 0.0f64, 0.0f64);
    let mut max_iter_excess = i64::MIN;
    for (k, (a, b)) in pairs.iter().enumerate() {
        let o = polygon_distance(a, b);
        let bf = polygon_distance_bruteforce(a, b);
        let sat = polygons_intersect_sat(a, b);
        let err = (o.distance - bf).abs();
        max_err = max_err.max(err);
        assert!(
            err <= 1e-12,
            "pair {k}: gjk {} brute {bf} (err {err:e}) {o:?}",
            o.distance
        );
        assert_eq!(o.intersecting, sat, "pair {k}: verdict {o:?} vs SAT {sat}");
        assert!(o.distance.is_finite() && o.witness_a.iter().all(|c| c.is_finite()));
        if o.intersecting {
            n_int += 1;
            assert_eq!(o.distance, 0.0);
            assert_eq!(o.witness_a, o.witness_b);
        } else {
            let e = (norm(o.witness_a - o.witness_b) - o.distance).abs();
            max_wit_err = max_wit_err.max(e);
            assert!(e <= 1e-12, "pair {k}: ‖wa − wb‖ off by {e:e}");
        }
        assert!(
            in_or_on(a, o.witness_a, 1e-9),
            "pair {k}: witness_a off A {o:?}"
        );
        assert!(
            in_or_on(b, o.witness_b, 1e-9),
            "pair {k}: witness_b off B {o:?}"
        );
        let cap = (a.len() + b.len()) as u32;
        assert!(
            o.iterations >= 1 && o.iterations <= cap,
            "pair {k}: {} iterations > {cap}",
            o.iterations
        );
        max_iter = max_iter.max(o.iterations);
        max_iter_excess = max_iter_excess.max(o.iterations as i64 - cap as i64);
        // Symmetry: swapping the shapes gives the same distance.
        let s = polygon_distance(b, a);
        assert!(
            (s.distance - o.distance).abs() <= 1e-12 && s.intersecting == o.intersecting,
            "pair {k}: swap"
        );
    }
    eprintln!(
        "gjk vs brute force: {} pairs, {n_int} intersecting, max iterations {max_iter} (max iterations − (n_A + n_B) = \
         {max_iter_excess}), max |Δdistance| {max_err:e}, max witness error {max_wit_err:e}",
        pairs.len()
    );
    assert!(
        n_int > 100 && n_int < pairs.len() - 100,
        "want a mix of intersecting and separated pairs"
    );
}

#[test]
fn traced_equals_plain() {
    let pairs = random_pairs(7, 300);
    let mut trace = Vec::new();
    for (a, b) in &pairs {
        let (ra, rb) = (Rounded::polygon(a), Rounded::polygon(b));
        let o = gjk(&ra, &rb);
        let t = gjk_traced(&ra, &rb, &mut trace);
        assert_eq!(o, t);
        assert_eq!(trace.len(), o.iterations as usize);
        let last = trace.last().unwrap();
        let xx = last.nearest.dot(&last.nearest);
        assert!(
            last.gap <= GAP_REL_TOL * xx + 1e-15,
            "last gap {} ‖x‖² {xx}",
            last.gap
        );
        for st in &trace {
            assert!((1..=3).contains(&st.simplex.len()));
            assert_eq!(st.support, st.support_a - st.support_b);
        }
        // ‖x_k‖ decreases strictly along the trace.
        for w in trace.windows(2) {
            assert!(w[1].nearest.norm() < w[0].nearest.norm());
        }
        if o.intersecting {
            assert_eq!(last.nearest, Vec2::zeros());
        } else {
            assert!((norm(last.nearest) - o.distance).abs() <= 1e-12);
        }
    }
}

#[test]
fn rounded_hand_cases() {
    let sq = ConvexPolygon::try_rect(0.0, 0.0, 1.0, 1.0).unwrap();
    let s = Rounded::polygon(&sq);
    // Disc at (3, 0), r = 0.5, vs the unit square: nearest square point (1, 0), distance 2 − 0.5.
    let o = gjk(&Rounded::disc(v2(3.0, 0.0), 0.5), &s);
    assert_eq!(o.distance, 1.5);
    assert!(!o.intersecting);
    assert_eq!((o.witness_a, o.witness_b), (v2(2.5, 0.0), v2(1.0, 0.0)));
    // Disc above the corner (1, 1) along the diagonal: distance √2·2 − 1.
    let o = gjk(&Rounded::disc(v2(3.0, 3.0), 1.0), &s);
    assert!((o.distance - (8f64.sqrt() - 1.0)).abs() < 1e-15);
    assert!((o.witness_b - v2(1.0, 1.0)).norm() < 1e-15);
    assert!((o.witness_a - v2(3.0 - 0.5f64.sqrt(), 3.0 - 0.5f64.sqrt())).norm() < 1e-15);
    // Vertical capsule at x = 2 with radius 1 touches the square's right edge: intersecting, distance 0.
    let o = gjk(&Rounded::capsule(v2(2.0, 0.25), v2(2.0, 0.75), 1.0), &s);
    assert!(o.intersecting && o.distance == 0.0, "{o:?}");
    // Radius 0.75: distance 0.25, witnesses on the capsule's flank and on the edge x = 1.
    let o = gjk(&Rounded::capsule(v2(2.0, 0.25), v2(2.0, 0.75), 0.75), &s);
    assert!((o.distance - 0.25).abs() < 1e-15 && !o.intersecting);
    assert!((o.witness_a.x - 1.25).abs() < 1e-15 && (o.witness_b.x - 1.0).abs() < 1e-15);
    assert!(o.witness_a.y >= 0.25 && o.witness_a.y <= 0.75 && o.witness_a.y == o.witness_b.y);
    // Capsule vs capsule: perpendicular segments, core distance 2, radii 0.25 + 0.5.
    let o = gjk(
        &Rounded::capsule(v2(0.0, 0.0), v2(1.0, 0.0), 0.25),
        &Rounded::capsule(v2(0.5, 2.0), v2(0.5, 3.0), 0.5),
    );
    assert_eq!(o.distance, 1.25);
    assert_eq!((o.witness_a, o.witness_b), (v2(0.5, 0.25), v2(0.5, 1.5)));
    // Crossing capsules: cores meet, distance 0, a common point.
    let o = gjk(
        &Rounded::capsule(v2(-1.0, 0.0), v2(1.0, 0.0), 0.1),
        &Rounded::capsule(v2(0.0, -1.0), v2(0.0, 1.0), 0.1),
    );
    assert!(o.intersecting && o.distance == 0.0);
    assert!(o.witness_a.norm() < 1e-15 && o.witness_a == o.witness_b);
    // Disc vs disc: centres 5 apart, radii 1 and 2.
    let o = gjk(
        &Rounded::disc(v2(0.0, 0.0), 1.0),
        &Rounded::disc(v2(3.0, 4.0), 2.0),
    );
    assert!((o.distance - 2.0).abs() < 1e-15);
    assert!(
        (o.witness_a - v2(0.6, 0.8)).norm() < 1e-15 && (o.witness_b - v2(1.8, 2.4)).norm() < 1e-15
    );
    // Discs overlapping only through their radii: intersecting, distance 0.
    let o = gjk(
        &Rounded::disc(v2(0.0, 0.0), 3.0),
        &Rounded::disc(v2(3.0, 4.0), 2.0),
    );
    assert!(o.intersecting && o.distance == 0.0);
    // Point inside the square, and a point on its boundary (closed sets).
    let o = gjk(&Rounded::point(v2(0.3, 0.6)), &s);
    assert!(o.intersecting && o.distance == 0.0 && (o.witness_a - v2(0.3, 0.6)).norm() < 1e-15);
    let o = gjk(&Rounded::point(v2(1.0, 0.6)), &s);
    assert!(o.intersecting && o.distance == 0.0);
    // Point vs segment, interior foot.
    let o = gjk(
        &Rounded::point(v2(0.5, 2.0)),
        &Rounded::capsule(v2(-1.0, 0.0), v2(3.0, 0.0), 0.0),
    );
    assert_eq!(o.distance, 2.0);
    assert_eq!(o.witness_b, v2(0.5, 0.0));
}

fn assert_touching(o: &GjkOutput, what: &str) {
    assert!(o.intersecting && o.distance == 0.0, "{what}: {o:?}");
    assert!(o.witness_a.iter().all(|c| c.is_finite()), "{what}");
}

#[test]
fn degenerate_input() {
    let sq = ConvexPolygon::try_rect(0.0, 0.0, 1.0, 1.0).unwrap();
    let s = Rounded::polygon(&sq);
    // Identical polygons.
    assert_touching(&polygon_distance(&sq, &sq), "identical squares");
    for (a, _) in random_pairs(11, 100) {
        let o = polygon_distance(&a, &a);
        assert_touching(&o, "identical random polygons");
        assert!(a.dist_sq_to_point(o.witness_a) <= 1e-24);
        // The polygon vs each of its own vertices as a Point.
        for &v in a.vertices() {
            let o = gjk(&Rounded::polygon(&a), &Rounded::point(v));
            assert_touching(&o, "polygon vs own vertex");
            assert!((o.witness_a - v).norm() <= 1e-12);
        }
    }
    // Zero-length segment = point.
    let p = v2(2.5, 0.5);
    let o = gjk(&Rounded::capsule(p, p, 0.0), &s);
    assert_eq!(o.distance, 1.5);
    assert_eq!(o, gjk(&Rounded::point(p), &s));
    let o = gjk(
        &Rounded::capsule(p, p, 0.0),
        &Rounded::capsule(v2(0.0, 0.0), v2(0.0, 0.0), 0.5),
    );
    assert!((o.distance - (6.5f64.sqrt() - 0.5)).abs() < 1e-15);
    // Squares sharing an edge, sharing only a corner, and 1e-9 apart.
    let right = ConvexPolygon::try_rect(1.0, 0.0, 2.0, 1.0).unwrap();
    assert_touching(&polygon_distance(&sq, &right), "shared edge");
    assert!(polygons_intersect_sat(&sq, &right) && polygon_distance_bruteforce(&sq, &right) == 0.0);
    let shifted = ConvexPolygon::try_rect(1.0, 0.5, 2.0, 1.5).unwrap();
    assert_touching(&polygon_distance(&sq, &shifted), "shared half edge");
    let corner = ConvexPolygon::try_rect(1.0, 1.0, 2.0, 2.0).unwrap();
    assert_touching(&polygon_distance(&sq, &corner), "shared corner");
    assert!(polygons_intersect_sat(&sq, &corner));
    let gap = ConvexPolygon::try_rect(1.0 + 1e-9, 0.0, 2.0, 1.0).unwrap();
    let o = polygon_distance(&sq, &gap);
    assert!(
        !o.intersecting && (o.distance - 1e-9).abs() < 1e-15,
        "{o:?}"
    );
    // Collinear vertices on an edge, and a degenerate "polygon" of collinear and repeated points (a segment).
    let col = ConvexPolygon::try_new(vec![
        v2(3.0, 0.0),
        v2(4.0, 0.0),
        v2(5.0, 0.0),
        v2(5.0, 1.0),
        v2(3.0, 1.0),
    ])
    .unwrap();
    assert_eq!(polygon_distance(&sq, &col).distance, 2.0);
    let flat = [
        v2(3.0, 0.0),
        v2(4.0, 0.0),
        v2(4.0, 0.0),
        v2(5.0, 0.0),
        v2(3.0, 0.0),
    ];
    let o = gjk(&Rounded::new(Shape::Polygon(&flat), 0.0), &s);
    assert_eq!(o.distance, 2.0);
    let o = gjk(
        &Rounded::new(Shape::Polygon(&flat), 0.0),
        &Rounded::capsule(v2(3.5, 1.0), v2(3.5, 3.0), 1.0),
    );
    assert_touching(&o, "flat polygon vs capsule");
    // Coincident points, coincident segments, the empty polygon.
    assert_touching(&gjk(&Rounded::point(p), &Rounded::point(p)), "same point");
    let seg = Rounded::capsule(v2(0.0, 0.0), v2(1.0, 1.0), 0.0);
    assert_touching(&gjk(&seg, &seg), "same segment");
    let empty: [Vec2; 0] = [];
    let o = gjk(
        &Rounded::new(Shape::Polygon(&empty), 0.0),
        &Rounded::point(v2(3.0, 4.0)),
    );
    assert_eq!(o.distance, 5.0);
    // Negative / NaN radii act as 0; NaN coordinates terminate without panicking.
    assert_eq!(gjk(&Rounded::disc(p, -1.0), &s).distance, 1.5);
    assert_eq!(gjk(&Rounded::disc(p, f64::NAN), &s).distance, 1.5);
    let o = gjk(&Rounded::point(v2(f64::NAN, 1.0)), &s);
    assert!(o.iterations <= 1 + 4 + 16);
}

fn scaled(p: &ConvexPolygon, s: f64) -> Vec<Vec2> {
    p.vertices().iter().map(|&v| v * s).collect()
}

#[test]
fn scale_invariance() {
    let pairs = random_pairs(1234, 400);
    let mut max_rel = [0.0f64; 2];
    for (a, b) in &pairs {
        let base = polygon_distance(a, b);
        for (k, s) in [1e-9, 1e6].into_iter().enumerate() {
            // Coordinates up to ~5e6 exceed ConvexPolygon's ±1e6 check, so go through Shape::Polygon directly.
            let (va, vb) = (scaled(a, s), scaled(b, s));
            let o = gjk(
                &Rounded::new(Shape::Polygon(&va), 0.0),
                &Rounded::new(Shape::Polygon(&vb), 0.0),
            );
            assert_eq!(
                o.intersecting, base.intersecting,
                "scale {s}: {o:?} vs {base:?}"
            );
            let rel = (o.distance / s - base.distance).abs() / base.distance.max(1e-300);
            if !base.intersecting {
                max_rel[k] = max_rel[k].max(rel);
                assert!(rel <= 1e-9, "scale {s}: relative error {rel:e}");
                assert!(((o.witness_a - o.witness_b).norm() - o.distance).abs() <= 1e-12 * s);
            } else {
                assert_eq!(o.distance, 0.0);
            }
        }
    }
    eprintln!(
        "scale 1e-9: max relative error {:e}; scale 1e6: {:e}",
        max_rel[0], max_rel[1]
    );
    // Far from the origin: unit shapes translated by 1e6 − 10.
    let t = v2(1e6 - 10.0, -1e6 + 10.0);
    for (a, b) in pairs.iter().take(100) {
        let base = polygon_distance(a, b);
        let o = polygon_distance(&a.translated(t), &b.translated(t));
        assert!(
            (o.distance - base.distance).abs() <= 1e-8,
            "{o:?} vs {base:?}"
        );
    }
}

/// Regular n-gons (up to 64 vertices, nearly parallel neighbouring edges) and almost parallel rectangles.
#[test]
fn many_vertices_and_near_parallel_edges() {
    let mut rng = SplitMix64::new(99);
    let ngon = |n: usize, c: Vec2, r: f64, phase: f64| {
        let t = |k: usize| phase + k as f64 * TAU / n as f64;
        ConvexPolygon::try_new(
            (0..n)
                .map(|k| c + v2(r * cos(t(k)), r * sin(t(k))))
                .collect(),
        )
        .unwrap()
    };
    let (mut max_err, mut max_iter, mut max_ratio) = (0.0f64, 0u32, 0.0f64);
    for _ in 0..500 {
        let (na, nb) = (rng.int(3, 64), rng.int(3, 64));
        let a = ngon(
            na,
            v2(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)),
            rng.range(0.3, 2.0),
            rng.range(0.0, TAU),
        );
        let b = ngon(
            nb,
            v2(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)),
            rng.range(0.3, 2.0),
            rng.range(0.0, TAU),
        );
        let o = polygon_distance(&a, &b);
        let err = (o.distance - polygon_distance_bruteforce(&a, &b)).abs();
        max_err = max_err.max(err);
        assert!(err <= 1e-12, "n-gons {na}/{nb}: err {err:e}");
        assert_eq!(o.intersecting, polygons_intersect_sat(&a, &b));
        assert!(o.iterations <= (na + nb) as u32);
        max_iter = max_iter.max(o.iterations);
        max_ratio = max_ratio.max(o.iterations as f64 / (na + nb) as f64);
    }
    // Rectangles whose facing edges differ in direction by 1e-12…1e-3 rad.
    let base = ConvexPolygon::try_rect(-1.0, -0.5, 1.0, 0.5).unwrap();
    for k in 0..200 {
        let tilt =
            10f64.powf(-3.0 - 9.0 * (k as f64 / 199.0)) * if k % 2 == 0 { 1.0 } else { -1.0 };
        let other = base.transformed(rng.range(-0.5, 0.5), 1.0 + rng.range(1e-6, 0.5), tilt);
        let o = polygon_distance(&base, &other);
        let err = (o.distance - polygon_distance_bruteforce(&base, &other)).abs();
        max_err = max_err.max(err);
        assert!(err <= 1e-12, "tilt {tilt:e}: err {err:e}");
        assert!(o.iterations <= 8);
    }
    eprintln!(
        "n-gons and tilted rectangles: max |Δdistance| {max_err:e}, max iterations {max_iter}, \
         max iterations/(n_A+n_B) {max_ratio:.3}"
    );
}
