//! The `cspace` command's contract (docs/scene-format.md): JSON on stdout, one line on stderr and status 2 on bad input.
use std::process::Command;

use serde_json::Value;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_cspace"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("JSON on stdout")
}

#[test]
fn raster_micro_and_lab() {
    let m = json(&["raster", "--preset", "micro"]);
    assert_eq!(
        (
            m["occupied"].as_u64(),
            m["row_counts"][180].as_u64(),
            m["qo_components"].as_u64()
        ),
        (Some(2015), Some(29), Some(1))
    );
    assert_eq!(m["touches_seam"], Value::Bool(false));
    let l = json(&["raster", "--preset", "lab"]);
    assert_eq!(
        (l["qo_components"].as_u64(), l["free_components"].as_u64()),
        (Some(3), Some(2))
    );
    assert!((l["percent"].as_f64().unwrap() - 33.5).abs() < 0.05);
    assert_eq!(l["same_component"], Value::Bool(false));
    assert!(l["start"]["free"].as_bool().unwrap() && l["goal"]["free"].as_bool().unwrap());
    assert_ne!(l["start"]["component"], l["goal"]["component"]);
    assert_eq!(
        l["full_row_bands_deg"],
        serde_json::json!([[8.0, 47.0], [118.0, 152.0]])
    );
}

#[test]
fn both_engines_print_identical_output() {
    for p in ["micro", "workbench", "lab"] {
        let (_, a, _) = run(&["raster", "--preset", p, "--engine", "fast"]);
        let (_, b, _) = run(&["raster", "--preset", p, "--engine", "per-cell"]);
        assert!(a.contains("\"occupied\""), "{p}: {a}");
        assert_eq!(a, b, "{p}: the two engines print the same bytes");
    }
}

#[test]
fn other_commands_print_their_keys() {
    let s = json(&["star", "--preset", "star", "--theta-deg", "30"]);
    assert_eq!(
        (
            s["vertex_count"].as_u64(),
            s["brute_force_agrees"].as_bool()
        ),
        (Some(7), Some(true))
    );
    let s0 = json(&[
        "star",
        "--robot",
        "[[0,0],[0.2,0],[0,0.2]]",
        "--obstacle",
        "[[2,1],[2,2],[1,2],[1,1]]",
        "--theta-deg",
        "0",
    ]);
    assert_eq!(s0["vertex_count"].as_u64(), Some(5));
    assert!((s0["area"].as_f64().unwrap() - 1.42).abs() < 1e-12);
    let g = json(&[
        "gjk",
        "--robot",
        "[[0,0],[0.2,0],[0,0.2]]",
        "--obstacle",
        "[[1,1],[2,1],[2,2],[1,2]]",
        "--pose",
        "0,0,0",
    ]);
    // The hypotenuse x + y = 0.2 against the corner (1, 1): 1.8 / √2.
    assert!(
        (g["distance"].as_f64().unwrap() - 1.8 / 2f64.sqrt()).abs() < 1e-12,
        "{}",
        g["distance"]
    );
    for k in ["intersecting", "iterations", "witness_a", "witness_b"] {
        assert!(!g[k].is_null(), "gjk {k}");
    }
    let c = json(&["contacts", "--preset", "contacts_f7", "--at", "qb"]);
    assert_eq!(c["contacts"].as_array().unwrap().len(), 7);
    assert_eq!(c["collision"], Value::Bool(false));
    let d = json(&["doorway", "--radius", "0.11"]);
    assert!((d["crate_cobstacle_area"].as_f64().unwrap() - 0.7240).abs() < 5e-5);
    assert_eq!(
        (d["free_components"].as_u64(), d["path_exists"].as_bool()),
        (Some(1), Some(true))
    );
    assert_eq!(
        json(&["doorway", "--radius", "0.35"])["free_components"].as_u64(),
        Some(2)
    );
    assert!(
        (json(&["doorway", "--radius", "0"])["free_area"]
            .as_f64()
            .unwrap()
            - 19.6)
            .abs()
            < 1e-9
    );
    let j = json(&["jacobian", "--lengths", "1,1", "--q-deg", "45,90"]);
    assert!(
        (j["det"].as_f64().unwrap() - 1.0).abs() < 1e-12 && j["singular"] == Value::Bool(false)
    );
    assert_eq!(
        json(&["jacobian", "--lengths", "1,1", "--q-deg", "30,0"])["singular"],
        Value::Bool(true)
    );
    assert_eq!(json(&["presets"])["presets"].as_array().unwrap().len(), 11);
}

#[test]
fn bad_input_is_one_line_and_status_two() {
    let dir = std::env::temp_dir().join(format!("cspace-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, r#"{"arm": {"lengths": [1, 1]}, "obstacles": [{"name": "w", "polygon": [[0,0],[0,1],[1,0]]}]}"#).unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["raster".into(), bad.display().to_string()],
            "clockwise",
        ),
        (
            vec!["raster".into(), "--preset".into(), "nope".into()],
            "micro, workbench, lab",
        ),
        (
            vec!["raster".into(), "/no/such/file.json".into()],
            "cannot read",
        ),
        (
            vec!["raster3".into(), "--n".into(), "8.9".into()],
            "not a whole number",
        ),
        (
            vec!["raster3".into(), "--slices".into(), "2.5".into()],
            "not a whole number",
        ),
        (
            vec![
                "raster".into(),
                "--preset".into(),
                "lab".into(),
                "--engine".into(),
                "slow".into(),
            ],
            "fast or per-cell",
        ),
        (
            vec![
                "star".into(),
                "--robot".into(),
                "[[0,0]]".into(),
                "--obstacle".into(),
                "[[0,0],[1,0],[0,1]]".into(),
            ],
            "at least 3",
        ),
        (
            vec![
                "gjk".into(),
                "--preset".into(),
                "star".into(),
                "--pose".into(),
                "1,2".into(),
            ],
            "3 comma-separated",
        ),
        (
            vec!["doorway".into(), "--radius".into(), "NaN".into()],
            "finite number",
        ),
        (
            vec![
                "jacobian".into(),
                "--lengths".into(),
                "1".into(),
                "--q-deg".into(),
                "1,2".into(),
            ],
            "2 comma-separated",
        ),
        (vec!["frobnicate".into()], "unknown command"),
        (
            vec!["raster".into(), "--bogus".into(), "1".into()],
            "unknown option",
        ),
    ];
    for (args, words) in cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, out, err) = run(&a);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty(), "{args:?}: nothing on stdout");
        assert_eq!(
            err.trim_end().lines().count(),
            1,
            "{args:?}: one line, got {err:?}"
        );
        assert!(
            err.contains(words),
            "{args:?}: {err:?} should mention {words:?}"
        );
    }
    let (code, out, _) = run(&["--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("cspace raster") && out.contains("cspace doorway"));
}

/// Tags of an XML document balance (start, end, self-closing), attribute quotes close, and nothing but one root
/// element: enough to know a browser's SVG parser will take it (the e2e test also renders it).
fn well_formed(doc: &str) -> Result<usize, String> {
    let mut stack: Vec<String> = Vec::new();
    let mut elements = 0;
    let mut rest = doc.trim();
    while let Some(open) = rest.find('<') {
        if !rest[..open].trim().is_empty() && stack.is_empty() {
            return Err(format!(
                "text outside the root: {:?}",
                &rest[..open.min(40)]
            ));
        }
        let close = rest[open..].find('>').ok_or("a tag never closes")? + open;
        let tag = &rest[open + 1..close];
        if tag.matches('"').count() % 2 == 1 {
            return Err(format!("unbalanced quotes in <{tag}>"));
        }
        if let Some(name) = tag.strip_prefix('/') {
            let top = stack
                .pop()
                .ok_or_else(|| format!("</{name}> closes nothing"))?;
            if top != name {
                return Err(format!("</{name}> closes <{top}>"));
            }
        } else {
            elements += 1;
            let name = tag
                .split_whitespace()
                .next()
                .unwrap_or("")
                .trim_end_matches('/')
                .to_string();
            if !tag.ends_with('/') {
                stack.push(name);
            }
        }
        rest = &rest[close + 1..];
        if stack.is_empty() && !rest.trim().is_empty() {
            return Err("more than one root element".into());
        }
    }
    if stack.is_empty() {
        Ok(elements)
    } else {
        Err(format!("unclosed <{}>", stack.join("> <")))
    }
}

/// Issue 15.3, issue 27: `cspace figure` paints every widget's panels with the widgets' own painters into one SVG file.
#[test]
fn figure_writes_each_widget_as_one_well_formed_svg() {
    let dir = std::env::temp_dir();
    for (preset, widget, panels) in [
        ("lab", "morph", 2),
        ("micro", "morph", 2),
        ("star", "studio", 2),
        ("contacts_f7", "studio", 2),
        ("doorway", "doorway", 1),
        ("jacobian", "lens", 2),
        ("workbench3", "slices", 3),
        ("rod", "planner", 2),
    ] {
        let out = dir.join(format!("cspace-figure-{preset}-{}.svg", std::process::id()));
        let v = json(&["figure", "--preset", preset, "--out", out.to_str().unwrap()]);
        assert_eq!(
            (v["widget"].as_str(), v["panels"].as_u64()),
            (Some(widget), Some(panels)),
            "{preset}"
        );
        let svg = std::fs::read_to_string(&out).unwrap();
        let _ = std::fs::remove_file(&out);
        assert!(
            svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""),
            "{preset}"
        );
        let n = well_formed(&svg).unwrap_or_else(|e| panic!("{preset}: {e}"));
        assert!(n > 50, "{preset}: {n} elements is too few for a figure");
        assert!(
            svg.matches("<g transform=\"translate(").count() >= panels as usize,
            "{preset}: one group per panel"
        );
        assert!(svg.contains("<text"), "{preset}: labels are text");
    }
    let lab = std::fs::read_to_string({
        let out = dir.join(format!("cspace-figure-lab2-{}.svg", std::process::id()));
        json(&[
            "figure",
            "--preset",
            "lab",
            "--out",
            out.to_str().unwrap(),
            "--size",
            "300",
        ]);
        out
    })
    .unwrap();
    assert!(
        lab.contains("width=\"616\""),
        "two 300 px panels 16 px apart"
    );
    assert!(
        lab.contains("data:image/png;base64,"),
        "the raster is embedded as an image"
    );
}

#[test]
fn figure_refuses_what_it_cannot_write() {
    for (args, says) in [
        (
            vec!["figure", "--preset", "lab"],
            "--out FILE.svg is required",
        ),
        (
            vec!["figure", "--preset", "lab", "--out", "x.png"],
            "ending in .svg",
        ),
        (
            vec![
                "figure", "--preset", "star", "--widget", "morph", "--out", "x.svg",
            ],
            "the morph widget opens micro, workbench, lab",
        ),
        (
            vec!["figure", "--widget", "torus", "--out", "x.svg"],
            "use one of morph, studio, doorway, lens, slices, planner",
        ),
        (
            vec!["figure", "--preset", "nowhere", "--out", "x.svg"],
            "--preset nowhere: no widget opens it",
        ),
        (
            vec!["figure", "--out", "/nonexistent-dir/x.svg"],
            "cannot write it",
        ),
        (vec!["figure", "--out", "x.svg", "--size", "5"], "size"),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!((code, out.as_str()), (2, ""), "{args:?}");
        assert!(
            err.contains(says) && err.lines().count() == 1,
            "{args:?}: {err}"
        );
    }
}

/// Exercise 6: `cspace translate` with the keys of docs/scene-format.md, the rod's pinned verdicts and sweep, a
/// scene from a file, and bad input as one line with status 2.
#[test]
fn translate_prints_the_pinned_rod_and_refuses_bad_scenes() {
    let at0 = json(&["translate", "--preset", "rod"]);
    assert_eq!(
        (
            &at0["start_free"],
            &at0["goal_free"],
            &at0["free_components"],
            &at0["path_exists"],
            &at0["path"]
        ),
        (
            &Value::Bool(true),
            &Value::Bool(true),
            &Value::from(2),
            &Value::Bool(false),
            &Value::Null
        )
    );
    assert_eq!(at0["cobstacles"].as_array().unwrap().len(), 6);
    let at90 = json(&["translate", "--preset", "rod", "--theta-deg", "90"]);
    assert_eq!(
        (&at90["free_components"], &at90["path_exists"]),
        (&Value::from(1), &Value::Bool(true))
    );
    assert!(
        at90["path"].as_array().unwrap().len() >= 2 && at90["path_length"].as_f64().unwrap() >= 3.0
    );
    let sw = json(&["translate", "--preset", "rod", "--sweep", "1"]);
    assert_eq!(sw["headings_with_path_count"], Value::from(214));
    assert_eq!(
        sw["headings_with_path"],
        serde_json::json!([[-143.0, -37.0], [37.0, 143.0]])
    );
    let b: Vec<f64> = sw["boundary_headings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let a = 0.75f64.atan().to_degrees();
    for (got, want) in b.iter().zip([-(180.0 - a), -a, a, 180.0 - a]) {
        assert!((got - want).abs() < 2e-6, "{got} vs {want}");
    }
    let file = std::env::temp_dir().join(format!("cspace-rod-{}.json", std::process::id()));
    std::fs::write(&file, r#"{"robot": [[-0.5,-0.1],[0.5,-0.1],[0.5,0.1],[-0.5,0.1]], "obstacles": [{"name": "west", "rect": [-3,-0.1,-0.3,0.1]}, {"name": "east", "rect": [0.3,-0.1,3,0.1]}], "bounds": [-3,-3,3,3], "theta_deg": 90, "start": [0,-1.5], "goal": [0,1.5]}"#).unwrap();
    let f = json(&["translate", file.to_str().unwrap()]);
    assert_eq!(
        (&f["theta_deg"], &f["path_exists"]),
        (&Value::from(90.0), &Value::Bool(true))
    );
    for bad in [
        vec!["translate", "--preset", "moon"],
        vec!["translate"],
        vec!["translate", "--preset", "rod", "--sweep", "0"],
        vec!["translate", "--preset", "rod", "--theta-deg", "north"],
        vec!["translate", "/no/such/file.json"],
    ] {
        let (code, out, err) = run(&bad);
        assert_eq!(code, 2, "{bad:?}");
        assert!(
            out.is_empty() && err.trim().lines().count() == 1 && err.len() > 20,
            "{bad:?}: {err}"
        );
    }
    let _ = std::fs::remove_file(&file);
}

/// Issue 29: `cspace raster --certify on [--refine D]` prints the certified counts, the slack, both component
/// bounds and what they prove; the pinned numbers hold, and a depth past the limit is refused with the limit.
#[test]
fn raster_certify_prints_the_pinned_counts_and_a_proved_verdict() {
    for (preset, free, comps) in [
        ("micro", 127_117, 1),
        ("workbench", 114_508, 1),
        ("lab", 83_169, 2),
    ] {
        let v = json(&["raster", "--preset", preset, "--certify", "on"]);
        let c = &v["certify"];
        assert_eq!(
            (
                c["certified_free"].as_u64(),
                c["certified_free_components"].as_u64()
            ),
            (Some(free), Some(comps)),
            "{preset}"
        );
        let eps: Vec<f64> = c["eps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e.as_f64().unwrap())
            .collect();
        assert!(
            (eps[0] - 0.008727).abs() < 5e-7 && (eps[1] - 0.026180).abs() < 5e-7,
            "{preset}: {eps:?}"
        );
        let cells = c["certified_free"].as_u64().unwrap()
            + c["certified_occupied"].as_u64().unwrap()
            + c["mixed"].as_u64().unwrap();
        assert_eq!(cells, 129_600, "{preset}: every cell has one kind");
    }
    // The lab at 2°: certification splits a free component (2 sampled, 3 certified-free).
    let mut lab: Value =
        serde_json::from_str(&cspace::presets::scene("lab").unwrap().to_json()).unwrap();
    lab["raster"] = serde_json::json!({ "n1": 180, "n2": 180 });
    let file =
        std::env::temp_dir().join(format!("cspace-certify-lab2-{}.json", std::process::id()));
    std::fs::write(&file, lab.to_string()).unwrap();
    let v = json(&[
        "raster",
        file.to_str().unwrap(),
        "--certify",
        "on",
        "--refine",
        "2",
    ]);
    let _ = std::fs::remove_file(&file);
    let c = &v["certify"];
    assert_eq!(
        (
            v["free_components"].as_u64(),
            c["certified_free"].as_u64(),
            c["certified_free_components"].as_u64()
        ),
        (Some(2), Some(20_110), Some(3))
    );
    assert_eq!(
        (c["status"].as_str(), c["path"].as_bool()),
        (Some("proved"), Some(false)),
        "the clamp separates start and goal: proved"
    );
    assert_eq!(c["refined_cells"], serde_json::json!([720, 720]));
    assert_eq!(
        (
            c["refined_free_components"].as_u64(),
            c["refined_possibly_free_components"].as_u64()
        ),
        (Some(2), Some(2)),
        "refined, the count of two is proved"
    );
    let (code, _, err) = run(&["raster", "--preset", "lab", "--refine", "9"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("refine 9 is not accepted") && err.contains("0 to 4"),
        "{err}"
    );
    let (code, _, err) = run(&["raster", "--preset", "lab", "--certify", "maybe"]);
    assert!(code == 2 && err.contains("use on or off"), "{err}");
}

/// Issue 31: `cspace linkage` prints the four-bar's class, its C-space's circuits with their windings and ranges, and
/// both assemblies at a crank angle; bad lengths are one line and status 2.
#[test]
fn linkage_prints_the_pinned_classes_and_circuits() {
    for (lengths, class, n, wraps) in [
        ("1,0.5,1.2,0.8", "crank-rocker", 2, [true, false]),
        ("1,0.9,0.9,0.85", "non-Grashof", 1, [false, false]),
        ("0.5,1,1.2,0.8", "double-crank", 2, [true, true]),
        ("1,0.8,0.5,1.2", "double-rocker", 2, [false, false]),
        ("1,0.5,1.2,0.7", "change point", 1, [true, false]),
    ] {
        let v = json(&["linkage", "--lengths", lengths]);
        assert_eq!(
            (v["class"].as_str(), v["components"].as_u64()),
            (Some(class), Some(n)),
            "{lengths}"
        );
        for c in v["circuits"].as_array().unwrap() {
            assert_eq!(c["wraps"], serde_json::json!(wraps), "{lengths}");
        }
    }
    let v = json(&[
        "linkage",
        "--lengths",
        "1,0.5,1.2,0.8",
        "--theta2-deg",
        "30",
    ]);
    let t4 = v["assemblies"][0]["theta4_deg"].as_f64().unwrap();
    let f = cspace::linkage::FourBar::new([1.0, 0.5, 1.2, 0.8]).unwrap();
    assert!(f.closure_error(30f64.to_radians(), t4.to_radians()).abs() < 1e-8);
    let (code, out, err) = run(&["linkage", "--lengths", "1,0.5,0.1,3"]);
    assert!(
        code == 2
            && out.is_empty()
            && err.trim().lines().count() == 1
            && err.contains("not accepted"),
        "{err}"
    );
}

/// Issue 30: `cspace plan` on the lab: every search exhausts the start's 20,026 cells and says so, the field stalls,
/// the roadmap stays in pieces; with the clamp out of the first link's reach A* finds the 258-move path.
#[test]
fn plan_prints_each_planners_verdict_on_the_lab() {
    for planner in ["bfs", "dijkstra", "astar"] {
        let v = json(&["plan", "--preset", "lab", "--planner", planner]);
        assert_eq!(
            (v["verdict"].as_str(), v["expanded"].as_u64()),
            (Some("no path"), Some(20_026)),
            "{planner}"
        );
        assert!(v["why"]
            .as_str()
            .unwrap()
            .contains("20026 cells, is exhausted"));
    }
    assert_eq!(
        json(&["plan", "--preset", "lab", "--planner", "field"])["verdict"],
        "local minimum"
    );
    for planner in ["prm", "rrt"] {
        let v = json(&[
            "plan",
            "--preset",
            "lab",
            "--planner",
            planner,
            "--seed",
            "7",
            "--samples",
            "3000",
        ]);
        assert_eq!(v["verdict"], "not joined", "{planner}");
    }
    let mut lab = cspace::presets::scene("lab").unwrap();
    let k = lab
        .obstacles
        .iter()
        .position(|o| o.name == "clamp")
        .unwrap();
    assert!(lab.move_obstacle_within(k, cspace::v2(-1.3, 0.9), 10.0));
    let file = std::env::temp_dir().join(format!("cspace-plan-{}.json", std::process::id()));
    std::fs::write(&file, lab.to_json()).unwrap();
    let v = json(&[
        "plan",
        file.to_str().unwrap(),
        "--planner",
        "astar",
        "--step",
        "100",
    ]);
    let _ = std::fs::remove_file(&file);
    assert_eq!(
        (v["verdict"].as_str(), v["path_moves"].as_u64()),
        (Some("path"), Some(258))
    );
    assert!(v["frontier"]["cells"].as_u64().unwrap() > 0);
    let (code, _, err) = run(&["plan", "--preset", "lab", "--planner", "dfs"]);
    assert!(
        code == 2 && err.contains("use bfs, dijkstra, astar, field, prm or rrt"),
        "{err}"
    );
}

/// Issue 35 (part): inputs that would cost without bound are refused in one line, naming the limit: a file that never
/// ends, a polygon of 3,000 vertices, an arm of 1,000 links, and a three-link arm given to the two-angle raster.
#[test]
fn unbounded_inputs_are_refused_with_their_limit() {
    let dir = std::env::temp_dir().join(format!("cspace-bounds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = |lengths: Vec<f64>| {
        serde_json::json!({ "arm": { "lengths": lengths }, "obstacles": [{ "name": "b", "rect": [0.5, 0.5, 0.6, 0.6] }], "raster": { "n1": 36, "n2": 36 } })
            .to_string()
    };
    let many = dir.join("many.json");
    std::fs::write(&many, scene(vec![0.01; 1000])).unwrap();
    let three = dir.join("three.json");
    std::fs::write(&three, scene(vec![1.0, 1.0, 0.7])).unwrap();
    let ngon: Vec<[f64; 2]> = (0..3000)
        .map(|k| {
            let t = k as f64 * std::f64::consts::TAU / 3000.0;
            [t.cos(), t.sin()]
        })
        .collect();
    let ngon = serde_json::to_string(&ngon).unwrap();
    for (args, want) in [
        (vec!["raster", "/dev/zero"], "larger than 16 MiB"),
        (vec!["raster", many.to_str().unwrap()], "at most 16 links"),
        (vec!["raster", three.to_str().unwrap()], "use raster3"),
        (
            vec![
                "star",
                "--robot",
                &ngon,
                "--obstacle",
                &ngon,
                "--theta-deg",
                "0",
            ],
            "at most 1000",
        ),
    ] {
        let (code, out, err) = run(&args);
        assert!(
            code == 2 && out.is_empty() && err.contains(want) && err.trim().lines().count() == 1,
            "{:?}: {err}",
            &args[..2]
        );
    }
    // raster3, which `raster` sends a three-link arm to, draws that arm: its third link, not a default one.
    let t3 = json(&["raster3", three.to_str().unwrap(), "--n", "36"]);
    assert_eq!(t3["l3"], 0.7, "the scene's third link (the default is 0.5)");
    let four = dir.join("four.json");
    std::fs::write(&four, scene(vec![1.0, 1.0, 0.5, 0.5])).unwrap();
    for (args, want) in [
        (
            vec!["raster3", three.to_str().unwrap(), "--l3", "0.4"],
            "third link is 0.7 m and --l3 says 0.4 m",
        ),
        (vec!["raster3", four.to_str().unwrap()], "has 4 links"),
    ] {
        let (code, out, err) = run(&args);
        assert!(
            code == 2 && out.is_empty() && err.contains(want),
            "{args:?}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 35: a scene over the command's budget is refused at once with the estimate and the way round it, and work
/// under a second prints no progress (long work reports on stderr once a second).
#[test]
fn costly_scenes_are_refused_with_the_estimate_and_short_work_is_quiet() {
    let (code, out, err) = run(&["raster", "--preset", "lab"]);
    assert_eq!((code, err.as_str()), (0, ""), "the lab is quiet");
    assert!(out.contains("occupied"));
    let poly: Vec<String> = (0..100)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 100.0;
            format!("[{},{}]", 0.2 * a.cos(), 0.2 * a.sin())
        })
        .collect();
    let obstacles: Vec<String> = (0..64)
        .map(|k| format!("{{\"name\":\"o{k}\",\"polygon\":[{}]}}", poly.join(",")))
        .collect();
    let scene = format!(
        "{{\"arm\":{{\"lengths\":[1,1]}},\"obstacles\":[{}],\"raster\":{{\"n1\":720,\"n2\":720}}}}",
        obstacles.join(",")
    );
    let f = std::env::temp_dir().join(format!("cspace-cost-{}.json", std::process::id()));
    std::fs::write(&f, scene).unwrap();
    let (code, _, err) = run(&["raster", f.to_str().unwrap(), "--engine", "per-cell"]);
    std::fs::remove_file(&f).ok();
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("3.3 × 10⁹ cell–edge tests") && err.contains("--max-cost"),
        "{err}"
    );
}
