//! A seeded fuzzer over arbitrary bytes and arbitrary finite geometry: the scene parser, both rasterizers, the star
//! algorithm, GJK, the contact test and the doorway must never panic (a panic kills every widget on a page).
//! `CSPACE_FUZZ_CASES` sets the budget (default 20,000 per target in `npm test`; the recorded run used 1,000,000).
use cspace::contact::contact_table;
use cspace::doorway::{try_readout, Room};
use cspace::gjk::{gjk, Rounded, Shape};
use cspace::raster::{rasterize_obstacle_fast, rasterize_per_cell, BitGrid, Scratch, TorusGrid};
use cspace::rng::SplitMix64;
use cspace::star::{minkowski_bruteforce, star};
use cspace::{v2, Arm, ConvexPolygon, Scene, Vec2};

fn budget() -> usize {
    std::env::var("CSPACE_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000)
}

/// A number that is usually ordinary and sometimes hostile.
fn wild(rng: &mut SplitMix64) -> f64 {
    match rng.int(0, 19) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e300,
        4 => -1e-300,
        5 => 0.0,
        6 => 1e6,
        7 => 1e-9 * rng.range(-1.0, 1.0),
        _ => rng.range(-3.0, 3.0),
    }
}

fn finite(rng: &mut SplitMix64) -> f64 {
    match rng.int(0, 9) {
        0 => 0.0,
        1 => 1e-9 * rng.range(-1.0, 1.0),
        2 => rng.range(-1e5, 1e5),
        _ => rng.range(-3.0, 3.0),
    }
}

fn maybe_polygon(rng: &mut SplitMix64, hostile: bool) -> Vec<Vec2> {
    let n = rng.int(0, 9);
    (0..n)
        .map(|_| {
            if hostile {
                v2(wild(rng), wild(rng))
            } else {
                v2(finite(rng), finite(rng))
            }
        })
        .collect()
}

fn convex(rng: &mut SplitMix64) -> ConvexPolygon {
    loop {
        let pts: Vec<Vec2> = (0..rng.int(3, 12))
            .map(|_| v2(finite(rng), finite(rng)))
            .collect();
        if let Ok(p) = cspace::polygon::convex_hull(&pts) {
            return p;
        }
    }
}

#[test]
fn scene_parser_never_panics() {
    let mut rng = SplitMix64::new(1);
    let good = r#"{"arm":{"lengths":[1.0,1.0],"link_radius":0.03},"obstacles":[{"name":"b","rect":[0.5,0.1,0.9,0.5]},{"name":"w","polygon":[[1.2,-0.4],[1.6,-0.4],[1.4,-0.1]]}],"raster":{"n1":90,"n2":90},"query":{"start_deg":[90,57],"goal_deg":[-90,57]}}"#;
    let alphabet = b"{}[]\":,.-0123456789eE naultrsbfpxy\\";
    let mut ok = 0;
    for _ in 0..budget() {
        let mut bytes: Vec<u8> = good.as_bytes().to_vec();
        match rng.int(0, 3) {
            0 => bytes = (0..rng.int(0, 200)).map(|_| rng.next_u64() as u8).collect(),
            _ => {
                for _ in 0..rng.int(1, 6) {
                    let k = rng.int(0, bytes.len().saturating_sub(1));
                    match rng.int(0, 2) {
                        0 => bytes[k] = alphabet[rng.int(0, alphabet.len() - 1)],
                        1 => {
                            bytes.remove(k);
                        }
                        _ => bytes.insert(k, alphabet[rng.int(0, alphabet.len() - 1)]),
                    }
                    if bytes.is_empty() {
                        break;
                    }
                }
            }
        }
        let text = String::from_utf8_lossy(&bytes);
        if let Ok(s) = Scene::from_json(&text) {
            ok += 1;
            // Whatever parses is valid: a raster of it must not panic either (at a small size).
            let small = Scene {
                n1: 16,
                n2: 16,
                ..s
            };
            let _ = cspace::raster::rasterize_fast(&small, 0.0);
        }
    }
    eprintln!(
        "{} byte strings parsed without panic ({ok} valid scenes)",
        budget()
    );
}

#[test]
fn polygon_constructor_never_panics() {
    let mut rng = SplitMix64::new(2);
    for _ in 0..budget() {
        let vs = maybe_polygon(&mut rng, true);
        if let Ok(p) = ConvexPolygon::try_new(vs) {
            assert!(p.area() > 0.0 && p.len() >= 3);
        }
    }
}

#[test]
fn geometry_never_panics_and_stays_finite() {
    let mut rng = SplitMix64::new(3);
    let n = budget();
    for k in 0..n {
        let a = convex(&mut rng);
        let b = convex(&mut rng);
        let theta = finite(&mut rng);
        let s = star(&a, theta, &b);
        assert!(s.polygon.area().is_finite());
        let _ = minkowski_bruteforce(&a, theta, &b);
        let out = gjk(&Rounded::polygon(&a), &Rounded::polygon(&b));
        assert!(
            out.distance.is_finite() && out.distance >= 0.0,
            "gjk distance {}",
            out.distance
        );
        let seg = Rounded::new(
            Shape::Segment(
                v2(wild(&mut rng), wild(&mut rng)),
                v2(finite(&mut rng), finite(&mut rng)),
            ),
            wild(&mut rng),
        );
        let _ = gjk(&seg, &Rounded::polygon(&b));
        let _ = contact_table(&a, (finite(&mut rng), finite(&mut rng), theta), &b);
        if k % 50 == 0 {
            // Rasterizers on a small grid, both engines, any arm.
            let l1 = rng.range(0.0, 2.0);
            let l2 = rng.range(0.0, 2.0);
            let r = if rng.unit() < 0.3 {
                0.0
            } else {
                rng.range(0.0, 0.5)
            };
            if let Ok(arm) = Arm::try_new(vec![l1.max(1e-6), l2.max(1e-6)], r) {
                let grid = TorusGrid::new(rng.int(8, 40), rng.int(8, 40));
                let mut out = BitGrid::new(grid.n1, grid.n2);
                rasterize_obstacle_fast(&arm, r, &b, grid, &mut Scratch::new(grid.n1), &mut out);
                let scene = Scene::try_new(
                    arm,
                    vec![cspace::Obstacle {
                        name: "b".into(),
                        polygon: b.clone(),
                    }],
                    grid.n1,
                    grid.n2,
                    None,
                )
                .unwrap();
                assert_eq!(
                    out,
                    rasterize_per_cell(&scene, 0.0),
                    "fast == per-cell on fuzzed geometry"
                );
            }
        }
        if k % 500 == 0 {
            let room = Room::preset().with_crate_at(v2(wild(&mut rng), wild(&mut rng)));
            let _ = try_readout(&room, wild(&mut rng));
        }
    }
    eprintln!("{n} geometry cases without panic");
}
