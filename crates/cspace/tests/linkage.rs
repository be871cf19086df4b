//! The four-bar linkage (issue 31): the pinned table of classes, components, windings and limits; Grashof's rule as a
//! component count on seeded random lengths; loop closure along every branch; Grübler's formula.
use cspace::linkage::{gruebler, Class, FourBar};
use cspace::rng::SplitMix64;
use cspace::ConvexPolygon;

const DEG: f64 = core::f64::consts::PI / 180.0;

/// Four seeded lengths, each 0.2 to 2 m.
fn lengths(rng: &mut SplitMix64) -> [f64; 4] {
    [0; 4].map(|_| rng.range(0.2, 2.0))
}

fn bar(r: [f64; 4]) -> FourBar {
    FourBar::new(r).unwrap()
}

#[test]
fn the_pinned_table() {
    for (r, excess, class, comps, wraps) in [
        (
            [1.0, 0.5, 1.2, 0.8],
            -0.10,
            Class::CrankRocker,
            2,
            [true, false],
        ),
        (
            [1.0, 0.9, 0.9, 0.85],
            0.05,
            Class::NonGrashof,
            1,
            [false, false],
        ),
        (
            [0.5, 1.0, 1.2, 0.8],
            -0.10,
            Class::DoubleCrank,
            2,
            [true, true],
        ),
        (
            [1.0, 0.8, 0.5, 1.2],
            -0.10,
            Class::DoubleRocker,
            2,
            [false, false],
        ),
        (
            [1.0, 0.5, 1.2, 0.7],
            0.0,
            Class::ChangePoint,
            1,
            [true, false],
        ),
    ] {
        let f = bar(r);
        assert!(
            (f.excess() - excess).abs() < 1e-12,
            "{r:?}: excess {}",
            f.excess()
        );
        assert_eq!(f.class(), class, "{r:?}");
        let c = f.circuits();
        assert_eq!(c.len(), comps, "{r:?}: {c:?}");
        assert!(c.iter().all(|k| k.wraps == wraps), "{r:?}: {c:?}");
    }
    // The limits, in closed form by the pinned check: the crank-rocker's rocker swings over [38.625°, 135.951°] on one
    // circuit (and the mirror on the other); the non-Grashof crank over |θ2| ≤ 134.094°; the double-rocker's crank
    // over [44.049°, 141.375°] and its mirror.
    let cr = bar([1.0, 0.5, 1.2, 0.8]).circuits();
    let mut rocker: Vec<[f64; 2]> = cr
        .iter()
        .map(|c| c.theta4.unwrap().map(|x| x / DEG))
        .collect();
    rocker.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let want = [[-135.951, -38.625], [38.625, 135.951]];
    for (got, want) in rocker.iter().zip(want) {
        assert!(
            (got[0] - want[0]).abs() < 5e-4 && (got[1] - want[1]).abs() < 5e-4,
            "rocker {rocker:?}"
        );
    }
    let ng = bar([1.0, 0.9, 0.9, 0.85]).circuits();
    let [a, b] = ng[0].theta2.unwrap().map(|x| x / DEG);
    assert!(
        ((b - a) - 2.0 * 134.094).abs() < 2e-3
            && ((a + b) / 2.0 - 360.0 * ((a + b) / 720.0).round()).abs() < 1e-6,
        "crank {a} … {b}"
    );
    let dr = bar([1.0, 0.8, 0.5, 1.2]).circuits();
    let mut crank: Vec<[f64; 2]> = dr
        .iter()
        .map(|c| c.theta2.unwrap().map(|x| x / DEG))
        .collect();
    for c in &mut crank {
        if c[0] > 180.0 {
            *c = [c[0] - 360.0, c[1] - 360.0];
        }
    }
    crank.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let want = [[-141.375, -44.049], [44.049, 141.375]];
    for (got, want) in crank.iter().zip(want) {
        assert!(
            (got[0] - want[0]).abs() < 5e-4 && (got[1] - want[1]).abs() < 5e-4,
            "crank {crank:?}"
        );
    }
}

/// Every configuration the branches give closes the loop to 1e−9, over seeded lengths and crank angles.
#[test]
fn every_branch_point_closes_the_loop() {
    let mut rng = SplitMix64::new(0x4BA7);
    let mut checked = 0;
    for _ in 0..300 {
        let r = lengths(&mut rng);
        let Ok(f) = FourBar::new(r) else { continue };
        for k in 0..720 {
            let t2 = -core::f64::consts::PI + k as f64 * 0.5 * DEG;
            if let Some(t4s) = f.rocker(t2) {
                for t4 in t4s {
                    assert!(
                        f.closure_error(t2, t4).abs() < 1e-9,
                        "{r:?} at θ2 {t2}, θ4 {t4}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 50_000, "{checked} configurations checked");
}

/// Grashof's rule as a count: away from the change point (|excess| > 0.05), two circuits exactly when Grashof.
#[test]
fn two_circuits_exactly_when_grashof() {
    let mut rng = SplitMix64::new(0x6AA5);
    let (mut grashof, mut not) = (0, 0);
    for _ in 0..2000 {
        let r = lengths(&mut rng);
        let Ok(f) = FourBar::new(r) else { continue };
        if f.excess().abs() <= 0.05 {
            continue;
        }
        let n = f.circuits().len();
        assert_eq!(
            n == 2,
            f.excess() < 0.0,
            "{r:?}: excess {} and {n} circuits",
            f.excess()
        );
        if f.excess() < 0.0 {
            grashof += 1
        } else {
            not += 1
        }
    }
    assert!(grashof > 200 && not > 200, "{grashof} Grashof, {not} not");
}

#[test]
fn gruebler_counts_the_chapters_mechanisms() {
    assert_eq!(
        gruebler(6, &[1; 7]),
        1,
        "figure 3.9: six links, seven revolute joints"
    );
    assert_eq!(gruebler(4, &[1; 4]), 1, "the four-bar");
    assert_eq!(gruebler(5, &[1; 5]), 2, "the five-bar");
    assert_eq!(
        gruebler(3, &[1; 2]),
        2,
        "Reach: ground, two links, two joints"
    );
}

#[test]
fn bad_lengths_are_refused_in_words() {
    for r in [
        [1.0, 0.5, 1.2, f64::NAN],
        [1.0, 0.5, 0.2, 3.0],
        [0.0, 1.0, 1.0, 1.0],
        [1e3, 1.0, 1.0, 1.0],
    ] {
        let e = FourBar::new(r).unwrap_err().to_string();
        assert!(
            e.contains("not accepted") && e.contains("r1 (ground)"),
            "{e}"
        );
    }
}

/// Walking each circuit: every parameter gives a configuration that closes the loop to 1e−9, consecutive points
/// are close on the torus (the walk is continuous, through the folds too), and `locate` finds each point again.
#[test]
fn walks_close_the_loop_are_continuous_and_locate_back() {
    let mut rng = SplitMix64::new(0x3A1C);
    let mut checked = 0;
    for _ in 0..200 {
        let r = lengths(&mut rng);
        let Ok(f) = FourBar::new(r) else { continue };
        // Near the change point the curve turns sharply where the circuits almost touch.
        if f.excess().abs() <= 0.05 {
            continue;
        }
        let circuits = f.circuits();
        for (c, circuit) in circuits.iter().enumerate() {
            let per = circuit.walk.period();
            let n = 1440;
            let mut last = f.walk_at(circuit.walk, 0.0);
            for k in 1..=n {
                let p = per * k as f64 / n as f64;
                let q = f.walk_at(circuit.walk, p);
                assert!(
                    f.closure_error(q.theta2, q.theta4).abs() < 1e-9,
                    "{r:?} c{c} p {p}"
                );
                let step = wrap(q.theta2 - last.theta2).hypot(wrap(q.theta4 - last.theta4));
                assert!(
                    step < 0.12,
                    "{r:?} circuit {c}: a jump of {step} rad at p {p}"
                );
                last = q;
                if k % 97 == 0 {
                    let (c2, p2) = f.locate(&circuits, q.theta2, q.theta4).unwrap();
                    let back = f.walk_at(circuits[c2].walk, p2);
                    let miss = wrap(back.theta2 - q.theta2).hypot(wrap(back.theta4 - q.theta4));
                    assert!(miss < 1e-7, "{r:?}: located {c2} at {p2}, {miss} rad off");
                    assert_eq!(c2, c, "{r:?}: located on the wrong circuit");
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 100_000, "{checked} configurations walked");
}

fn wrap(t: f64) -> f64 {
    cspace::math::wrap_pi(t)
}

/// Obstacles cut the curve into arcs: the blocked arcs agree with a dense sampling (every sample inside an arc
/// hits, every sample outside misses), and a block out of reach cuts nothing.
#[test]
fn a_block_cuts_the_curve_into_arcs() {
    let f = bar([1.0, 0.5, 1.2, 0.8]);
    let block = ConvexPolygon::try_rect(0.45, 0.6, 0.6, 0.75).unwrap();
    let far = ConvexPolygon::try_rect(5.0, 5.0, 5.3, 5.3).unwrap();
    let mut cut = 0;
    for circuit in f.circuits() {
        assert!(f
            .blocked_arcs(circuit.walk, 0.02, std::slice::from_ref(&far))
            .is_empty());
        let arcs = f.blocked_arcs(circuit.walk, 0.02, std::slice::from_ref(&block));
        cut += arcs.len();
        let per = circuit.walk.period();
        for k in 0..5000 {
            let p = per * (k as f64 + 0.5) / 5000.0;
            let inside = arcs.iter().any(|a| a[0] <= p && p <= a[1]);
            let near_edge = arcs
                .iter()
                .any(|a| (a[0] - p).abs() < 1e-6 || (a[1] - p).abs() < 1e-6);
            let hit = f.hits(
                f.walk_at(circuit.walk, p),
                0.02,
                std::slice::from_ref(&block),
            );
            assert!(
                near_edge || hit == inside,
                "p {p}: hit {hit}, inside an arc {inside}, arcs {arcs:?}"
            );
        }
    }
    assert!(
        cut >= 1,
        "the block beside the rocker's swing cuts the crank-rocker's curve"
    );
}
