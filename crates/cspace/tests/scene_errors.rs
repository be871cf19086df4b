//! Every rejection of docs/scene-format.md, with the message checked: it names the field or obstacle, says what is wrong
//! and what is accepted.
use cspace::Scene;

fn err(json: &str) -> String {
    match Scene::from_json(json) {
        Ok(_) => panic!("accepted: {json}"),
        Err(e) => e.to_string(),
    }
}

fn with_obstacles(obs: &str) -> String {
    format!(r#"{{"arm": {{"lengths": [1, 1], "link_radius": 0.03}}, "obstacles": [{obs}]}}"#)
}

fn has(msg: &str, words: &[&str]) {
    for w in words {
        assert!(msg.contains(w), "message {msg:?} should contain {w:?}");
    }
}

#[test]
fn malformed_json_names_line_and_column() {
    has(
        &err("{\n  \"arm\": {\"lengths\": [1, 1]},\n  \"obstacles\": [,]\n}"),
        &["scene JSON", "line 3", "column"],
    );
    has(&err(""), &["scene JSON", "line 1"]);
    has(&err("null"), &["a scene object"]);
}

#[test]
fn unknown_and_missing_fields() {
    has(
        &err(r#"{"arm": {"lengths": [1, 1]}, "obstacles": [], "colour": 1}"#),
        &["unknown field `colour`", "expected one of"],
    );
    has(
        &err(r#"{"arm": {"lengths": [1, 1], "radius": 0.1}, "obstacles": []}"#),
        &["unknown field `radius`", "link_radius"],
    );
    has(&err(r#"{"obstacles": []}"#), &["missing field `arm`"]);
    has(
        &err(r#"{"arm": {"lengths": [1, 1]}}"#),
        &["missing field `obstacles`"],
    );
    has(
        &err(&with_obstacles(r#"{"name": "b"}"#)),
        &["\"b\"", "missing", "rect", "polygon"],
    );
    has(
        &err(&with_obstacles(
            r#"{"name": "b", "rect": [0, 0, 1, 1], "polygon": [[0,0],[1,0],[0,1]]}"#,
        )),
        &["\"b\"", "not both"],
    );
}

#[test]
fn non_finite_and_absurd_numbers() {
    has(
        &err(&with_obstacles(
            r#"{"name": "far", "rect": [0, 0, 2e6, 1]}"#,
        )),
        &["\"far\"", "rect xmax", "absurd", "1e6"],
    );
    has(
        &err(&with_obstacles(
            r#"{"name": "huge", "polygon": [[0, 0], [1e7, 0], [0, 1]]}"#,
        )),
        &["\"huge\"", "polygon[1]", "1e6"],
    );
    // JSON has no NaN or infinity literals: they are malformed JSON, and an overflowing literal is out of range.
    has(
        &err(&with_obstacles(r#"{"name": "n", "rect": [NaN, 0, 1, 1]}"#)),
        &["scene JSON", "line 1"],
    );
    has(
        &err(&with_obstacles(
            r#"{"name": "i", "rect": [1e999, 0, 1, 1]}"#,
        )),
        &["scene JSON", "number out of range"],
    );
    has(
        &err(r#"{"arm": {"lengths": [1, 1e300]}, "obstacles": []}"#),
        &["arm.lengths[1]", "absurd"],
    );
}

#[test]
fn bad_polygons() {
    has(
        &err(&with_obstacles(
            r#"{"name": "cw", "polygon": [[0, 0], [0, 1], [1, 1], [1, 0]]}"#,
        )),
        &["\"cw\"", "clockwise", "counterclockwise"],
    );
    has(
        &err(&with_obstacles(
            r#"{"name": "dent", "polygon": [[0, 0], [2, 0], [1, 0.3], [2, 2], [0, 2]]}"#,
        )),
        &["\"dent\"", "not convex", "vertex 2"],
    );
    has(
        &err(&with_obstacles(
            r#"{"name": "star", "polygon": [[1, 0], [-0.809, 0.588], [0.309, -0.951], [0.309, 0.951], [-0.809, -0.588]]}"#,
        )),
        &["\"star\"", "crosses itself"],
    );
    has(
        &err(&with_obstacles(
            r#"{"name": "two", "polygon": [[0, 0], [1, 0], [1, 0]]}"#,
        )),
        &["\"two\"", "2 distinct vertices", "at least 3"],
    );
    has(
        &err(&with_obstacles(
            r#"{"name": "flat", "polygon": [[0, 0], [1, 0], [2, 0]]}"#,
        )),
        &["\"flat\"", "no area"],
    );
    has(
        &err(&with_obstacles(r#"{"name": "r", "rect": [1, 0, 0, 1]}"#)),
        &["\"r\"", "xmin 1 ≥ xmax 0", "xmin < xmax"],
    );
    has(
        &err(&with_obstacles(r#"{"name": "r", "rect": [0, 1, 1, 1]}"#)),
        &["\"r\"", "ymin", "ymin < ymax"],
    );
}

#[test]
fn negative_radius_or_length_and_bad_rasters() {
    has(
        &err(r#"{"arm": {"lengths": [1, 1], "link_radius": -0.1}, "obstacles": []}"#),
        &["arm.link_radius", "negative", "0 to 0.1 m"],
    );
    // Issue 32: a radius of 4 m was accepted (the Morph's slider then read "400.0 cm").
    has(
        &err(r#"{"arm": {"lengths": [1, 1], "link_radius": 4}, "obstacles": []}"#),
        &[
            "arm.link_radius",
            "4 is thicker",
            "0 to 0.1 m",
            "left out, it is 0",
        ],
    );
    has(
        &err(r#"{"arm": {"lengths": [1, -1]}, "obstacles": []}"#),
        &["arm.lengths[1]", "not positive", "> 0"],
    );
    has(
        &err(r#"{"arm": {"lengths": [1]}, "obstacles": []}"#),
        &["arm.lengths", "two or more"],
    );
    has(
        &err(r#"{"arm": {"lengths": [1, 1]}, "obstacles": [], "raster": {"n1": 4, "n2": 360}}"#),
        &["raster.n1", "8…1440"],
    );
    has(
        &err(r#"{"arm": {"lengths": [1, 1]}, "obstacles": [], "raster": {"n1": 360, "n2": 5000}}"#),
        &["raster.n2", "8…1440"],
    );
    has(
        &err(
            r#"{"arm": {"lengths": [1, 1]}, "obstacles": [], "query": {"start_deg": [0, 1e9], "goal_deg": [0, 0]}}"#,
        ),
        &["query.start_deg", "absurd"],
    );
}

#[test]
fn valid_scenes_round_trip() {
    let text = r#"{"arm": {"lengths": [1.0, 1.0], "link_radius": 0.03}, "obstacles": [{"name": "block", "rect": [0.55, 0.15, 0.95, 0.55]},
      {"name": "wedge", "polygon": [[1.2, -0.4], [1.6, -0.4], [1.4, -0.1]]}], "raster": {"n1": 360, "n2": 180}, "query": {"start_deg": [90, 57], "goal_deg": [-90, 57]}}"#;
    let s = Scene::from_json(text).unwrap();
    assert_eq!((s.obstacles.len(), s.n1, s.n2), (2, 360, 180));
    let again = Scene::from_json(&s.to_json()).unwrap();
    assert_eq!(
        (
            again.obstacles.clone(),
            again.arm.clone(),
            again.n1,
            again.n2
        ),
        (s.obstacles.clone(), s.arm.clone(), s.n1, s.n2)
    );
    let (q0, q1) = (s.query.unwrap(), again.query.unwrap());
    assert!(
        (q0.start.th1() - q1.start.th1()).abs() < 1e-12
            && (q0.goal.th2() - q1.goal.th2()).abs() < 1e-12
    );
}

#[test]
fn the_presets_equal_the_json_copy() {
    // tests/data/presets.json is the project's copy of the chapter's presets (spec/presets.json).
    let all: serde_json::Value = serde_json::from_str(include_str!("data/presets.json")).unwrap();
    for name in cspace::presets::SCENE_PRESETS {
        let s = Scene::from_json(&all[name].to_string()).unwrap();
        assert_eq!(s, cspace::presets::scene(name).unwrap(), "{name}");
    }
}
