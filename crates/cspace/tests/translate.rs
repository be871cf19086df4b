//! Exercise 6 (Choset's problem 3.18): translation at a fixed heading. The pinned rod, the exercise's own
//! cross-check (the robot rasterized on a grid of reference points against the QO_i(θ)), and seeded random scenes
//! where every path the decomposition gives is certified free and every grid path it could have missed is not.
use cspace::gjk::polygons_intersect_sat;
use cspace::math::rad;
use cspace::polygon::convex_hull;
use cspace::presets::translation;
use cspace::rng::SplitMix64;
use cspace::star::{minkowski_bruteforce, same_polygon};
use cspace::translate::{sweep, TranslationScene};
use cspace::{v2, ConvexPolygon, Obstacle, Vec2};

fn rod() -> TranslationScene {
    translation("rod").unwrap()
}

/// Every segment of a path strictly clear of every C-obstacle (closed sets: touching is collision) and in bounds.
fn certified(path: &[Vec2], s: &TranslationScene, qo: &[ConvexPolygon]) -> bool {
    let [x0, y0, x1, y1] = s.bounds;
    path.iter()
        .all(|p| (x0..=x1).contains(&p.x) && (y0..=y1).contains(&p.y))
        && path
            .windows(2)
            .all(|w| qo.iter().all(|o| o.segment_dist_sq(w[0], w[1]) > 0.0))
}

#[test]
fn the_rod_at_0_and_90_degrees() {
    let v = rod().verdict(0.0);
    assert!(v.start_free && v.goal_free);
    assert_eq!(
        (v.free_components, v.path_exists),
        (2, false),
        "θ = 0°: the rod lies across the gap"
    );
    let v = rod().verdict(rad(90.0));
    assert_eq!(
        (v.free_components, v.path_exists),
        (1, true),
        "θ = 90°: it passes end first"
    );
    let path = v.path.as_ref().unwrap();
    assert_eq!(
        (path[0], *path.last().unwrap()),
        (v2(0.0, -1.5), v2(0.0, 1.5))
    );
    assert!(
        certified(path, &rod(), &v.cobstacles),
        "the path is free: {path:?}"
    );
}

/// numbers.md: a path exists iff 36.870° < |θ| < 143.130° (atan(3/4) and its supplement): 214 of the 360 whole
/// degrees, and the boundaries found by bisection to 1e−6°.
#[test]
fn the_rod_sweep_is_the_pinned_one() {
    let sw = sweep(&rod(), 1.0).unwrap();
    assert_eq!(sw.headings.len(), 360);
    assert_eq!(sw.with_path(), 214);
    assert_eq!(sw.intervals, vec![[-143.0, -37.0], [37.0, 143.0]]);
    let a = (0.75f64).atan().to_degrees();
    let want = [-(180.0 - a), -a, a, 180.0 - a];
    assert_eq!(sw.boundaries.len(), 4, "{:?}", sw.boundaries);
    for (got, want) in sw.boundaries.iter().zip(want) {
        assert!((got - want).abs() < 2e-6, "boundary {got} vs {want}");
    }
    for (t, ok) in &sw.headings {
        assert_eq!(*ok, t.abs() > a && t.abs() < 180.0 - a, "θ = {t}°");
    }
}

/// The sweep done a few headings at a time (the command's progress line, the page's frames) is the sweep, and its
/// progress goes up by steps from none to all.
#[test]
fn the_sweep_in_small_steps_is_the_sweep_and_counts_its_progress() {
    use cspace::translate::SweepPass;
    let mut pass = SweepPass::over(1.0, None);
    assert_eq!(pass.progress(), (0, 720));
    let mut last = 0;
    while !pass.advance(&rod(), 4) {
        let (done, of) = pass.progress();
        assert!(done > last && done < of, "{done} of {of} after {last}");
        last = done;
    }
    assert_eq!(pass.progress(), (720, 720));
    let whole = sweep(&rod(), 1.0).unwrap();
    let stepped = pass.finish();
    assert_eq!(
        (stepped.headings, stepped.boundaries),
        (whole.headings, whole.boundaries)
    );
}

/// The exercise's cross-check: the robot placed at every reference point of a grid, tested against every obstacle
/// exactly (separating axes), is in collision exactly where the point lies in some QO_i(θ).
#[test]
fn the_rasterized_robot_matches_the_union_of_slices() {
    let mut rng = SplitMix64::new(36);
    let mut scenes = vec![(rod(), 0.0), (rod(), rad(40.0)), (rod(), rad(-120.0))];
    for _ in 0..6 {
        let s = random_scene(&mut rng);
        let t = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
        scenes.push((s, t));
    }
    for (s, theta) in scenes {
        let qo = s.cobstacles(theta);
        let [x0, y0, x1, y1] = s.bounds;
        let (mut hits, mut n) = (0, 0);
        for i in 0..61 {
            for j in 0..61 {
                let p = v2(
                    x0 + (x1 - x0) * (i as f64 + 0.37) / 61.0,
                    y0 + (y1 - y0) * (j as f64 + 0.61) / 61.0,
                );
                let placed = s.robot.transformed(p.x, p.y, theta);
                let occupied = s
                    .obstacles
                    .iter()
                    .any(|o| polygons_intersect_sat(&placed, &o.polygon));
                let inside = |p: Vec2| qo.iter().any(|q| q.contains(p));
                let near = [v2(1e-9, 0.0), v2(-1e-9, 0.0), v2(0.0, 1e-9), v2(0.0, -1e-9)]
                    .iter()
                    .any(|&d| inside(p + d) != inside(p));
                if near {
                    continue; // on a boundary to rounding: either answer is right
                }
                assert_eq!(
                    occupied,
                    qo.iter().any(|q| q.contains(p)),
                    "θ = {theta}, point {p:?}"
                );
                hits += occupied as usize;
                n += 1;
            }
        }
        assert!(hits > 50 && hits < n, "the grid meets both: {hits} of {n}");
    }
}

/// A random convex polygon of 3 to 8 vertices about c with radius up to r.
fn random_convex(rng: &mut SplitMix64, c: Vec2, r: f64) -> ConvexPolygon {
    loop {
        let k = 3 + (rng.next_u64() % 6) as usize;
        let pts: Vec<Vec2> = (0..k)
            .map(|_| {
                let a = rng.range(0.0, std::f64::consts::TAU);
                let d = rng.range(0.3 * r, r);
                c + v2(d * a.cos(), d * a.sin())
            })
            .collect();
        if let Ok(p) = convex_hull(&pts) {
            if p.area() > 0.01 * r * r {
                return p;
            }
        }
    }
}

fn random_scene(rng: &mut SplitMix64) -> TranslationScene {
    let size = rng.range(0.15, 0.6);
    let robot = random_convex(rng, v2(0.0, 0.0), size);
    let k = 2 + (rng.next_u64() % 5) as usize;
    let obstacles = (0..k)
        .map(|i| {
            let c = v2(rng.range(-2.5, 2.5), rng.range(-2.5, 2.5));
            let r = rng.range(0.2, 1.2);
            Obstacle {
                name: format!("o{i}"),
                polygon: random_convex(rng, c, r),
            }
        })
        .collect();
    TranslationScene {
        robot,
        obstacles,
        bounds: [-3.0, -3.0, 3.0, 3.0],
        theta: 0.0,
        start: v2(rng.range(-2.9, 2.9), rng.range(-2.9, 2.9)),
        goal: v2(rng.range(-2.9, 2.9), rng.range(-2.9, 2.9)),
    }
}

/// A path over a grid of free points whose every step is certified free, if the grid finds one.
fn grid_path(s: &TranslationScene, qo: &[ConvexPolygon], n: usize) -> Option<Vec<Vec2>> {
    let [x0, y0, x1, y1] = s.bounds;
    let at = |i: usize, j: usize| {
        v2(
            x0 + (x1 - x0) * i as f64 / n as f64,
            y0 + (y1 - y0) * j as f64 / n as f64,
        )
    };
    let free = |p: Vec2| qo.iter().all(|q| !q.contains(p));
    let nearest = |p: Vec2| {
        (0..=n)
            .flat_map(|i| (0..=n).map(move |j| (i, j)))
            .filter(|&(i, j)| {
                free(at(i, j)) && qo.iter().all(|q| q.segment_dist_sq(p, at(i, j)) > 0.0)
            })
            .min_by(|a, b| {
                (at(a.0, a.1) - p)
                    .norm()
                    .total_cmp(&(at(b.0, b.1) - p).norm())
            })
    };
    let (a, b) = (nearest(s.start)?, nearest(s.goal)?);
    let mut prev = vec![None; (n + 1) * (n + 1)];
    let id = |(i, j): (usize, usize)| i * (n + 1) + j;
    let mut queue = std::collections::VecDeque::from([a]);
    prev[id(a)] = Some(a);
    while let Some(c) = queue.pop_front() {
        if c == b {
            let mut path = vec![s.goal, at(b.0, b.1)];
            let mut k = b;
            while k != a {
                k = prev[id(k)].unwrap();
                path.push(at(k.0, k.1));
            }
            path.push(s.start);
            path.reverse();
            return Some(path);
        }
        for (di, dj) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
            let (i, j) = (c.0 as i64 + di, c.1 as i64 + dj);
            if i < 0 || j < 0 || i > n as i64 || j > n as i64 {
                continue;
            }
            let next = (i as usize, j as usize);
            let (p, q) = (at(c.0, c.1), at(next.0, next.1));
            if prev[id(next)].is_none()
                && free(q)
                && qo.iter().all(|o| o.segment_dist_sq(p, q) > 0.0)
            {
                prev[id(next)] = Some(c);
                queue.push_back(next);
            }
        }
    }
    None
}

/// 500 seeded scenes (random convex robots, 2 to 6 random obstacles, random headings): the star slices equal the
/// brute-force hulls; the decomposition agrees with the polygons on which points are free; a path it reports is
/// certified free segment by segment; and a certified grid path never exists where it reports none.
#[test]
fn random_scenes_agree_with_brute_force() {
    let mut rng = SplitMix64::new(318);
    let (mut paths, mut apart, mut grid_missed) = (0, 0, 0);
    for k in 0..500 {
        let s = random_scene(&mut rng);
        let theta = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
        let qo = s.cobstacles(theta);
        for (o, q) in s.obstacles.iter().zip(&qo) {
            let brute = minkowski_bruteforce(&s.robot, theta, &o.polygon).unwrap();
            assert!(
                same_polygon(&q.canonical(), &brute.canonical(), 1e-9),
                "scene {k}: QO(θ) of {}",
                o.name
            );
        }
        let d = s.decompose(theta);
        for _ in 0..100 {
            let p = v2(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
            let free = qo.iter().all(|q| !q.contains(p));
            assert_eq!(d.cell_of(p).is_some(), free, "scene {k}: point {p:?}");
        }
        let v = s.verdict(theta);
        if let Some(path) = &v.path {
            assert!(
                certified(path, &s, &qo),
                "scene {k}: the path crosses a C-obstacle: {path:?}"
            );
            paths += 1;
        } else {
            apart += 1;
            if v.start_free && v.goal_free && k % 5 == 0 {
                assert!(
                    grid_path(&s, &qo, 60).is_none(),
                    "scene {k}: a certified grid path exists where none was reported"
                );
            }
        }
        if v.path_exists && k % 5 == 0 && grid_path(&s, &qo, 60).is_none() {
            grid_missed += 1;
        }
    }
    println!("500 scenes: {paths} with a path, {apart} without; the 60 × 60 grid missed {grid_missed} of the paths it was asked about");
    assert!(
        paths > 50 && apart > 50,
        "the scenes meet both verdicts: {paths} / {apart}"
    );
}

/// A gap exactly as wide as the robot is closed (touching is collision); a hair wider is open. An obstacle that
/// touches the bounds closes the way along that side.
#[test]
fn exact_gaps_and_obstacles_touching_the_bounds() {
    let square = ConvexPolygon::try_rect(-0.1, -0.1, 0.1, 0.1).unwrap();
    let wall = |gap: f64| {
        vec![
            Obstacle {
                name: "w".into(),
                polygon: ConvexPolygon::try_rect(-2.0, -0.1, -gap / 2.0, 0.1).unwrap(),
            },
            Obstacle {
                name: "e".into(),
                polygon: ConvexPolygon::try_rect(gap / 2.0, -0.1, 2.0, 0.1).unwrap(),
            },
        ]
    };
    let scene = |gap: f64| TranslationScene {
        robot: square.clone(),
        obstacles: wall(gap),
        bounds: [-2.0, -2.0, 2.0, 2.0],
        theta: 0.0,
        start: v2(0.0, -1.0),
        goal: v2(0.0, 1.0),
    };
    assert!(
        !scene(0.2).verdict(0.0).path_exists,
        "a gap exactly the robot's width is closed"
    );
    let open = scene(0.2 + 1e-9).verdict(0.0);
    assert!(open.path_exists, "a hair wider is open");
    assert!(certified(
        open.path.as_ref().unwrap(),
        &scene(0.2 + 1e-9),
        &open.cobstacles
    ));
    // The walls reach the bounds on both sides: no way around them.
    let v = scene(0.1).verdict(0.0);
    assert_eq!((v.free_components, v.path_exists), (2, false));
}

#[test]
fn bad_translation_scenes_are_refused_with_what_is_accepted() {
    let good = r#"{"robot": [[-0.5,-0.1],[0.5,-0.1],[0.5,0.1],[-0.5,0.1]], "obstacles": [{"rect": [0.3,-0.1,3,0.1]}],
        "bounds": [-3,-3,3,3], "theta_deg": 90, "start": [0,-1.5], "goal": [0,1.5]}"#;
    let s = TranslationScene::from_json(good).unwrap();
    assert!((s.theta - rad(90.0)).abs() < 1e-15);
    for (bad, says) in [
        (
            good.replace("\"theta_deg\": 90", "\"theta_deg\": 1e400"),
            "JSON",
        ),
        (good.replace("[0,1.5]", "[0,3.5]"), "outside bounds"),
        (good.replace("[-3,-3,3,3]", "[3,-3,-3,3]"), "is empty"),
        (
            good.replace(
                "[[-0.5,-0.1],[0.5,-0.1],[0.5,0.1],[-0.5,0.1]]",
                "[[-0.5,0.1],[0.5,0.1],[0.5,-0.1],[-0.5,-0.1]]",
            ),
            "robot",
        ),
        (good.replace("\"bounds\"", "\"box\""), "unknown field"),
        (good.replace("[0.3,-0.1,3,0.1]", "[3,-0.1,0.3,0.1]"), "xmin"),
        ("{".to_string(), "JSON"),
    ] {
        let e = TranslationScene::from_json(&bad)
            .expect_err(&bad)
            .to_string();
        assert!(e.contains(says), "{bad}: {e}");
    }
}
