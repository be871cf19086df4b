//! `<torus-slices>` against the core and against what a reader does to it (Exercise 5).
use crate::editor::BlockEditor;
use cspace::math::rad;
use cspace::raster::{cell_angle, Engine, Rasterizer};
use cspace::{presets, v2, Scene};

use super::handle::{TorusSlices, SLICES, STACKED, WORKSPACE};
use super::model::SlicesModel;
use crate::widget::testing::apply_state;
use crate::widget::Widget;

fn exercise() -> SlicesModel {
    SlicesModel::from_preset("workbench3").unwrap()
}

/// The pinned numbers at 2° (numbers.md, Exercise 5): 749,268 occupied cells of 5,832,000, 4 C-obstacle pieces, 1
/// free component, slices k = 0, 60, 120 with 3,327, 4,187 and 4,347 occupied cells.
#[test]
fn the_exercise_readout_is_the_pinned_one_and_the_cores() {
    let m = exercise();
    let r = m.readout();
    assert_eq!((r.n, r.cells, r.occupied), (180, 5_832_000, 749_268));
    assert_eq!((r.qo_components, r.free_components), (4, 1));
    let occ: Vec<usize> = r.slices.iter().map(|s| s.occupied).collect();
    assert_eq!(occ, [3_327, 4_187, 4_347]);
    let core =
        cspace::raster3::readout(&presets::scene("workbench").unwrap(), 0.5, 180, 3).unwrap();
    assert_eq!(core.occupied, r.occupied);
    for (a, b) in core.slices.iter().zip(&r.slices) {
        assert_eq!(
            (a.occupied, a.free_components),
            (b.occupied, b.free_components)
        );
        assert!((a.theta3_deg - b.theta3_deg).abs() < 1e-9);
    }
}

/// The whole scene's T³ raster at 3° (what a drag's united raster must equal).
fn whole_raster(m: &SlicesModel) -> cspace::raster3::Raster3 {
    cspace::raster3::rasterize3_fast(&m.scene.arm, m.scene.arm.radius(), &m.scene, [120; 3])
        .unwrap()
}

/// What `cspace raster3` prints for the model's scene and l3 at 3° with three slices.
fn command_numbers(m: &SlicesModel) -> cspace::raster3::Readout3 {
    let mut two = m.scene.clone();
    two.arm =
        cspace::Arm::try_new(m.scene.arm.lengths()[..2].to_vec(), m.scene.arm.radius()).unwrap();
    cspace::raster3::readout(&two, m.l3, 120, 3).unwrap()
}

/// A dragged block re-rasterizes only itself; the united raster stays equal to the whole scene's, step by step.
#[test]
fn a_drag_keeps_the_raster_equal_to_the_whole_scene() {
    let mut m = exercise();
    m.set_resolution(3.0).unwrap();
    let start = m.scene.obstacles[0].polygon.centroid();
    for step in 1..=6 {
        let c = start + v2(-0.12 * step as f64, 0.05 * step as f64);
        assert!(m.move_obstacle_to(0, c));
        assert_eq!(m.raster(), &whole_raster(&m), "step {step}");
        let (r, core) = (m.readout(), command_numbers(&m));
        assert_eq!(
            (r.occupied, r.qo_components, r.free_components),
            (core.occupied, core.qo_components, core.free_components),
            "step {step}"
        );
    }
}

/// Held by the pointer, a block unites with the others' union and leaves the T³ component counts for the next
/// frame: the raster and the slice numbers are the whole scene's at every step; the counts catch up on `refine`
/// and at the end of the drag.
#[test]
fn a_held_block_defers_only_the_component_counts() {
    use super::model::Grab;
    let mut m = exercise();
    m.set_resolution(3.0).unwrap();
    let start = m.scene.obstacles[0].polygon.centroid();
    m.grab = Grab::Obstacle(0, v2(0.0, 0.0));
    for step in 1..=4 {
        assert!(m.move_obstacle_to(0, start + v2(-0.15 * step as f64, 0.06 * step as f64)));
        assert_eq!(m.raster(), &whole_raster(&m), "step {step}");
        let (r, want) = (m.readout(), command_numbers(&m));
        assert!(r.components_pending, "step {step}");
        assert_eq!(
            (r.occupied, r.slices.len()),
            (want.occupied, 3),
            "step {step}"
        );
        let slices: Vec<(usize, usize)> = r
            .slices
            .iter()
            .map(|s| (s.occupied, s.free_components))
            .collect();
        let wanted: Vec<(usize, usize)> = want
            .slices
            .iter()
            .map(|s| (s.occupied, s.free_components))
            .collect();
        assert_eq!(slices, wanted, "step {step}: every slice's numbers at once");
        // The slices drawn (cut from the held block's raster and united with the others', cut once per drag) are
        // the whole raster's: the K side by side, the stack's and the arm's.
        let n = m.n();
        let stack = (0..super::model::STACK).map(|s| s * n / super::model::STACK);
        for k in stack
            .chain((0..3).map(|s| m.slice_k(s)))
            .chain([r.arm_slice.index])
        {
            assert_eq!(
                m.slice_at(k),
                Some(&m.raster().slice(k)),
                "step {step}: slice {k}"
            );
        }
        if step == 3 {
            // The keyboard moves the arm to another θ3 mid-drag: its slice is cut and counted at once.
            assert!(m.step_q([0, 0, 1]));
            let arm = m.readout().arm_slice;
            let g = m.raster().slice(arm.index);
            assert_eq!((arm.occupied, Some(&g)), (g.count(), m.slice_at(arm.index)));
        }
        if step == 2 {
            assert!(m.refine_components());
            let r = m.readout();
            assert!(!r.components_pending);
            assert_eq!(
                (r.qo_components, r.free_components),
                (want.qo_components, want.free_components)
            );
        }
    }
    m.release();
    let (r, want) = (m.readout(), command_numbers(&m));
    assert!(!r.components_pending && !m.refine_components());
    assert_eq!(
        (r.occupied, r.qo_components, r.free_components),
        (want.occupied, want.qo_components, want.free_components)
    );
}

/// The arm's verdict is the exact test at q, and the raster marks q's cell the same way, over a sweep of cells.
#[test]
fn the_verdict_at_q_is_the_rasters_cell() {
    let mut m = exercise();
    m.set_resolution(3.0).unwrap();
    let (mut hits, mut free) = (0, 0);
    for i in (0..120).step_by(7) {
        for j in (0..120).step_by(11) {
            for k in (0..120).step_by(13) {
                m.set_q([cell_angle(120, i), cell_angle(120, j), cell_angle(120, k)]);
                let r = m.readout();
                assert_eq!(r.cell, [i, j, k]);
                assert_eq!(r.collides, r.occupied_at_q, "cell {:?}", r.cell);
                if r.collides {
                    hits += 1
                } else {
                    free += 1
                }
            }
        }
    }
    assert!(
        hits > 20 && free > 20,
        "the sweep meets both verdicts: {hits} / {free}"
    );
}

/// With l3 = 0 the third link is a point at the wrist: every θ3-slice is the two-link Morph's raster, bit for bit.
#[test]
fn with_l3_zero_every_slice_is_the_two_link_chart() {
    let mut m = exercise();
    m.set_l3(0.0).unwrap();
    m.set_q([rad(90.0), rad(-60.0), 0.0]);
    let s2 = Scene {
        n1: 180,
        n2: 180,
        ..presets::scene("workbench").unwrap()
    };
    let mut two = Rasterizer::new(180, 180);
    let grid = two.rasterize(&s2, 0.0, Engine::Fast).clone();
    let r = m.readout();
    assert_eq!(r.arm_slice.theta3_deg, 0.0);
    assert_eq!(r.arm_slice.occupied, grid.count());
    assert_eq!(r.arm_slice_row_counts, grid.row_counts());
    for s in 0..3 {
        assert_eq!(m.slice_grid(s), Some(&grid), "slice {s}");
    }
}

/// Every refused value names what is accepted, and leaves the state as it was.
#[test]
fn bad_values_are_refused_and_change_nothing() {
    let mut w = TorusSlices::new("workbench3").unwrap();
    let before = Widget::state(&w);
    for (name, v, says) in [
        ("l3", "0.81", "between 0 and 0.8"),
        ("l3", "-0.1", "between 0 and 0.8"),
        ("l3", "NaN", "between 0 and 0.8"),
        ("resolution", "4", "use 1, 2 or 3"),
        ("resolution", "", "use 1, 2 or 3"),
        ("slices", "0", "from 1 to 6"),
        ("slices", "2.5", "from 1 to 6"),
        ("slices", "7", "from 1 to 6"),
        ("q", "[1, 2]", "[θ1, θ2, θ3]"),
        ("q", "[1, 2, x]", "[θ1, θ2, θ3]"),
        ("preset", "", "use one of: workbench3"),
        ("preset", "moon", "use one of: workbench3"),
        ("scene", "{", "JSON"),
        ("centres", "{\"nothing\": [0, 0]}", "the scene has"),
        ("yaw", "inf", "degrees"),
        ("colour", "1", "use one of"),
    ] {
        let e = Widget::set(&mut w, name, Some(v)).expect_err(name);
        assert!(e.contains(says), "{name} = {v:?}: {e}");
        assert_eq!(
            Widget::state(&w),
            before,
            "{name} = {v:?} changed the state"
        );
    }
}

/// A permalink's state, applied to a fresh widget, gives the same readout.
#[test]
fn the_state_round_trips() {
    let mut a = TorusSlices::new("workbench3").unwrap();
    for (n, v) in [
        ("resolution", "3"),
        ("l3", "0.3"),
        ("slices", "4"),
        ("q", "[30, 60, -90]"),
        ("yaw", "15"),
    ] {
        Widget::set(&mut a, n, Some(v)).unwrap();
    }
    Widget::act(&mut a, "move-obstacle", &[0.0, 0.2, 1.1]).unwrap();
    let mut b = TorusSlices::new("workbench3").unwrap();
    apply_state(&mut b, &Widget::state(&a));
    assert_eq!(a_model(&a).readout(), a_model(&b).readout());
    assert_eq!(a_model(&a).readout(), a.model_readout());
    // A state read back is a fixed point (numbers print as they parse).
    assert_eq!(Widget::state(&b), Widget::state(&a_model_handle(&b)));
}

fn a_model(w: &TorusSlices) -> SlicesModel {
    a_model_handle(w).into_model()
}

fn a_model_handle(w: &TorusSlices) -> TorusSlices {
    // The handle's model through its state: a fresh handle with the same properties.
    let mut t = TorusSlices::new("workbench3").unwrap();
    apply_state(&mut t, &Widget::state(w));
    t
}

/// Every key the help lists does something on its canvas, and the slice keys move q on T³.
#[test]
fn every_listed_key_acts() {
    let mut w = TorusSlices::new("workbench3").unwrap();
    Widget::resize(&mut w, &[(300.0, 300.0), (660.0, 240.0), (300.0, 300.0)]);
    for h in Widget::keys(&w) {
        for key in h.keys {
            let before = Widget::state(&w);
            assert!(
                Widget::key(&mut w, h.canvas, key, false).unwrap(),
                "{key} on canvas {}",
                h.canvas
            );
            assert!(
                Widget::state(&w) != before
                    || h.canvas == WORKSPACE && key.starts_with('n')
                    || key.starts_with('N'),
                "{key} on canvas {} changed nothing",
                h.canvas
            );
        }
    }
    let q0 = Widget::state(&w);
    assert!(Widget::key(&mut w, SLICES, "PageUp", false).unwrap());
    assert!(Widget::key(&mut w, SLICES, "PageDown", false).unwrap());
    assert_eq!(Widget::state(&w), q0, "up and down a cell in θ3 comes back");
    assert!(Widget::key(&mut w, STACKED, "ArrowRight", true).unwrap());
}

/// A press on a slice chart puts q there, with that slice's θ3; a drag on the stack turns it.
#[test]
fn pointer_on_a_slice_sets_q_and_on_the_stack_turns() {
    let mut w = TorusSlices::new("workbench3").unwrap();
    Widget::resize(&mut w, &[(300.0, 300.0), (900.0, 300.0), (300.0, 300.0)]);
    let (x, y) = Widget::to_screen(&w, SLICES, 0.0, 0.0);
    assert_eq!(Widget::pointer_down(&mut w, SLICES, x, y), "configuration");
    let r = w.model_readout();
    assert_eq!(r.on_slice, Some(0));
    assert_eq!(r.q[2], -180.0);
    Widget::release(&mut w);
    let yaw = w.model_readout().yaw_deg;
    assert_eq!(Widget::pointer_down(&mut w, STACKED, 100.0, 100.0), "stack");
    assert!(Widget::pointer_move(&mut w, STACKED, 140.0, 100.0).unwrap());
    assert_eq!(w.model_readout().yaw_deg, yaw + 20.0);
}

/// A key moves another block while one is held: the held block's next steps, and the release, still give the whole
/// scene's raster and count (the union of the others is made again).
#[test]
fn another_block_moved_mid_drag_is_in_the_next_step() {
    use super::model::Grab;
    let mut m = exercise();
    m.set_resolution(3.0).unwrap();
    let (a, b) = (m.scene.obstacles[0].polygon.centroid(), 1);
    m.grab = Grab::Obstacle(0, v2(0.0, 0.0));
    assert!(m.move_obstacle_to(0, a + v2(-0.1, 0.05)));
    assert!(m.nudge_obstacle(b, -0.3, 0.2));
    for step in 2..=3 {
        assert!(m.move_obstacle_to(0, a + v2(-0.1 * step as f64, 0.05)));
        assert_eq!(m.raster(), &whole_raster(&m), "step {step}");
        assert_eq!(
            m.readout().occupied,
            whole_raster(&m).count(),
            "step {step}"
        );
    }
    m.release();
    assert_eq!(m.raster(), &whole_raster(&m));
    assert_eq!(m.readout().occupied, command_numbers(&m).occupied);
}

/// Issue 35.3: T³ keeps a raster per obstacle; a scene whose rasters would not fit the page's memory budget at the
/// resolution asked for is refused in words, and the widget keeps its scene.
#[test]
fn t3_memory_is_bounded_before_any_raster_is_made() {
    let mut m = SlicesModel::from_preset("workbench3").unwrap();
    m.set_resolution(3.0).unwrap();
    let obstacles: Vec<String> = (0..60)
        .map(|k| {
            format!(
                "{{\"name\":\"b{k}\",\"rect\":[{},1.0,{},1.1]}}",
                -1.5 + 0.05 * k as f64,
                -1.48 + 0.05 * k as f64
            )
        })
        .collect();
    let json = format!(
        "{{\"arm\":{{\"lengths\":[1,1]}},\"obstacles\":[{}]}}",
        obstacles.join(",")
    );
    m.set_scene_json(&json).expect("60 blocks at 3° fit");
    let e = m.set_resolution(1.0).unwrap_err();
    assert!(
        e.contains("MB of T³ rasters") && e.contains("60 obstacles, 360³"),
        "{e}"
    );
    assert_eq!(m.n(), 120, "the resolution is kept");
}

/// A scene of `k` small blocks in a row above the arm's base (4 edges each).
fn blocks(k: usize) -> String {
    let obstacles: Vec<String> = (0..k)
        .map(|i| {
            let x = -1.2 + 0.14 * i as f64;
            format!("{{\"name\":\"b{i}\",\"rect\":[{x},1.0,{},1.08]}}", x + 0.08)
        })
        .collect();
    format!(
        "{{\"arm\":{{\"lengths\":[1,1]}},\"obstacles\":[{}]}}",
        obstacles.join(",")
    )
}

/// The job a model waits for, run as a Worker runs it, and handed back.
fn finish(m: &mut SlicesModel) -> bool {
    let job = m.job().expect("a job waits");
    let mut calls = 0;
    let bytes = crate::jobs::run(job.kind, &job.input, &mut |_, _| calls += 1).unwrap();
    assert!(calls > 0, "the job reports its progress");
    m.finish_job(job.seq, &bytes).unwrap()
}

/// Issue 34.2: with a Worker, a raster too long for a frame waits for it. The widget keeps its state (and says what
/// it waits for), a change meanwhile supersedes the job, a block moved meanwhile is in the next one, and what comes
/// back equals the raster made here; Cancel keeps the state on screen.
#[test]
fn a_heavy_raster_waits_for_a_worker_and_arrives_equal_to_one_made_here() {
    let json = blocks(17); // 68 edges: 2.2 × 10⁶ column tests at 2°
    let mut here = exercise();
    here.set_scene_json(&json).unwrap();
    let mut m = exercise();
    m.offload = true;
    let before = m.readout();
    m.set_scene_json(&json).unwrap();
    assert_eq!(
        m.readout().occupied,
        before.occupied,
        "the state on screen stays"
    );
    let what = m.readout().computing.expect("it says what it waits for");
    assert!(what.contains("2° per cell"), "{what}");
    let first = m.job().unwrap();
    m.set_l3(0.45).unwrap();
    let second = m.job().unwrap();
    assert!(second.seq > first.seq && second.input != first.input);
    let stale = crate::jobs::run(first.kind, &first.input, &mut |_, _| {}).unwrap();
    assert!(
        !m.finish_job(first.seq, &stale).unwrap(),
        "a superseded job is dropped"
    );
    assert!(
        m.finish_job(second.seq, b"T3R1").is_err() && m.job().is_some(),
        "bad bytes: it waits on"
    );
    assert!(finish(&mut m) && m.job().is_none());
    here.set_l3(0.45).unwrap();
    let (a, b) = (m.readout(), here.readout());
    assert_eq!(
        (a.occupied, a.qo_components, a.free_components),
        (b.occupied, b.qo_components, b.free_components)
    );
    assert_eq!((a.l3, a.obstacles.len(), a.computing), (0.45, 17, None));
    // A block moved while the next raster waits is in it.
    m.set_l3(0.4).unwrap();
    let seq = m.job().unwrap().seq;
    assert!(m.move_obstacle_to(0, v2(-1.0, 1.2)));
    assert!(m.job().unwrap().seq > seq);
    assert!(finish(&mut m));
    here.set_l3(0.4).unwrap();
    assert!(here.move_obstacle_to(0, v2(-1.0, 1.2)));
    assert_eq!(m.readout().occupied, here.readout().occupied);
    // Cancel: the state stays.
    let shown = m.readout();
    m.set_l3(0.3).unwrap();
    assert!(m.cancel_job() && m.job().is_none());
    assert_eq!(m.readout(), shown);
    // Light work is done at once, Worker or not.
    let mut light = exercise();
    light.offload = true;
    light.set_l3(0.3).unwrap();
    assert!(light.job().is_none() && light.readout().l3 == 0.3);
}
