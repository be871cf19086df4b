//! The star algorithm against the brute-force hull, and the contact test against GJK (docs/numbers.md, star and GJK).
use cspace::contact::polygon_intersects;
use cspace::gjk::{gjk, Rounded};
use cspace::math::PI;
use cspace::rng::SplitMix64;
use cspace::star::{minkowski_bruteforce, same_polygon, star};
use cspace::{v2, ConvexPolygon, Vec2};

fn random_convex(rng: &mut SplitMix64, centre: Vec2, size: f64) -> ConvexPolygon {
    rng.convex_polygon(centre, size)
}

#[test]
fn star_equals_bruteforce_hull() {
    let mut rng = SplitMix64::new(7);
    let mut worst_gap: f64 = 0.0;
    for k in 0..600 {
        let (c, size) = (
            v2(rng.range(-0.2, 0.2), rng.range(-0.2, 0.2)),
            rng.range(0.1, 1.0),
        );
        let robot = random_convex(&mut rng, c, size);
        let (c, size) = (
            v2(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)),
            rng.range(0.1, 2.0),
        );
        let obs = random_convex(&mut rng, c, size);
        let theta = rng.range(-PI, PI);
        let s = star(&robot, theta, &obs);
        let b = minkowski_bruteforce(&robot, theta, &obs).unwrap();
        assert!(
            same_polygon(&s.polygon, &b, 1e-12),
            "pair {k}: star {:?} vs hull {:?}",
            s.polygon,
            b
        );
        assert_eq!(s.steps.len(), robot.len() + obs.len());
        worst_gap = worst_gap.max((s.polygon.area() - b.area()).abs());
    }
    assert!(worst_gap <= 1e-12);
    eprintln!("600 pairs: star == brute-force hull; worst area gap {worst_gap:e}");
}

#[test]
fn contact_test_agrees_with_gjk() {
    let mut rng = SplitMix64::new(11);
    let (mut hits, mut n) = (0, 0);
    while n < 5000 {
        let size = rng.range(0.2, 1.0);
        let robot = random_convex(&mut rng, v2(0.0, 0.0), size);
        let size = rng.range(0.2, 1.0);
        let obs = random_convex(&mut rng, v2(0.0, 0.0), size);
        let pose = (
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-PI, PI),
        );
        let placed = robot.transformed(pose.0, pose.1, pose.2);
        let g = gjk(&Rounded::polygon(&placed), &Rounded::polygon(&obs));
        let c = polygon_intersects(&robot, pose, &obs);
        assert_eq!(
            c, g.intersecting,
            "pose {pose:?}: contacts say {c}, GJK says {} at distance {}",
            g.intersecting, g.distance
        );
        hits += usize::from(c);
        n += 1;
    }
    assert!(
        hits > 500 && hits < 4500,
        "a mix of collisions and misses: {hits}"
    );
    eprintln!("5000 poses: contact test == GJK verdict; {hits} collisions");
}

/// At headings where an edge of the robot runs parallel to an edge of the obstacle the scan emits points that lie on
/// an edge up to rounding; the star polygon and the brute-force hull drop them alike (θ = 45° in the chapter's star
/// preset once disagreed). Every whole degree, both presets.
#[test]
fn star_equals_bruteforce_at_every_whole_degree() {
    let (star_robot, star_obstacle, ..) = cspace::presets::star();
    let (f7_robot, f7_obstacle, ..) = cspace::presets::contacts_f7();
    for (preset, robot, obstacle) in [
        ("star", star_robot, star_obstacle),
        ("contacts_f7", f7_robot, f7_obstacle),
    ] {
        for d in -180..180 {
            let theta = cspace::math::rad(d as f64);
            let s = star(&robot, theta, &obstacle);
            let b = minkowski_bruteforce(&robot, theta, &obstacle).unwrap();
            assert!(
                same_polygon(&s.polygon, &b, 1e-9),
                "{preset} at {d}°: star {:?} vs brute {:?}",
                s.polygon,
                b
            );
        }
    }
}
