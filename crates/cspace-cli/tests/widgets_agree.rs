//! Every widget's model and the `cspace` command print the same numbers: for each preset (and a few more states),
//! every key the widget's readout shares with the command's output (camelCase there, snake_case here) is equal to
//! the last bit. Both come from one core function, so a disagreement is a widget computing a number itself.
use cspace_wasm::editor::BlockEditor;
use std::process::Command;

use cspace_wasm::doorway::{Disc, DoorwayModel};
use cspace_wasm::lens::LensModel;
use cspace_wasm::morph::MorphModel;
use cspace_wasm::studio::StudioModel;
use serde_json::{Map, Value};

fn cli(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_cspace"))
        .args(args)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

/// camelCase → snake_case, with the digits of "l1l2" kept together.
fn snake(k: &str) -> String {
    let mut s = String::new();
    for c in k.chars() {
        if c.is_ascii_uppercase() {
            s.push('_');
            s.push(c.to_ascii_lowercase());
        } else {
            s.push(c);
        }
    }
    s.replace("l1l2_", "l1_l2_")
}

fn snake_keys(v: &Value) -> Map<String, Value> {
    v.as_object()
        .expect("an object")
        .iter()
        .map(|(k, x)| (snake(k), x.clone()))
        .collect()
}

/// Keys the two name alike but mean differently: the Studio's `steps` counts the steps the command lists, and its
/// `pose` is (x, y) where the command's is (x, y, θ); the planner's `headingsWithPath` counts the headings the
/// command's `headings_with_path` lists as intervals (its count is `headings_with_path_count`).
const HOMONYMS: [&str; 3] = ["steps", "pose", "headings_with_path"];

/// Asserts every key of `widget` that `command` also has is equal (objects key by key, camelCase keys inside them
/// compared as snake_case); returns how many values were compared.
fn agree(what: &str, widget: &Map<String, Value>, command: &Value) -> usize {
    let command = command.as_object().expect("an object");
    let mut n = 0;
    for (k, w) in widget {
        let Some(c) = command.get(k).filter(|_| !HOMONYMS.contains(&k.as_str())) else {
            continue;
        };
        if let (Value::Object(_), Value::Object(_)) = (w, c) {
            n += agree(&format!("{what}.{k}"), &snake_keys(w), c);
        } else {
            assert_eq!(w, c, "{what}: key {k}");
            n += 1;
        }
    }
    n
}

#[test]
fn the_morph_and_cspace_raster_agree_on_every_preset() {
    for preset in ["micro", "workbench", "lab", "buried"] {
        let w = snake_keys(
            &serde_json::to_value(cspace_wasm::morph::Morph::new(preset).unwrap().numbers())
                .unwrap(),
        );
        let edge = if preset == "buried" { "on" } else { "off" };
        let c = cli(&["raster", "--preset", preset, "--edge-test", edge]);
        let n = agree(preset, &w, &c);
        let query = if preset == "lab" { 5 } else { 0 };
        assert!(n >= 9 + query, "{preset}: {n} keys compared");
        assert_eq!(
            w.get("edge_test_misses").filter(|v| !v.is_null()).is_some(),
            preset == "buried",
            "only the buried preset compares the edge test"
        );
    }
}

/// Issue 13.1: the Morph's path and `cspace raster`'s `path_moves` for the lab (apart), the lab without its clamp
/// at 1° and at 2°, and a goal moved on the chart.
#[test]
fn the_morph_path_and_cspace_raster_path_moves_agree() {
    let mut open = MorphModel::from_preset("lab").unwrap();
    open.scene.obstacles.retain(|o| o.name != "clamp");
    let mut moved = MorphModel::new(open.scene.clone());
    moved.set_end(
        cspace_wasm::morph::End::Goal,
        cspace::T2::from_deg(-120.0, 20.0),
    );
    let mut coarse = MorphModel::new(open.scene.clone());
    coarse.set_resolution(2.0).unwrap();
    let dir = std::env::temp_dir();
    for (name, m) in [
        ("lab", MorphModel::from_preset("lab").unwrap()),
        ("open", MorphModel::new(open.scene.clone())),
        ("moved", moved),
        ("coarse", coarse),
    ] {
        let file = dir.join(format!("cspace-path-{name}-{}.json", std::process::id()));
        std::fs::write(&file, m.scene.to_json()).unwrap();
        let c = cli(&["raster", file.to_str().unwrap()]);
        let _ = std::fs::remove_file(&file);
        let w = serde_json::to_value(m.readout_with(Default::default())).unwrap();
        assert_eq!(
            w["path"]["moves"].as_u64(),
            c["path_moves"].as_u64(),
            "{name}"
        );
        assert_eq!(w["path"].is_null(), c["path_moves"].is_null(), "{name}");
        assert_eq!(w["path"]["wraps"], c["path_wraps"], "{name}: wraps");
    }
}

#[test]
fn the_lens_and_cspace_jacobian_agree() {
    for q in [[45.0, 90.0], [30.0, 10.0], [-120.0, 0.0], [10.0, 180.0]] {
        let mut m = LensModel::new();
        m.set_q_deg(q[0], q[1]).unwrap();
        let mut w = snake_keys(&serde_json::to_value(m.readout()).unwrap());
        w.insert(
            "sigma".into(),
            serde_json::json!([w["sigma1"], w["sigma2"]]),
        );
        let c = cli(&[
            "jacobian",
            "--lengths",
            "1,1",
            "--q-deg",
            &format!("{},{}", q[0], q[1]),
        ]);
        let n = agree(&format!("{q:?}"), &w, &c);
        assert!(n >= 10, "{q:?}: {n} keys compared");
    }
}

#[test]
fn the_studio_and_cspace_star_contacts_gjk_agree() {
    let mut s = StudioModel::from_preset("star").unwrap();
    for theta in [0.0, 30.0, -75.0] {
        s.set_theta_deg(theta).unwrap();
        let w = snake_keys(&serde_json::to_value(s.readout()).unwrap());
        let c = cli(&[
            "star",
            "--preset",
            "star",
            "--theta-deg",
            &theta.to_string(),
        ]);
        assert!(agree(&format!("star {theta}"), &w, &c) >= 5);
        let merged: Vec<Value> = w["merged"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["angleDeg"].clone())
            .collect();
        assert_eq!(
            Value::from(merged),
            c["merged_deg"],
            "merged angles at {theta}"
        );
    }
    let mut f7 = StudioModel::from_preset("contacts_f7").unwrap();
    for at in ["qa", "qb"] {
        f7.set_at(at).unwrap();
        let w = snake_keys(&serde_json::to_value(f7.readout()).unwrap());
        let c = cli(&["contacts", "--preset", "contacts_f7", "--at", at]);
        assert!(agree(at, &w, &c) >= 2, "contacts and collision at {at}");
        let p = &w["pose"];
        let pose = format!("{},{},0", p[0], p[1]);
        let g = cli(&["gjk", "--preset", "contacts_f7", "--pose", &pose]);
        assert!(
            agree(&format!("gjk {at}"), &snake_keys(&w["gjk"]), &g) >= 5,
            "gjk at {at}"
        );
    }
}

#[test]
fn the_doorway_and_cspace_doorway_agree() {
    for r in [0.0, 0.11, 0.29, 0.35] {
        let mut m = DoorwayModel::new();
        m.set_custom_radius(r).unwrap();
        m.set_disc(Disc::Custom);
        let w = snake_keys(&serde_json::to_value(m.readout()).unwrap());
        let c = cli(&["doorway", "--radius", &r.to_string()]);
        assert!(agree(&format!("r = {r}"), &w, &c) >= 8, "r = {r}");
    }
}

/// Issue 13.3: `<torus-slices>` and `cspace raster3` agree on every shared key and on every slice, for the exercise
/// at 2° and 3°, a shorter third link, four slices, and a moved block.
#[test]
fn torus_slices_and_cspace_raster3_agree() {
    use cspace_wasm::slices::SlicesModel;
    let dir = std::env::temp_dir();
    for (name, deg, l3, k, moved) in [
        ("exercise", 2.0, 0.5, 3, false),
        ("coarse", 3.0, 0.5, 3, false),
        ("short", 3.0, 0.2, 4, false),
        ("moved", 3.0, 0.5, 3, true),
    ] {
        let mut m = SlicesModel::from_preset("workbench3").unwrap();
        m.set_resolution(deg).unwrap();
        m.set_l3(l3).unwrap();
        m.set_slices(k as f64).unwrap();
        if moved {
            assert!(m.move_obstacle_to(0, cspace::v2(0.2, 0.9)));
        }
        let file = dir.join(format!("cspace-t3-{name}-{}.json", std::process::id()));
        std::fs::write(&file, m.scene_json()).unwrap();
        let n = (360.0 / deg) as usize;
        let c = cli(&[
            "raster3",
            file.to_str().unwrap(),
            "--l3",
            &l3.to_string(),
            "--n",
            &n.to_string(),
            "--slices",
            &k.to_string(),
        ]);
        let _ = std::fs::remove_file(&file);
        let mut w = snake_keys(&serde_json::to_value(m.readout()).unwrap());
        let slices = w.remove("slices").unwrap();
        assert!(agree(name, &w, &c) >= 7, "{name}: keys compared");
        let ws = slices.as_array().unwrap();
        let cs = c["slices"].as_array().unwrap();
        assert_eq!(ws.len(), k, "{name}: slices");
        assert_eq!(ws.len(), cs.len(), "{name}: slices");
        for (a, b) in ws.iter().zip(cs) {
            assert_eq!(a["occupied"], b["occupied"], "{name}");
            assert_eq!(a["freeComponents"], b["free_components"], "{name}");
            let t = b["theta3_deg"].as_f64().unwrap();
            assert_eq!(
                a["theta3Deg"].as_f64().unwrap(),
                (t * 1e9).round() / 1e9,
                "{name}"
            );
        }
    }
}

/// Issue 14: `<heading-planner>` and `cspace translate --sweep 1` agree on every shared key, at three headings and
/// with a wall moved.
#[test]
fn the_heading_planner_and_cspace_translate_agree() {
    use cspace_wasm::planner::PlannerModel;
    let dir = std::env::temp_dir();
    for (name, theta, moved) in [
        ("flat", 0.0, false),
        ("upright", 90.0, false),
        ("slant", 40.0, false),
        ("wider", 30.0, true),
    ] {
        let mut m = PlannerModel::from_preset("rod").unwrap();
        m.set_theta_deg(theta).unwrap();
        if moved {
            let c = m
                .position(cspace_wasm::planner::model::Item::Obstacle(1))
                .unwrap();
            assert!(m.move_to(
                cspace_wasm::planner::model::Item::Obstacle(1),
                c + cspace::v2(0.3, 0.0)
            ));
        }
        let file = dir.join(format!("cspace-hp-{name}-{}.json", std::process::id()));
        std::fs::write(&file, m.scene.to_json()).unwrap();
        let c = cli(&["translate", file.to_str().unwrap(), "--sweep", "1"]);
        let _ = std::fs::remove_file(&file);
        let w = snake_keys(&serde_json::to_value(m.readout()).unwrap());
        assert!(agree(name, &w, &c) >= 7, "{name}: keys compared");
        assert_eq!(
            w["headings_with_path"], c["headings_with_path_count"],
            "{name}"
        );
        assert_eq!(w["heading_intervals"], c["headings_with_path"], "{name}");
        assert_eq!(w["theta"], c["theta_deg"], "{name}");
    }
}

/// Issue 29: the Morph's Certify control and `cspace raster --certify on --refine D` agree on every key, on every
/// scene preset and on the lab at 2° refined once.
#[test]
fn the_morph_certificate_and_cspace_raster_certify_agree() {
    let mut lab2 = cspace::presets::scene("lab").unwrap();
    lab2.n1 = 180;
    lab2.n2 = 180;
    let file = std::env::temp_dir().join(format!("cspace-agree-lab2-{}.json", std::process::id()));
    std::fs::write(&file, lab2.to_json()).unwrap();
    let lab2_path = file.to_str().unwrap().to_string();
    let mut cases: Vec<(String, Vec<String>, MorphModel, u32)> = cspace::presets::SCENE_PRESETS
        .iter()
        .map(|&p| {
            let args = vec!["--preset".to_string(), p.to_string()];
            (p.to_string(), args, MorphModel::from_preset(p).unwrap(), 0)
        })
        .collect();
    cases.push((
        "lab 2°".into(),
        vec![lab2_path.clone()],
        MorphModel::new(lab2),
        1,
    ));
    for (what, args, mut m, depth) in cases {
        m.set_certify(true);
        m.certify.set_depth(depth as f64).unwrap();
        m.certify.finish(&m.scene);
        let w = snake_keys(&serde_json::to_value(m.readout_with(Default::default())).unwrap());
        let d = depth.to_string();
        let mut argv: Vec<&str> = vec!["raster"];
        argv.extend(args.iter().map(String::as_str));
        argv.extend(["--certify", "on", "--refine", &d]);
        let c = cli(&argv);
        let n = agree(&what, &w, &c);
        assert!(n >= 30, "{what}: {n} keys compared");
        assert!(
            c["certify"]["certified_free"].as_u64().unwrap() > 0,
            "{what}"
        );
    }
    let _ = std::fs::remove_file(&file);
}
