//! Exercise 5: the three-link arm on T³.
use cspace::raster::{cell_angle, rasterize_per_cell, Components};
use cspace::raster3::{rasterize3_fast, rasterize3_per_cell};
use cspace::{presets, Arm, Scene};

#[test]
fn zero_third_link_slice_is_the_two_link_grid() {
    for name in ["micro", "lab"] {
        let s = presets::scene(name).unwrap();
        let n = 120;
        let s2 = Scene {
            n1: n,
            n2: n,
            ..s.clone()
        };
        let arm3 = Arm::try_new(
            vec![s.arm.lengths()[0], s.arm.lengths()[1], 0.0],
            s.arm.radius(),
        )
        .unwrap();
        let t3 = rasterize3_fast(&arm3, arm3.radius(), &s, [n, n, 16]).unwrap();
        let k0 = (0..16).find(|&k| cell_angle(16, k) == 0.0).unwrap();
        assert_eq!(
            t3.slice(k0),
            rasterize_per_cell(&s2, 0.0),
            "{name}: θ3 = 0 slice with L3 = 0"
        );
    }
}

#[test]
fn fast_t3_equals_per_cell_t3() {
    let s = presets::scene("lab").unwrap();
    for (l3, r) in [(0.5, 0.03), (0.3, 0.0), (0.8, 0.05)] {
        let arm = Arm::try_new(vec![1.0, 1.0, l3], r).unwrap();
        for n in [[24, 30, 36], [40, 40, 40]] {
            let fast = rasterize3_fast(&arm, r, &s, n).unwrap();
            let slow = rasterize3_per_cell(&arm, r, &s, n);
            assert_eq!(fast, slow, "L3 = {l3}, r = {r}, n = {n:?}");
        }
    }
}

#[test]
fn t3_components_wrap_all_three_axes() {
    let s = presets::scene("workbench").unwrap();
    let arm = Arm::try_new(vec![1.0, 1.0, 0.5], 0.03).unwrap();
    let t3 = rasterize3_fast(&arm, 0.03, &s, [36, 36, 36]).unwrap();
    let mut c = Components::new();
    let free = t3.components(false, &mut c);
    let qo = t3.components(true, &mut c);
    assert!(free >= 1 && qo >= 1);
    // A single band through the θ3 seam is one component, not two.
    let mut g = cspace::raster3::Raster3::new(8, 8, 8);
    for i in 0..8 {
        for j in 0..8 {
            g.bits.set(i * 8 + j, 0, true);
            g.bits.set(i * 8 + j, 7, true);
        }
    }
    assert_eq!(g.components(true, &mut c), 1);
    assert_eq!(g.components(false, &mut c), 1);
    let r = cspace::raster3::readout(&s, 0.5, 36, 3).unwrap();
    assert_eq!(r.cells, 36 * 36 * 36);
    use cspace::raster3::{readout, Raster3Error};
    let e = readout(&s, f64::NAN, 36, 3).unwrap_err();
    assert!(matches!(e, Raster3Error::ThirdLink { .. }), "{e:?}");
    assert!(e.to_string().contains("between 0 and 1000 m"), "{e}");
    let e = readout(&s, 0.5, 400, 3).unwrap_err();
    assert_eq!(e, Raster3Error::Cells { n: 400 });
    assert!(e.to_string().contains("8 and 360"), "{e}");
}

#[test]
fn per_obstacle_rasters_unite_to_the_scene_raster() {
    use cspace::raster3::{rasterize3_obstacle, Raster3};
    for name in ["workbench", "lab", "micro"] {
        let s = presets::scene(name).unwrap();
        let arm = cspace::raster3::arm3(&s, 0.5).unwrap();
        let n = [30, 36, 24];
        let mut union = Raster3::new(n[0], n[1], n[2]);
        for p in s.polygons() {
            union.union_with(&rasterize3_obstacle(&arm, arm.radius(), p, n).unwrap());
        }
        let whole = rasterize3_fast(&arm, arm.radius(), &s, n).unwrap();
        assert!(whole.count() > 0, "{name}: the scene must occupy something");
        assert_eq!(union, whole, "{name}: QO(A ∪ B) = QO(A) ∪ QO(B)");
    }
}

#[test]
fn slices_cut_in_one_pass_equal_the_cells() {
    // Rows longer than a word on both axes (n2 = 130, n3 = 150), with empty, full and mixed rows.
    let s = presets::scene("lab").unwrap();
    let arm = Arm::try_new(vec![1.0, 1.0, 0.5], 0.03).unwrap();
    let n = [70, 130, 150];
    let t3 = rasterize3_fast(&arm, 0.03, &s, n).unwrap();
    let rows = |full: bool| {
        (0..n[0] * n[1])
            .filter(|&r| (0..n[2]).all(|k| t3.bits.get(r, k) == full))
            .count()
    };
    assert!(
        rows(true) > 0 && rows(false) > 0,
        "the raster has full and empty rows"
    );
    let ks = [0, 1, 63, 64, 65, 100, 127, 128, 149, 64];
    let cut = t3.slices(&ks);
    for (&k, g) in ks.iter().zip(&cut) {
        let mut want = cspace::raster::BitGrid::new(n[0], n[1]);
        for i in 0..n[0] {
            for j in 0..n[1] {
                want.set(i, j, t3.get(i, j, k));
            }
        }
        assert_eq!(g, &want, "slice {k} cut with the others");
        assert_eq!(t3.slice(k), want, "slice {k} alone");
        assert!(want.count() > 0, "slice {k} is not empty");
    }
}

#[test]
fn a_block_rasterized_again_in_place_is_the_fresh_raster_and_lists_its_rows() {
    use cspace::raster3::{rasterize3_obstacle, rasterize3_obstacle_into, Raster3};
    let s = presets::scene("workbench").unwrap();
    let arm = cspace::raster3::arm3(&s, 0.5).unwrap();
    let n = [40, 70, 130];
    let block = s.obstacles[0].polygon.clone();
    let (mut held, mut rows) = (Raster3::new(n[0], n[1], n[2]), Vec::new());
    // A block carried across the arm's reach: near the base (link 1's slabs), mid-way, at the wrist's reach.
    for step in 0..8 {
        let d = cspace::v2(-0.2 * step as f64, 0.1 * step as f64);
        let moved = block.translated(d);
        assert!(rasterize3_obstacle_into(
            &arm,
            arm.radius(),
            &moved,
            &mut held,
            &mut rows
        ));
        let fresh = rasterize3_obstacle(&arm, arm.radius(), &moved, n).unwrap();
        assert_eq!(held, fresh, "step {step}");
        let occupied: Vec<usize> = (0..n[0] * n[1])
            .filter(|&r| held.bits.row_count(r) > 0)
            .collect();
        assert_eq!(
            rows, occupied,
            "step {step}: the rows listed are the rows occupied, ascending"
        );
        let ks = [0, 1, 63, 64, 65, 129];
        assert_eq!(
            held.slices_in_rows(&ks, &rows),
            fresh.slices(&ks),
            "step {step}: slices"
        );
    }
    let two = Arm::try_new(vec![1.0, 1.0], 0.03).unwrap();
    let before = held.clone();
    assert!(!rasterize3_obstacle_into(
        &two, 0.03, &block, &mut held, &mut rows
    ));
    assert_eq!(held, before, "a two-link arm changes nothing");
}

/// The rasterizer a widget keeps: a held obstacle's in-place steps, a moved one's update and a release each leave
/// the raster, the slices it cuts and (after refining) the counts equal to rasterizing the moved scene whole.
#[test]
fn the_kept_rasterizer_equals_a_whole_raster_after_every_move() {
    use cspace::raster3::{arm3, Raster3, Rasterizer3, Readout3};
    let mut scene = presets::scene("workbench").unwrap();
    scene.arm = arm3(&scene, 0.5).unwrap();
    let (n, half) = (36, scene.view_half_width());
    let whole = |s: &Scene| rasterize3_fast(&s.arm, s.arm.radius(), s, [n; 3]).unwrap();
    let counted = |r: &Raster3| Readout3::of(r, 0.5, 0, &mut Components::new());
    let mut t = Rasterizer3::default();
    t.rasterize(&scene.arm, scene.polygons(), n);
    assert_eq!(t.raster(), &whole(&scene));
    let start = scene.obstacles[0].polygon.centroid();
    let ks = [0, 9, 20];
    for step in 1..=4 {
        let c = start + cspace::v2(-0.12 * step as f64, 0.05 * step as f64);
        assert!(scene.move_obstacle_within(0, c, half));
        let grids = t
            .update_held(&scene.arm, 0, &scene.obstacles[0].polygon, &ks)
            .unwrap();
        let want = whole(&scene);
        assert_eq!(t.raster(), &want, "held step {step}");
        assert_eq!(grids, want.slices(&ks), "held step {step}: the slices cut");
        assert!(t.components_pending());
        assert_eq!(
            t.counts().occupied,
            want.count(),
            "held step {step}: occupied counted row by row"
        );
    }
    t.release();
    assert!(t.refine_components() && !t.refine_components());
    let (r, want) = (t.counts(), counted(t.raster()));
    assert_eq!(
        (r.qo_components, r.free_components),
        (want.qo_components, want.free_components)
    );
    // A key on another obstacle: only it is rasterized again.
    let c = scene.obstacles[1].polygon.centroid() + cspace::v2(0.1, -0.1);
    assert!(scene.move_obstacle_within(1, c, half));
    assert!(t.update(&scene.arm, 1, &scene.obstacles[1].polygon));
    assert_eq!(t.raster(), &whole(&scene));
    assert!(!t.components_pending());
    assert!(
        !t.update(&scene.arm, 99, &scene.obstacles[1].polygon),
        "no raster for index 99"
    );
    // Obstacle 2 held, then a key on obstacle 0 meanwhile: the held one's raster is kept as the hold left it.
    let c = scene.obstacles[2].polygon.centroid() + cspace::v2(0.0, 0.15);
    assert!(scene.move_obstacle_within(2, c, half));
    t.update_held(&scene.arm, 2, &scene.obstacles[2].polygon, &ks)
        .unwrap();
    let c = scene.obstacles[0].polygon.centroid() + cspace::v2(0.05, 0.0);
    assert!(scene.move_obstacle_within(0, c, half));
    assert!(t.update(&scene.arm, 0, &scene.obstacles[0].polygon));
    assert_eq!(t.raster(), &whole(&scene), "a key while another is held");
    let mut fresh = Rasterizer3::default();
    fresh.rasterize(&scene.arm, scene.polygons(), n);
    assert!(
        t.to_bytes() == fresh.to_bytes(),
        "each obstacle's kept raster is the moved scene's"
    );
}

/// Issue 35: the rasterizer keeps each obstacle's raster as its occupied rows, so what it holds for many blocks is
/// a small part of a whole raster per block.
#[test]
fn the_kept_rasterizer_holds_each_obstacle_in_its_occupied_rows() {
    use cspace::raster3::{arm3, Rasterizer3};
    let mut scene = presets::scene("workbench").unwrap();
    scene.arm = arm3(&scene, 0.5).unwrap();
    let n = 90;
    let mut t = Rasterizer3::default();
    t.rasterize(&scene.arm, scene.polygons(), n);
    let whole = n * n * n.div_ceil(64) * 8;
    let k = scene.obstacles.len();
    let kept = t.kept_bytes();
    assert!(
        kept < k * whole / 2,
        "{k} obstacles keep {kept} bytes; whole rasters would be {}",
        k * whole
    );
}

/// Issue 34.2: what a Worker computes comes back as bytes; read again they are the same rasters and counts, and a
/// message cut short, lengthened or of another form is refused rather than read wrong.
#[test]
fn the_kept_rasterizer_survives_its_bytes_and_refuses_bad_ones() {
    use cspace::raster3::{arm3, Rasterizer3};
    let mut scene = presets::scene("workbench").unwrap();
    scene.arm = arm3(&scene, 0.5).unwrap();
    let n = 40;
    let mut calls = Vec::new();
    let mut t = Rasterizer3::default();
    t.rasterize_with(&scene.arm, scene.polygons(), n, &mut |done, total| {
        calls.push((done, total))
    });
    let k = scene.obstacles.len();
    assert_eq!(
        calls,
        (1..=k).map(|d| (d, k)).collect::<Vec<_>>(),
        "one call per obstacle"
    );
    let mut whole = Rasterizer3::default();
    whole.rasterize(&scene.arm, scene.polygons(), n);
    assert_eq!(t.raster(), whole.raster());
    let bytes = t.to_bytes();
    let back = Rasterizer3::from_bytes(&bytes).unwrap();
    assert_eq!(back.raster(), t.raster());
    assert_eq!(back.counts(), t.counts());
    assert!(!back.components_pending());
    let again = back.to_bytes();
    assert!(
        again == bytes,
        "read back, it writes the same bytes: {} vs {}, first difference at {:?}",
        again.len(),
        bytes.len(),
        again.iter().zip(&bytes).position(|(a, b)| a != b)
    );
    assert!(t.counts().free_components > 0 && t.counts().occupied > 0);
    // The same scene moved on from the read one: an update equals one from the original.
    let (mut a, mut b) = (back, t);
    assert!(scene.move_obstacle_within(
        0,
        scene.obstacles[0].polygon.centroid() + cspace::v2(0.1, 0.0),
        2.0
    ));
    assert!(a.update(&scene.arm, 0, &scene.obstacles[0].polygon));
    assert!(b.update(&scene.arm, 0, &scene.obstacles[0].polygon));
    assert_eq!((a.raster(), a.counts()), (b.raster(), b.counts()));
    for bad in [
        &bytes[..bytes.len() - 8],
        &bytes[4..],
        &[bytes.as_slice(), &[0; 8]].concat()[..],
        b"T3R1",
    ] {
        assert!(
            Rasterizer3::from_bytes(bad).is_err(),
            "{} bytes accepted",
            bad.len()
        );
    }
    // A header that asks for more than the finest T³ (1°, n = 360), or for more rows than the message holds, is
    // refused before its union (1024³ bits: 128 MiB) or its rows are allocated.
    let words = |w: &[u64]| {
        [
            &bytes[..4],
            &w.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>()[..],
        ]
        .concat()
    };
    for bad in [
        words(&[1024, 0, 0, 0, 0]),
        words(&[361, 0, 0, 0, 0]),
        words(&[360, 1, 0, 0, 0, 129_600]),
    ] {
        assert!(
            Rasterizer3::from_bytes(&bad).is_err(),
            "{:?} accepted",
            &bad[4..]
        );
    }
    let mut lying = bytes.clone();
    lying[4 + 16] ^= 1; // the occupied count
    assert!(
        Rasterizer3::from_bytes(&lying).is_err(),
        "a count that does not match its cells"
    );
}
