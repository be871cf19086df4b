//! Certified cells (issue 29): the pinned counts, and the bound held by sampling inside cells.
use cspace::certify::{link_slack, Certified};
use cspace::math::PI;
use cspace::raster::{rasterize_fast, Components};
use cspace::{presets, Scene};

fn at(name: &str, n: usize) -> Scene {
    Scene {
        n1: n,
        n2: n,
        ..presets::scene(name).unwrap()
    }
}

#[test]
fn the_pinned_counts() {
    for (name, n, free, cert, comps, cert_comps) in [
        ("micro", 360, 127_585, 127_117, 1, 1),
        ("workbench", 360, 116_283, 114_508, 1, 1),
        ("lab", 360, 86_184, 83_169, 2, 2),
        ("lab", 180, 21_481, 20_110, 2, 3),
    ] {
        let s = at(name, n);
        let sampled = rasterize_fast(&s, 0.0);
        let mut c = Components::new();
        let got_free = n * n - sampled.count();
        let got_comps = c.compute(&sampled, false, true, true).count();
        let cells = Certified::of(&s);
        let got = (
            got_free,
            cells.free.count(),
            got_comps,
            cells.free_components(&mut c),
        );
        assert_eq!(got, (free, cert, comps, cert_comps), "{name} at {n}");
    }
    let e = link_slack(&[1.0, 1.0], &[PI / 360.0, PI / 360.0]);
    assert!(
        (e[0] - 0.008727).abs() < 5e-7 && (e[1] - 0.026180).abs() < 5e-7,
        "{e:?}"
    );
}

/// The bound itself: inside certified-free cells no sampled configuration collides, inside certified-occupied ones
/// every one does (1,000 seeded samples per cell, corners included, by the exact contact test), over every preset
/// at three resolutions; the cells sampled are those next to a cell of the other kind, where the bound is tight.
#[test]
fn sampling_inside_cells_never_contradicts_a_certificate() {
    use cspace::raster::cell_angle;
    use cspace::rng::SplitMix64;
    let mut rng = SplitMix64::new(0xCE27);
    let mut checked = (0, 0);
    for name in presets::SCENE_PRESETS {
        for n in [36, 90, 360] {
            let s = at(name, n);
            let cells = Certified::of(&s);
            let h = PI / n as f64;
            let edge = |g: &cspace::BitGrid, i: usize, j: usize| {
                [(1, 0), (n - 1, 0), (0, 1), (0, n - 1)]
                    .iter()
                    .any(|&(di, dj)| !g.get((i + di) % n, (j + dj) % n))
            };
            let mut picked = Vec::new();
            for i in 0..n {
                for j in 0..n {
                    if cells.free.get(i, j) && edge(&cells.free, i, j) {
                        picked.push((i, j, true));
                    } else if cells.occupied.get(i, j) && edge(&cells.occupied, i, j) {
                        picked.push((i, j, false));
                    }
                }
            }
            // At most 120 cells of each scene and size, spread over the list.
            let step = (picked.len() / 120).max(1);
            for &(i, j, free) in picked.iter().step_by(step) {
                let (c1, c2) = (cell_angle(n, i), cell_angle(n, j));
                for k in 0..1000 {
                    let (u, v) = match k {
                        0..=3 => ([-1.0, 1.0][k % 2], [-1.0, 1.0][k / 2]),
                        _ => (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)),
                    };
                    let q = [c1 + u * h, c2 + v * h];
                    let hits = !s.contacts_at(&q).is_empty();
                    assert_eq!(
                        hits,
                        !free,
                        "{name} at {n}: cell ({i}, {j}) certified {} but {q:?} {}",
                        if free { "free" } else { "occupied" },
                        if hits { "collides" } else { "is free" }
                    );
                }
                if free {
                    checked.0 += 1
                } else {
                    checked.1 += 1
                }
            }
        }
    }
    eprintln!("sampled {} certified-free and {} certified-occupied boundary cells, 1,000 configurations each", checked.0, checked.1);
    assert!(checked.0 > 900 && checked.1 > 400, "{checked:?}");
}

/// A negative control for the sampler: with half the slack, cells certified free do hold colliding configurations
/// (so the test above can fail, and the bound is not twice too generous).
#[test]
fn half_the_slack_is_caught_by_the_same_sampling() {
    use cspace::certify::{bounded, classify, CellKind};
    use cspace::raster::cell_angle;
    let (s, n) = (at("lab", 36), 36);
    let h = PI / n as f64;
    let half: Vec<f64> = link_slack(s.arm.lengths(), &[h, h])
        .iter()
        .map(|e| e / 2.0)
        .collect();
    let polys = bounded(&s);
    let mut wrong = 0;
    for i in 0..n {
        for j in 0..n {
            let c = [cell_angle(n, i), cell_angle(n, j)];
            if classify(&s.arm, &polys, &c, &half) != CellKind::Free {
                continue;
            }
            let corners = [
                (-1.0, -1.0),
                (-1.0, 1.0),
                (1.0, -1.0),
                (1.0, 1.0),
                (0.0, 1.0),
                (1.0, 0.0),
                (0.0, -1.0),
                (-1.0, 0.0),
            ];
            if corners
                .iter()
                .any(|&(u, v)| !s.contacts_at(&[c[0] + u * h, c[1] + v * h]).is_empty())
            {
                wrong += 1;
            }
        }
    }
    assert!(
        wrong > 0,
        "half the slack certified no colliding cell: the sampler would not notice a loose bound"
    );
}

/// Issue 29's pocket: the Workbench with its block at (0.75, 0.35) samples two free components at 1° (the second
/// the cells (4°, −2°) and (4°, −1°)); refined three levels (0.125°), certified-free cells inside (4°, −1°) belong to
/// the main certified-free component: the free space is one piece, proved.
#[test]
fn the_pocket_refined_three_levels_is_proved_connected() {
    use cspace::certify::{verdict, Refined, Verdict};
    use cspace::raster::TorusGrid;
    use cspace::T2;
    let mut s = at("workbench", 360);
    let k = s.obstacles.iter().position(|o| o.name == "block").unwrap();
    assert!(s.move_obstacle_within(k, cspace::v2(0.75, 0.35), 10.0));
    let sampled = rasterize_fast(&s, 0.0);
    let mut c = Components::new();
    assert_eq!(sampled.count(), 29_749);
    c.compute(&sampled, false, true, true);
    assert_eq!(c.count(), 2);
    for (n, want) in [(720, 2), (1440, 1)] {
        let fine = Scene {
            n1: n,
            n2: n,
            ..s.clone()
        };
        assert_eq!(
            c.compute(&rasterize_fast(&fine, 0.0), false, true, true)
                .count(),
            want,
            "sampled at {n}"
        );
    }
    c.compute(&sampled, false, true, true);
    let g = TorusGrid::new(360, 360);
    let (i, j) = g.nearest_cell(T2::from_deg(4.0, -1.0));
    let (i2, j2) = g.nearest_cell(T2::from_deg(4.0, -2.0));
    let pocket = c.label_at(i, j).unwrap();
    assert_eq!(
        c.label_at(i2, j2),
        Some(pocket),
        "the pocket is the two cells"
    );
    assert_eq!(c.sizes()[pocket as usize], 2);
    let main = T2::from_deg(90.0, 90.0);
    let coarse = Certified::of(&s);
    let refined = Refined::of(&s, &coarse, 3).unwrap();
    assert_eq!(refined.n(), (2880, 2880));
    assert_eq!(
        verdict(&refined, T2::from_deg(4.0, -1.0), main, &mut c),
        Verdict::Undecided,
        "the pocket's centre itself is not certified free"
    );
    // Some fine cell inside (4°, −1°) is certified free and in the main component.
    c.compute(&refined.free, true, true, true);
    let (mi, mj) = refined.cell_of(main);
    let main_label = c
        .label_at(mi, mj)
        .expect("the main free space is certified");
    let inside = (i * 8..i * 8 + 8).flat_map(|a| (j * 8..j * 8 + 8).map(move |b| (a, b)));
    let joined = inside
        .filter(|&(a, b)| c.label_at(a, b) == Some(main_label))
        .count();
    assert!(
        joined > 0,
        "no certified-free cell of (4°, −1°) joins the main component"
    );
    eprintln!("the pocket: {joined} of 64 fine cells of (4°, −1°) in the main certified-free component; {} classifications", refined.classified);
}

/// Refined to depth 0, the cells are the coarse ones (no cell is split); each level only turns mixed cells into
/// free or occupied ones, never the other way.
#[test]
fn refinement_only_decides_mixed_cells() {
    use cspace::certify::Refined;
    let s = at("lab", 90);
    let coarse = Certified::of(&s);
    let zero = Refined::of(&s, &coarse, 0).unwrap();
    assert_eq!(
        (zero.free.count(), zero.classified),
        (coarse.free.count(), 0)
    );
    assert_eq!(90 * 90 - zero.possible.count(), coarse.occupied.count());
    let mut last = (
        zero.free.count() as f64,
        (90 * 90 - zero.possible.count()) as f64,
        1.0,
    );
    for d in 1..=4 {
        let r = Refined::of(&s, &coarse, d).unwrap();
        let area = (1u64 << (2 * d)) as f64;
        let (free, occ) = (
            r.free.count() as f64 / area,
            (r.n().0 * r.n().1 - r.possible.count()) as f64 / area,
        );
        assert!(
            free >= last.0 && occ >= last.1,
            "depth {d}: free {free} occupied {occ} (coarse-cell units) shrank"
        );
        last = (free, occ, area);
    }
    assert!(Refined::of(&s, &coarse, 5).is_err());
}

/// Certifying a few rows at a time (as the Morph does over animation frames) gives the same cells as all at once.
#[test]
fn certifying_in_pieces_equals_certifying_at_once() {
    use cspace::certify::Refined;
    let s = at("lab", 90);
    let whole = Certified::of(&s);
    let mut pieces = Certified::empty(&s);
    for k in (0..90).step_by(7) {
        pieces.certify_rows(&s, k..k + 7);
    }
    assert_eq!(pieces, whole);
    let refined = Refined::of(&s, &whole, 2).unwrap();
    let mut by_rows = Refined::empty(&s, 2).unwrap();
    for k in (0..90).step_by(11) {
        by_rows.refine_rows(&s, &whole, k..k + 11);
    }
    assert_eq!(by_rows, refined);
}

/// The needle preset (issue 29): the 1° raster's shortest path passes between cell centres through the needle
/// (found at a configuration the exact contact test confirms), and the path through certified-free cells, checked
/// as densely, does not; the certified one is proved free besides (its segments lie in closed free cells).
#[test]
fn the_needle_slips_between_cell_centres() {
    use cspace::certify::{certified_path, fine_point, path_collision, Refined};
    use cspace::raster::readout::query_path;
    use cspace::raster::{PathSearch, TorusGrid};
    let s = presets::scene("needle").unwrap();
    let bits = rasterize_fast(&s, 0.0);
    let mut free = Components::new();
    free.compute(&bits, false, true, true);
    assert_eq!(free.count(), 1);
    let mut search = PathSearch::new();
    let sampled = query_path(&bits, &free, s.query, &mut search).expect("a sampled path");
    let g = TorusGrid::new(360, 360);
    let (k, q) = path_collision(&s, &sampled.cells, |i, j| g.point(i, j), 64).expect("it collides");
    assert_eq!(
        s.contacts_at(&q.angles()),
        vec![(1, 0)],
        "link 2 meets the needle"
    );
    let (a, b) = (sampled.cells[k], sampled.cells[k + 1]);
    assert!(
        !bits.get(a[0], a[1]) && !bits.get(b[0], b[1]),
        "both cell centres are free"
    );
    let cells = Refined::of(&s, &Certified::of(&s), 0).unwrap();
    let q0 = s.query.unwrap();
    let proved = certified_path(&cells, q0.start, q0.goal, &mut search).expect("a certified path");
    assert!(proved.moves() > sampled.moves());
    assert_eq!(
        path_collision(&s, &proved.cells, |i, j| fine_point(&cells, i, j), 256),
        None
    );
}

/// The depth inside a polygon that a certified-occupied cell rests on (issue 35: it was an all-pairs search, O(n³)
/// per segment): for segments through regular polygons of 3 to 400 vertices, the deepest point found is within
/// 1e−9 m of the best of 20,001 samples along the segment, and never deeper than the deepest sample by more than the
/// samples' spacing allows (the result is a true depth, never more).
#[test]
fn the_deepest_point_of_a_segment_inside_a_polygon() {
    use cspace::certify::segment_signed_distance;
    use cspace::{v2, ConvexPolygon, Vec2};
    let depth = |poly: &ConvexPolygon, x: Vec2| {
        let v = poly.vertices();
        (0..v.len())
            .map(|k| {
                let (p, q) = (v[k], v[(k + 1) % v.len()]);
                let e = q - p;
                (e.x * (x.y - p.y) - e.y * (x.x - p.x)) / cspace::math::norm(e)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut rng = cspace::rng::SplitMix64::new(35);
    let mut met = 0;
    for n in [3, 4, 7, 40, 400] {
        let poly = ConvexPolygon::try_new(
            (0..n)
                .map(|k| {
                    let t = k as f64 * 2.0 * PI / n as f64 + 0.1;
                    v2(0.3 + 0.5 * t.cos(), -0.2 + 0.4 * t.sin())
                })
                .collect(),
        )
        .unwrap();
        for _ in 0..40 {
            let (a, b) = (
                v2(rng.range(-0.6, 1.2), rng.range(-0.9, 0.5)),
                v2(rng.range(-0.6, 1.2), rng.range(-0.9, 0.5)),
            );
            let got = -segment_signed_distance(a, b, &poly);
            let sampled = (0..=20_000)
                .map(|k| depth(&poly, a + (b - a) * (k as f64 / 20_000.0)))
                .fold(f64::NEG_INFINITY, f64::max);
            if sampled <= 0.0 {
                continue;
            }
            met += 1;
            let spacing = cspace::math::norm(b - a) / 20_000.0;
            assert!(
                got >= sampled - 1e-9,
                "n = {n}: {got} below the sampled {sampled}"
            );
            assert!(
                got <= sampled + spacing,
                "n = {n}: {got} deeper than the samples allow ({sampled})"
            );
        }
    }
    assert!(met >= 100, "only {met} of 200 segments met their polygon");
}
