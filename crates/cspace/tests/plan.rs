//! The planners on the torus raster (issue 30): the lab's pinned numbers, the PRM that never joins the lab's two
//! components, and a property test over random scenes (every path free cell by cell, A* as short as breadth-first and
//! never expanding more than Dijkstra, and every planner failing wherever breadth-first says there is no path).
use cspace::plan::{descend, prm, rrt, search, segment_free, Order, Roadmap};
use cspace::raster::{rasterize_fast, BitGrid, Components, PathSearch, TorusGrid};
use cspace::rng::SplitMix64;
use cspace::{presets, v2, Scene, T2};

fn lab(n: usize, clamp: Option<[f64; 2]>) -> Scene {
    let mut s = presets::scene("lab").unwrap();
    s.n1 = n;
    s.n2 = n;
    if let Some([x, y]) = clamp {
        let k = s.obstacles.iter().position(|o| o.name == "clamp").unwrap();
        assert!(s.move_obstacle_within(k, v2(x, y), 10.0));
    }
    s
}

fn ends(s: &Scene) -> ([usize; 2], [usize; 2]) {
    let g = TorusGrid::new(s.n1, s.n2);
    let q = s.query.unwrap();
    let (a, b) = (g.nearest_cell(q.start), g.nearest_cell(q.goal));
    ([a.0, a.1], [b.0, b.1])
}

#[test]
fn the_lab_exhausts_the_starts_component() {
    for (n, cells) in [(360, 20_026), (180, 5_003)] {
        let s = lab(n, None);
        let bits = rasterize_fast(&s, 0.0);
        let (a, b) = ends(&s);
        let mut c = Components::new();
        c.compute(&bits, false, true, true);
        let l = c.label_at(a[0], a[1]).unwrap();
        assert_eq!(
            c.sizes()[l as usize] as usize,
            cells,
            "the start's component at {n}"
        );
        for order in [Order::BreadthFirst, Order::Dijkstra, Order::AStar] {
            let run = search(&bits, a, b, order).unwrap();
            assert_eq!(
                (run.path.is_none(), run.expanded.len()),
                (true, cells),
                "{order:?} at {n}"
            );
        }
        let d = descend(&bits, a, b).unwrap();
        assert!(!d.reached, "the field stalls");
    }
    // At 2° the start (90°, 57°) lies on a cell boundary and goes to the cell above, θ2 = 58° (docs/numbers.md);
    // the cell below, 56°, is in the same 5,003-cell component.
    let g = TorusGrid::new(180, 180);
    assert_eq!(
        g.nearest_cell(T2::from_deg(90.0, 57.0)).1 as f64 * 2.0 - 180.0,
        58.0
    );
    let s = lab(180, None);
    let bits = rasterize_fast(&s, 0.0);
    let mut c = Components::new();
    c.compute(&bits, false, true, true);
    let (i, j56) = (
        g.nearest_cell(T2::from_deg(90.0, 56.0)).0,
        g.nearest_cell(T2::from_deg(90.0, 56.0)).1,
    );
    let (_, j58) = g.nearest_cell(T2::from_deg(90.0, 58.0));
    assert_eq!(c.label_at(i, j56), c.label_at(i, j58));
}

#[test]
fn astar_finds_the_breadth_first_length_with_fewer_expansions() {
    let s = lab(360, Some([-1.3, 0.9]));
    let bits = rasterize_fast(&s, 0.0);
    let (a, b) = ends(&s);
    let bfs = search(&bits, a, b, Order::BreadthFirst).unwrap();
    let astar = search(&bits, a, b, Order::AStar).unwrap();
    let dijkstra = search(&bits, a, b, Order::Dijkstra).unwrap();
    let moves = |r: &cspace::plan::SearchRun| r.path.as_ref().unwrap().moves();
    assert_eq!(
        (moves(&bfs), moves(&astar), moves(&dijkstra)),
        (258, 258, 258)
    );
    assert!(
        astar.expanded.len() < dijkstra.expanded.len(),
        "A* {} vs Dijkstra {}",
        astar.expanded.len(),
        dijkstra.expanded.len()
    );
    eprintln!(
        "expansions: breadth-first {}, Dijkstra {}, A* {}",
        bfs.expanded.len(),
        dijkstra.expanded.len(),
        astar.expanded.len()
    );
    // The frontier can be rebuilt at any step: at the start it is the start's free neighbours' reach, at the end the
    // open list that remained.
    assert_eq!(astar.frontier_at(0), vec![a]);
    assert!(!astar.frontier_at(astar.expanded.len() / 2).is_empty());
}

#[test]
fn the_prm_never_joins_the_labs_two_components() {
    let s = lab(360, None);
    let bits = rasterize_fast(&s, 0.0);
    let q = s.query.unwrap();
    for seed in 1..=100 {
        let map = prm(&bits, q.start, q.goal, 10_000, 0.1, seed).unwrap();
        assert!(!map.joined, "seed {seed}");
        assert!(map.components >= 2);
    }
    // With the clamp out of reach, the same roadmap joins them.
    let open = lab(360, Some([-1.8, 1.8]));
    let bits = rasterize_fast(&open, 0.0);
    let map = prm(&bits, q.start, q.goal, 10_000, 0.1, 1).unwrap();
    assert!(map.joined);
    assert_path_free(&bits, &map);
}

/// Every edge of a roadmap's path is free, checked independently: points every 1/20 cell along it lie in free cells.
fn assert_path_free(bits: &BitGrid, map: &Roadmap) {
    let n = [bits.n1(), bits.n2()];
    for w in map.path.windows(2) {
        let (a, b) = (map.nodes[w[0] as usize], map.nodes[w[1] as usize]);
        let d = [
            cspace::math::wrap_pi(b.th1() - a.th1()),
            cspace::math::wrap_pi(b.th2() - a.th2()),
        ];
        let cells = (d[0].abs().max(d[1].abs()) / (core::f64::consts::TAU / n[0] as f64) * 20.0)
            as usize
            + 2;
        for k in 0..=cells {
            let t = k as f64 / cells as f64;
            let c =
                cspace::plan::roadmap::cell_of(n, T2::new(a.th1() + t * d[0], a.th2() + t * d[1]));
            assert!(!bits.get(c[0], c[1]), "an edge crosses occupied cell {c:?}");
        }
    }
}

fn random_scene(rng: &mut SplitMix64, n: usize) -> Scene {
    let mut s = presets::scene("workbench").unwrap();
    s.n1 = n;
    s.n2 = n;
    s.obstacles.clear();
    for k in 0..rng.int(1, 4) {
        let (x, y) = (rng.range(-1.8, 1.8), rng.range(-1.8, 1.8));
        let (w, h) = (rng.range(0.05, 0.5), rng.range(0.05, 0.5));
        s.obstacles.push(cspace::Obstacle {
            name: format!("b{k}"),
            polygon: cspace::ConvexPolygon::try_rect(x, y, x + w, y + h).unwrap(),
        });
    }
    s
}

#[test]
fn every_planner_respects_the_raster_on_random_scenes() {
    let mut rng = SplitMix64::new(0x9A7);
    let (mut with_path, mut without) = (0, 0);
    let mut bfs = PathSearch::new();
    for _ in 0..500 {
        let s = random_scene(&mut rng, 72);
        let bits = rasterize_fast(&s, 0.0);
        let g = TorusGrid::new(72, 72);
        let free: Vec<[usize; 2]> = (0..72 * 72)
            .map(|k| [k / 72, k % 72])
            .filter(|c| !bits.get(c[0], c[1]))
            .collect();
        if free.len() < 2 {
            continue;
        }
        let (a, b) = (
            free[rng.int(0, free.len() - 1)],
            free[rng.int(0, free.len() - 1)],
        );
        let truth = bfs.shortest(&bits, a, b);
        let runs: Vec<_> = [Order::BreadthFirst, Order::Dijkstra, Order::AStar]
            .map(|o| search(&bits, a, b, o).unwrap())
            .into();
        for r in &runs {
            if let Some(p) = &r.path {
                assert!(
                    p.cells.iter().all(|c| !bits.get(c[0], c[1])),
                    "a search path through an occupied cell"
                );
                assert!(p
                    .cells
                    .windows(2)
                    .all(|w| cspace::plan::search::torus_manhattan([72, 72], w[0], w[1]) == 1));
            }
        }
        assert_eq!(
            runs[2].path.as_ref().map(|p| p.moves()),
            truth.as_ref().map(|p| p.moves()),
            "A* is as short as breadth-first"
        );
        assert!(
            runs[2].expanded.len() <= runs[1].expanded.len(),
            "A* never expands more than Dijkstra"
        );
        let (qa, qb) = (g.point(a[0], a[1]), g.point(b[0], b[1]));
        let roadmap = prm(&bits, qa, qb, 600, 0.35, rng.next_u64()).unwrap();
        let tree = rrt(&bits, qa, qb, 600, 0.2, rng.next_u64()).unwrap();
        let field = descend(&bits, a, b).unwrap();
        for m in [&roadmap, &tree] {
            if m.joined {
                assert_path_free(&bits, m);
            }
        }
        if truth.is_none() {
            without += 1;
            assert!(
                runs.iter().all(|r| r.path.is_none())
                    && !roadmap.joined
                    && !tree.joined
                    && !field.reached,
                "breadth-first says no path, so every planner fails"
            );
        } else {
            with_path += 1;
        }
        assert!(
            field.cells.iter().all(|c| !bits.get(c[0], c[1])),
            "the field's walk stays in free cells"
        );
    }
    assert!(
        with_path > 100 && without > 20,
        "{with_path} with a path, {without} without"
    );
}

#[test]
fn a_segment_through_a_cell_corner_counts_both_sides() {
    let mut bits = BitGrid::new(8, 8);
    bits.set(1, 0, true);
    let g = TorusGrid::new(8, 8);
    // From the centre of (0, 0) to the centre of (1, 1): through the corner they share with (1, 0) and (0, 1).
    assert!(!segment_free(&bits, g.point(0, 0), g.point(1, 1)));
    assert!(segment_free(&bits, g.point(0, 0), g.point(0, 3)));
    // The short way round: from column 7 to column 0 crosses the seam, not the whole chart.
    bits.set(0, 3, true);
    assert!(segment_free(&bits, g.point(0, 7), g.point(0, 0)));
}
