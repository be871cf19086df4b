//! The Morph model against what a reader does to it: flip the elbow, drag the tip, drag a block away, play and stop.
use crate::editor::BlockEditor;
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

/// The lab without its clamp: one free component, so start and goal are joined (numbers.md: 244 moves at 1°).
fn open_lab() -> MorphModel {
    let mut s = MorphModel::from_preset("lab").unwrap().scene;
    s.obstacles.retain(|o| o.name != "clamp");
    MorphModel::new(s)
}

/// Issue 13.1: the path readout is the core's breadth-first distance, null when the ends are apart.
#[test]
fn the_path_joins_start_and_goal_only_when_they_share_a_component() {
    let lab = lab();
    assert_eq!(
        (lab.readout().same_component, lab.readout().path),
        (Some(false), None)
    );
    let m = open_lab();
    let r = m.readout();
    let p = r.path.expect("a path without the clamp");
    assert_eq!(p.moves, 244);
    assert_eq!(m.path().unwrap().wraps(), p.wraps);
    let mut two = open_lab();
    two.set_resolution(2.0).unwrap();
    assert_eq!(
        two.readout().path.map(|p| p.moves),
        Some(122),
        "57° goes to the cell above, 58°"
    );
}

/// Issue 13.1: Play path walks the arm from the start cell to the goal cell through free configurations only (the
/// arm itself checked at each cell centre it passes, not the raster), and stops there.
#[test]
fn play_path_walks_the_arm_through_free_cells_to_the_goal() {
    let mut m = open_lab();
    assert!(m.set_playing_path(true));
    let g = m.grid();
    let goal = m.path().unwrap().cells.last().copied().unwrap();
    let mut steps = 0;
    while m.playing_path() {
        assert!(m.step_play(1.0 / super::model::PATH_CELLS_PER_S));
        steps += 1;
        assert!(steps <= 244, "the walk ends after the path's moves");
        let (i, j) = g.nearest_cell(m.q);
        assert!(
            !m.raster().combined().get(i, j),
            "q at a free cell after {steps} steps"
        );
        assert!(
            m.contacts(g.point(i, j)).is_empty(),
            "the arm is free at cell ({i}, {j})"
        );
    }
    assert_eq!(steps, 244);
    assert_eq!(g.nearest_cell(m.q), (goal[0], goal[1]));
    assert!(!lab().set_playing_path(true), "no path, nothing to play");
}

/// Issue 13.1: moving an end on the chart re-searches; moving an obstacle stops a playing path.
#[test]
fn moving_an_end_or_a_block_updates_the_path() {
    use super::model::End;
    let mut m = open_lab();
    let before = m.readout().path.unwrap().moves;
    assert!(m.set_end(End::Goal, T2::from_deg(-90.0, 0.0)));
    let after = m.readout().path.unwrap().moves;
    assert_ne!(before, after);
    assert!(
        !m.set_end(End::Goal, T2::from_deg(-90.2, 0.3)),
        "the same cell is no move"
    );
    assert!(m.set_playing_path(true));
    assert!(m.move_obstacle_to(0, v2(0.75, 0.6)));
    assert!(!m.playing_path(), "the raster changed under the path");
    let mut free = MorphModel::from_preset("workbench").unwrap();
    assert!(
        !free.set_end(End::Start, T2::from_deg(0.0, 0.0)),
        "a scene without a query has no ends"
    );
}

/// Issue 13.1: a path that wraps is drawn as pieces that end and start on opposite glued edges, one more piece than
/// seam crossings, every point inside the chart.
#[test]
fn a_wrapping_path_is_drawn_in_pieces_meeting_the_glued_edges() {
    use super::paint::path_pieces;
    use cspace::raster::{BitGrid, PathSearch, TorusGrid};
    let bits = BitGrid::new(36, 36);
    let p = PathSearch::new().shortest(&bits, [1, 34], [34, 2]).unwrap();
    assert_eq!(p.wraps(), [1, 1]);
    let pieces = path_pieces(TorusGrid::new(36, 36), &p.cells);
    assert_eq!(pieces.len(), 3);
    for w in pieces.windows(2) {
        let (exit, entry) = (w[0][w[0].len() - 1], w[1][0]);
        let on_edge = |v: f64| v.abs() == 180.0;
        assert!(
            on_edge(exit.0) || on_edge(exit.1),
            "{exit:?} ends on an edge"
        );
        assert!((exit.0 == -entry.0 && on_edge(exit.0)) || (exit.1 == -entry.1 && on_edge(exit.1)));
    }
    assert!(pieces
        .iter()
        .flatten()
        .all(|&(a, b)| a.abs() <= 180.0 && b.abs() <= 180.0));
    let lab = open_lab();
    let n = lab.path().unwrap().wraps();
    assert_eq!(
        path_pieces(lab.grid(), &lab.path().unwrap().cells).len(),
        1 + n[0] + n[1]
    );
}

/// The glued torus's camera and roll travel in the permalink's state (to a hundredth of a degree) and come back
/// whole in a fresh widget; a bad view is refused, saying what is accepted, and the state stays.
#[test]
fn the_glued_torus_view_travels_in_the_state() {
    use super::handle::Morph;
    use crate::widget::testing::{apply_state, refuses};
    use crate::widget::Widget;
    let mut a = Morph::new("lab").unwrap();
    let fresh = Widget::state(&a);
    assert!(
        fresh.contains(r#""view":{"yaw":-25,"pitch":30,"roll":2}"#),
        "{fresh}"
    );
    assert!(Widget::act(&mut a, "turn", &[123.456, -10.0]).unwrap());
    assert!(Widget::act(&mut a, "set-roll", &[1.0]).unwrap());
    let turned = Widget::state(&a);
    assert!(
        turned.contains(r#""view":{"yaw":98.46,"pitch":20,"roll":1}"#),
        "{turned}"
    );
    let mut b = Morph::new("lab").unwrap();
    apply_state(&mut b, &turned);
    assert_eq!(Widget::state(&b), turned);
    // At the seam: a yaw that rounds to 180 is written as −180, and reads back as written.
    Widget::set(&mut a, "view", Some(r#"{"yaw": 179.996}"#)).unwrap();
    let seam = Widget::state(&a);
    assert!(seam.contains(r#""yaw":-180,"#), "{seam}");
    apply_state(&mut a, &seam);
    assert_eq!(Widget::state(&a), seam);
    refuses(
        &mut b,
        &[
            ("view", r#"{"pitch": 90}"#, "−89 to 89"),
            ("view", r#"{"zoom": 2}"#, "\"yaw\""),
            ("view", "[1, 2]", "\"roll\""),
            ("view", r#"{"roll": -1}"#, "the square"),
            ("view", r#"{"yaw": "north"}"#, "degrees"),
        ],
    );
}

/// Issue 29: the Certify control's numbers are the core's (and so the command's), computed a budget at a time.
#[test]
fn certify_gives_the_pinned_counts_a_budget_at_a_time() {
    use super::certify::STEP_BUDGET;
    let mut m = MorphModel::from_preset("lab").unwrap();
    assert!(!m.readout().certify.on);
    m.set_certify(true);
    assert!(m.readout().certify.pending && m.readout().certify.certified_free == 0);
    let mut steps = 0;
    while !m.certify.step(&m.scene, STEP_BUDGET) {
        steps += 1;
        assert!(steps < 100, "the work ends");
    }
    let c = m.readout().certify;
    assert!(!c.pending && steps >= 5, "{steps} steps");
    assert_eq!(
        (
            c.certified_free,
            c.certified_free_components,
            c.possibly_free_components
        ),
        (83_169, 2, 2)
    );
    let core = cspace::certify::Certified::of(&m.scene);
    assert_eq!(
        (c.certified_occupied, c.mixed),
        (core.occupied.count(), core.mixed())
    );
    assert_eq!(c.eps, core.eps);
    // The lab's start and goal lie in different pieces: proved apart at the raster's own size.
    assert_eq!((c.status, c.path), ("proved", Some(false)));
    // A dragged block makes the certificate stale, not gone; the next budgets bring it up to date.
    let k = m.pick;
    let centre = m.scene.obstacles[k].polygon.centroid();
    assert!(m.move_obstacle_to(k, centre + v2(0.0, 0.05)));
    let r = m.readout().certify;
    assert!(
        r.pending && r.certified_free == 83_169,
        "the old numbers stay, marked pending"
    );
    m.certify.finish(&m.scene);
    assert!(!m.readout().certify.pending);
}

/// Issue 29: the top Morph's first drag (the Workbench block to (0.75, 0.35)) leaves a pocket of two cells; refined
/// three levels, fine cells inside it are certified free and in the main certified-free component: joined, proved.
#[test]
fn the_pocket_is_marked_and_refining_it_proves_it_joined() {
    let mut m = MorphModel::from_preset("workbench").unwrap();
    let k = m
        .scene
        .obstacles
        .iter()
        .position(|o| o.name == "block")
        .unwrap();
    assert!(m.move_obstacle_to(k, v2(0.75, 0.35)));
    let r = m.readout();
    assert_eq!(r.free_components, 2);
    assert_eq!(r.pockets.len(), 1);
    let p = &r.pockets[0];
    assert_eq!((p.cells, p.verdict), (2, None));
    assert_eq!(p.at, [4.0, -2.0]);
    m.set_certify(true);
    m.certify.set_depth(3.0).unwrap();
    m.certify.finish(&m.scene);
    let r = m.readout();
    let p = &r.pockets[0];
    assert_eq!(p.verdict, Some("joined"));
    assert!(p.joined_cells > 0);
    assert_eq!(r.certify.refined_cells, [2880, 2880]);
    assert!(m.certify.set_depth(5.0).is_err() && m.certify.set_depth(1.5).is_err());
}

/// Issue 29: on the needle preset the sampled path collides between cell centres (where, by the exact test), and the
/// path through certified-free cells is longer and free at every cell centre.
#[test]
fn the_needle_sampled_path_collides_and_the_certified_one_does_not() {
    let mut m = MorphModel::from_preset("needle").unwrap();
    assert_eq!(
        m.readout().sampled_path_collision,
        None,
        "only with Certify on"
    );
    m.set_certify(true);
    m.certify.finish(&m.scene);
    let r = m.readout();
    let hit = r
        .sampled_path_collision
        .clone()
        .expect("the sampled path collides");
    assert_eq!((hit.link, hit.obstacle.as_str()), (2, "needle"));
    assert!(m.scene.collides(&[rad(hit.q[0]), rad(hit.q[1])]));
    let path = &r.certified_path;
    assert_eq!(r.certify.certified_path_moves, Some(path.len() - 1));
    assert!(path.len() - 1 > r.path.as_ref().unwrap().moves);
    assert!(path
        .iter()
        .all(|q| !m.scene.collides(&[rad(q[0]), rad(q[1])])));
    assert_eq!((r.certify.status, r.certify.path), ("proved", Some(true)));
}

/// Issue 30: the planner panel on the lab: A* exhausts the start's 20,026 cells and says so; stepping back shows the
/// frontier growing; with the clamp out of reach A* finds the 258-move path; the field stalls; the PRM stays apart.
#[test]
fn the_planner_panel_runs_the_lab() {
    let mut m = MorphModel::from_preset("lab").unwrap();
    m.set_planner("astar").unwrap();
    let r = m.readout().plan;
    assert_eq!((r.verdict, r.steps, r.step), ("no path", 20_026, 20_026));
    assert!(r.why.contains("20,026 cells, is exhausted"), "{}", r.why);
    assert!(m.plan.step_by(Some(-20_000)));
    let r = m.readout().plan;
    assert_eq!((r.verdict, r.step, r.done), ("running", 26, 26));
    assert!(r.frontier > 0);
    assert!(m.plan.step_by(None) && m.readout().plan.verdict == "no path");
    m.set_planner("field").unwrap();
    assert_eq!(m.readout().plan.verdict, "local minimum");
    m.set_planner("prm").unwrap();
    assert_eq!(m.readout().plan.verdict, "not joined");
    let k = m
        .scene
        .obstacles
        .iter()
        .position(|o| o.name == "clamp")
        .unwrap();
    m.set_planner("astar").unwrap();
    assert!(m.move_obstacle_to(k, v2(-1.3, 0.9)));
    let r = m.readout().plan;
    assert_eq!(
        (r.verdict, r.path_moves),
        ("path", Some(258)),
        "the run is redone when the raster changes"
    );
    assert!(m
        .set_planner("dfs")
        .unwrap_err()
        .contains("use one of: off, bfs"));
}

/// Issue 35 (part): a scene the Morph cannot draw (three links) is refused in words and the Morph keeps its scene.
#[test]
fn a_three_link_scene_is_refused_and_the_scene_kept() {
    let mut m = MorphModel::from_preset("lab").unwrap();
    let before = m.scene.to_json();
    let e = m
        .set_scene_json(r#"{"arm":{"lengths":[1,1,0.5]},"obstacles":[]}"#)
        .unwrap_err();
    assert!(
        e.contains("give two links") && e.contains("torus-slices"),
        "{e}"
    );
    assert_eq!(m.scene.to_json(), before);
}

/// Issue 34: the buried preset's edge-test comparison is left out of a drag step (it made the pin's drag 83 ms a
/// frame) and brought up to date by the deferred step or the release, equal to computing it at once.
#[test]
fn the_edge_test_waits_for_a_quiet_frame() {
    let mut m = MorphModel::from_preset("buried").unwrap();
    let pin = m.scene.obstacles[0].polygon.centroid();
    assert!(matches!(m.workspace_down(pin, 0.01), Grab::Obstacle(0, _)));
    assert!(m.workspace_move(pin + v2(0.05, 0.02), 0.01));
    assert!(
        m.readout().edge_test_pending,
        "a drag step leaves the comparison for later"
    );
    // A pass of MISSES_ROWS rows a step: pending until the last, then equal to computing it at once.
    let steps = (0..100).take_while(|_| !m.refine_misses()).count() + 1;
    assert_eq!(
        steps,
        360_usize.div_ceil(super::model::MISSES_ROWS),
        "steps of the deferred pass"
    );
    assert!(!m.readout().edge_test_pending);
    let deferred = m.readout().edge_test_misses;
    let fresh = cspace::naive::misses(&m.scene, m.raster().combined()).count();
    assert_eq!(deferred, Some(fresh));
    assert!(m.workspace_move(pin + v2(0.1, 0.0), 0.01));
    m.release();
    assert!(
        m.readout().edge_test_pending,
        "the release leaves the pass to the next frames"
    );
    while !m.refine_misses() {}
    assert!(!m.readout().edge_test_pending);
}

/// Issue 34: a PRM's run is dropped during a drag (no stale roadmap is shown) and run again at the release, equal to
/// a fresh run on the scene as it is then; a search runs at every step still.
#[test]
fn a_roadmap_waits_for_the_drag_end_and_a_search_does_not() {
    let mut m = MorphModel::from_preset("lab").unwrap();
    m.set_planner("prm").unwrap();
    let block = m.scene.obstacles[0].polygon.centroid();
    assert!(matches!(
        m.workspace_down(block, 0.01),
        Grab::Obstacle(0, _)
    ));
    assert!(m.workspace_move(block + v2(0.03, 0.0), 0.01));
    let during = m.readout().plan;
    assert!(during.pending && during.steps == 0, "{during:?}");
    m.release();
    let after = m.readout().plan;
    let mut fresh = MorphModel::from_preset("lab").unwrap();
    fresh.scene = m.scene.clone();
    fresh.recompute_all();
    fresh.set_planner("prm").unwrap();
    assert!(!after.pending);
    assert_eq!(
        after,
        fresh.readout().plan,
        "the release runs it on the moved scene"
    );
    m.set_planner("astar").unwrap();
    assert!(matches!(
        m.workspace_down(block + v2(0.03, 0.0), 0.01),
        Grab::Obstacle(0, _)
    ));
    assert!(m.workspace_move(block, 0.01));
    let astar = m.readout().plan;
    assert!(
        !astar.pending && astar.steps > 0,
        "A* runs during the drag: {astar:?}"
    );
    m.release();
}

/// Issue 35: a scene every limit allows but whose raster would hold the page (64 polygons of 300 vertices at 1,440²)
/// is refused before any work, naming the estimate and the page's budget; the Morph keeps its scene.
#[test]
fn a_scene_over_the_page_budget_is_refused_with_the_estimate() {
    let mut m = MorphModel::from_preset("lab").unwrap();
    let before = m.scene.to_json();
    let poly: Vec<String> = (0..300)
        .map(|k| {
            let a = k as f64 * core::f64::consts::TAU / 300.0;
            format!("[{},{}]", 0.2 * a.cos(), 0.2 * a.sin())
        })
        .collect();
    let obstacles: Vec<String> = (0..64)
        .map(|k| format!("{{\"name\":\"o{k}\",\"polygon\":[{}]}}", poly.join(",")))
        .collect();
    let json = format!(
        "{{\"arm\":{{\"lengths\":[1,1]}},\"obstacles\":[{}],\"raster\":{{\"n1\":1440,\"n2\":1440}}}}",
        obstacles.join(",")
    );
    let t0 = std::time::Instant::now();
    let e = m.set_scene_json(&json).unwrap_err();
    assert!(t0.elapsed().as_millis() < 2000, "refused before the work");
    assert!(
        e.contains("2.8 × 10⁷ column–edge tests")
            && e.contains("the page's widgets allow 1.5 × 10⁷"),
        "{e}"
    );
    assert_eq!(m.scene.to_json(), before);
}

/// A scene whose raster is over the Worker threshold (2 × 10⁶ column–edge tests): eight 200-gons at 1,440².
fn costly_scene() -> String {
    let obstacles: Vec<String> = (0..8)
        .map(|k| {
            let (cx, cy) = (0.9 * (k as f64 * 0.8).cos(), 0.9 * (k as f64 * 0.8).sin());
            let poly: Vec<String> = (0..200)
                .map(|j| {
                    let a = j as f64 * core::f64::consts::TAU / 200.0;
                    format!("[{},{}]", cx + 0.1 * a.cos(), cy + 0.1 * a.sin())
                })
                .collect();
            format!("{{\"name\":\"o{k}\",\"polygon\":[{}]}}", poly.join(","))
        })
        .collect();
    format!(
        "{{\"arm\":{{\"lengths\":[1,1],\"link_radius\":0.02}},\"obstacles\":[{}],\"raster\":{{\"n1\":1440,\"n2\":1440}}}}",
        obstacles.join(",")
    )
}

/// What a Worker does with the model's job: its bytes.
fn work(m: &MorphModel) -> (u32, Vec<u8>) {
    let job = m.job().expect("a job waits");
    assert_eq!(job.kind, super::job::JOB_KIND);
    (
        job.seq,
        crate::jobs::run(job.kind, &job.input, &mut |_, _| {}).unwrap(),
    )
}

/// Issue 35.3: with Workers, a costly scene waits (the readout says so, the scene on screen stays) and the Worker's
/// raster gives the same readout as the raster made at once; without Workers it is made at once.
#[test]
fn a_costly_scene_waits_for_a_worker_and_comes_back_the_same() {
    let json = costly_scene();
    let mut direct = lab();
    direct.set_scene_json(&json).unwrap();
    assert!(direct.job().is_none() && direct.readout().computing.is_none());

    let mut m = lab();
    m.jobs.offload = true;
    let before = m.scene.to_json();
    m.set_scene_json(&json).unwrap();
    assert_eq!(m.scene.to_json(), before, "the scene on screen stays");
    let computing = m
        .readout()
        .computing
        .expect("the readout says what it waits for");
    assert!(
        computing.contains("1440 × 1440 cells (8 obstacles)"),
        "{computing}"
    );
    let (seq, bytes) = work(&m);
    assert_eq!(
        m.finish_job(seq + 1, &bytes),
        Ok(false),
        "a superseded job changes nothing"
    );
    assert!(
        m.finish_job(seq, b"T2R1").is_err() && m.job().is_some(),
        "bad bytes: the scene still waits"
    );
    assert_eq!(m.finish_job(seq, &bytes), Ok(true));
    assert_eq!(m.readout(), direct.readout());
}

/// Issue 35.3: Cancel keeps the state on screen; a link radius asked for while a new scene waits makes one job of
/// both, which lands as a new scene at that radius.
#[test]
fn cancel_keeps_the_scene_and_a_change_while_waiting_joins_the_job() {
    let json = costly_scene();
    let mut m = lab();
    m.jobs.offload = true;
    let before = m.readout();
    m.set_scene_json(&json).unwrap();
    assert!(m.cancel_job() && m.job().is_none());
    assert_eq!(m.readout(), before);
    assert!(!m.cancel_job(), "nothing waits");

    m.set_scene_json(&json).unwrap();
    let first = m.job().unwrap().seq;
    m.set_thickness(0.03).unwrap();
    let (seq, bytes) = work(&m);
    assert!(seq > first);
    assert_eq!(m.finish_job(first, &bytes), Ok(false));
    assert_eq!(m.finish_job(seq, &bytes), Ok(true));
    let mut direct = lab();
    direct.set_scene_json(&json).unwrap();
    direct.set_thickness(0.03).unwrap();
    assert_eq!(m.readout(), direct.readout());
    assert_eq!(m.thickness, 0.03);
}

/// Issue 35.3: what the reader does while a raster waits is not lost when it lands. A block nudged while the same
/// scene waits at another link radius is in the job's scene too (its job starts again); the `centres` property
/// while a new scene waits moves that scene's blocks (the names are the new scene's); and removing the thickness
/// attribute afterwards restores the radius the scene was written with, as without a Worker.
#[test]
fn edits_while_a_raster_waits_land_with_it() {
    let json = costly_scene();
    let direct = |f: &dyn Fn(&mut MorphModel)| {
        let mut d = lab();
        f(&mut d);
        d
    };
    let mut m = lab();
    m.jobs.offload = true;
    m.set_scene_json(&json).unwrap();
    let (seq, bytes) = work(&m);
    assert_eq!(m.finish_job(seq, &bytes), Ok(true));
    m.set_thickness(0.03).unwrap();
    let waiting = m.job().expect("the thicker raster waits").seq;
    assert!(m.nudge_obstacle(0, 0.1, 0.0));
    let (seq, bytes) = work(&m);
    assert!(seq > waiting, "the nudge starts the job again");
    assert_eq!(m.finish_job(seq, &bytes), Ok(true));
    let d = direct(&|d| {
        d.set_scene_json(&json).unwrap();
        d.set_thickness(0.03).unwrap();
        assert!(d.nudge_obstacle(0, 0.1, 0.0));
    });
    assert_eq!(m.scene.to_json(), d.scene.to_json(), "the nudge is kept");
    assert_eq!(m.readout(), d.readout());

    let mut m = lab();
    m.jobs.offload = true;
    m.set_scene_json(&json).unwrap();
    m.set_centres(r#"{"o3": [0.2, -0.6]}"#)
        .expect("the names are the waiting scene's");
    m.set_thickness(0.05).unwrap();
    let (seq, bytes) = work(&m);
    assert_eq!(m.finish_job(seq, &bytes), Ok(true));
    let c = m.scene.obstacles[3].polygon.centroid();
    assert!((c - v2(0.2, -0.6)).norm() < 1e-9, "o3 at {c:?}");
    m.set_thickness(m.written.1).unwrap();
    let (seq, bytes) = work(&m);
    assert_eq!(m.finish_job(seq, &bytes), Ok(true));
    let d = direct(&|d| {
        d.set_scene_json(&json).unwrap();
        d.set_centres(r#"{"o3": [0.2, -0.6]}"#).unwrap();
        d.set_thickness(0.05).unwrap();
        d.set_thickness(d.written.1).unwrap();
    });
    assert_eq!(
        (m.written, m.thickness),
        ((0.25, 0.02), 0.02),
        "the radius the scene was written with"
    );
    assert_eq!((d.written, d.thickness), (m.written, m.thickness));
    assert_eq!(m.readout(), d.readout());
}

/// Issue 35.3: an element offers Workers once, then applies its attributes; a preset among them (every page's
/// Morph has one) keeps the offer, so a costly scene set after it still waits for a Worker.
#[test]
fn a_preset_keeps_the_offer_of_workers() {
    use crate::widget::Widget;
    let mut w = super::Morph::new("lab").unwrap();
    Widget::set_offload(&mut w, true);
    Widget::set(&mut w, "preset", Some("workbench")).unwrap();
    Widget::set(&mut w, "scene", Some(&costly_scene())).unwrap();
    assert!(
        Widget::job(&w).is_some(),
        "the costly scene waits for a Worker"
    );
}

/// Issue 35: certified cells are bounded too. Over the page's budget the coarse pass is refused before any work,
/// in words; a refinement that outgrows the budget stops there and says so; either way nothing stale stays and the
/// control answers again once the scene is lighter.
#[test]
fn certified_cells_over_the_page_budget_are_refused_or_stopped_in_words() {
    use super::certify::STEP_BUDGET;
    let mut m = lab();
    m.set_scene_json(&costly_scene()).unwrap();
    m.set_certify(true);
    assert!(!m.certify.step(&m.scene, STEP_BUDGET) && !m.certify.pending());
    let c = m.readout().certify;
    let why = c.refused.expect("refused");
    assert!(
        why.contains("cell–edge tests for certified cells") && why.contains("allow 8"),
        "{why}"
    );
    assert_eq!((c.on, c.certified_free, c.pending), (true, 0, false));

    // At 1° the coarse pass fits (2.2 × 10⁸) but four levels of refinement do not.
    m.set_resolution(1.0).unwrap();
    m.certify.set_depth(4.0).unwrap();
    let mut steps = 0;
    while m.certify.pending() {
        m.certify.step(&m.scene, STEP_BUDGET);
        steps += 1;
        assert!(steps < 1000, "the work ends");
    }
    let why = m.readout().certify.refused.expect("stopped");
    assert!(why.contains("refined 4 levels were stopped after"), "{why}");
    assert!(
        steps > 100,
        "{steps} steps: the budget is spent a step at a time"
    );

    // One level fits: the certificate is made.
    m.certify.set_depth(1.0).unwrap();
    m.certify.finish(&m.scene);
    let c = m.readout().certify;
    assert!(c.refused.is_none() && c.certified_free > 0 && c.depth == 1);

    // Memory: the lab on 1,440² is cheap to certify (1.7 × 10⁸), but four levels would hold 133 MB of fine cells.
    let mut fine = cspace::presets::scene("lab").unwrap();
    (fine.n1, fine.n2) = (1440, 1440);
    m.set_scene_json(&fine.to_json()).unwrap();
    m.certify.set_depth(4.0).unwrap();
    m.certify.step(&m.scene, STEP_BUDGET);
    let why = m.readout().certify.refused.expect("refused");
    assert!(
        why.contains("refining 1440 × 1440 cells 4 levels needs 133 MB of fine cells")
            && why.contains("allow 67 MB"),
        "{why}"
    );
    m.certify.set_depth(3.0).unwrap();
    m.certify.step(&m.scene, STEP_BUDGET);
    let c = m.readout().certify;
    assert!(
        c.refused.is_none() && c.pending,
        "three levels (33 MB) start: {c:?}"
    );
}
