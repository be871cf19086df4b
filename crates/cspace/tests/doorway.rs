//! The disc doorway of Choset §3.2.1 (figure 3.5): exact free areas, C-obstacle areas, components, paths and the
//! closing radius, cross-checked against independent brute-force estimates.
use std::time::Instant;

use cspace::doorway::*;
use cspace::math::{point_segment_dist_sq, segment_segment_dist_sq, PI};
use cspace::{v2, ConvexPolygon, Vec2};

const RADII: [f64; 5] = [0.0, 0.11, 0.2, 0.35, 0.5];

/// Independent free test in plain floats: strictly inside the shrunk room, distance > r to the crate and every wall.
struct Brute {
    lo: [f64; 2],
    hi: [f64; 2],
    crate_: Vec<[f64; 4]>,
    walls: Vec<[f64; 4]>,
    r2: f64,
}

fn d2_seg(px: f64, py: f64, s: &[f64; 4]) -> f64 {
    let (ex, ey) = (s[2] - s[0], s[3] - s[1]);
    let l2 = ex * ex + ey * ey;
    let t = if l2 > 0.0 {
        (((px - s[0]) * ex + (py - s[1]) * ey) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (px - s[0] - t * ex, py - s[1] - t * ey);
    dx * dx + dy * dy
}

impl Brute {
    fn new(room: &Room, r: f64) -> Brute {
        let [x0, y0, x1, y1] = room.bounds;
        let v = room.crate_.vertices();
        let crate_ = (0..v.len())
            .map(|i| {
                [
                    v[i].x,
                    v[i].y,
                    v[(i + 1) % v.len()].x,
                    v[(i + 1) % v.len()].y,
                ]
            })
            .collect();
        let walls = room
            .walls
            .iter()
            .map(|(a, b)| [a.x, a.y, b.x, b.y])
            .collect();
        Brute {
            lo: [x0 + r, y0 + r],
            hi: [x1 - r, y1 - r],
            crate_,
            walls,
            r2: r * r,
        }
    }
    fn free(&self, x: f64, y: f64) -> bool {
        if !(x > self.lo[0] && x < self.hi[0] && y > self.lo[1] && y < self.hi[1]) {
            return false;
        }
        let inside = self
            .crate_
            .iter()
            .all(|s| (s[2] - s[0]) * (y - s[1]) - (s[3] - s[1]) * (x - s[0]) >= 0.0);
        if inside {
            return false;
        }
        self.walls
            .iter()
            .chain(&self.crate_)
            .all(|s| d2_seg(x, y, s) > self.r2)
    }
}

/// Stratified Monte-Carlo estimate: one uniformly jittered sample in each cell of an n × m grid of the room (a plain
/// cell-centre count is biased by up to h·L along axis-aligned boundaries), split over two threads.
fn grid_area(room: &Room, r: f64, n: usize, m: usize) -> f64 {
    let [x0, y0, x1, y1] = room.bounds;
    let (dx, dy) = ((x1 - x0) / n as f64, (y1 - y0) / m as f64);
    let brute = Brute::new(room, r);
    let count_rows = |j0: usize, j1: usize| {
        let mut rng = cspace::rng::SplitMix64::new(0x5eed + j0 as u64);
        let mut c = 0usize;
        for j in j0..j1 {
            for i in 0..n {
                let (x, y) = (
                    x0 + (i as f64 + rng.unit()) * dx,
                    y0 + (j as f64 + rng.unit()) * dy,
                );
                if brute.free(x, y) {
                    c += 1;
                }
            }
        }
        c
    };
    let total = std::thread::scope(|s| {
        let h = s.spawn(|| count_rows(0, m / 2));
        let b = count_rows(m / 2, m);
        h.join().unwrap() + b
    });
    total as f64 * dx * dy
}

fn seg_poly_dist(a: Vec2, b: Vec2, poly: &ConvexPolygon) -> f64 {
    if poly.contains(a) || poly.contains(b) {
        return 0.0;
    }
    (0..poly.len())
        .map(|i| segment_segment_dist_sq(a, b, poly.vertex(i), poly.vertex(i + 1)).sqrt())
        .fold(f64::INFINITY, f64::min)
}

/// Asserts every point and segment of the path keeps distance ≥ r − 1e-9 from walls and crate and stays in the
/// shrunk room; returns the smallest clearance seen.
fn check_path(room: &Room, r: f64, path: &Path) -> f64 {
    let [x0, y0, x1, y1] = room.bounds;
    assert_eq!(path.points.first(), Some(&room.start));
    assert_eq!(path.points.last(), Some(&room.goal));
    let mut worst = f64::INFINITY;
    for p in &path.points {
        assert!(
            p.x > x0 + r - 1e-9
                && p.x < x1 - r + 1e-9
                && p.y > y0 + r - 1e-9
                && p.y < y1 - r + 1e-9
        );
    }
    let mut len = 0.0;
    for w in path.points.windows(2) {
        let (a, b) = (w[0], w[1]);
        len += (b - a).norm();
        for &(p, q) in &room.walls {
            let d = segment_segment_dist_sq(a, b, p, q).sqrt();
            worst = worst.min(d);
            assert!(
                d >= r - 1e-9,
                "segment {a:?}-{b:?} at {d} from wall {p:?}-{q:?}, r = {r}"
            );
        }
        let d = seg_poly_dist(a, b, &room.crate_);
        worst = worst.min(d);
        assert!(
            d >= r - 1e-9,
            "segment {a:?}-{b:?} at {d} from the crate, r = {r}"
        );
    }
    assert!((len - path.length).abs() < 1e-12);
    worst
}

fn shrunk_area(room: &Room, r: f64) -> f64 {
    let [x0, y0, x1, y1] = room.bounds;
    ((x1 - x0 - 2.0 * r).max(0.0)) * ((y1 - y0 - 2.0 * r).max(0.0))
}

#[test]
fn point_robot_free_area_is_19_60() {
    let room = Room::preset();
    let a = free_area(&room, 0.0);
    eprintln!("point robot free area {a:.12}");
    assert!((a - 19.60).abs() < 1e-9);
}

#[test]
fn rustys_crate_cobstacle_is_0_7240() {
    let room = Room::preset();
    let a = inflated_area(&room.crate_, RUSTY_RADIUS);
    let closed = 0.4 + 0.11 * 2.6 + PI * 0.11 * 0.11;
    eprintln!("Rusty's crate C-obstacle {a:.6} m² (closed form {closed:.12})");
    assert!((a - 0.7240).abs() < 1e-4);
    assert!((a - closed).abs() < 1e-12);
}

#[test]
fn chord_areas_of_the_unit_square() {
    let sq = ConvexPolygon::try_rect(1.0, 1.0, 2.0, 2.0).unwrap();
    let exact = inflated_area(&sq, 0.5);
    let a32 = inflate_chord_area(&sq, 0.5, 32);
    let a720 = inflate_chord_area(&sq, 0.5, 720);
    eprintln!("square r=0.5: N=32 {a32:.6}, N=720 {a720:.6}, closed form {exact:.6}");
    assert!((a32 - 3.7804).abs() < 1e-4);
    assert!((a720 - 3.7854).abs() < 1e-4);
    assert_eq!(
        inflate_chords(&sq, 0.5, 32).len(),
        4 * 9,
        "8 chords per corner, both arc ends kept"
    );
    let mut last = 0.0;
    for n in [4, 8, 16, 32, 64, 128, 720, 4096] {
        let a = inflate_chord_area(&sq, 0.5, n);
        assert!(a < exact && a > last, "N = {n}: {a}");
        last = a;
    }
    assert_eq!(inflate_chords(&sq, 0.0, 32), sq.vertices().to_vec());
    // Counterclockwise, and every chord vertex lies on the grown boundary.
    let pts = inflate_chords(&sq, 0.5, 64);
    assert!(cspace::polygon::signed_area(&pts) > 0.0);
    for p in pts {
        assert!((sq.dist_sq_to_point(p).sqrt() - 0.5).abs() < 1e-12);
    }
}

#[test]
fn free_area_closed_forms_for_the_preset() {
    let room = Room::preset();
    for r in RADII {
        let a = free_area(&room, r);
        let lens = if 2.0 * r > 0.6 {
            2.0 * r * r * (0.6 / (2.0 * r)).acos() - 0.3 * (4.0 * r * r - 0.36).sqrt()
        } else {
            0.0
        };
        let walls = 2.0 * ((1.7 - r) * 2.0 * r + PI * r * r / 2.0) - lens;
        let expect = shrunk_area(&room, r) - inflated_area(&room.crate_, r) - walls;
        eprintln!("preset r={r:.2}: free area {a:.9} (closed form {expect:.9})");
        assert!((a - expect).abs() < 1e-9);
    }
}

fn crate_positions() -> Vec<(&'static str, Vec2)> {
    vec![
        ("preset", Room::preset().crate_centre()),
        ("free, upper left", v2(1.2, 4.0)),
        ("near the top-left corner", v2(0.5, 4.7)),
        ("on the dividing wall", v2(1.0, 2.6)),
        ("in the doorway", v2(2.0, 2.45)),
        ("half outside the room", v2(3.9, 0.2)),
        ("over the top side", v2(1.2, 4.9)),
    ]
}

#[test]
fn free_area_matches_a_fine_grid() {
    let base = Room::preset();
    let t = Instant::now();
    let mut worst: f64 = 0.0;
    for (name, c) in crate_positions() {
        let room = base.with_crate_at(c);
        for r in RADII {
            let exact = free_area(&room, r);
            let grid = grid_area(&room, r, 2000, 2500);
            eprintln!(
                "crate {name:<22} r={r:.2}: exact {exact:.6}  grid {grid:.6}  diff {:+.2e}",
                exact - grid
            );
            assert!((exact - grid).abs() < 0.01, "{name}, r = {r}");
            worst = worst.max((exact - grid).abs());
        }
    }
    eprintln!("worst |exact − grid| {worst:.2e} m² ({:?})", t.elapsed());
}

#[test]
fn dragging_the_crate() {
    let preset = Room::preset();
    let moved = preset.with_crate_at(v2(1.2, 4.0));
    assert!((moved.crate_centre() - v2(1.2, 4.0)).norm() < 1e-12);
    let on_wall = preset.with_crate_at(v2(1.15, 2.6));
    for r in [0.0, 0.11, 0.2, 0.35] {
        // Overlapping nothing: the free area does not change.
        let (a0, a1) = (free_area(&preset, r), free_area(&moved, r));
        assert!((a0 - a1).abs() < 1e-9, "r = {r}: {a0} vs {a1}");
        // Overlapping a wall capsule: the overlap is removed once, so the area exceeds the sum of parts.
        let walls_union = shrunk_area(&preset, r) - inflated_area(&preset.crate_, r) - a0;
        let parts = shrunk_area(&preset, r) - inflated_area(&preset.crate_, r) - walls_union;
        let a2 = free_area(&on_wall, r);
        let overlap = a2 - parts;
        // The overlap, independently: cells blocked by both the grown crate and a wall capsule.
        // Window [0, 2.4] × [1.6, 3.6] holds the grown crate; 0.002 m cells.
        let (n, m) = (1200, 1000);
        let (dx, dy) = (2.4 / n as f64, 2.0 / m as f64);
        let mut both = 0usize;
        for j in 0..m {
            for i in 0..n {
                let p = v2((i as f64 + 0.5) * dx, 1.6 + (j as f64 + 0.5) * dy);
                let in_room = p.x > r && p.x < 4.0 - r && p.y > r && p.y < 5.0 - r;
                let in_crate = in_room && on_wall.crate_.dist_sq_to_point(p) <= r * r;
                let in_wall = on_wall
                    .walls
                    .iter()
                    .any(|&(a, b)| point_segment_dist_sq(p, a, b) <= r * r);
                if in_crate && in_wall {
                    both += 1;
                }
            }
        }
        let grid_overlap = both as f64 * dx * dy;
        eprintln!(
            "r={r:.2}: preset {a0:.6}, moved {a1:.6}, on the wall {a2:.6} = parts {parts:.6} + overlap {overlap:.6} (grid {grid_overlap:.6})"
        );
        if r > 0.0 {
            assert!(a2 > parts + 1e-3);
        } else {
            assert!(
                (a2 - parts).abs() < 1e-9,
                "a zero-width wall overlaps nothing"
            );
        }
        assert!((overlap - grid_overlap).abs() < 2e-3);
    }
}

#[test]
fn components_1_1_2() {
    let room = Room::preset();
    let mut counts = Vec::new();
    for r in [0.0, 0.11, 0.35] {
        let c = free_components(&room, r, 0.02);
        eprintln!(
            "r={r:.2}: {} components, sizes {:?} ({}×{} nodes)",
            c.count,
            c.sizes(),
            c.nx,
            c.ny
        );
        counts.push(c.count);
        if c.count == 2 {
            assert_ne!(c.label_at(room.start), c.label_at(room.goal));
            assert!(c.label_at(room.start) > 0 && c.label_at(room.goal) > 0);
        } else {
            assert_eq!(c.label_at(room.start), c.label_at(room.goal));
        }
    }
    assert_eq!(counts, vec![1, 1, 2]);
    // The lattice agrees with the exact criterion on both sides of the closing radius.
    for r in [0.25, 0.28, 0.29, 0.299, 0.3, 0.301, 0.32] {
        let c = free_components(&room, r, 0.02);
        let same = c.label_at(room.start) == c.label_at(room.goal);
        assert_eq!(same, r < 0.3, "r = {r}");
    }
}

#[test]
fn closing_radius_is_0_30() {
    let room = Room::preset();
    let c = closing_radius(&room, 1e-6);
    eprintln!(
        "closing radius {c:.12} (doorway gap {:.12})",
        doorway_gap(&room)
    );
    assert!((c - 0.30).abs() < 1e-6);
    assert!((doorway_gap(&room) - 0.6).abs() < 1e-12);
    // The crate dragged above the doorway: the passage is the 0.25 m slot between wall and crate.
    let slot = room.with_crate_at(v2(2.0, 3.0));
    let c2 = closing_radius(&slot, 1e-6);
    eprintln!("crate above the doorway: closing radius {c2:.9}");
    assert!((c2 - 0.125).abs() < 1e-6);
    assert!(shortest_path(&slot, 0.12).is_some() && shortest_path(&slot, 0.13).is_none());
    // The crate plugging the doorway: closed for every radius.
    let plug = room.with_crate_at(v2(2.0, 2.5));
    assert_eq!(closing_radius(&plug, 1e-6), 0.0);
    assert!(shortest_path(&plug, 0.0).is_none());
    // A start in collision closes at its own clearance.
    let mut near = room.clone();
    near.set_start(v2(1.0, 2.4));
    let c3 = closing_radius(&near, 1e-6);
    assert!((c3 - 0.1).abs() < 1e-9, "{c3}");
}

#[test]
fn paths_and_their_clearance() {
    let room = Room::preset();
    // Lengths of the true geodesic (tangent segments and arcs), from an independent tangent construction.
    let geodesic = [
        (0.25, 3.6065426445),
        (0.29, 3.6276422347),
        (0.299, 3.6385033590),
    ];
    let mut last = 0.0;
    for r in [0.0, 0.05, 0.11, 0.2, 0.25, 0.29, 0.299] {
        let t = Instant::now();
        let p = shortest_path(&room, r).unwrap_or_else(|| panic!("no path at r = {r}"));
        let el = t.elapsed();
        let worst = check_path(&room, r, &p);
        eprintln!(
            "r={r:.3}: path length {:.6} m, {} points, min clearance {worst:.9} ({el:?})",
            p.length,
            p.points.len()
        );
        if r <= 0.2 {
            assert_eq!(
                p.points.len(),
                2,
                "the straight line clears everything up to r ≈ 0.222"
            );
            assert!((p.length - 13f64.sqrt()).abs() < 1e-12);
        }
        if let Some(&(_, g)) = geodesic.iter().find(|(rr, _)| *rr == r) {
            eprintln!("          geodesic {g:.6}, excess {:.2e}", p.length - g);
            assert!(p.length >= g - 1e-9 && p.length - g < 1e-3);
        }
        assert!(p.length >= last - 1e-12);
        last = p.length;
    }
    for r in [0.31, 0.35, 0.5] {
        assert!(shortest_path(&room, r).is_none(), "r = {r}");
    }
    // Paths stay valid wherever the crate is dragged.
    for (name, c) in crate_positions() {
        let moved = room.with_crate_at(c);
        for r in [0.0, 0.05, 0.11, 0.2] {
            if let Some(p) = shortest_path(&moved, r) {
                check_path(&moved, r, &p);
            } else {
                eprintln!("crate {name}, r={r}: no path");
            }
        }
    }
}

#[test]
fn readout_numbers_and_timing() {
    let room = Room::preset();
    for r in [0.0, RUSTY_RADIUS, 0.2, 0.29, DEFAULT_RADIUS, 0.5] {
        let ro = readout(&room, r);
        eprintln!("{ro:?}");
        assert!((ro.clearance_per_side - (0.6 - 2.0 * r) / 2.0).abs() < 1e-12);
        assert_eq!(ro.path_exists, r < 0.3);
        assert_eq!(ro.path_exists, ro.path_length.is_some());
        assert!(ro.crate_chord_area < ro.crate_cobstacle_area || r == 0.0);
        assert_eq!(Ok(ro), try_readout(&room, r));
    }
    let n = if cfg!(debug_assertions) { 3 } else { 50 };
    let t = Instant::now();
    for k in 0..n {
        let _ = readout(&room, 0.5 * k as f64 / n as f64);
    }
    let per = t.elapsed() / n;
    eprintln!(
        "readout: {per:?} per call (debug assertions {})",
        if cfg!(debug_assertions) { "on" } else { "off" }
    );
    if !cfg!(debug_assertions) {
        assert!(per.as_secs_f64() < 0.020);
    }
}

#[test]
fn bad_inputs() {
    let room = Room::preset();
    for r in [f64::NAN, -0.1, f64::INFINITY, f64::NEG_INFINITY, 2.5, 1e300] {
        let e = try_readout(&room, r).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("radius must be a finite number between 0 and 2 m"),
            "{e}"
        );
        let ro = readout(&room, r);
        assert!(ro.free_area.is_finite() && ro.free_area >= 0.0);
    }
    assert_eq!(readout(&room, f64::NAN), readout(&room, 0.0));
    assert_eq!(free_area(&room, 1e300), 0.0);
    assert_eq!(free_components(&room, 3.0, 0.02).count, 0);
    let _ = free_components(&room, 0.1, f64::NAN);
    let _ = free_components(&room, 0.1, -1.0);
    let fine = free_components(&room, 1.9, 1e-9);
    assert!(fine.nx * fine.ny <= MAX_GRID_NODES);
    assert!(try_readout(&room, 2.0).is_ok());
    let mut bad = room.clone();
    bad.bounds = [0.0, 0.0, -1.0, 5.0];
    assert!(matches!(try_readout(&bad, 0.1), Err(DoorwayError::Room(_))));
    let _ = readout(&bad, 0.1);
    bad.bounds = [f64::NAN, 0.0, 4.0, 5.0];
    let _ = readout(&bad, 0.1);
    let mut nan_start = room.clone();
    nan_start.set_start(v2(f64::NAN, 1.0));
    assert!(shortest_path(&nan_start, 0.1).is_none());
    let _ = readout(&nan_start, 0.1);
    let _ = room.with_crate_at(v2(f64::NAN, 0.0));
    // Degenerate walls (a point) and no walls at all.
    let mut odd = room.clone();
    odd.walls.push((v2(3.0, 1.0), v2(3.0, 1.0)));
    let a = free_area(&odd, 0.2);
    assert!((free_area(&room, 0.2) - a - PI * 0.04).abs() < 1e-9);
    odd.walls.clear();
    assert!(readout(&odd, 0.35).path_exists);
}

#[test]
fn near_the_closing_radius() {
    let room = Room::preset();
    for r in [0.2995, 0.2999, 0.29999, 0.299999, 0.3, 0.300001] {
        let t = Instant::now();
        let ro = readout(&room, r);
        let el = t.elapsed();
        if let Some(p) = shortest_path(&room, r) {
            check_path(&room, r, &p);
        }
        eprintln!(
            "r={r}: path_exists {}, path_length {:?}, components {} ({el:?})",
            ro.path_exists, ro.path_length, ro.free_components
        );
        assert_eq!(ro.path_exists, r < 0.3);
    }
}

#[test]
fn seeded_sweep_of_crate_positions_and_radii() {
    let base = Room::preset();
    let mut rng = cspace::rng::SplitMix64::new(7);
    let mut worst: f64 = 0.0;
    for _ in 0..40 {
        let c = v2(rng.range(-0.5, 4.5), rng.range(-0.5, 5.5));
        let r = rng.range(0.0, 0.6);
        let room = base.with_crate_at(c);
        let exact = free_area(&room, r);
        let grid = grid_area(&room, r, 800, 1000);
        worst = worst.max((exact - grid).abs());
        assert!(
            (exact - grid).abs() < 0.02,
            "crate at {c:?}, r = {r}: exact {exact}, grid {grid}"
        );
        let ro = readout(&room, r);
        assert_eq!(ro.path_exists, r < ro.closing_radius);
        if let Some(p) = shortest_path(&room, r) {
            check_path(&room, r, &p);
        }
        let comps = free_components(&room, r, 0.02);
        // Away from the closing radius the lattice and the exact criterion agree.
        if (r - ro.closing_radius).abs() > 0.02
            && comps.label_at(room.start) > 0
            && comps.label_at(room.goal) > 0
        {
            assert_eq!(
                comps.label_at(room.start) == comps.label_at(room.goal),
                ro.path_exists,
                "crate {c:?} r {r}"
            );
        }
    }
    eprintln!("sweep: worst |exact − jittered grid(800×1000)| {worst:.2e} m²");
}

#[test]
fn coincident_boundaries() {
    let base = Room::preset();
    let rect = |x0, y0, x1, y1| base.with_crate(ConvexPolygon::try_rect(x0, y0, x1, y1).unwrap());
    let cases = [
        ("crate sitting on the wall", rect(1.0, 2.5, 1.5, 3.0)),
        ("crate corner at the wall end", rect(1.7, 2.5, 2.0, 2.9)),
        ("crate flush with the left side", rect(0.0, 1.0, 0.5, 1.5)),
        ("crate 1 m from the left side", rect(1.0, 0.5, 1.3, 1.0)),
        ("crate filling the doorway", rect(1.7, 2.4, 2.3, 2.6)),
    ];
    for (name, room) in cases {
        for r in [0.0, 0.1, 0.25, 0.5] {
            let exact = free_area(&room, r);
            let grid = grid_area(&room, r, 2000, 2500);
            eprintln!(
                "{name:<32} r={r:.2}: exact {exact:.6} grid {grid:.6} diff {:+.1e}",
                exact - grid
            );
            assert!((exact - grid).abs() < 0.002, "{name}, r = {r}");
        }
    }
}

/// The lattice, computed the slow way (every node tested against every obstacle, as it was before rows and boxes
/// pruned the far ones): the same labels, node for node, for seeded crate positions and radii, r = 0 included.
#[test]
fn the_pruned_lattice_equals_the_exhaustive_one() {
    let mut rng = cspace::rng::SplitMix64::new(44);
    for k in 0..24 {
        let c = v2(rng.range(0.6, 3.4), rng.range(0.5, 4.5));
        let room = Room::preset().with_crate_at(c);
        let r = if k % 6 == 0 {
            0.0
        } else {
            rng.range(0.0, 0.45)
        };
        let fast = free_components(&room, r, READOUT_CELL);
        let slow = exhaustive_components(&room, r, fast.cell, fast.nx, fast.ny);
        assert_eq!(
            (fast.count, &fast.labels),
            (slow.0, &slow.1),
            "crate at {c:?}, r = {r}"
        );
    }
}

/// A crate dragged through the room (and a radius change, a start move, a bad room between): the cache that
/// recomputes only the rows near the crate's old and new places gives the full lattice's labels at every step.
#[test]
fn the_cached_lattice_follows_a_crate_drag_exactly() {
    let mut rng = cspace::rng::SplitMix64::new(45);
    let mut cache = LatticeCache::default();
    let mut r = 0.11;
    for k in 0..40 {
        let c = v2(rng.range(0.4, 3.6), rng.range(0.3, 4.7));
        let mut room = Room::preset().with_crate_at(c);
        if k % 10 == 9 {
            r = rng.range(0.0, 0.45);
        }
        if k % 7 == 3 {
            room.start = v2(rng.range(0.2, 3.8), rng.range(0.2, 4.8));
        }
        if k == 20 {
            let mut bad = room.clone();
            bad.bounds = [1.0, 1.0, 0.0, 0.0];
            assert_eq!(
                cache.components(&bad, r).count,
                0,
                "an invalid room has no lattice"
            );
        }
        let cached = cache.components(&room, r);
        assert_eq!(
            *cached,
            free_components(&room, r, READOUT_CELL),
            "step {k}: crate at {c:?}, r = {r}"
        );
    }
}

/// The reference lattice: free nodes by `is_free`, exact clearances, joins by `is_segment_free`, labels in scan order.
fn exhaustive_components(
    room: &Room,
    r: f64,
    cell: f64,
    nx: usize,
    ny: usize,
) -> (usize, Vec<u32>) {
    let [x0, y0, ..] = room.bounds;
    let at = |i: usize, j: usize| v2(x0 + i as f64 * cell, y0 + j as f64 * cell);
    let clear: Vec<f64> = (0..nx * ny)
        .map(|a| {
            let p = at(a % nx, a / nx);
            if !is_free(room, r, p) {
                return f64::NAN;
            }
            let poly = &room.crate_;
            let edges = (0..poly.len()).map(|i| (poly.vertex(i), poly.vertex(i + 1)));
            let d2 = edges
                .chain(room.walls.iter().copied())
                .map(|(a, b)| point_segment_dist_sq(p, a, b))
                .fold(f64::INFINITY, f64::min);
            if poly.contains(p) {
                0.0
            } else {
                d2.sqrt()
            }
        })
        .collect();
    let mut parent: Vec<usize> = (0..nx * ny).collect();
    fn root(p: &mut [usize], mut a: usize) -> usize {
        while p[a] != a {
            p[a] = p[p[a]];
            a = p[a];
        }
        a
    }
    for a in 0..nx * ny {
        let (i, j) = (a % nx, a / nx);
        for (b, ok) in [(a + 1, i + 1 < nx), (a + nx, j + 1 < ny)] {
            if !ok || clear[a].is_nan() || clear[b].is_nan() {
                continue;
            }
            let m = clear[a].min(clear[b]);
            let (pa, pb) = (at(i, j), at(b % nx, b / nx));
            if m - 0.5 * cell > r * (1.0 + 1e-12) + 1e-12 || is_segment_free(room, r, pa, pb) {
                let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
                parent[ra.max(rb)] = ra.min(rb);
            }
        }
    }
    let (mut labels, mut of_root, mut count) = (vec![0u32; nx * ny], vec![0u32; nx * ny], 0u32);
    for a in 0..nx * ny {
        if clear[a].is_nan() {
            continue;
        }
        let ra = root(&mut parent, a);
        if of_root[ra] == 0 {
            count += 1;
            of_root[ra] = count;
        }
        labels[a] = of_root[ra];
    }
    (count as usize, labels)
}
