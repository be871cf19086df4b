//! `<heading-planner>` against the core and against what a reader does to it (Exercise 6).
use cspace::math::rad;
use cspace::translate::{sweep, TranslationScene};
use cspace::v2;

use super::handle::{HeadingPlanner, PLANE, STRIP};
use super::model::{Item, PlannerModel};
use crate::widget::testing::{apply_state, refuses};
use crate::widget::Widget;

fn rod() -> PlannerModel {
    PlannerModel::from_preset("rod").unwrap()
}

/// numbers.md: at 0° two components and no path; at 90° one and a path; 214 headings; boundaries ±36.87°, ±143.13°.
#[test]
fn the_rod_reads_the_pinned_numbers() {
    let mut m = rod();
    let r = m.readout();
    assert_eq!(
        (r.start_free, r.goal_free, r.free_components, r.path_exists),
        (true, true, 2, false)
    );
    assert_eq!(r.headings_with_path, 214);
    assert_eq!(
        r.boundary_headings,
        vec![-143.130102, -36.869898, 36.869898, 143.130102]
    );
    m.set_theta_deg(90.0).unwrap();
    let r = m.readout();
    assert_eq!((r.free_components, r.path_exists), (1, true));
    let p = r.path.unwrap();
    assert_eq!((p[0], *p.last().unwrap()), ([0.0, -1.5], [0.0, 1.5]));
}

/// After a drag the readout is the core's verdict and sweep of the dragged scene.
#[test]
fn a_moved_wall_changes_the_strip_as_the_core_says() {
    let mut m = rod();
    let c = m.position(Item::Obstacle(1)).unwrap();
    assert!(m.move_to(Item::Obstacle(1), c + v2(0.3, 0.0)));
    let r = m.readout();
    let s: TranslationScene = m.scene.clone();
    let sw = sweep(&s, 1.0).unwrap();
    let v = s.verdict(rad(r.theta));
    assert_eq!(r.headings_with_path, sw.with_path());
    assert!(
        r.headings_with_path > 214,
        "a wider gap passes more headings: {}",
        r.headings_with_path
    );
    assert_eq!(r.boundary_headings, sw.boundaries);
    assert_eq!(
        (r.free_components, r.path_exists),
        (v.free_components, v.path_exists)
    );
}

#[test]
fn bad_values_are_refused_and_change_nothing() {
    let mut w = HeadingPlanner::new("rod").unwrap();
    refuses(
        &mut w,
        &[
            ("theta", "NaN", "heading in degrees"),
            ("theta", "1e300", "heading in degrees"),
            ("theta", "", "heading in degrees"),
            ("preset", "moon", "use: rod"),
            ("scene", "{", "JSON"),
            (
                "scene",
                r#"{"robot": [[0,0],[1,0],[0,1]], "obstacles": [], "bounds": [0,0,1,1], "start": [2,2], "goal": [0,0]}"#,
                "outside bounds",
            ),
            ("pick", "moon", "use one of"),
            ("colour", "1", "use one of"),
        ],
    );
}

#[test]
fn the_state_round_trips() {
    let mut a = HeadingPlanner::new("rod").unwrap();
    Widget::set(&mut a, "theta", Some("50")).unwrap();
    Widget::act(&mut a, "move", &[0.0, -1.0, 0.5]).unwrap();
    let mut b = HeadingPlanner::new("rod").unwrap();
    apply_state(&mut b, &Widget::state(&a));
    assert_eq!(Widget::state(&a), Widget::state(&b));
    assert_eq!(a.model().readout(), b.model().readout());
}

#[test]
fn keys_turn_the_heading_and_move_the_picked_item() {
    let mut w = HeadingPlanner::new("rod").unwrap();
    Widget::resize(&mut w, &[(400.0, 400.0), (600.0, 70.0)]);
    assert!(Widget::key(&mut w, STRIP, "ArrowRight", true).unwrap());
    assert_eq!(w.model().readout().theta, 10.0);
    assert!(Widget::key(&mut w, PLANE, "n", false).unwrap());
    assert!(Widget::key(&mut w, PLANE, "N", false).unwrap());
    let before = w.model().readout().obstacles[0].centre;
    assert!(Widget::key(&mut w, PLANE, "ArrowUp", false).unwrap());
    let after = w.model().readout().obstacles[0].centre;
    assert!((after[1] - before[1] - 0.02).abs() < 1e-12);
    // A press on the strip sets the heading there.
    let (x, y) = Widget::to_screen(&w, STRIP, 90.0, 0.0);
    assert_eq!(Widget::pointer_down(&mut w, STRIP, x, y), "heading");
    assert!((w.model().readout().theta - 90.0).abs() < 1.0);
    assert!(w.model().readout().path_exists);
}

#[test]
fn play_walks_the_path_to_the_goal() {
    let mut m = rod();
    m.set_theta_deg(90.0).unwrap();
    assert!(m.set_playing(true));
    let mut steps = 0;
    while m.step(0.1) && m.playing() {
        let p = m.play_point().unwrap();
        assert!(
            m.decomposition().is_free(p),
            "the robot stays free at {p:?}"
        );
        steps += 1;
        assert!(steps < 1000);
    }
    assert!(!m.playing() && steps >= 25, "{steps} steps to the goal");
}

/// A corner drag reshapes an obstacle and the strip follows; a drag that would make it non-convex is refused, the
/// last valid shape kept.
#[test]
fn a_corner_drag_reshapes_a_wall_or_is_refused() {
    let mut m = rod();
    let before = m.readout().headings_with_path;
    // The east wall's corner at (0.3, 0.1), pulled right: the gap widens at its top.
    let (k, i) = m.vertex_at(v2(0.3, 0.1), 1e-6).expect("a corner there");
    assert_eq!(k, 1);
    assert!(m.move_vertex(k, i, v2(0.5, 0.1)).unwrap());
    assert!(m.readout().headings_with_path >= before);
    let shape = m.scene.obstacles[1].polygon.clone();
    let e = m
        .move_vertex(k, i, v2(2.0, -0.05))
        .expect_err("a dent is refused");
    assert!(e.contains("Edit refused") && e.contains("kept"), "{e}");
    assert_eq!(m.scene.obstacles[1].polygon, shape);
}

/// During a drag the strip is redone a chunk per step, going round, and is the core's sweep bit for bit once it has
/// caught up: after a pause of a few frames, or at once when the drag ends. Other edits redo it at once.
#[test]
fn a_drag_redoes_the_strip_a_chunk_at_a_time_and_ends_exact() {
    use super::model::{Grab, STRIP_CHUNK};
    let mut m = rod();
    let before = m.strip().clone();
    let c = m.position(Item::Obstacle(1)).unwrap();
    m.grab = Grab::Item(Item::Obstacle(1), v2(0.0, 0.0));
    for k in 1..=5 {
        assert!(m.move_to(Item::Obstacle(1), c + v2(0.06 * k as f64, 0.0)));
        assert!(
            m.strip_pending(),
            "step {k}: 45 of 360 headings redone, the strip still owes the rest"
        );
        assert!(m.readout().strip_pending);
        assert_eq!(
            m.strip().intervals,
            before.intervals,
            "the last complete sweep is shown meanwhile"
        );
    }
    // A pause: frames refine until the strip holds for the scene as it is now.
    let mut frames = 0;
    while m.refine_strip() {
        frames += 1;
    }
    let want = sweep(&m.scene, 1.0).unwrap();
    // The first chunk came with the last move; then 7 frames of 45 verdicts, and the boundaries' bisections (30
    // decompositions each) two a frame.
    assert_eq!(
        frames,
        360 / STRIP_CHUNK - 1 + want.boundaries.len().div_ceil(2)
    );
    assert_eq!(
        (
            &m.strip().headings,
            &m.strip().intervals,
            &m.strip().boundaries
        ),
        (&want.headings, &want.intervals, &want.boundaries)
    );
    assert!(!m.readout().strip_pending);
}

/// The end of a drag redoes the strip at once, and so does an edit with nothing held (a key).
#[test]
fn the_end_of_a_drag_and_a_key_redo_the_strip_at_once() {
    use super::model::Grab;
    let mut m = rod();
    let before = m.strip().clone();
    let c = m.position(Item::Obstacle(1)).unwrap();
    m.grab = Grab::Item(Item::Obstacle(1), v2(0.0, 0.0));
    assert!(m.move_to(Item::Obstacle(1), c + v2(0.5, 0.0)));
    assert!(m.strip_pending());
    m.release();
    let want = sweep(&m.scene, 1.0).unwrap();
    assert!(!m.strip_pending());
    assert_eq!(
        (&m.strip().intervals, &m.strip().boundaries),
        (&want.intervals, &want.boundaries)
    );
    assert!(
        m.strip().with_path() > before.with_path(),
        "a wider gap passes more headings"
    );
    // A keyboard move (nothing held) redoes the strip at once.
    assert!(m.move_to(Item::Obstacle(1), c));
    assert!(!m.strip_pending());
    assert_eq!(m.strip().intervals, before.intervals);
}

/// Issue 35.2: the planner's decomposition grows as about the cube of the C-obstacle edges (64 crossing bars: 56 s);
/// a scene whose 360-heading strip would hold the page is refused before any of it, naming the estimate and the
/// budget, and the planner keeps its scene.
#[test]
fn a_scene_whose_strip_would_hold_the_page_is_refused_first() {
    let mut m = PlannerModel::new(cspace::presets::translation("rod").unwrap());
    let before = m.scene.to_json();
    let bars: Vec<String> = (0..32)
        .map(|k| {
            let a = core::f64::consts::PI * k as f64 / 32.0;
            let (c, s) = (a.cos(), a.sin());
            let pts: Vec<String> = [(-2.5, -0.02), (2.5, -0.02), (2.5, 0.02), (-2.5, 0.02)]
                .iter()
                .map(|&(x, y): &(f64, f64)| format!("[{},{}]", x * c - y * s, x * s + y * c))
                .collect();
            format!("{{\"name\":\"b{k}\",\"polygon\":[{}]}}", pts.join(","))
        })
        .collect();
    let json = format!(
        "{{\"robot\":[[-0.05,-0.05],[0.05,-0.05],[0.05,0.05],[-0.05,0.05]],\"obstacles\":[{}],\"bounds\":[-3,-3,3,3],\"start\":[2.9,2.9],\"goal\":[-2.9,-2.9]}}",
        bars.join(",")
    );
    let t0 = std::time::Instant::now();
    let e = m.set_scene_json(&json).unwrap_err();
    assert!(t0.elapsed().as_millis() < 1000, "refused before the strip");
    assert!(
        e.contains("360 headings × 256³ C-obstacle edges") && e.contains("allow 1.5 × 10⁸"),
        "{e}"
    );
    assert_eq!(m.scene.to_json(), before);
}

/// `k` bars `2 half` m long crossing at the origin: the decomposition's costliest kind of scene (issue 35). Longer
/// than 4.8 m (in the 6 m box), they leave gaps by the walls that the rod passes at some headings only: 9 bars of
/// 5 m give 40 boundaries.
fn crossing_bars(k: usize, half: f64) -> String {
    let bars: Vec<String> = (0..k)
        .map(|i| {
            let a = core::f64::consts::PI * i as f64 / k as f64;
            let (s, c) = a.sin_cos();
            let corner = |u: f64, v: f64| {
                format!(
                    "[{}, {}]",
                    half * u * c - 0.02 * v * s,
                    half * u * s + 0.02 * v * c
                )
            };
            format!(
                r#"{{"name": "bar {i}", "polygon": [{}, {}, {}, {}]}}"#,
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0)
            )
        })
        .collect();
    format!(
        r#"{{"robot": [[-0.5, -0.1], [0.5, -0.1], [0.5, 0.1], [-0.5, 0.1]], "bounds": [-3, -3, 3, 3],
            "start": [2.8, -2.8], "goal": [-2.8, 2.8], "obstacles": [{}]}}"#,
        bars.join(", ")
    )
}

/// A scene at the page's budget (9 crossing bars) is swept over the frames after it is set, 16 headings a step
/// (STEP_COST), then a boundary a step (a bisection, 30 decompositions, is not split; the step of the last verdicts
/// starts one with what it has left), the previous strip shown meanwhile, and ends as the core's sweep; a key on
/// it does the same.
#[test]
fn a_costly_scene_is_swept_over_frames_a_bounded_step_at_a_time() {
    use super::model::STEP_COST;
    let mut m = rod();
    let before = m.strip().clone();
    m.set_scene_json(&crossing_bars(9, 2.5)).unwrap();
    let per_step = (STEP_COST / cspace::cost::sweep_cost(&m.scene, 1)) as usize;
    assert_eq!(per_step, 16, "72 C-obstacle edges: 72³ a decomposition");
    assert!(m.strip_pending() && m.readout().strip_pending);
    assert_eq!(
        m.strip().headings,
        before.headings,
        "the rod's strip is shown meanwhile"
    );
    let mut frames = 1;
    while m.refine_strip() {
        frames += 1;
    }
    let want = sweep(&m.scene, 1.0).unwrap();
    assert_eq!(m.strip(), &want);
    let b = want.boundaries.len();
    assert_eq!(b, 40, "the gaps by the walls open and close");
    let verdicts = 360usize.div_ceil(per_step);
    let shared = usize::from(360 % per_step != 0);
    assert_eq!(
        frames,
        verdicts + b - shared,
        "{verdicts} steps of verdicts, then a boundary a step"
    );
    let c = m.position(Item::Obstacle(0)).unwrap();
    assert!(m.move_to(Item::Obstacle(0), c + v2(0.1, 0.0)));
    assert!(
        m.strip_pending(),
        "a key on it leaves the strip to the frames after"
    );
}
