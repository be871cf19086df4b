//! The Morph model against what a reader does to it: flip the elbow, drag the tip, drag a block away, play and stop.
use cspace::math::{deg, norm, rad};
use cspace::{v2, T2};

use super::model::{Grab, MorphModel};

/// The lab as the chapter's first Morph opens it: q = (90°, −60°).
fn lab() -> MorphModel {
    let mut m = MorphModel::from_preset("lab").unwrap();
    m.set_q(T2::new(rad(90.0), rad(-60.0)));
    m
}

fn tip(m: &MorphModel) -> cspace::Vec2 {
    m.scene.arm.tip(&m.q.angles())
}

/// Issue 18.1: the elbow flag and q never disagree, and Flip moves the arm to its mirror with the same tip.
#[test]
fn flip_elbow_mirrors_the_arm_on_a_fresh_page() {
    let mut m = lab();
    assert_eq!(m.readout().q, [90.0, -60.0]);
    assert!(!m.readout().elbow_up, "θ2 = −60° is the elbow-down branch");
    let before = tip(&m);
    m.toggle_elbow();
    let r = m.readout();
    assert!(r.elbow_up);
    assert!((r.q[1] - 60.0).abs() < 1e-9, "θ2 changes sign: {:?}", r.q);
    assert!(norm(tip(&m) - before) < 1e-12, "the tip stays");
    m.toggle_elbow();
    assert!((deg(m.q.th1()) - 90.0).abs() < 1e-9 && (deg(m.q.th2()) + 60.0).abs() < 1e-9);
}

/// Issue 18.1: a 2 px drag of the tip moves the tip about 2 px, not to the mirror pose.
#[test]
fn a_small_tip_drag_moves_the_tip_a_small_distance() {
    let mut m = lab();
    let t = tip(&m);
    let slack = 0.01;
    assert_eq!(m.workspace_down(t, slack), Grab::Tip);
    let to = t + v2(0.005, 0.0);
    assert!(m.workspace_move(to, slack));
    assert!(norm(tip(&m) - to) < 1e-9, "tip follows the pointer");
    assert!(
        deg(m.q.th2()) < 0.0 && (deg(m.q.th2()) + 60.0).abs() < 2.0,
        "stays elbow-down: {:?}",
        m.readout().q
    );
}

/// Issue 18.1: setting q on either branch (keys, the chart, a permalink) sets the flag that matches it.
#[test]
fn q_sets_the_elbow_flag() {
    let mut m = lab();
    for (t2, up) in [
        (60.0, true),
        (-60.0, false),
        (0.0, false),
        (10.0, true),
        (180.0, true),
    ] {
        m.set_q(T2::new(rad(30.0), rad(t2)));
        assert_eq!(m.readout().elbow_up, up, "θ2 = {t2}");
    }
}

/// Issue 18.3: a block dragged far outside the drawn workspace stays wholly inside it.
#[test]
fn a_dragged_block_stays_inside_the_window() {
    let mut m = lab();
    let w = m.window();
    for far in [v2(2.6, 2.6), v2(-9.0, 0.3), v2(0.0, -40.0)] {
        m.move_obstacle_to(0, far);
        for v in m.scene.obstacles[0].polygon.vertices() {
            assert!(
                v.x.abs() <= w + 1e-9 && v.y.abs() <= w + 1e-9,
                "vertex {v:?} outside ±{w} after drag to {far:?}"
            );
        }
    }
}

/// Issue 18.3: Stop returns the block and the arm to where Play began; grabbing something stops without undoing.
#[test]
fn stop_returns_to_where_play_began() {
    let mut m = lab();
    let (q0, c0) = (m.q, m.scene.obstacles[0].polygon.centroid());
    m.set_playing(true);
    for _ in 0..40 {
        m.step_play(0.1);
    }
    assert!(
        norm(m.scene.obstacles[0].polygon.centroid() - c0) > 1e-3,
        "play moved the block"
    );
    m.set_playing(false);
    assert!(!m.playing());
    assert_eq!(
        m.scene.obstacles[0].polygon.centroid(),
        c0,
        "exactly back, to the last bit"
    );
    assert_eq!((m.q.th1(), m.q.th2()), (q0.th1(), q0.th2()));
    let r = m.readout();
    assert!(!r.elbow_up);
    m.set_playing(true);
    m.step_play(0.2);
    let moved = m.scene.obstacles[0].polygon.centroid();
    m.workspace_down(v2(5.0, 5.0), 0.01);
    assert!(!m.playing());
    assert!(
        norm(m.scene.obstacles[0].polygon.centroid() - moved) < 1e-12,
        "a grab keeps what Play did"
    );
}
