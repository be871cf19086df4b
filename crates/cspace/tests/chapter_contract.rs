#![allow(clippy::approx_constant)]
//! Every number of `docs/numbers.md`, computed by the code (run in debug and in release).
use cspace::contact::{applicable_contacts, contact_table, polygon_intersects, ContactKind};
use cspace::inflate::{inflate_chords, inflated_area};
use cspace::jacobian::{body_point_jacobian, det, jacobian2, singular_values};
use cspace::math::{atan, deg, rad, FRAC_PI_2, PI};
use cspace::raster::{rasterize_fast, rasterize_per_cell, Components, TorusGrid};
use cspace::star::{minkowski_bruteforce, same_polygon, star};
use cspace::{polygon::signed_area, presets, v2, Arm, Scene, T2};
use nalgebra::Vector2;

fn micro() -> Scene {
    presets::scene("micro").unwrap()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

// ---- micro-example ----

#[test]
fn micro_five_configurations() {
    let s = micro();
    for (d1, d2, hit) in [
        (0.0, 0.0, true),
        (0.0, 13.0, true),
        (45.0, -90.0, true),
        (0.0, 15.0, false),
    ] {
        assert_eq!(
            s.collides(&T2::from_deg(d1, d2).angles()),
            hit,
            "q = ({d1}°, {d2}°)"
        );
    }
    for d2 in (-180..180).step_by(5) {
        assert!(
            !s.collides(&T2::from_deg(90.0, d2 as f64).angles()),
            "q = (90°, {d2}°) must be free"
        );
    }
    let tip = s.arm.tip(&[rad(45.0), rad(-90.0)]);
    assert!(close(tip.x, 1.4142, 5e-5) && close(tip.y, 0.0, 5e-5));
    // Nearest square point from the elbow at θ1 = 90°: the corner (1.4, 0.1) at 1.664 > L2.
    let elbow = s.arm.joints(&[FRAC_PI_2, 0.0])[1];
    let d = s.obstacles[0].polygon.dist_sq_to_point(elbow).sqrt();
    assert!(close(d, 1.664, 5e-4) && d > s.arm.lengths()[1]);
}

#[test]
fn micro_raster_numbers() {
    let s = micro();
    for bits in [rasterize_per_cell(&s, 0.0), rasterize_fast(&s, 0.0)] {
        let g = TorusGrid::new(360, 360);
        assert_eq!(bits.row_count(180), 29, "θ1 = 0° row");
        let row: Vec<i64> = (0..360)
            .filter(|&j| bits.get(180, j))
            .map(|j| j as i64 - 180)
            .collect();
        assert_eq!((row[0], *row.last().unwrap()), (-14, 14));
        assert_eq!(bits.row_count(180 + 49), 1);
        assert_eq!(bits.row_count(180 - 49), 1);
        assert_eq!(bits.row_count(180 + 50), 0);
        assert_eq!(bits.row_count(180 - 50), 0);
        let rows: Vec<i64> = (0..360)
            .filter(|&i| bits.row_count(i) > 0)
            .map(|i| i as i64 - 180)
            .collect();
        assert_eq!((rows[0], *rows.last().unwrap()), (-49, 49));
        assert_eq!(bits.count(), 2015);
        assert!(close(bits.percent(), 1.55, 0.005));
        let mut c = Components::new();
        assert_eq!(c.compute(&bits, true, true, true).count(), 1);
        assert!(!bits.touches_seam());
        assert!((g.theta1(180)).abs() == 0.0);
        // Link 1 never touches the square.
        let link1 = Arm::try_new(vec![1.0, 1e-9], 0.0).unwrap();
        let only1 = Scene {
            arm: link1,
            ..s.clone()
        };
        assert_eq!(rasterize_per_cell(&only1, 0.0).count(), 0);
    }
}

#[test]
fn micro_half_width_by_bisection() {
    // Bisect the exact segment test along θ1 = 0 between 14° (hit) and 15° (free).
    let s = micro();
    let (mut lo, mut hi) = (rad(14.0), rad(15.0));
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if s.collides(&[0.0, mid]) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    assert!(close(lo, atan(0.25), 1e-9), "{lo} vs atan(1/4)");
    assert!(close(lo, 0.2450, 5e-5) && close(deg(lo), 14.04, 5e-3));
}

#[test]
fn micro_analytic_theta1_extent() {
    // 2.8 cos θ1 + 0.2 sin θ1 = 1.97, by bisection on [0, π/2].
    let f = |t: f64| 2.8 * t.cos() + 0.2 * t.sin() - 1.97;
    let (mut lo, mut hi) = (0.0, FRAC_PI_2);
    for _ in 0..80 {
        let m = 0.5 * (lo + hi);
        if f(m) >= 0.0 {
            lo = m
        } else {
            hi = m
        }
    }
    assert!(close(lo, 0.864, 5e-4) && close(deg(lo), 49.5, 0.05), "{lo}");
}

// ---- Jacobian ----

#[test]
fn jacobian_choset_example() {
    let arm = Arm::choset();
    let j = jacobian2(&arm, [PI / 4.0, PI / 2.0]);
    let s = 2f64.sqrt();
    let want = [[-s, -s / 2.0], [0.0, -s / 2.0]];
    for r in 0..2 {
        for c in 0..2 {
            assert!(
                close(j[(r, c)], want[r][c], 1e-12),
                "J[{r}][{c}] = {}",
                j[(r, c)]
            );
        }
    }
    assert!(close(det(&j), 1.0, 1e-12));
    let xdot = j * Vector2::new(1.0, 0.0);
    assert!(close(xdot.x, -1.4142, 5e-5) && close(xdot.x, -s, 1e-12) && close(xdot.y, 0.0, 1e-12));
}

#[test]
fn jacobian_ellipse_at_ten_degrees() {
    let arm = Arm::choset();
    for t1 in [-170.0, -45.0, 0.0, 33.0, 120.0] {
        let j = jacobian2(&arm, [rad(t1), rad(10.0)]);
        let (s1, s2) = singular_values(&j);
        assert!(
            close(s1, 2.228, 5e-4) && close(s2, 0.078, 5e-4),
            "{s1} {s2}"
        );
        assert!(close(s1 / s2, 28.6, 0.05));
        assert!(close(s1 * s2, rad(10.0).sin(), 1e-12) && close(s1 * s2, 0.1736, 5e-5));
        assert!(close(s1 * s1 + s2 * s2, 4.9696, 5e-5));
    }
}

#[test]
fn body_point_jacobian_has_rank_two() {
    for k in 0..100 {
        let t = k as f64 * 0.0731;
        let j = body_point_jacobian(Vector2::new(0.3, -0.7), t);
        let minor = j[(0, 0)] * j[(1, 1)] - j[(0, 1)] * j[(1, 0)];
        assert!(minor.abs() > 0.5, "rank 2");
    }
}

// ---- inflation ----

#[test]
fn inflation_of_the_unit_square() {
    let (sq, r, [n32, n720]) = presets::inflate();
    assert!(close(inflated_area(&sq, r), 3.7854, 5e-5));
    assert!(close(inflated_area(&sq, r), 1.0 + 2.0 + PI * 0.25, 1e-12));
    let a32 = signed_area(&inflate_chords(&sq, r, n32));
    let a720 = signed_area(&inflate_chords(&sq, r, n720));
    assert!(close(a32, 3.7804, 5e-5), "{a32}");
    assert!(close(a720, 3.7854, 5e-5), "{a720}");
    assert!(a32 < a720 && a720 < inflated_area(&sq, r));
    assert_eq!(
        inflate_chords(&sq, r, n32).len(),
        4 * 9,
        "8 chords per corner"
    );
}

// ---- contacts F.7 ----

#[test]
fn contact_table_f7() {
    let (robot, obs, theta, qa, qb) = presets::contacts_f7();
    let kinds = applicable_contacts(&robot, theta, &obs);
    assert_eq!(kinds.len(), 7);
    assert_eq!(
        kinds
            .iter()
            .filter(|k| matches!(k, ContactKind::A { .. }))
            .count(),
        3
    );
    let want = [
        ("E1R, o4", -0.658, -0.575),
        ("E2R, o1", -0.565, -0.233),
        ("E3R, o2", -1.236, -1.715),
        ("E1W, r3", -0.800, -0.800),
        ("E2W, r1", -1.200, -1.700),
        ("E3W, r1", -0.700, -0.700),
        ("E4W, r2", -0.400, 0.100),
    ];
    let ta = contact_table(&robot, (qa.x, qa.y, theta), &obs);
    let tb = contact_table(&robot, (qb.x, qb.y, theta), &obs);
    for (k, (label, va, vb)) in want.iter().enumerate() {
        assert_eq!(ta[k].kind.label(), *label);
        assert!(
            close(ta[k].value, *va, 5e-4),
            "{label} at qa: {}",
            ta[k].value
        );
        assert!(
            close(tb[k].value, *vb, 5e-4),
            "{label} at qb: {}",
            tb[k].value
        );
    }
    assert!(polygon_intersects(&robot, (qa.x, qa.y, theta), &obs));
    assert!(!polygon_intersects(&robot, (qb.x, qb.y, theta), &obs));
    let violated: Vec<_> = tb.iter().filter(|c| c.value > 0.0).collect();
    assert_eq!(violated.len(), 1);
    assert_eq!(violated[0].kind.label(), "E4W, r2");
    assert!(close(violated[0].value, 0.1, 1e-12), "separation 0.1");
}

// ---- star ----

#[test]
fn star_preset() {
    let (robot, obs, [t0, t30], slices) = presets::star();
    let s = star(&robot, rad(t0), &obs);
    let angles: Vec<f64> = s
        .merged
        .iter()
        .map(|e| (deg(e.angle) * 1e6).round() / 1e6)
        .collect();
    assert_eq!(angles, vec![0.0, 0.0, 90.0, 90.0, 180.0, 225.0, 270.0]);
    let pts = [
        (2.0, 0.8),
        (2.0, 1.0),
        (2.0, 2.0),
        (1.8, 2.0),
        (0.8, 2.0),
        (0.8, 1.0),
        (1.0, 0.8),
    ];
    assert_eq!(s.emitted.len(), 7);
    for (p, w) in s.emitted.iter().zip(pts) {
        assert!((p - v2(w.0, w.1)).amax() < 1e-12, "{p:?} vs {w:?}");
    }
    let want = cspace::ConvexPolygon::try_new(vec![
        v2(1.0, 0.8),
        v2(2.0, 0.8),
        v2(2.0, 2.0),
        v2(0.8, 2.0),
        v2(0.8, 1.0),
    ])
    .unwrap();
    assert!(same_polygon(&s.polygon, &want, 1e-12));
    assert!(close(s.polygon.area(), 1.42, 1e-12));
    assert_eq!(star(&robot, rad(t30), &obs).polygon.len(), 7);
    assert!(same_polygon(
        &s.polygon,
        &minkowski_bruteforce(&robot, 0.0, &obs).unwrap(),
        1e-12
    ));
    assert_eq!(cspace::star::se2_slices(&robot, &obs, slices).len(), 24);
}

// ---- the lab ----

fn lab_numbers(s: &Scene) -> (usize, f64, usize, usize, Option<u32>, Option<u32>) {
    let bits = rasterize_fast(s, 0.0);
    let mut qo = Components::new();
    let mut free = Components::new();
    qo.compute(&bits, true, true, true);
    free.compute(&bits, false, true, true);
    let g = TorusGrid::new(s.n1, s.n2);
    let q = s.query.unwrap();
    let (si, sj) = g.nearest_cell(q.start);
    let (gi, gj) = g.nearest_cell(q.goal);
    (
        qo.count(),
        bits.percent(),
        free.count(),
        bits.count(),
        free.label_at(si, sj),
        free.label_at(gi, gj),
    )
}

#[test]
fn lab_numbers_hold() {
    let s = presets::scene("lab").unwrap();
    let (qo, pct, free, _, start, goal) = lab_numbers(&s);
    assert_eq!(qo, 3);
    assert!(close(pct, 33.5, 0.05), "{pct}");
    assert_eq!(free, 2);
    assert!(start.is_some() && goal.is_some() && start != goal);
    // Bands: link 1 alone hits the block for θ1 ∈ [8°, 47°] and the clamp for [118°, 152°].
    let bits = rasterize_per_cell(&s, 0.0);
    assert_eq!(bits, rasterize_fast(&s, 0.0));
    let full: Vec<i64> = (0..360)
        .filter(|&i| bits.row_count(i) == 360)
        .map(|i| i as i64 - 180)
        .collect();
    let expect: Vec<i64> = (8..=47).chain(118..=152).collect();
    assert_eq!(full, expect);
    // Without the clamp, Qfree is one component.
    let mut no_clamp = s.clone();
    no_clamp.obstacles.retain(|o| o.name != "clamp");
    assert_eq!(lab_numbers(&no_clamp).2, 1);
}

/// The Morph's path (numbers.md, "Shortest path on the torus"): start and goal cells joined over free cells,
/// 4-neighbour with both seams glued. Checked against a breadth-first search written here over explicit
/// neighbour lists, and the path itself walked cell by cell.
#[test]
fn torus_path_numbers_hold() {
    use cspace::raster::readout::query_path;
    use cspace::raster::PathSearch;
    use cspace::scene::Query;
    let moves = |s: &Scene| {
        let bits = rasterize_fast(s, 0.0);
        let mut free = Components::new();
        free.compute(&bits, false, true, true);
        let path = query_path(&bits, &free, s.query, &mut PathSearch::new());
        if let Some(p) = &path {
            let g = TorusGrid::new(s.n1, s.n2);
            let q = s.query.unwrap();
            let ends = (g.nearest_cell(q.start), g.nearest_cell(q.goal));
            assert_eq!(
                (p.cells[0], *p.cells.last().unwrap()),
                ([ends.0 .0, ends.0 .1], [ends.1 .0, ends.1 .1])
            );
            assert!(
                p.cells.iter().all(|c| !bits.get(c[0], c[1])),
                "every cell free"
            );
            assert_eq!(
                Some(p.moves()),
                reference_distance(&bits, p.cells[0], *p.cells.last().unwrap())
            );
        }
        path.map(|p| p.moves())
    };
    let lab = presets::scene("lab").unwrap();
    assert_eq!(moves(&lab), None, "the clamp separates start and goal");
    let mut open = lab.clone();
    open.obstacles.retain(|o| o.name != "clamp");
    assert_eq!(moves(&open), Some(244));
    let at_2deg = |a: f64, b: f64| Scene {
        n1: 180,
        n2: 180,
        query: Some(Query {
            start: T2::from_deg(90.0, a),
            goal: T2::from_deg(-90.0, b),
        }),
        ..open.clone()
    };
    assert_eq!(moves(&at_2deg(58.0, 58.0)), Some(122));
    assert_eq!(moves(&at_2deg(56.0, 56.0)), Some(124));
    assert_eq!(
        moves(&at_2deg(57.0, 57.0)),
        Some(122),
        "57° lies on a boundary: it goes to the cell above, 58°"
    );
}

/// Breadth-first distance over free cells with a queue of explicit neighbour pairs (no shared code with the core).
fn reference_distance(
    bits: &cspace::raster::BitGrid,
    a: [usize; 2],
    b: [usize; 2],
) -> Option<usize> {
    let (n1, n2) = (bits.n1() as i64, bits.n2() as i64);
    let mut dist = vec![usize::MAX; (n1 * n2) as usize];
    let idx = |i: i64, j: i64| (i.rem_euclid(n1) * n2 + j.rem_euclid(n2)) as usize;
    let mut queue = std::collections::VecDeque::from([(a[0] as i64, a[1] as i64)]);
    dist[idx(a[0] as i64, a[1] as i64)] = 0;
    while let Some((i, j)) = queue.pop_front() {
        for (di, dj) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
            let (u, v) = ((i + di).rem_euclid(n1), (j + dj).rem_euclid(n2));
            if !bits.get(u as usize, v as usize) && dist[idx(u, v)] == usize::MAX {
                dist[idx(u, v)] = dist[idx(i, j)] + 1;
                queue.push_back((u, v));
            }
        }
    }
    let d = dist[idx(b[0] as i64, b[1] as i64)];
    (d != usize::MAX).then_some(d)
}

#[test]
fn default_workbench() {
    let s = presets::scene("workbench").unwrap();
    let bits = rasterize_fast(&s, 0.0);
    let mut free = Components::new();
    assert_eq!(free.compute(&bits, false, true, true).count(), 1);
    assert!(
        (0..360).all(|i| bits.row_count(i) < 360),
        "link 1 touches nothing"
    );
    let nearest = s
        .polygons()
        .map(|p| p.dist_sq_to_point(v2(0.0, 0.0)).sqrt())
        .fold(f64::INFINITY, f64::min);
    assert!(close(nearest, 1.12, 5e-3) && nearest > 1.03, "{nearest}");
}

#[test]
fn sizes_quoted() {
    assert_eq!(360 * 360, 129_600);
    assert_eq!(360u64.pow(3), 46_656_000);
}
