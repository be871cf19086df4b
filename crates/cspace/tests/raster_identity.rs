//! The fast rasterizer equals the per-cell oracle bit for bit (docs/numbers.md, "The fast rasterizer"), and run-based components equal a flood fill.
use cspace::math::{cos, sin, PI};
use cspace::raster::{
    cell_angle, components_flood, rasterize_fast, rasterize_per_cell, Components,
};
use cspace::rng::SplitMix64;
use cspace::{presets, v2, Arm, BitGrid, ConvexPolygon, Obstacle, Scene, Vec2};

fn random_convex(rng: &mut SplitMix64, centre: Vec2, size: f64) -> ConvexPolygon {
    rng.convex_polygon(centre, size)
}

fn random_scene(rng: &mut SplitMix64, big: bool) -> Scene {
    let (l1, l2) = (rng.range(0.3, 1.5), rng.range(0.3, 1.5));
    let radius = if rng.unit() < 0.2 {
        0.0
    } else {
        rng.range(0.0, 0.1)
    };
    let reach = l1 + l2;
    let k = rng.int(1, 4);
    let obstacles = (0..k)
        .map(|m| {
            let rho = reach * rng.range(0.0, 1.1);
            let t = rng.range(-PI, PI);
            let size = rng.range(0.03, 0.5);
            Obstacle {
                name: format!("o{m}"),
                polygon: random_convex(rng, v2(rho * cos(t), rho * sin(t)), size),
            }
        })
        .collect();
    let (lo, hi) = if big { (90, 720) } else { (90, 240) };
    let n1 = rng.int(lo, hi);
    let n2 = if rng.unit() < 0.3 {
        n1
    } else {
        rng.int(lo, hi)
    };
    Scene::try_new(
        Arm::try_new(vec![l1, l2], radius).unwrap(),
        obstacles,
        n1,
        n2,
        None,
    )
    .unwrap()
}

fn assert_identical(scene: &Scene, what: &str) {
    let slow = rasterize_per_cell(scene, 0.0);
    let fast = rasterize_fast(scene, 0.0);
    if slow != fast {
        let bad: Vec<(usize, usize)> = (0..scene.n1)
            .flat_map(|i| (0..scene.n2).map(move |j| (i, j)))
            .filter(|&(i, j)| slow.get(i, j) != fast.get(i, j))
            .take(5)
            .collect();
        panic!(
            "{what}: fast != per-cell at {bad:?} (first of them); scene {}",
            scene.to_json()
        );
    }
}

#[test]
fn presets_are_identical() {
    for name in presets::SCENE_PRESETS {
        assert_identical(&presets::scene(name).unwrap(), name);
    }
}

#[test]
fn seeded_random_scenes_are_identical() {
    let mut rng = SplitMix64::new(0x5eed_0001);
    let mut occupied = 0;
    for k in 0..1000 {
        let s = random_scene(&mut rng, k % 10 == 0);
        assert_identical(&s, &format!("random scene {k}"));
        occupied += rasterize_fast(&s, 0.0).count();
    }
    assert!(occupied > 0, "the scenes must hit something");
    eprintln!("1000 random scenes identical; {occupied} occupied cells in all");
}

fn rect(name: &str, r: [f64; 4]) -> Obstacle {
    Obstacle {
        name: name.into(),
        polygon: ConvexPolygon::try_rect(r[0], r[1], r[2], r[3]).unwrap(),
    }
}

fn scene_with(lengths: [f64; 2], radius: f64, obstacles: Vec<Obstacle>, n: usize) -> Scene {
    Scene::try_new(
        Arm::try_new(lengths.to_vec(), radius).unwrap(),
        obstacles,
        n,
        n,
        None,
    )
    .unwrap()
}

/// A scene of one obstacle `t` with links [1, 1] of radius r at n × n.
fn one(polygon: ConvexPolygon, r: f64, n: usize) -> Scene {
    scene_with(
        [1.0, 1.0],
        r,
        vec![Obstacle {
            name: "t".into(),
            polygon,
        }],
        n,
    )
}

/// A triangle, counterclockwise whichever way its vertices came.
fn ccw_triangle(mut vs: Vec<Vec2>) -> ConvexPolygon {
    if cspace::polygon::signed_area(&vs) < 0.0 {
        vs.reverse();
    }
    ConvexPolygon::try_new(vs).unwrap()
}

/// Blocks touching or containing the base, the elbow circle, the reach circle, at link radius r.
fn boundary_cases(r: f64) -> Vec<(String, Scene)> {
    let arm = |b: [f64; 4], n: usize| scene_with([1.0, 1.0], r, vec![rect("b", b)], n);
    vec![
        (
            format!("touching the base r={r}"),
            arm([0.0, 0.0, 0.3, 0.3], 360),
        ),
        (
            format!("containing the base r={r}"),
            arm([-0.1, -0.1, 0.1, 0.1], 360),
        ),
        (
            format!("containing the elbow circle r={r}"),
            arm([-1.5, -1.5, 1.5, 1.5], 180),
        ),
        (
            format!("tangent to the reach circle r={r}"),
            arm([2.0 + r, -0.2, 2.4, 0.2], 360),
        ),
        (
            format!("tangent inside the reach r={r}"),
            arm([-0.2, 2.0 + r, 0.2, 2.5], 360),
        ),
        (
            format!("edge at elbow radius r={r}"),
            arm([1.0 + r, -0.3, 1.3, 0.3], 360),
        ),
    ]
}

/// A vertex exactly on a cell-centre ray from the base, and from an elbow, at link radius r.
fn cell_ray_cases(r: f64) -> Vec<(String, Scene)> {
    let mut cases = Vec::new();
    for n in [90usize, 360, 720] {
        let t = cell_angle(n, n / 2 + n / 36);
        let v = v2(1.5 * cos(t), 1.5 * sin(t));
        let tri = ConvexPolygon::try_new(vec![v, v + v2(0.3, 0.05), v + v2(0.1, 0.3)]).unwrap();
        cases.push((format!("vertex on a cell ray n={n} r={r}"), one(tri, r, n)));
        let e = v2(cos(cell_angle(n, n / 2)), sin(cell_angle(n, n / 2)));
        let t2 = cell_angle(n, n / 2 + n / 24);
        let w = e + v2(0.7 * cos(t2), 0.7 * sin(t2));
        let tri2 = ConvexPolygon::try_new(vec![w, w + v2(0.2, 0.0), w + v2(0.0, 0.2)]).unwrap();
        cases.push((
            format!("vertex on an elbow cell ray n={n} r={r}"),
            one(tri2, r, n),
        ));
    }
    cases
}

/// A polygon whose extreme vertex sits exactly on a cell-centre ray (from the base, and from an elbow), so the
/// closed-form interval ends exactly at a cell centre: only the exact tie-break keeps the engines equal.
fn extreme_vertex_cases() -> Vec<(String, Scene)> {
    let mut cases = Vec::new();
    for n in [90usize, 180, 360, 720, 1440] {
        for k in [1usize, 7, 13, 29] {
            let t = cell_angle(n, n / 2 + k);
            let u = v2(cos(t), sin(t));
            let at = |a: f64, rho: f64| v2(cos(t + a), sin(t + a)) * rho;
            for (rho, side) in [(0.9, 1.0), (0.6, -1.0), (1.7, 1.0)] {
                let tri = ccw_triangle(vec![
                    u * rho,
                    at(side * 0.4, rho + 0.15),
                    at(side * 0.2, rho + 0.3),
                ]);
                cases.push((
                    format!("extreme vertex on base ray n={n} k={k} rho={rho}"),
                    one(tri, 0.0, n),
                ));
            }
            // From the elbow of row n/2 (θ1 = 0, elbow (1, 0)): link 2's heading equals θ2.
            let e = v2(1.0, 0.0);
            let tri = ccw_triangle(vec![e + u * 0.7, e + at(0.3, 0.9), e + at(0.15, 1.0)]);
            cases.push((
                format!("extreme vertex on elbow ray n={n} k={k}"),
                one(tri, 0.0, n),
            ));
        }
    }
    cases
}

#[test]
fn adversarial_scenes_are_identical() {
    let mut cases: Vec<(String, Scene)> = Vec::new();
    for r in [0.0, 0.03] {
        cases.extend(boundary_cases(r));
        cases.extend(cell_ray_cases(r));
    }
    cases.extend(extreme_vertex_cases());
    let at = |name: &str, n1: usize, n2: usize| Scene {
        n1,
        n2,
        ..presets::scene(name).unwrap()
    };
    cases.push(("micro at 1440".into(), at("micro", 1440, 1440)));
    cases.push(("lab at 90 x 720".into(), at("lab", 90, 720)));
    assert_eq!(
        cases.len(),
        2 * (6 + 6) + 5 * 4 * 4 + 2,
        "every case is run"
    );
    for (what, s) in &cases {
        assert_identical(s, what);
    }
}

#[test]
fn thickened_rasters_are_identical() {
    for t in [0.0, 0.01, 0.05, 0.1] {
        let s = presets::scene("lab").unwrap();
        let slow = rasterize_per_cell(&s, t);
        let fast = cspace::raster::Rasterizer::new(360, 360)
            .rasterize(&s, t, cspace::raster::Engine::Fast)
            .clone();
        assert_eq!(slow, fast, "thicken {t}");
    }
}

#[test]
fn incremental_update_equals_full_raster() {
    let mut s = presets::scene("lab").unwrap();
    let mut r = cspace::raster::Rasterizer::new(360, 360);
    r.rasterize(&s, 0.0, cspace::raster::Engine::Fast);
    for step in 0..20 {
        let c = v2(0.3 + 0.05 * step as f64, 0.1 + 0.04 * step as f64);
        assert!(s.move_obstacle_to(0, c));
        let inc = r
            .update_obstacle(&s, 0.0, cspace::raster::Engine::Fast, 0)
            .clone();
        assert_eq!(
            inc,
            rasterize_per_cell(&s, 0.0),
            "after moving the block to {c:?}"
        );
    }
}

#[test]
fn run_components_equal_flood_fill() {
    let mut rng = SplitMix64::new(42);
    let mut comps = Components::new();
    for k in 0..300 {
        let (n1, n2) = (rng.int(8, 80), rng.int(8, 80));
        let density = rng.range(0.05, 0.7);
        let mut g = BitGrid::new(n1, n2);
        for i in 0..n1 {
            for j in 0..n2 {
                g.set(i, j, rng.unit() < density);
            }
        }
        for occupied in [true, false] {
            for (w1, w2) in [(true, true), (false, false), (true, false), (false, true)] {
                let (count, labels) = components_flood(&g, occupied, w1, w2);
                comps.compute(&g, occupied, w1, w2);
                assert_eq!(
                    comps.count(),
                    count,
                    "grid {k} occupied={occupied} wrap=({w1},{w2})"
                );
                // Same partition, and the same numbering (both in row-major order of first appearance).
                assert_eq!(comps.cell_labels(), labels, "grid {k}");
                let total: u32 = comps.sizes().iter().sum();
                assert_eq!(total as usize, labels.iter().filter(|&&l| l >= 0).count());
            }
        }
    }
    // And on every preset's raster.
    for name in presets::SCENE_PRESETS {
        let bits = rasterize_fast(&presets::scene(name).unwrap(), 0.0);
        for occupied in [true, false] {
            assert_eq!(
                comps.compute(&bits, occupied, true, true).count(),
                components_flood(&bits, occupied, true, true).0,
                "{name}"
            );
        }
    }
}

/// Issue 35.3: a raster sent back from a Worker as bytes is the same raster, every obstacle's grid and their union,
/// at a width that is not a multiple of 64; bytes cut short, padded, or with another header are refused.
#[test]
fn a_raster_survives_its_bytes_and_bad_bytes_are_refused() {
    let mut rng = SplitMix64::new(35);
    for _ in 0..6 {
        let s = random_scene(&mut rng, false);
        let mut r = cspace::raster::Rasterizer::new(s.n1, s.n2);
        r.rasterize(&s, 0.0, cspace::raster::Engine::Fast);
        let bytes = r.to_bytes();
        let back = cspace::raster::Rasterizer::from_bytes(&bytes).unwrap();
        assert_eq!(back.combined(), r.combined());
        for k in 0..=s.obstacles.len() {
            assert_eq!(back.obstacle_grid(k), r.obstacle_grid(k), "obstacle {k}");
        }
        let refused = |b: &[u8]| cspace::raster::Rasterizer::from_bytes(b).is_err();
        assert!(refused(&bytes[..bytes.len() - 1]), "cut short");
        assert!(refused(&[&bytes[..], &[0; 8]].concat()), "padded");
        assert!(refused(&[b"T2R2", &bytes[4..]].concat()), "another header");
        assert!(refused(&bytes[..10]), "no header");
    }
    // Headers that would make the rasterizer allocate without bound: a side over 1,440 (with no obstacles, an empty
    // body matched any size), an obstacle count whose byte size overflows.
    let header = |n1: u32, n2: u32, k: u32| {
        [
            &b"T2R1"[..],
            &n1.to_le_bytes(),
            &n2.to_le_bytes(),
            &k.to_le_bytes(),
        ]
        .concat()
    };
    for (n1, n2, k) in [
        (u32::MAX, u32::MAX, 0),
        (1441, 8, 0),
        (8, 100_000, 0),
        (0, 8, 0),
        (1440, 1440, u32::MAX),
    ] {
        assert!(
            cspace::raster::Rasterizer::from_bytes(&header(n1, n2, k)).is_err(),
            "{n1} × {n2}, {k} obstacles"
        );
    }
    assert!(
        cspace::raster::Rasterizer::from_bytes(&header(8, 8, 0)).is_ok(),
        "an empty scene's raster is one"
    );
}
