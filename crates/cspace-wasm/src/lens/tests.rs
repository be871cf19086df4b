//! The Lens model against the chapter's Jacobian numbers and its own drags.
use cspace::math::{norm, rad, sin, unit, FRAC_PI_2, PI};
use cspace::rng::SplitMix64;
use cspace::{v2, T2};

use super::model::{chart_q, LensGrab, LensModel};

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
}

#[test]
fn choset_example_at_45_90() {
    let m = LensModel::new();
    let r = m.readout();
    assert_eq!(r.q, [45.0, 90.0]);
    let s = core::f64::consts::SQRT_2;
    let want = [[-s, -s / 2.0], [0.0, -s / 2.0]];
    for (row, want_row) in r.j.iter().zip(want) {
        for (x, w) in row.iter().zip(want_row) {
            close(*x, w, 1e-12, "J");
        }
    }
    close(r.det, 1.0, 1e-12, "det");
    close(r.l1l2_sin_theta2, 1.0, 1e-12, "L1 L2 sin θ2");
    assert_eq!(r.qdot, [1.0, 0.0]);
    close(r.tip_velocity[0], -s, 1e-12, "ẋ");
    close(r.tip_velocity[1], 0.0, 1e-12, "ẏ");
    assert!(!r.singular && !r.near_singular);
    assert!(r.status.starts_with("not singular"));
}

#[test]
fn ten_degrees_gives_ratio_28_6_for_any_theta1() {
    let mut m = LensModel::new();
    for t1 in [-170.0, -90.0, 0.0, 33.0, 45.0, 120.0, 179.0] {
        m.set_q_deg(t1, 10.0).unwrap();
        let r = m.readout();
        assert_eq!(format!("{:.3}", r.sigma1), "2.228", "σ1 at θ1 = {t1}");
        assert_eq!(format!("{:.3}", r.sigma2), "0.078", "σ2 at θ1 = {t1}");
        assert_eq!(
            format!("{:.1}", r.ratio.unwrap()),
            "28.6",
            "ratio at θ1 = {t1}"
        );
        close(r.sigma1 * r.sigma2, rad(10.0).sin(), 1e-12, "σ1σ2");
        close(
            r.sigma1 * r.sigma1 + r.sigma2 * r.sigma2,
            4.9696,
            5e-5,
            "σ1²+σ2²",
        );
        assert!(r.near_singular && !r.singular);
    }
}

#[test]
fn det_is_l1_l2_sin_theta2_on_seeded_arms() {
    let mut rng = SplitMix64::new(7);
    let mut m = LensModel::new();
    for _ in 0..500 {
        let (l1, l2) = (rng.range(0.1, 3.0), rng.range(0.1, 3.0));
        m.set_lengths(l1, l2).unwrap();
        m.set_q(T2::new(rng.range(-PI, PI), rng.range(-PI, PI)));
        let r = m.readout();
        close(
            r.det,
            l1 * l2 * sin(m.q().th2()),
            1e-12 * (1.0 + l1 * l2),
            "det",
        );
        close(r.det, r.l1l2_sin_theta2, 1e-12 * (1.0 + l1 * l2), "beside");
        close(r.sigma1 * r.sigma2, r.manipulability, 1e-9, "σ1σ2 = |det|");
        assert!(r.sigma1 >= r.sigma2);
    }
}

#[test]
fn singular_exactly_when_sin_theta2_is_zero() {
    let mut m = LensModel::new();
    for (t2, kind) in [(0.0, "straight"), (180.0, "folded"), (-180.0, "folded")] {
        m.set_q_deg(37.0, t2).unwrap();
        let r = m.readout();
        assert!(r.singular, "θ2 = {t2}");
        assert_eq!(r.singular_kind, Some(kind));
        assert_eq!(
            r.status,
            format!("singular: the arm is {kind}, motion along the arm is impossible")
        );
        assert!(r.sigma2 < 1e-12);
        // Issue 32: it was 5.26e16 at θ2 = 0, a rounding error printed as a ratio.
        assert_eq!(r.ratio, None, "σ1/σ2 is unbounded at θ2 = {t2}");
    }
    let mut rng = SplitMix64::new(11);
    for _ in 0..2000 {
        let t2 = rng.range(-PI, PI);
        m.set_q(T2::new(rng.range(-PI, PI), t2));
        let r = m.readout();
        assert_eq!(r.singular, sin(m.q().th2()).abs() <= 1e-12, "θ2 = {t2}");
    }
    // A microradian off the line is not singular.
    m.set_q(T2::new(0.3, 1e-6));
    assert!(!m.readout().singular && m.readout().near_singular);
}

#[test]
fn torques_obey_the_power_identity() {
    let mut rng = SplitMix64::new(3);
    let mut m = LensModel::new();
    m.transpose = true;
    for _ in 0..500 {
        m.set_lengths(rng.range(0.2, 2.0), rng.range(0.2, 2.0))
            .unwrap();
        m.set_q(T2::new(rng.range(-PI, PI), rng.range(-PI, PI)));
        m.set_qdot(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0))
            .unwrap();
        m.set_force_angle(rng.range(-PI, PI));
        let r = m.readout();
        let j = m.jacobian();
        let f = m.force();
        let want = j.transpose() * f;
        close(r.torques[0], want.x, 1e-12, "τ1");
        close(r.torques[1], want.y, 1e-12, "τ2");
        close(r.power[0], r.power[1], 1e-9, "τ·q̇ = f·(J q̇)");
        close(norm(v2(r.force[0], r.force[1])), 1.0, 1e-12, "unit force");
    }
}

#[test]
fn force_ellipse_long_axis_is_velocity_short_axis() {
    let mut m = LensModel::new();
    m.set_q_deg(20.0, 50.0).unwrap();
    let r = m.readout();
    let j = m.jacobian();
    let u_long = unit(rad(r.force_ellipse.angle_deg));
    let u_short = unit(rad(r.ellipse_angle_deg));
    // A force along the long axis needs the least torque: ‖Jᵀ u‖ = σ2.
    close(
        (j.transpose() * u_long).norm(),
        r.sigma2,
        1e-12,
        "‖Jᵀ u_long‖",
    );
    close(
        (j.transpose() * u_short).norm(),
        r.sigma1,
        1e-12,
        "‖Jᵀ u_short‖",
    );
    close(r.force_ellipse.long.unwrap(), 1.0 / r.sigma2, 1e-12, "1/σ2");
    assert!(r.force_ellipse.long.unwrap() > r.force_ellipse.short);
    m.set_q_deg(20.0, 0.0).unwrap();
    assert_eq!(m.readout().force_ellipse.long, None);
}

#[test]
fn ellipse_points_are_the_image_of_the_unit_circle() {
    let m = LensModel::new();
    let r = m.readout();
    let tip = v2(r.tip[0], r.tip[1]);
    let k = m.velocity_scale();
    let mut lo = f64::INFINITY;
    let mut hi: f64 = 0.0;
    for p in m.velocity_ellipse_points(3600) {
        let d = norm(p - tip) / k;
        lo = lo.min(d);
        hi = hi.max(d);
    }
    close(hi, r.sigma1, 1e-5, "max radius σ1");
    close(lo, r.sigma2, 1e-5, "min radius σ2");
}

#[test]
fn dragging_the_tip_outward_ends_straight_and_singular() {
    let mut m = LensModel::new();
    let tip = m.joints()[2];
    assert_eq!(m.down(tip, 0.05), LensGrab::Tip);
    let dir = tip / norm(tip);
    let mut last = m.readout().sigma2;
    for k in 1..=20 {
        let p = tip + dir * (0.04 * k as f64);
        assert!(m.drag(p));
        let r = m.readout();
        assert!(
            r.sigma2 <= last + 1e-12,
            "σ2 decreases: {} then {}",
            last,
            r.sigma2
        );
        last = r.sigma2;
        if norm(p) < 2.0 {
            close(norm(m.joints()[2] - p), 0.0, 1e-9, "IK reaches the pointer");
        }
    }
    let r = m.readout();
    assert!(r.singular && r.sigma2 == 0.0 && r.q[1] == 0.0);
    assert_eq!(r.singular_kind, Some("straight"));
    m.release();
    // Pulled to the base the equal-length arm folds.
    m.grab = LensGrab::Tip;
    m.drag(v2(0.0, 0.0));
    assert_eq!(m.readout().singular_kind, Some("folded"));
}

#[test]
fn joint_drags_and_elbow_flip() {
    let mut m = LensModel::new();
    let [_, elbow, tip] = m.joints();
    assert_eq!(m.down(elbow, 0.05), LensGrab::Elbow);
    m.drag(v2(0.0, 1.0));
    close(m.q().th1(), FRAC_PI_2, 1e-12, "θ1 follows the elbow");
    close(m.q().th2(), FRAC_PI_2, 1e-12, "θ2 kept");
    m.release();
    let mid = (m.joints()[1] + m.joints()[2]) / 2.0;
    assert_eq!(m.down(mid, 0.05), LensGrab::Link2);
    let e = m.joints()[1];
    m.drag(e + v2(1.0, 0.0));
    close(
        m.q().th2(),
        -FRAC_PI_2,
        1e-12,
        "link 2 points at the pointer",
    );
    assert!(!m.elbow_up);
    m.release();
    m.set_q_deg(45.0, 90.0).unwrap();
    let before = m.joints()[2];
    assert!((before - tip).norm() < 1e-12);
    m.toggle_elbow();
    close(
        norm(m.joints()[2] - before),
        0.0,
        1e-12,
        "flip keeps the tip",
    );
    close(m.q().th2(), -FRAC_PI_2, 1e-12, "flip negates θ2");
    m.transpose = true;
    let head = m.force_head();
    assert_eq!(m.down(head, 0.05), LensGrab::Force);
    m.drag(m.joints()[2] + v2(0.0, 1.0));
    close(m.force_angle(), FRAC_PI_2, 1e-12, "force direction");
}

#[test]
fn chart_points_snap_to_whole_degrees_and_the_singular_lines() {
    let d = |q: T2| {
        [
            cspace::math::deg_clean(q.th1()),
            cspace::math::deg_clean(q.th2()),
        ]
    };
    assert_eq!(d(chart_q(10.4, 33.6)), [10.0, 34.0]);
    assert_eq!(d(chart_q(-60.2, 1.2)), [-60.0, 0.0]);
    assert_eq!(d(chart_q(30.0, -179.0)), [30.0, -180.0]);
    assert_eq!(d(chart_q(30.0, 179.9)), [30.0, -180.0]);
    assert_eq!(d(chart_q(180.0, 2.0)), [-180.0, 2.0]);
}

#[test]
fn keys_step_whole_degrees() {
    let mut m = LensModel::new();
    m.nudge_deg(1.0, 0.0);
    assert_eq!(m.readout().q, [46.0, 90.0]);
    m.nudge_deg(0.0, -10.0);
    assert_eq!(m.readout().q, [46.0, 80.0]);
    m.set_q(T2::new(0.1234, 0.0051));
    m.nudge_deg(0.0, -1.0);
    assert_eq!(m.readout().q, [7.0, -1.0]);
    m.set_q_deg(179.0, 179.0).unwrap();
    m.nudge_deg(1.0, 1.0);
    assert_eq!(m.readout().q, [-180.0, -180.0]);
    assert!(m.readout().singular);
}

#[test]
fn bad_attributes_name_what_is_accepted_and_keep_state() {
    let mut m = LensModel::new();
    let before = m.readout();
    for (which, s) in [(0, "abc"), (1, ""), (0, "NaN"), (1, "1e9")] {
        let e = m.set_theta_text(which, s).unwrap_err();
        assert!(e.contains("angle in degrees"), "{e}");
    }
    for s in [
        "[1]",
        "[1, -1]",
        "1, 1",
        "[1, 1, 1]",
        "[0, 1]",
        "[\"a\", 1]",
    ] {
        let e = m.set_lengths_text(s).unwrap_err();
        assert!(e.contains("two positive link lengths"), "{s}: {e}");
    }
    let e = m.set_transpose_text(Some("maybe")).unwrap_err();
    assert!(e.contains("boolean attribute"), "{e}");
    let e = m.set_qdot_text("[1]").unwrap_err();
    assert!(e.contains("joint speeds"), "{e}");
    assert_eq!(m.readout(), before);
    m.set_lengths_text(" [1.5, 0.5] ").unwrap();
    m.set_theta_text(1, " 30 ").unwrap();
    m.set_transpose_text(Some("")).unwrap();
    let r = m.readout();
    assert_eq!(
        (r.lengths, r.q, r.transpose),
        ([1.5, 0.5], [45.0, 30.0], true)
    );
    m.set_transpose_text(None).unwrap();
    assert!(!m.readout().transpose);
}

/// Issue 18.10: a positive σ2 is never "0.0 % of σ1".
#[test]
fn tiny_shares_read_less_than_a_tenth_of_a_percent() {
    use super::readout::share;
    assert_eq!(share(0.0004), "< 0.1\u{a0}%");
    assert_eq!(share(0.035), "3.5\u{a0}%");
    let mut m = LensModel::new();
    m.set_q_deg(0.0, 0.01).unwrap();
    let r = m.readout();
    assert!(
        r.near_singular && !r.status.contains("0.0 %"),
        "{}",
        r.status
    );
    assert!(r.status.contains("< 0.1"), "{}", r.status);
}

/// Issue 18.9: the Jᵀ force direction has keys, PageUp and PageDown, and they do nothing while Jᵀ is off.
#[test]
fn page_keys_turn_the_force() {
    use crate::lens::Lens;
    use crate::widget::Widget;
    let mut w = Lens::new();
    assert!(
        !Widget::key(&mut w, 0, "PageUp", false).unwrap(),
        "Jᵀ off: not used"
    );
    Widget::set(&mut w, "transpose", Some("true")).unwrap();
    let a0 = w.model.force_angle();
    assert!(Widget::key(&mut w, 0, "PageUp", false).unwrap());
    assert!((w.model.force_angle() - a0 - 5f64.to_radians()).abs() < 1e-12);
    assert!(Widget::key(&mut w, 0, "PageDown", true).unwrap());
    assert!((w.model.force_angle() - a0 + 10f64.to_radians()).abs() < 1e-12);
}

/// Exercise 4's second fact: ‖J‖² = σ1² + σ2² = L1² + 2 L2² + 2 L1 L2 cos θ2, whatever θ1.
#[test]
fn norm_sq_is_the_sum_of_squared_singular_values() {
    let mut m = LensModel::new();
    for (t1, t2) in [(0.0, 10.0), (70.0, 10.0), (-120.0, 135.0)] {
        m.set_q_deg(t1, t2).unwrap();
        let r = m.readout();
        close(
            r.norm_sq,
            r.sigma1.powi(2) + r.sigma2.powi(2),
            1e-12,
            "σ1² + σ2²",
        );
        close(
            r.norm_sq,
            3.0 + 2.0 * cspace::math::cos(rad(t2)),
            1e-12,
            "3 + 2 cos θ2",
        );
    }
}
