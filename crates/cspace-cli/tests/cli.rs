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
    assert_eq!(json(&["presets"])["presets"].as_array().unwrap().len(), 8);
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
