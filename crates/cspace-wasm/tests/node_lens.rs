//! The Jacobian Lens handle under node (wasm-pack test --node): the readout the element shows, through the same
//! handle and the same serializer, checked against the chapter's numbers and against the core directly.
use cspace::jacobian::jacobian2;
use cspace::math::{rad, sin};
use cspace::rng::SplitMix64;
use cspace_wasm::lens::Lens;
use serde::Deserialize;
use wasm_bindgen_test::*;

mod common;
use common::{act, set};

#[derive(Deserialize, Debug)]
#[serde(rename_all = "camelCase")]
struct Readout {
    q: [f64; 2],
    lengths: [f64; 2],
    j: [[f64; 2]; 2],
    det: f64,
    l1l2_sin_theta2: f64,
    sigma1: f64,
    sigma2: f64,
    ratio: Option<f64>,
    manipulability: f64,
    singular: bool,
    singular_kind: Option<String>,
    status: String,
    qdot: [f64; 2],
    tip_velocity: [f64; 2],
    transpose: bool,
    force: [f64; 2],
    torques: [f64; 2],
    power: [f64; 2],
}

fn read(l: &Lens) -> Readout {
    let v = l.readout().map_err(|_| "readout").unwrap();
    serde_wasm_bindgen::from_value(v).unwrap()
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
}

#[wasm_bindgen_test]
fn choset_example() {
    let l = Lens::new();
    let r = read(&l);
    assert_eq!(
        (r.q, r.lengths, r.qdot),
        ([45.0, 90.0], [1.0, 1.0], [1.0, 0.0])
    );
    let s = core::f64::consts::SQRT_2;
    let want = [[-s, -s / 2.0], [0.0, -s / 2.0]];
    for (row, want_row) in r.j.iter().zip(want) {
        for (x, w) in row.iter().zip(want_row) {
            close(*x, w, 1e-12, "J");
        }
    }
    close(r.det, 1.0, 1e-12, "det J");
    close(r.l1l2_sin_theta2, 1.0, 1e-12, "L1 L2 sin θ2");
    // J·(1, 0) = (−√2, 0) = (−1.4142, 0): the shoulder alone moves the tip straight left.
    close(r.tip_velocity[0], -s, 1e-12, "J·(1,0) x");
    assert_eq!(format!("{:.4}", r.tip_velocity[0]), "-1.4142");
    close(r.tip_velocity[1], 0.0, 1e-12, "J·(1,0) y");
    assert!(!r.singular && r.singular_kind.is_none());
}

#[wasm_bindgen_test]
fn ten_degrees_for_several_theta1() {
    let mut l = Lens::new();
    for t1 in ["-150", "-45", "0", "45", "90", "170"] {
        set(&mut l, "theta1", t1).unwrap();
        set(&mut l, "theta2", "10").unwrap();
        let r = read(&l);
        assert_eq!(format!("{:.3}", r.sigma1), "2.228", "θ1 = {t1}");
        assert_eq!(format!("{:.3}", r.sigma2), "0.078", "θ1 = {t1}");
        assert_eq!(format!("{:.1}", r.ratio.unwrap()), "28.6", "θ1 = {t1}");
        close(
            r.manipulability,
            0.173_648_177_666_930_3,
            1e-12,
            "σ1σ2 = sin 10°",
        );
    }
}

#[wasm_bindgen_test]
fn det_is_l1_l2_sin_theta2_on_seeded_arms() {
    let mut rng = SplitMix64::new(2026);
    let mut l = Lens::new();
    for _ in 0..300 {
        let (l1, l2) = (rng.range(0.1, 3.0), rng.range(0.1, 3.0));
        set(&mut l, "lengths", &format!("[{l1}, {l2}]")).unwrap();
        let (a, b) = (rng.range(-180.0, 180.0), rng.range(-180.0, 180.0));
        set(&mut l, "q", &format!("[{a}, {b}]")).unwrap();
        let r = read(&l);
        assert_eq!(r.lengths, [l1, l2]);
        let tol = 1e-12 * (1.0 + l1 * l2);
        close(r.det, l1 * l2 * sin(rad(b)), tol, "det J = L1 L2 sin θ2");
        close(
            r.det,
            r.l1l2_sin_theta2,
            tol,
            "the two printed side by side",
        );
        // And the handle's J is the core's J.
        let j = jacobian2(
            &cspace::Arm::try_new(vec![l1, l2], 0.0).unwrap(),
            [rad(a), rad(b)],
        );
        close(r.j[0][0], j[(0, 0)], 1e-12, "J00");
        close(r.j[1][1], j[(1, 1)], 1e-12, "J11");
    }
}

#[wasm_bindgen_test]
fn singular_exactly_when_sin_theta2_is_zero() {
    let mut l = Lens::new();
    for (t2, kind) in [("0", "straight"), ("180", "folded"), ("-180", "folded")] {
        set(&mut l, "theta2", t2).unwrap();
        let r = read(&l);
        assert!(r.singular, "θ2 = {t2}");
        assert_eq!(r.singular_kind.as_deref(), Some(kind));
        assert!(r.status.contains("motion along the arm is impossible"));
    }
    let mut rng = SplitMix64::new(99);
    for _ in 0..1000 {
        let b = rng.range(-180.0, 180.0);
        set(&mut l, "q", &format!("[10, {b}]")).unwrap();
        assert_eq!(read(&l).singular, sin(rad(b)).abs() <= 1e-12, "θ2 = {b}°");
    }
    set(&mut l, "q", "[10, 0.001]").unwrap();
    assert!(!read(&l).singular);
}

#[wasm_bindgen_test]
fn torques_obey_the_power_identity() {
    let mut rng = SplitMix64::new(5);
    let mut l = Lens::new();
    set(&mut l, "transpose", "").unwrap();
    for _ in 0..300 {
        let q = format!(
            "[{}, {}]",
            rng.range(-180.0, 180.0),
            rng.range(-180.0, 180.0)
        );
        set(&mut l, "q", &q).unwrap();
        act(
            &mut l,
            "qdot",
            &[rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)],
        )
        .unwrap();
        set(&mut l, "force-angle", &rng.range(-180.0, 180.0).to_string()).unwrap();
        let r = read(&l);
        assert!(r.transpose);
        // τ = Jᵀ f entry by entry, and τ·q̇ = f·(J q̇).
        close(
            r.torques[0],
            r.j[0][0] * r.force[0] + r.j[1][0] * r.force[1],
            1e-12,
            "τ1",
        );
        close(
            r.torques[1],
            r.j[0][1] * r.force[0] + r.j[1][1] * r.force[1],
            1e-12,
            "τ2",
        );
        let tq = r.torques[0] * r.qdot[0] + r.torques[1] * r.qdot[1];
        let fv = r.force[0] * r.tip_velocity[0] + r.force[1] * r.tip_velocity[1];
        close(tq, fv, 1e-12, "power");
        close(r.power[0], r.power[1], 1e-12, "power in the readout");
    }
}

#[wasm_bindgen_test]
fn bad_values_are_refused_and_the_state_kept() {
    let mut l = Lens::new();
    assert!(set(&mut l, "theta1", "north").is_err());
    assert!(set(&mut l, "lengths", "[1]").is_err());
    assert!(set(&mut l, "lengths", "[1, 0]").is_err());
    assert!(set(&mut l, "transpose", "maybe").is_err());
    assert!(set(&mut l, "qdot", "fast").is_err());
    let r = read(&l);
    assert_eq!(
        (r.q, r.lengths, r.transpose),
        ([45.0, 90.0], [1.0, 1.0], false)
    );
}
