//! The naive edge-crossing test (`cspace::naive`) against the capsule test the rasters use: where they disagree,
//! and why (issue 17's buried preset).
use cspace::math::point_segment_dist_sq;
use cspace::naive::{edges_cross, misses, swallowed, ARC_CHORDS};
use cspace::raster::{Engine, Rasterizer, TorusGrid};
use cspace::rng::SplitMix64;
use cspace::{presets, BitGrid, Scene, T2};

fn raster(s: &Scene) -> BitGrid {
    Rasterizer::new(s.n1, s.n2)
        .rasterize(s, 0.0, Engine::Fast)
        .clone()
}

/// Obstacle o lies inside link k's outline at q, checked without the crate's outline: every vertex within the
/// outline's outer radius of the link's segment.
fn inside_link(s: &Scene, q: T2, k: usize, o: usize) -> bool {
    let (a, b) = s.arm.link_segment(&q.angles(), k);
    let r = s.arm.radius() / (core::f64::consts::PI / ARC_CHORDS as f64 / 2.0).cos();
    s.obstacles[o]
        .polygon
        .vertices()
        .iter()
        .all(|&p| point_segment_dist_sq(p, a, b) <= r * r + 1e-12)
}

#[test]
fn on_the_buried_preset_the_edge_test_misses_blocks_inside_the_links() {
    let s = presets::scene("buried").unwrap();
    let occupied = raster(&s);
    let missed = misses(&s, &occupied);
    let g = TorusGrid::new(s.n1, s.n2);
    assert_eq!(
        (occupied.count(), missed.count()),
        (32_868, 4_619),
        "occupied and missed cells at 1°"
    );
    let mut by_link = [0usize; 2];
    for i in 0..s.n1 {
        for j in 0..s.n2 {
            if !missed.get(i, j) {
                continue;
            }
            let q = g.point(i, j);
            assert!(
                occupied.get(i, j) && !edges_cross(&s, q),
                "a miss is a collision the edge test calls free"
            );
            let inside: Vec<(usize, usize)> = (0..2)
                .flat_map(|k| swallowed(&s, q, k).into_iter().map(move |o| (k, o)))
                .collect();
            assert!(
                !inside.is_empty(),
                "at cell ({i}, {j}) some block lies inside a link"
            );
            for &(k, o) in &inside {
                assert!(
                    inside_link(&s, q, k, o),
                    "cell ({i}, {j}): {} inside link {}",
                    s.obstacles[o].name,
                    k + 1
                );
                by_link[k] += 1;
            }
        }
    }
    assert!(
        by_link[0] > 1000 && by_link[1] > 50,
        "link 1 swallows the pin, link 2 the peg: {by_link:?}"
    );
}

#[test]
fn with_thin_links_and_a_free_base_the_edge_test_misses_nothing() {
    // A link inside an obstacle would have the chain cross the obstacle's boundary on its way from the free base.
    let mut rng = SplitMix64::new(17);
    let mut scenes = 0;
    while scenes < 12 {
        let mut s = presets::scene("lab").unwrap();
        s.arm = s.arm.with_radius(0.0).unwrap();
        s.n1 = 120;
        s.n2 = 120;
        for o in &mut s.obstacles {
            let c = cspace::v2(rng.range(-1.6, 1.6), rng.range(-1.6, 1.6));
            o.polygon = o.polygon.translated(c - o.polygon.centroid());
        }
        if s.obstacles
            .iter()
            .any(|o| o.polygon.dist_sq_to_point(cspace::v2(0.0, 0.0)) < 1e-6)
        {
            continue;
        }
        scenes += 1;
        let occupied = raster(&s);
        assert_eq!(
            misses(&s, &occupied).count(),
            0,
            "scene {scenes}: {} occupied",
            occupied.count()
        );
    }
}

#[test]
fn a_thinner_link_than_the_block_swallows_nothing() {
    let mut s = presets::scene("buried").unwrap();
    s.arm = s.arm.with_radius(0.03).unwrap();
    assert_eq!(misses(&s, &raster(&s)).count(), 0);
}

/// The outline hugs its capsule from outside: each vertex lies between r and r / cos(half a chord's angle) from
/// the segment, the tangent points at r exactly, and it never turns clockwise (convex; a tangent point lies on the straight side
/// through it, so three vertices there are collinear).
#[test]
fn a_links_outline_is_a_convex_polygon_just_outside_its_capsule() {
    use cspace::math::{orient, v2};
    use cspace::naive::outline;
    let mut rng = SplitMix64::new(0x0071_14e5);
    let outer = 1.0 / (core::f64::consts::PI / ARC_CHORDS as f64 / 2.0).cos();
    for _ in 0..200 {
        let mut p = || v2(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
        let (a, b, r) = (p(), p(), 0.05 + 0.1 * (a_unit(&mut rng)));
        let pts = outline(a, b, r);
        assert_eq!(pts.len(), 2 * ARC_CHORDS + 4);
        for (i, &v) in pts.iter().enumerate() {
            let d = point_segment_dist_sq(v, a, b).sqrt();
            assert!(
                d >= r - 1e-12 && d <= r * outer + 1e-12,
                "vertex {i} at {d} from the segment, r = {r}"
            );
            let (u, w) = (pts[(i + 1) % pts.len()], pts[(i + 2) % pts.len()]);
            assert!(orient(v, u, w) > -1e-12, "a right turn at vertex {}", i + 1);
        }
        for tangent in [0, ARC_CHORDS + 1, ARC_CHORDS + 2, 2 * ARC_CHORDS + 3] {
            let d = point_segment_dist_sq(pts[tangent], a, b).sqrt();
            assert!((d - r).abs() < 1e-12, "tangent point {tangent} at {d}");
        }
    }
}

fn a_unit(rng: &mut SplitMix64) -> f64 {
    rng.range(0.0, 1.0)
}
