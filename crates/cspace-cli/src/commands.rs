//! One function per subcommand: parse the arguments, ask the core, print its readout.
use serde_json::{json, Value};

use cspace::math::{deg, rad};
use cspace::raster::{Components, Engine, Rasterizer};
use cspace::{presets, v2, ConvexPolygon, Scene};

use crate::Args;

fn scene_from(a: &Args) -> Result<Scene, String> {
    match (a.get("preset"), a.positional.first()) {
        (Some(_), Some(_)) => {
            Err("give either --preset NAME or a SCENE.json file, not both".into())
        }
        (Some(name), None) => presets::scene(name).ok_or_else(|| {
            format!(
                "no scene preset `{name}`; scene presets: {}",
                presets::SCENE_PRESETS.join(", ")
            )
        }),
        (None, Some(path)) => {
            Scene::from_json(&read_text(path)?).map_err(|e| format!("{path}: {e}"))
        }
        (None, None) => Err("give a SCENE.json file (or - for stdin) or --preset NAME".into()),
    }
}

/// The largest scene file read (a scene within every limit is far smaller; `/dev/zero` is refused, not read until
/// memory runs out).
const SCENE_BYTES_MAX: u64 = 16 << 20;

/// A file's text, or standard input for `-`, up to [`SCENE_BYTES_MAX`] bytes.
fn read_text(path: &str) -> Result<String, String> {
    use std::io::Read;
    let (what, source): (String, Box<dyn Read>) = if path == "-" {
        ("standard input".into(), Box::new(std::io::stdin()))
    } else {
        let f = std::fs::File::open(path).map_err(|e| format!("cannot read {path}: {e}"))?;
        (path.to_string(), Box::new(f))
    };
    let mut bytes = Vec::new();
    source
        .take(SCENE_BYTES_MAX + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read {what}: {e}"))?;
    if bytes.len() as u64 > SCENE_BYTES_MAX {
        return Err(format!(
            "{what} is larger than {} MiB; a scene file is at most that",
            SCENE_BYTES_MAX >> 20
        ));
    }
    String::from_utf8(bytes).map_err(|_| format!("{what} is not UTF-8 text"))
}

fn number(name: &str, s: &str, lo: f64, hi: f64) -> Result<f64, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("--{name} {s:?} is not a number"))?;
    if !x.is_finite() || x < lo || x > hi {
        return Err(format!(
            "--{name} {s} is out of range; give a finite number in [{lo}, {hi}]"
        ));
    }
    Ok(x)
}

/// A whole number option in [lo, hi]: `--n 8.9` is refused, not run as 8.
fn count(name: &str, s: &str, lo: usize, hi: usize) -> Result<usize, String> {
    let x = number(name, s, lo as f64, hi as f64)?;
    if x.fract() != 0.0 {
        return Err(format!(
            "--{name} {s} is not a whole number; give an integer in [{lo}, {hi}]"
        ));
    }
    Ok(x as usize)
}

fn numbers<const N: usize>(name: &str, s: &str, lo: f64, hi: f64) -> Result<[f64; N], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != N {
        return Err(format!("--{name} {s:?} needs {N} comma-separated numbers"));
    }
    let mut out = [0.0; N];
    for (k, p) in parts.iter().enumerate() {
        out[k] = number(name, p, lo, hi)?;
    }
    Ok(out)
}

/// The most vertices a command-line polygon may have (as a scene's obstacle: the star's brute-force check is
/// quadratic in them).
const POLYGON_VERTICES_MAX: usize = 1000;

fn polygon(name: &str, s: &str) -> Result<ConvexPolygon, String> {
    let vs: Vec<[f64; 2]> = serde_json::from_str(s)
        .map_err(|e| format!("--{name}: not a JSON list of [x, y] pairs ({e})"))?;
    if vs.len() > POLYGON_VERTICES_MAX {
        return Err(format!(
            "--{name} has {} vertices; at most {POLYGON_VERTICES_MAX}",
            vs.len()
        ));
    }
    ConvexPolygon::try_new(vs.iter().map(|p| v2(p[0], p[1])).collect())
        .map_err(|e| format!("--{name} {e}"))
}

fn pt(p: cspace::Vec2) -> Value {
    json!([p.x, p.y])
}

/// The readout of a scene's raster: the numbers the C-Space Morph shows (`cspace::raster::readout`).
pub fn raster_readout(scene: &Scene, thicken: f64, engine: Engine) -> Value {
    let mut r = Rasterizer::new(scene.n1, scene.n2);
    let bits = r.rasterize_with(
        scene,
        thicken,
        engine,
        &mut progress_on_stderr("rasterizing", "obstacle"),
    );
    let (mut qo, mut free) = (Components::new(), Components::new());
    qo.compute(bits, true, true, true);
    free.compute(bits, false, true, true);
    let mut v = serde_json::to_value(cspace::raster::readout::readout(
        bits,
        &qo,
        &free,
        scene.query,
    ))
    .unwrap_or_default();
    let bands: Vec<Value> = cspace::raster::link1_bands(scene)
        .iter()
        .map(|b| json!({ "obstacle": b.obstacle, "deg": b.deg, "width_deg": b.width_deg }))
        .collect();
    v["link1_bands"] = Value::Array(bands);
    v
}

/// A progress callback for long work (issue 35.3): silent for the first second, then a line on stderr at most once
/// a second, "cspace: rasterizing: obstacle 12 of 256 (3.0 s)". Ctrl-C stops the command at any point (exit status
/// 130, as for any process killed by SIGINT); nothing is written until the work is done.
fn progress_on_stderr(what: &'static str, unit: &'static str) -> impl FnMut(usize, usize) {
    let t0 = std::time::Instant::now();
    let mut last = 0.0f64;
    move |done, of| {
        let t = t0.elapsed().as_secs_f64();
        if t >= 1.0 && t - last >= 1.0 {
            last = t;
            eprintln!("cspace: {what}: {unit} {done} of {of} ({t:.1} s)");
        }
    }
}

/// The raster's estimated cost against the command's budget (`--max-cost N` sets another, `--max-cost none` none).
fn within_budget(a: &Args, scene: &Scene, engine: Engine) -> Result<(), String> {
    use cspace::cost;
    if a.get("max-cost") == Some("none") {
        return Ok(());
    }
    let (what, estimate, default) = match engine {
        Engine::Fast => (
            "column–edge tests",
            cost::raster_cost(scene),
            cost::COMMAND_RASTER_BUDGET,
        ),
        Engine::PerCell => (
            "cell–edge tests",
            cost::per_cell_cost(scene),
            cost::COMMAND_PER_CELL_BUDGET,
        ),
    };
    let budget = a
        .get("max-cost")
        .map(|s| number("max-cost", s, 1.0, 1e18))
        .transpose()?
        .unwrap_or(default);
    cost::within(what, estimate, budget, scene)
        .map_err(|e| format!("{e} (or pass --max-cost N, or --max-cost none)"))
}

pub fn raster(a: &Args) -> Result<Value, String> {
    let scene = scene_from(a)?;
    if scene.arm.links() != 2 {
        return Err(format!(
            "the scene's arm has {} links; raster draws the torus of two joint angles (for three links use raster3, which takes this scene as it is)",
            scene.arm.links()
        ));
    }
    let engine = match a.get("engine").unwrap_or("fast") {
        "fast" => Engine::Fast,
        "per-cell" => Engine::PerCell,
        other => return Err(format!("--engine {other:?}: use fast or per-cell")),
    };
    let thicken = a
        .get("thicken")
        .map(|s| number("thicken", s, 0.0, 1.0))
        .transpose()?
        .unwrap_or(0.0);
    within_budget(a, &scene, engine)?;
    let mut v = raster_readout(&scene, thicken, engine);
    match a.get("edge-test") {
        None | Some("off") => {}
        Some("on") => {
            // The C-obstacle's cells a naive edge-crossing test calls free (the Morph's `buried` comparison).
            let mut r = Rasterizer::new(scene.n1, scene.n2);
            let bits = r.rasterize(&scene, thicken, engine);
            v["edge_test_misses"] = json!(cspace::naive::misses(&scene, bits).count());
        }
        Some(other) => return Err(format!("--edge-test {other:?}: use on or off")),
    }
    match (a.get("certify"), a.get("refine")) {
        (None, None) | (Some("off"), None) => {}
        (None | Some("on"), refine) => {
            let depth = refine
                .map(|d| count("refine", d, 0, 64))
                .transpose()?
                .unwrap_or(0);
            let c = certified(&scene, depth as u32, certify_budget(a)?)?;
            for key in ["certify", "pockets", "sampled_path_collision"] {
                v[key] = c[key].clone();
            }
        }
        (Some(other), _) => return Err(format!("--certify {other:?}: use on or off")),
    }
    Ok(v)
}

/// `cspace raster --certify [--refine D]`: every cell certified free, certified occupied or mixed (§3.2.2), the
/// components on both sides, and with a query what they prove: the Morph's own Certify control, worked to the end,
/// so the numbers are the widget's (its readout's `certify`, `pockets` and `sampledPathCollision`, in snake_case).
fn certified(scene: &cspace::Scene, depth: u32, budget: f64) -> Result<Value, String> {
    let mut m = cspace_wasm::morph::MorphModel::new(scene.clone());
    m.set_certify(true);
    m.certify.set_depth(depth as f64)?;
    m.certify.budget = Some(budget);
    let mut report = progress_on_stderr("certifying the cells", "row");
    while m.certify.pending() {
        m.certify.step(&m.scene, 5_000_000);
        let (done, of) = m.certify.progress(m.scene.n1);
        report(done, of);
    }
    if let Some(why) = m.certify.refused() {
        return Err(format!("{why} (or pass --max-cost N, or --max-cost none)"));
    }
    let r = m.readout_with(Default::default());
    let v = serde_json::to_value((&r.certify, &r.pockets, &r.sampled_path_collision))
        .map_err(|e| e.to_string())?;
    Ok(json!({
        "certify": snake_keys(&v[0]),
        "pockets": snake_keys(&v[1]),
        "sampled_path_collision": snake_keys(&v[2]),
    }))
}

/// The certificate's budget: `--max-cost N`, none with `--max-cost none`, else the command's.
fn certify_budget(a: &Args) -> Result<f64, String> {
    match a.get("max-cost") {
        Some("none") => Ok(f64::INFINITY),
        Some(s) => number("max-cost", s, 1.0, 1e18),
        None => Ok(cspace::cost::COMMAND_CERTIFY_BUDGET),
    }
}

/// camelCase keys → snake_case, all the way down (the widgets' readouts are camelCase, the command's snake_case).
fn snake_keys(v: &Value) -> Value {
    match v {
        Value::Object(o) => Value::Object(
            o.iter()
                .map(|(k, x)| {
                    let mut s = String::new();
                    for c in k.chars() {
                        if c.is_ascii_uppercase() {
                            s.push('_');
                        }
                        s.push(c.to_ascii_lowercase());
                    }
                    (s, snake_keys(x))
                })
                .collect(),
        ),
        Value::Array(a) => Value::Array(a.iter().map(snake_keys).collect()),
        x => x.clone(),
    }
}

pub fn raster3(a: &Args) -> Result<Value, String> {
    let scene = if a.get("preset").is_none() && a.positional.is_empty() {
        presets::scene("workbench").ok_or("workbench preset missing")?
    } else {
        scene_from(a)?
    };
    let l3 = third_link(a, &scene)?;
    let n = a
        .get("n")
        .map(|s| count("n", s, 8, 360))
        .transpose()?
        .unwrap_or(180);
    let slices = a
        .get("slices")
        .map(|s| count("slices", s, 0, 16))
        .transpose()?
        .unwrap_or(3);
    let t = std::time::Instant::now();
    let r = cspace::raster3::readout(&scene, l3, n, slices).map_err(|e| e.to_string())?;
    let mut v = serde_json::to_value(&r).map_err(|e| e.to_string())?;
    v["seconds"] = json!(t.elapsed().as_secs_f64());
    Ok(v)
}

/// The third link of `raster3`: `--l3`, else a three-link scene's own third length, else 0.5 m. A scene of more
/// links, or a third length `--l3` contradicts, is refused rather than cut short without a word.
fn third_link(a: &Args, scene: &Scene) -> Result<f64, String> {
    let given = a.get("l3").map(|s| number("l3", s, 0.0, 1e3)).transpose()?;
    let ls = scene.arm.lengths();
    match (ls.len(), given) {
        (2, l3) => Ok(l3.unwrap_or(0.5)),
        (3, None) => Ok(ls[2]),
        (3, Some(l3)) if l3 == ls[2] => Ok(l3),
        (3, Some(l3)) => Err(format!(
            "the scene's third link is {} m and --l3 says {l3} m; give one of them",
            ls[2]
        )),
        (k, _) => Err(format!(
            "the scene's arm has {k} links; raster3 draws T³, the configurations of three (two in the scene and --l3, or three in the scene)"
        )),
    }
}

fn two_polygons(
    a: &Args,
    default: Option<(ConvexPolygon, ConvexPolygon)>,
) -> Result<(ConvexPolygon, ConvexPolygon), String> {
    match (a.get("robot"), a.get("obstacle"), default) {
        (Some(r), Some(o), _) => Ok((polygon("robot", r)?, polygon("obstacle", o)?)),
        (None, None, Some(d)) => Ok(d),
        _ => Err(
            "give both --robot '[[x,y],...]' and --obstacle '[[x,y],...]' (or a --preset)".into(),
        ),
    }
}

fn preset_pair(a: &Args, wanted: &str) -> Result<Option<(ConvexPolygon, ConvexPolygon)>, String> {
    match a.get("preset") {
        None => Ok(None),
        Some("star") => Ok(Some({
            let (r, o, _, _) = presets::star();
            (r, o)
        })),
        Some("contacts_f7") => Ok(Some({
            let (r, o, _, _, _) = presets::contacts_f7();
            (r, o)
        })),
        Some(p) => Err(format!("--preset {p}: this command takes {wanted}")),
    }
}

pub fn star(a: &Args) -> Result<Value, String> {
    let (robot, obstacle) = two_polygons(a, preset_pair(a, "star or contacts_f7")?)?;
    let theta = a
        .get("theta-deg")
        .map(|s| number("theta-deg", s, -1e6, 1e6))
        .transpose()?
        .unwrap_or(0.0);
    let s = cspace::star::star(&robot, rad(theta), &obstacle);
    let brute = cspace::star::minkowski_bruteforce(&robot, rad(theta), &obstacle)
        .map_err(|e| format!("brute-force hull {e}"))?;
    let agrees = cspace::star::same_polygon(&s.polygon, &brute, 1e-9);
    Ok(json!({
        "theta_deg": theta,
        "vertices": s.polygon.vertices().iter().map(|&p| pt(p)).collect::<Vec<_>>(),
        "vertex_count": s.polygon.len(),
        "area": s.polygon.area(),
        "brute_force_agrees": agrees,
        "merged_deg": s.merged.iter().map(|e| deg(e.angle)).collect::<Vec<_>>(),
        "emitted": s.emitted.iter().map(|&p| pt(p)).collect::<Vec<_>>(),
        "steps": s.steps.iter().map(|st| json!({
            "source": match st.entry.source { cspace::star::Source::Robot => "robot", cspace::star::Source::Obstacle => "obstacle" },
            "edge": st.entry.edge, "angle_deg": deg(st.entry.angle), "contact": st.contact.label(),
            "from": pt(st.from), "to": pt(st.to),
        })).collect::<Vec<_>>(),
    }))
}

fn pose(a: &Args, default: Option<[f64; 3]>) -> Result<[f64; 3], String> {
    match a.get("pose") {
        Some(s) => numbers::<3>("pose", s, -1e6, 1e6),
        None => default.ok_or_else(|| "give --pose X,Y,THETA_DEG".to_string()),
    }
}

pub fn gjk(a: &Args) -> Result<Value, String> {
    let (robot, obstacle) = two_polygons(a, preset_pair(a, "star or contacts_f7")?)?;
    let [x, y, t] = pose(a, None)?;
    let placed = robot.transformed(x, y, rad(t));
    let mut trace = Vec::new();
    let out = cspace::gjk::gjk_traced(
        &cspace::gjk::Rounded::polygon(&placed),
        &cspace::gjk::Rounded::polygon(&obstacle),
        &mut trace,
    );
    Ok(json!({
        "distance": out.distance, "intersecting": out.intersecting, "iterations": out.iterations,
        "witness_a": pt(out.witness_a), "witness_b": pt(out.witness_b),
    }))
}

pub fn contacts(a: &Args) -> Result<Value, String> {
    let preset = a.get("preset");
    let (robot, obstacle) = two_polygons(a, preset_pair(a, "contacts_f7 or star")?)?;
    let default_pose = if preset == Some("contacts_f7") {
        let (_, _, th, qa, qb) = presets::contacts_f7();
        let q = match a.get("at").unwrap_or("qa") {
            "qa" => qa,
            "qb" => qb,
            other => return Err(format!("--at {other:?}: use qa or qb")),
        };
        Some([q.x, q.y, deg(th)])
    } else {
        None
    };
    let [x, y, t] = pose(a, default_pose)?;
    let table = cspace::contact::contact_table(&robot, (x, y, rad(t)), &obstacle);
    Ok(json!({
        "pose": [x, y, t],
        "contacts": table.iter().map(|c| { let (i, j) = c.kind.indices(); json!({
            "kind": c.kind.letter(), "robot": i, "obstacle": j, "label": c.kind.label(), "value": c.value, "holds": c.value <= 0.0,
        })}).collect::<Vec<_>>(),
        "collision": cspace::contact::collides(&table),
    }))
}

pub fn doorway(a: &Args) -> Result<Value, String> {
    if let Some(p) = a.get("preset") {
        if p != "doorway" {
            return Err(format!("--preset {p}: this command takes doorway"));
        }
    }
    let r = a
        .get("radius")
        .map(|s| number("radius", s, 0.0, 2.0))
        .transpose()?
        .unwrap_or(0.11);
    let mut room = cspace::doorway::Room::preset();
    if let Some(c) = a.get("crate-at") {
        let [x, y] = numbers::<2>("crate-at", c, -1e3, 1e3)?;
        room = room.with_crate_at(v2(x, y));
    }
    let d = cspace::doorway::try_readout(&room, r).map_err(|e| e.to_string())?;
    Ok(json!({
        "radius": d.radius,
        "free_area": d.free_area,
        "crate_cobstacle_area": d.crate_cobstacle_area,
        "crate_chord_area": d.crate_chord_area,
        "clearance_per_side": d.clearance_per_side,
        "free_components": d.free_components,
        "path_exists": d.path_exists,
        "path_length": d.path_length,
    }))
}

/// `cspace plan SCENE | --preset P --planner bfs|dijkstra|astar|field|prm|rrt [--seed S] [--samples N] [--step K]`:
/// a planner on the scene's torus raster between its query's ends (§3.2.2): its verdict and why, the path's moves,
/// the expansions (and with `--step` the frontier after K of them), or the roadmap's nodes and components.
pub fn plan(a: &Args) -> Result<Value, String> {
    let scene = scene_from(a)?;
    let q = scene.query.ok_or(
        "the scene has no query: give it a \"query\" with start and goal (the lab preset has one)",
    )?;
    let bits = cspace::raster::rasterize_fast(&scene, 0.0);
    let g = cspace::raster::TorusGrid::new(scene.n1, scene.n2);
    let (s, t) = (g.nearest_cell(q.start), g.nearest_cell(q.goal));
    let ends = ([s.0, s.1], [t.0, t.1]);
    let mut comps = cspace::raster::Components::new();
    comps.compute(&bits, false, true, true);
    let start_cells = comps.label_at(s.0, s.1).map(|l| comps.sizes()[l as usize]);
    let planner = a.get("planner").unwrap_or("astar");
    let mut v = match planner {
        "bfs" | "dijkstra" | "astar" => plan_search(a, &bits, g, ends, planner)?,
        "field" => plan_field(&bits, g, ends)?,
        "prm" | "rrt" => plan_roadmap(a, &bits, q, planner)?,
        other => {
            return Err(format!(
                "--planner {other:?}: use bfs, dijkstra, astar, field, prm or rrt"
            ))
        }
    };
    v["planner"] = json!(planner);
    v["start_component_cells"] = json!(start_cells);
    Ok(v)
}

const BLOCKED: &str = "the start or the goal is in collision: no planner can start";

/// A cell's centre in degrees.
fn cell_deg(g: cspace::raster::TorusGrid, c: [usize; 2]) -> [f64; 2] {
    [
        cspace::math::deg_clean(g.theta1(c[0])),
        cspace::math::deg_clean(g.theta2(c[1])),
    ]
}

/// `cspace plan` for the three searches, with the frontier after `--step` expansions.
fn plan_search(
    a: &Args,
    bits: &cspace::BitGrid,
    g: cspace::raster::TorusGrid,
    (s, t): ([usize; 2], [usize; 2]),
    planner: &str,
) -> Result<Value, String> {
    use cspace::plan::{search, Order};
    let order = match planner {
        "bfs" => Order::BreadthFirst,
        "dijkstra" => Order::Dijkstra,
        _ => Order::AStar,
    };
    let run = search(bits, s, t, order).ok_or(BLOCKED)?;
    let mut v = json!({
        "verdict": if run.path.is_some() { "path" } else { "no path" },
        "why": match &run.path {
            Some(_) => format!("the goal was reached after {} expansions", run.expanded.len()),
            None => format!("the start's component, {} cells, is exhausted", run.expanded.len()),
        },
        "path_moves": run.path.as_ref().map(|p| p.moves()),
        "expanded": run.expanded.len(),
    });
    if let Some(k) = a.get("step") {
        let k = count("step", k, 0, run.expanded.len())?;
        let f = run.frontier_at(k);
        let deg: Vec<[f64; 2]> = f.iter().map(|&c| cell_deg(g, c)).collect();
        v["frontier"] = json!({ "step": k, "cells": f.len(), "deg": deg });
    }
    Ok(v)
}

/// `cspace plan --planner field`: where the descent stopped, and why.
fn plan_field(
    bits: &cspace::BitGrid,
    g: cspace::raster::TorusGrid,
    (s, t): ([usize; 2], [usize; 2]),
) -> Result<Value, String> {
    let d = cspace::plan::descend(bits, s, t).ok_or(BLOCKED)?;
    let end = cell_deg(g, *d.cells.last().unwrap_or(&s));
    Ok(json!({
        "verdict": if d.reached { "path" } else { "local minimum" },
        "why": if d.reached {
            "the descent reached the goal".to_string()
        } else {
            format!("no neighbour of ({}°, {}°) has a lower potential, and it is not the goal", end[0], end[1])
        },
        "path_moves": d.cells.len() - 1,
        "stop_deg": end,
        "potential": d.potential,
    }))
}

/// `cspace plan --planner prm|rrt [--seed S] [--samples N]`: the roadmap or tree, and whether it joined the ends.
fn plan_roadmap(
    a: &Args,
    bits: &cspace::BitGrid,
    q: cspace::scene::Query,
    planner: &str,
) -> Result<Value, String> {
    let seed = a
        .get("seed")
        .map(|x| count("seed", x, 0, usize::MAX))
        .transpose()?
        .unwrap_or(1) as u64;
    let samples = a
        .get("samples")
        .map(|x| count("samples", x, 1, 100_000))
        .transpose()?
        .unwrap_or(2000);
    let map = if planner == "prm" {
        cspace::plan::prm(bits, q.start, q.goal, samples, 0.1, seed)
    } else {
        cspace::plan::rrt(bits, q.start, q.goal, samples, 0.1, seed)
    }
    .ok_or(BLOCKED)?;
    let why = match (map.joined, planner) {
        (true, _) => format!("start and goal joined after {} samples", map.samples),
        (false, "prm") => format!("after {} samples start and goal are in different components of the roadmap ({} components)", map.samples, map.components),
        _ => format!("after {} samples the tree of {} nodes has not reached the goal", map.samples, map.nodes.len()),
    };
    Ok(json!({
        "verdict": if map.joined { "path" } else { "not joined" },
        "why": why,
        "nodes": map.nodes.len(),
        "edges": map.edges.len(),
        "components": map.components,
        "path_nodes": map.joined.then_some(map.path.len()),
        "seed": seed,
    }))
}

/// `cspace linkage --lengths r1,r2,r3,r4 [--theta2-deg T] [--block X,Y]`: the four-bar's Grashof excess and class,
/// the closed curves of its C-space on T² (θ2 and θ4 ranges in degrees, windings), the crank's limit angles,
/// Grübler's M, at a crank angle both assemblies (θ4 and θ3), and with a block (the widget's 0.16 m square) the arcs
/// it cuts from each circuit.
pub fn linkage(a: &Args) -> Result<Value, String> {
    use cspace::linkage::{arc_counts, gruebler, FourBar, BLOCK_HALF, LINK_RADIUS};
    let r = numbers::<4>(
        "lengths",
        a.get("lengths")
            .ok_or("give --lengths r1,r2,r3,r4 (ground, crank, coupler, rocker)")?,
        -1e9,
        1e9,
    )?;
    let f = FourBar::new(r).map_err(|e| e.to_string())?;
    let deg = |x: f64| cspace::math::deg_clean(x);
    let span = |v: [f64; 2]| [v[0].to_degrees(), v[1].to_degrees()];
    let block = match a.get("block") {
        Some(t) => {
            let [x, y] = numbers::<2>("block", t, -100.0, 100.0)?;
            vec![cspace::ConvexPolygon::try_rect(
                x - BLOCK_HALF,
                y - BLOCK_HALF,
                x + BLOCK_HALF,
                y + BLOCK_HALF,
            )
            .map_err(|e| e.to_string())?]
        }
        None => Vec::new(),
    };
    let circuits: Vec<Value> = f
        .circuits()
        .iter()
        .map(|c| {
            let mut v = json!({ "theta2_deg": c.theta2.map(span), "theta4_deg": c.theta4.map(span), "wraps": c.wraps });
            if !block.is_empty() {
                let (blocked, free, share) = arc_counts(&f.blocked_arcs(c.walk, LINK_RADIUS, &block), c.walk.period());
                v["blocked_arcs"] = json!(blocked);
                v["free_arcs"] = json!(free);
                v["blocked_share"] = json!(share);
            }
            v
        })
        .collect();
    let mut v = json!({
        "lengths": r,
        "grashof_excess": f.excess(),
        "class": f.class().name(),
        "components": circuits.len(),
        "circuits": circuits,
        "limits_deg": f.limits().iter().map(|l| l.0.to_degrees()).collect::<Vec<_>>(),
        "gruebler": gruebler(4, &[1; 4]),
    });
    if let Some(t) = a.get("theta2-deg") {
        let t2 = number("theta2-deg", t, -1e6, 1e6)?.to_radians();
        v["assemblies"] =
            match f.rocker(t2) {
                None => json!([]),
                Some(t4) => json!(t4
                    .map(|x| json!({ "theta4_deg": deg(x), "theta3_deg": deg(f.coupler(t2, x)) }))),
            };
    }
    Ok(v)
}

pub fn jacobian(a: &Args) -> Result<Value, String> {
    let (pl, pq, pqd, _) = presets::jacobian();
    let preset = match a.get("preset") {
        None => false,
        Some("jacobian") => true,
        Some(p) => return Err(format!("--preset {p}: this command takes jacobian")),
    };
    let lengths = match a.get("lengths") {
        Some(s) => numbers::<2>("lengths", s, 1e-9, 1e6)?,
        None if preset => pl,
        None => return Err("give --lengths L1,L2 and --q-deg A,B (or --preset jacobian)".into()),
    };
    let q = match a.get("q-deg") {
        Some(s) => numbers::<2>("q-deg", s, -1e6, 1e6)?,
        None if preset => pq,
        None => return Err("give --q-deg A,B".into()),
    };
    let qdot = a
        .get("qdot")
        .map(|s| numbers::<2>("qdot", s, -1e6, 1e6))
        .transpose()?
        .unwrap_or(pqd);
    let force = a
        .get("force")
        .map(|s| numbers::<2>("force", s, -1e6, 1e6))
        .transpose()?
        .unwrap_or([1.0, 0.0]);
    let arm = cspace::Arm::try_new(lengths.to_vec(), 0.0).map_err(|e| e.to_string())?;
    // q as the Lens holds it: both angles wrapped into [−180°, 180°).
    let r = cspace::jacobian::readout(&arm, cspace::T2::from_deg(q[0], q[1]).angles(), qdot, force);
    Ok(json!({
        "j": r.j, "det": r.det, "l1_l2_sin_theta2": r.l1_l2_sin_theta2,
        "sigma": r.sigma, "ratio": r.ratio, "manipulability": r.manipulability, "singular": r.singular,
        "qdot": r.qdot, "tip_velocity": r.tip_velocity, "force": r.force, "torques": r.torques,
    }))
}

/// `cspace figure`: a widget's panels at a preset, painted natively by the widget's own painters into SVG (the
/// print figure; the browser's Save SVG writes the same document). Every widget of the registry; without
/// `--widget`, the first that opens the preset.
pub fn figure(a: &Args) -> Result<Value, String> {
    use cspace_wasm::registry;
    let out = a.get("out").ok_or("--out FILE.svg is required")?;
    if !out.ends_with(".svg") {
        return Err(format!("--out {out:?}: give a file name ending in .svg (the figure is vector; a browser or any SVG tool makes a PNG of it)"));
    }
    let names = || registry::WIDGETS.map(|e| e.name).join(", ");
    let entry = match (a.get("widget"), a.get("preset")) {
        (Some(w), _) => {
            registry::by_name(w).ok_or_else(|| format!("--widget {w:?}: use one of {}", names()))?
        }
        (None, Some(p)) => registry::for_preset(p).ok_or_else(|| {
            format!(
                "--preset {p}: no widget opens it; presets: {}",
                presets::ALL_PRESETS.join(", ")
            )
        })?,
        (None, None) => registry::WIDGETS[0],
    };
    let preset = a.get("preset").unwrap_or(entry.preset);
    if !entry.presets.contains(&preset) {
        return Err(format!(
            "--preset {preset}: the {} widget opens {}",
            entry.name,
            entry.presets.join(", ")
        ));
    }
    let size = a
        .get("size")
        .map(|s| number("size", s, 200.0, 2000.0))
        .transpose()?
        .unwrap_or(460.0);
    let mut h = (entry.open)(preset)?;
    h.set_sizes(&[size; 6]);
    let panels = entry.figure_canvases;
    let svg = h.figure_svg(panels);
    std::fs::write(out, &svg).map_err(|e| format!("--out {out:?}: cannot write it ({e})"))?;
    Ok(
        json!({ "widget": entry.name, "preset": preset, "out": out, "panels": panels, "bytes": svg.len() }),
    )
}

/// Exercise 6: a convex robot translating at a fixed heading (`cspace translate SCENE.json | --preset rod
/// [--theta-deg T] [--sweep STEP_DEG]`).
pub fn translate(a: &Args) -> Result<Value, String> {
    use cspace::translate::TranslationScene;
    let scene = match (a.get("preset"), a.positional.first()) {
        (Some(_), Some(_)) => {
            return Err("give either --preset rod or a SCENE.json file, not both".into())
        }
        (Some(name), None) => presets::translation(name)
            .ok_or_else(|| format!("no translation preset `{name}`; translation presets: rod"))?,
        (None, Some(path)) => {
            TranslationScene::from_json(&read_text(path)?).map_err(|e| format!("{path}: {e}"))?
        }
        (None, None) => {
            return Err(
                "give a translation SCENE.json file (or - for stdin) or --preset rod".into(),
            )
        }
    };
    let theta = match a.get("theta-deg") {
        Some(t) => cspace::math::rad(number("theta-deg", t, -1e6, 1e6)?),
        None => scene.theta,
    };
    let v = scene.verdict(theta);
    let poly = |p: &ConvexPolygon| {
        p.vertices()
            .iter()
            .map(|v| json!([v.x, v.y]))
            .collect::<Vec<_>>()
    };
    let mut out = json!({
        "theta_deg": v.theta_deg,
        "start_free": v.start_free,
        "goal_free": v.goal_free,
        "free_components": v.free_components,
        "path_exists": v.path_exists,
        "path": v.path.as_ref().map(|p| p.iter().map(|&q| pt(q)).collect::<Vec<_>>()),
        "path_length": v.path_length(),
        "cobstacles": v.cobstacles.iter().map(poly).collect::<Vec<_>>(),
    });
    if let Some(step) = a.get("sweep") {
        let step = number("sweep", step, 0.1, 90.0)?;
        if a.get("max-cost") != Some("none") {
            let budget = a
                .get("max-cost")
                .map(|s| number("max-cost", s, 1.0, 1e18))
                .transpose()?
                .unwrap_or(cspace::cost::COMMAND_SWEEP_BUDGET);
            let headings = cspace::translate::sweep_headings(step).len();
            cspace::cost::sweep_within(&scene, headings, budget, "the command's defaults")
                .map_err(|e| format!("{e} (or pass --max-cost N, or --max-cost none)"))?;
        }
        let sw = sweep_reporting(&scene, step);
        out["headings_with_path"] = json!(sw.intervals);
        out["headings_with_path_count"] = json!(sw.with_path());
        out["headings_swept"] = json!(sw.headings.len());
        out["boundary_headings"] = json!(sw.boundaries);
    }
    Ok(out)
}

/// §4.3.4's sweep (the step checked by the caller), a heading at a time so that long work says on stderr how
/// far it is (issue 35.3).
fn sweep_reporting(
    scene: &cspace::translate::TranslationScene,
    step_deg: f64,
) -> cspace::translate::Sweep {
    let mut pass = cspace::translate::SweepPass::over(step_deg, None);
    let mut report = progress_on_stderr("sweeping the headings", "step");
    while !pass.advance(scene, 1) {
        let (done, of) = pass.progress();
        report(done, of);
    }
    pass.finish()
}
