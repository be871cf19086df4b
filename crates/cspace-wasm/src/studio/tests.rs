//! The Studio's model and readout against the chapter's numbers and the core.
use cspace::contact::contact_table;
use cspace::math::rad;
use cspace::{v2, ConvexPolygon, Vec2};

use cspace::gjk::{gjk, Rounded};
use cspace::rng::SplitMix64;

use super::model::{Body, Grab, Mode, Pick, StudioModel};

fn pt(p: Vec2) -> [f64; 2] {
    [p.x, p.y]
}

fn close(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12
}

#[test]
fn star_preset_at_0_and_30_degrees() {
    let mut m = StudioModel::from_preset("star").unwrap();
    let r = m.readout();
    let angles: Vec<f64> = r.merged.iter().map(|e| e.angle_deg).collect();
    let want = [0.0, 0.0, 90.0, 90.0, 180.0, 225.0, 270.0];
    assert_eq!(angles.len(), 7);
    for (a, b) in angles.iter().zip(want) {
        assert!((a - b).abs() < 1e-9, "{angles:?}");
    }
    let labels: Vec<&str> = r.merged.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(labels, ["−n3R", "n1W", "−n1R", "n2W", "n3W", "−n2R", "n4W"]);
    let emitted = [
        [2.0, 0.8],
        [2.0, 1.0],
        [2.0, 2.0],
        [1.8, 2.0],
        [0.8, 2.0],
        [0.8, 1.0],
        [1.0, 0.8],
    ];
    assert_eq!(r.emitted.len(), 7);
    for (a, b) in r.emitted.iter().zip(emitted) {
        assert!(close(*a, b), "{:?}", r.emitted);
    }
    assert_eq!((r.vertex_count, r.steps, r.step), (5, 7, 7));
    let want_v = [[1.0, 0.8], [2.0, 0.8], [2.0, 2.0], [0.8, 2.0], [0.8, 1.0]];
    let k0 = r
        .vertices
        .iter()
        .position(|v| close(*v, want_v[0]))
        .unwrap();
    for (t, w) in want_v.iter().enumerate() {
        assert!(close(r.vertices[(k0 + t) % 5], *w), "{:?}", r.vertices);
    }
    assert!((r.area - 1.42).abs() < 1e-12, "{}", r.area);
    assert!(r.brute_force_agrees);
    assert_eq!(r.brute_force_vertex_count, 5);
    m.set_theta_deg(30.0).unwrap();
    let r = m.readout();
    assert_eq!((r.vertex_count, r.theta), (7, 30.0));
    assert!(r.brute_force_agrees);
    assert_eq!(r.step, r.steps, "a stepper at its end stays there");
}

#[test]
fn stepping_walks_the_merged_list() {
    let mut m = StudioModel::from_preset("star").unwrap();
    assert!(m.set_step(0));
    assert!(m.readout().current.is_none());
    assert!(!m.step_back());
    assert!(m.step_forward());
    let c = m.readout().current.unwrap();
    assert_eq!((c.index, c.kind, c.label.as_str()), (1, "A", "E3R, o1"));
    assert!(close(c.from, [2.0, 0.8]) && close(c.to, [2.0, 1.0]));
    assert!(m.step_forward());
    let c = m.readout().current.unwrap();
    assert_eq!(
        (c.kind, c.label.as_str(), c.entry.as_str()),
        ("B", "E1W, r1", "n1W")
    );
    while m.step_forward() {}
    assert_eq!(m.step(), 7);
    assert!(m.at_end());
    // Stack mode steps through the slices, setting θ.
    m.set_mode("stack").unwrap();
    m.set_theta_deg(30.0).unwrap();
    assert_eq!(m.slice_index(), 14);
    assert!(m.step_forward());
    assert_eq!(m.theta_deg(), 45.0);
    assert_eq!(m.readout().slices, 24);
    // GJK mode steps through the iterations.
    m.set_mode("gjk").unwrap();
    m.set_theta_deg(0.0).unwrap();
    let n = m.gjk_trace().len();
    assert!(n == 3 && m.gjk_shown() == n, "{n}");
    assert!(m.set_step(1));
    assert_eq!(m.readout().gjk.shown, 1);
    assert!(m.set_mode("cube").is_err() && m.mode == Mode::Gjk);
}

#[test]
fn f7_table_at_qa_and_qb() {
    let mut m = StudioModel::from_preset("contacts_f7").unwrap();
    let want: [(&str, f64, f64); 7] = [
        ("E1R, o4", -0.658, -0.575),
        ("E2R, o1", -0.565, -0.233),
        ("E3R, o2", -1.236, -1.715),
        ("E1W, r3", -0.800, -0.800),
        ("E2W, r1", -1.200, -1.700),
        ("E3W, r1", -0.700, -0.700),
        ("E4W, r2", -0.400, 0.100),
    ];
    let r = m.readout();
    assert_eq!((r.at, r.contacts.len()), (Some("qa"), 7));
    for (row, w) in r.contacts.iter().zip(want) {
        assert_eq!(row.label, w.0);
        assert!(
            (row.value - w.1).abs() < 5e-4,
            "{} {}",
            row.label,
            row.value
        );
    }
    assert!(r.collision && r.separating.is_none() && r.gjk.intersecting);
    assert_eq!(r.contacts.iter().filter(|c| c.kind == "A").count(), 3);
    m.set_at("qb").unwrap();
    let r = m.readout();
    assert_eq!(r.at, Some("qb"));
    for (row, w) in r.contacts.iter().zip(want) {
        assert!(
            (row.value - w.2).abs() < 5e-4,
            "{} {}",
            row.label,
            row.value
        );
        assert_eq!(row.holds, w.2 <= 0.0);
    }
    assert!(!r.collision);
    assert_eq!(r.separating.as_deref(), Some("E4W, r2"));
    assert!(!r.gjk.intersecting && (r.gjk.distance - 0.1).abs() < 1e-12);
    assert!(m.set_at("qc").is_err());
    let mut s = StudioModel::from_preset("star").unwrap();
    assert!(s.set_at("qa").is_err());
    assert!(StudioModel::from_preset("square").is_err());
}

fn random_convex(rng: &mut SplitMix64, centre: Vec2, size: f64) -> ConvexPolygon {
    rng.convex_polygon(centre, size)
}

#[test]
fn gjk_and_contacts_equal_the_core_on_seeded_pairs() {
    let mut rng = SplitMix64::new(0x5eed_0005);
    let mut m = StudioModel::from_preset("star").unwrap();
    let mut overlaps = 0;
    for _ in 0..50 {
        let size = rng.range(0.1, 0.6);
        let robot = random_convex(&mut rng, v2(0.0, 0.0), size);
        let centre = v2(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let obstacle = random_convex(&mut rng, centre, 0.7);
        let (x, y, th) = (
            rng.range(-1.5, 1.5),
            rng.range(-1.5, 1.5),
            rng.range(-180.0, 180.0),
        );
        let vs = |p: &ConvexPolygon| p.vertices().iter().map(|&v| pt(v)).collect::<Vec<_>>();
        m.set_robot(&vs(&robot)).unwrap();
        m.set_obstacle(&vs(&obstacle)).unwrap();
        m.set_theta_deg(th).unwrap();
        m.set_pose(x, y);
        let placed = robot.transformed(x, y, rad(th));
        let core = gjk(&Rounded::polygon(&placed), &Rounded::polygon(&obstacle));
        let g = m.readout().gjk;
        assert_eq!(g.distance, core.distance);
        assert_eq!(g.iterations, core.iterations);
        assert_eq!(g.intersecting, core.intersecting);
        assert_eq!(
            (g.witness_a, g.witness_b),
            (pt(core.witness_a), pt(core.witness_b))
        );
        overlaps += g.intersecting as usize;
        let table = contact_table(&robot, (x, y, rad(th)), &obstacle);
        let r = m.readout();
        assert_eq!(r.contacts.len(), table.len());
        assert_eq!(r.collision, core.intersecting, "contacts and GJK agree");
        assert!(r.brute_force_agrees);
    }
    assert!(overlaps > 0 && overlaps < 50, "{overlaps}");
}

#[test]
fn refused_edits_keep_the_previous_polygon() {
    let mut m = StudioModel::from_preset("star").unwrap();
    let before = m.obstacle().clone();
    // Pull o1 = (2, 1) into the square: a right turn at o1.
    let err = m.move_vertex(Body::Obstacle, 0, v2(1.3, 1.6)).unwrap_err();
    assert!(
        err.contains("refused") && err.contains("not be convex"),
        "{err}"
    );
    assert_eq!(*m.obstacle(), before);
    // Drag the robot's r2 = (0.2, 0) across the edge r3 → r1: the triangle turns clockwise.
    let robot = m.robot().clone();
    let p = m.placed().vertex(0) + v2(-0.3, 0.1);
    let err = m.move_vertex(Body::Robot, 1, p).unwrap_err();
    assert!(err.contains("clockwise"), "{err}");
    assert_eq!(*m.robot(), robot);
    assert_eq!(m.readout().vertex_count, 5);
    // A valid edit goes through and everything follows.
    assert!(m.move_vertex(Body::Obstacle, 0, v2(2.3, 0.9)).unwrap());
    let r = m.readout();
    assert!(close(r.obstacle[0], [2.3, 0.9]) && r.brute_force_agrees);
    assert!(m
        .set_obstacle(&[[0.0, 0.0], [0.0, 1.0], [1.0, 0.0]])
        .is_err());
    assert!(close(m.readout().obstacle[0], [2.3, 0.9]));
}

#[test]
fn drags_and_keys() {
    let mut m = StudioModel::from_preset("star").unwrap();
    // Grab the obstacle's o3 = (1, 2) and drag it.
    assert_eq!(
        m.plane_down(v2(1.01, 2.0), 0.05),
        Grab::Vertex(Body::Obstacle, 2)
    );
    assert!(m.plane_move(v2(0.9, 2.2), 0.05).unwrap());
    m.release();
    assert!(close(pt(m.obstacle().vertex(2)), [0.9, 2.2]));
    assert!(m.readout().brute_force_agrees);
    // Grab the robot's body and move it.
    let inside = m.pose() + v2(0.05, 0.05);
    assert!(matches!(m.plane_down(inside, 0.01), Grab::Pose(_)));
    assert!(m.plane_move(inside + v2(0.1, 0.0), 0.01).unwrap());
    m.release();
    assert!(close(pt(m.pose()), [0.6, 1.3]));
    // The keyboard moves the picked vertex (robot vertices in the world frame).
    m.set_theta_deg(90.0).unwrap();
    m.set_pick_index(2); // r2
    assert_eq!(m.pick, Pick::Vertex(Body::Robot, 1));
    let w0 = m.vertex_world(Body::Robot, 1);
    assert!(m.nudge(0.0, 0.02).unwrap());
    let w1 = m.vertex_world(Body::Robot, 1);
    assert!((w1 - w0 - v2(0.0, 0.02)).norm() < 1e-12);
    assert_eq!(m.picks().len(), 1 + 3 + 4);
    m.set_pick_index(0);
    assert!(m.nudge(-0.1, 0.0).unwrap());
    assert!(close(pt(m.pose()), [0.5, 1.3]));
    // Contacts follow the pose.
    let t = contact_table(m.robot(), (0.5, 1.3, rad(90.0)), m.obstacle());
    assert_eq!(m.readout().contacts.len(), t.len());
}

/// Issue 33.8: GJK's Z = robot ⊖ obstacle is p − QO(θ) (the C-obstacle mirrored through the origin and moved by the
/// pose), as the prose says, not −QO; and only star mode's legend speaks of the normal circle.
#[test]
fn z_is_the_pose_minus_the_c_obstacle_and_the_legend_says_so() {
    let mut m = StudioModel::from_preset("star").unwrap();
    m.set_mode("gjk").unwrap();
    m.set_theta_deg(30.0).unwrap();
    let z = m.minkowski_difference().expect("Z in GJK mode");
    let p = m.pose();
    let mirrored: Vec<Vec2> = m
        .star_result()
        .polygon
        .vertices()
        .iter()
        .map(|&v| p - v)
        .collect();
    let moved = ConvexPolygon::try_new(mirrored).unwrap();
    assert_eq!(z.len(), moved.len());
    for &v in z.vertices() {
        assert!(
            moved.vertices().iter().any(|&w| (v - w).norm() < 1e-9),
            "{v:?} of Z is not p − a vertex of QO"
        );
    }
    let legend = super::paint_plane::legend(&m);
    assert!(legend.iter().any(|k| k.text.contains("p − QO(θ)")));
    assert!(
        !legend.iter().any(|k| k.text.contains("circle")),
        "no circle is drawn in GJK mode"
    );
    m.set_mode("star").unwrap();
    assert!(super::paint_plane::legend(&m)
        .iter()
        .any(|k| k.text.contains("on the circle")));
}
