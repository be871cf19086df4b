//! Certified cells (issue 29): the pinned counts, and the bound held by sampling inside cells.
use cspace::certify::{link_slack, Certified};
use cspace::math::PI;
use cspace::raster::{rasterize_fast, Components};
use cspace::{presets, Scene};

fn at(name: &str, n: usize) -> Scene {
    Scene { n1: n, n2: n, ..presets::scene(name).unwrap() }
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
        let got = (got_free, cells.free.count(), got_comps, cells.free_components(&mut c));
        assert_eq!(got, (free, cert, comps, cert_comps), "{name} at {n}");
    }
    let e = link_slack(&[1.0, 1.0], &[PI / 360.0, PI / 360.0]);
    assert!((e[0] - 0.008727).abs() < 5e-7 && (e[1] - 0.026180).abs() < 5e-7, "{e:?}");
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
    for name in ["micro", "workbench", "lab", "buried"] {
        for n in [36, 90, 360] {
            let s = at(name, n);
            let cells = Certified::of(&s);
            let h = PI / n as f64;
            let edge = |g: &cspace::BitGrid, i: usize, j: usize| {
                [(1, 0), (n - 1, 0), (0, 1), (0, n - 1)].iter().any(|&(di, dj)| !g.get((i + di) % n, (j + dj) % n))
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
                    assert_eq!(hits, !free, "{name} at {n}: cell ({i}, {j}) certified {} but {q:?} {}", if free { "free" } else { "occupied" }, if hits { "collides" } else { "is free" });
                }
                if free { checked.0 += 1 } else { checked.1 += 1 }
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
    use cspace::certify::{classify, CellKind};
    use cspace::raster::cell_angle;
    let (s, n) = (at("lab", 36), 36);
    let h = PI / n as f64;
    let half: Vec<f64> = link_slack(s.arm.lengths(), &[h, h]).iter().map(|e| e / 2.0).collect();
    let polys: Vec<_> = s.polygons().collect();
    let mut wrong = 0;
    for i in 0..n {
        for j in 0..n {
            let c = [cell_angle(n, i), cell_angle(n, j)];
            if classify(&s.arm, &polys, &c, &half) != CellKind::Free {
                continue;
            }
            let corners = [(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0), (0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)];
            if corners.iter().any(|&(u, v)| !s.contacts_at(&[c[0] + u * h, c[1] + v * h]).is_empty()) {
                wrong += 1;
            }
        }
    }
    assert!(wrong > 0, "half the slack certified no colliding cell: the sampler would not notice a loose bound");
}
