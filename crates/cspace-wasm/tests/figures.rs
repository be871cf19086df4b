//! Every text a widget paints, in every preset and the states the chapter sends readers to, at desktop and phone
//! sizes: no two texts overlap and none leaves its canvas (issue 18, defect 7). Painted natively into a
//! [`Recorder`], which measures text at 0.56 em per character (a little wider than the system sans-serif).
#![cfg(not(target_arch = "wasm32"))]

use cspace_wasm::doorway::Doorway;
use cspace_wasm::draw::palette::{delta_e, simulate, SIMULATIONS};
use cspace_wasm::draw::surface::{Recorder, SetText};
use cspace_wasm::draw::text::overlaps;
use cspace_wasm::draw::{Key, Palette, Rgba};
use cspace_wasm::lens::Lens;
use cspace_wasm::morph::Morph;
use cspace_wasm::planner::HeadingPlanner;
use cspace_wasm::slices::TorusSlices;
use cspace_wasm::studio::Studio;
use cspace_wasm::widget::{Look, Widget};

/// A state to paint: properties to set, then actions to take.
struct Case {
    name: &'static str,
    set: &'static [(&'static str, &'static str)],
    act: &'static [(&'static str, &'static [f64])],
}

const fn case(
    name: &'static str,
    set: &'static [(&'static str, &'static str)],
    act: &'static [(&'static str, &'static [f64])],
) -> Case {
    Case { name, set, act }
}

/// Square canvases at a phone's, a narrow column's and a wide column's width.
const SQUARES: [f64; 3] = [300.0, 340.0, 460.0];

/// The boxes that overlap each other or leave the w × h canvas, in words.
fn faults(texts: &[SetText], w: f64, h: f64) -> Vec<String> {
    let mut out = Vec::new();
    for (i, a) in texts.iter().enumerate() {
        let [x, y, bw, bh] = a.rect;
        if x < -0.5 || y < -0.5 || x + bw > w + 0.5 || y + bh > h + 0.5 {
            out.push(format!(
                "{:?} leaves the {w}×{h} canvas at {:?}",
                a.text, a.rect
            ));
        }
        for b in &texts[i + 1..] {
            if overlaps(a.rect, b.rect) {
                out.push(format!(
                    "{:?} {:?} overlaps {:?} {:?}",
                    a.text, a.rect, b.text, b.rect
                ));
            }
        }
    }
    out
}

/// Sets up `case` on a fresh widget, paints each canvas at each size, and collects every fault.
fn check<W: Widget>(make: impl Fn() -> W, widget: &str, cases: &[Case], sizes: &[Vec<(f64, f64)>]) {
    let mut all = Vec::new();
    for c in cases {
        for size in sizes {
            let mut w = make();
            w.resize(size);
            for (name, value) in c.set {
                w.set(name, Some(value))
                    .unwrap_or_else(|e| panic!("{widget} {}: {name}: {e}", c.name));
            }
            for (name, args) in c.act {
                w.act(name, args)
                    .unwrap_or_else(|e| panic!("{widget} {}: {name}: {e}", c.name));
            }
            w.resize(size);
            for palette in [Palette::light(), Palette::dark()] {
                let mut look = Look::new(size.len());
                look.palette = palette;
                let mut painted = Vec::new();
                for (k, &(cw, ch)) in size.iter().enumerate() {
                    let mut rec = Recorder::default();
                    w.paint(k, &mut rec, &look);
                    assert!(
                        !rec.texts.is_empty() || k > 0,
                        "{widget} {} canvas {k} painted no text",
                        c.name
                    );
                    for f in faults(&rec.texts, cw, ch) {
                        all.push(format!("{widget} {} canvas {k} at {cw}×{ch}: {f}", c.name));
                    }
                    if SHADED.contains(&(widget, k)) {
                        painted.extend(rec.fills.iter().map(|&c| unshade(&look.palette, c)));
                    } else {
                        painted.extend(rec.fills.iter().copied());
                    }
                    painted.extend(rec.strokes.iter().map(|s| s.color));
                    painted.extend(rec.image_colours.iter().copied());
                }
                let legend = w.legend();
                let p = &look.palette;
                let dark = if *p == Palette::dark() {
                    "dark"
                } else {
                    "light"
                };
                for f in unexplained(p, &painted, &legend)
                    .into_iter()
                    .chain(confusable(p, &legend))
                {
                    all.push(format!("{widget} {} ({dark}): {f}", c.name));
                }
            }
        }
    }
    assert!(
        all.is_empty(),
        "{} label faults:\n{}",
        all.len(),
        all.join("\n")
    );
}

/// Canvases whose surface is lit (the Morph's glued torus, drawn in 16 steps of shade from 9/16 to 1): a fill
/// there counts as the palette colour it is a shade of.
const SHADED: &[(&str, usize)] = &[("morph", 2), ("linkage", 2)];

/// The palette colour `c` is a shade of (k/16 of it, k = 8 to 16, to within a byte), or `c` itself.
fn unshade(p: &Palette, c: Rgba) -> Rgba {
    for (_, e) in p.entries() {
        for k in 8..=16 {
            let s = k as f64 / 16.0;
            let near = |a: u8, b: u8| ((a as f64 * s).round() - b as f64).abs() <= 1.0;
            if near(e.0, c.0) && near(e.1, c.1) && near(e.2, c.2) {
                return e;
            }
        }
    }
    c
}

/// Roles that need no key: the canvas, the ink of text and outlines, grids, halos and the muted forms a hovered
/// term gives the other roles.
const NEUTRAL: &[&str] = &[
    "--cs-bg",
    "--cs-panel",
    "--cs-border",
    "--cs-ink",
    "--cs-muted",
    "--cs-grid",
    "--cs-halo",
    "--cs-floor",
    "--cs-amber-muted",
    "--cs-free-muted",
];

/// The painted colours (compared without alpha) whose role is neither neutral nor in the legend.
fn unexplained(p: &Palette, painted: &[Rgba], legend: &[Key]) -> Vec<String> {
    let rgb = |c: Rgba| (c.0, c.1, c.2);
    let mut out = Vec::new();
    for &c in painted.iter().filter(|c| c.3 > 0) {
        let roles: Vec<&str> = p
            .entries()
            .into_iter()
            .filter(|(_, r)| rgb(*r) == rgb(c))
            .map(|(k, _)| k)
            .collect();
        let explained = roles
            .iter()
            .any(|r| NEUTRAL.contains(r) || legend.iter().any(|k| k.colour == *r));
        let line = format!(
            "colour {} ({}) is painted but has no legend key",
            c.css(),
            roles.join(" or ")
        );
        if !explained && !out.contains(&line) {
            out.push(line);
        }
    }
    out
}

/// Pairs of keys drawn with the same mark (two areas, two solid lines, …) in different colours, told apart by colour
/// alone, whose colours come closer than ΔE*ab = 20 with normal vision, or 12 under a simulated deficiency.
fn confusable(p: &Palette, legend: &[Key]) -> Vec<String> {
    let mut out = Vec::new();
    for (i, a) in legend.iter().enumerate() {
        for b in &legend[i + 1..] {
            if a.colour == b.colour || a.mark != b.mark {
                continue;
            }
            let (ca, cb) = (p.get(a.colour).unwrap(), p.get(b.colour).unwrap());
            for (vision, m) in SIMULATIONS {
                let d = delta_e(simulate(ca, m), simulate(cb, m));
                let min = if vision == "normal" { 20.0 } else { 12.0 };
                if d < min {
                    out.push(format!(
                        "{} and {} ({:?}) are only ΔE {d:.1} apart for {vision} vision ({} / {})",
                        a.colour, b.colour, a.mark, a.text, b.text
                    ));
                }
            }
        }
    }
    out
}

fn pairs(w: f64, h: f64, n: usize) -> Vec<(f64, f64)> {
    vec![(w, h); n]
}

#[test]
fn morph_labels_are_disjoint_and_inside() {
    let cases = [
        case("workbench", &[("preset", "workbench")], &[]),
        case(
            "workbench elbow flipped",
            &[("preset", "workbench"), ("q", "[90, -60]")],
            &[("toggle-elbow", &[])],
        ),
        case("micro", &[("preset", "micro")], &[]),
        case("lab", &[("preset", "lab")], &[]),
        case(
            "lab, block at the edge",
            &[("preset", "lab")],
            &[("move-obstacle", &[0.0, 9.0, 9.0])],
        ),
        case(
            "lab, clamp at the base",
            &[("preset", "lab")],
            &[("move-obstacle", &[1.0, 0.0, 0.0])],
        ),
        case(
            "lab, arm stretched",
            &[("preset", "lab"), ("q", "[0, 0]")],
            &[],
        ),
        case(
            "lab, arm at the corner",
            &[("preset", "lab"), ("q", "[-135, 0]")],
            &[],
        ),
        case(
            "lab, 2°",
            &[("preset", "lab"), ("resolution", "2"), ("thickness", "0.1")],
            &[],
        ),
    ];
    let sizes: Vec<_> = SQUARES.iter().map(|&s| pairs(s, s, 3)).collect();
    check(|| Morph::new("lab").unwrap(), "morph", &cases, &sizes);
}

#[test]
fn lens_labels_are_disjoint_and_inside() {
    let cases = [
        case("Choset 45, 90", &[], &[]),
        case("Jᵀ on", &[("transpose", "true")], &[]),
        case(
            "Jᵀ on, force along the arm",
            &[("transpose", "true"), ("force-angle", "135")],
            &[],
        ),
        case(
            "Jᵀ on, force down",
            &[("transpose", "true"), ("force-angle", "-90")],
            &[],
        ),
        case("θ2 = 10°", &[("theta2", "10")], &[]),
        case(
            "straight",
            &[("theta1", "0"), ("theta2", "0"), ("transpose", "true")],
            &[],
        ),
        case("folded", &[("theta2", "180")], &[]),
        case(
            "long link 2",
            &[
                ("lengths", "[0.5, 1.5]"),
                ("theta1", "-160"),
                ("theta2", "30"),
            ],
            &[],
        ),
        case(
            "elbow down",
            &[("theta1", "135"), ("theta2", "-90"), ("transpose", "true")],
            &[],
        ),
    ];
    let sizes: Vec<_> = [300.0, 420.0]
        .iter()
        .map(|&s| vec![(s, s), (300.0, 300.0)])
        .collect();
    check(Lens::new, "lens", &cases, &sizes);
}

#[test]
fn studio_labels_are_disjoint_and_inside() {
    let cases = [
        case("star θ 0", &[("preset", "star"), ("mode", "star")], &[]),
        case(
            "star step 3",
            &[("preset", "star"), ("mode", "star")],
            &[("step", &[3.0])],
        ),
        case(
            "star step 7",
            &[("preset", "star"), ("mode", "star")],
            &[("step", &[7.0])],
        ),
        case(
            "star θ 30 brute",
            &[("preset", "star"), ("mode", "star"), ("theta", "30")],
            &[("brute", &[1.0])],
        ),
        case(
            "star edited",
            &[("preset", "star"), ("mode", "star")],
            &[("move-vertex", &[1.0, 0.0, 2.3, 0.9]), ("step", &[2.0])],
        ),
        case("stack", &[("preset", "star"), ("mode", "stack")], &[]),
        case("gjk", &[("preset", "star"), ("mode", "gjk")], &[]),
        case(
            "f7 qa",
            &[("preset", "contacts_f7"), ("mode", "gjk"), ("at", "qa")],
            &[],
        ),
        case(
            "f7 qb",
            &[("preset", "contacts_f7"), ("mode", "gjk"), ("at", "qb")],
            &[],
        ),
        case(
            "f7 qb star",
            &[("preset", "contacts_f7"), ("mode", "star"), ("at", "qb")],
            &[("step", &[4.0])],
        ),
    ];
    let sizes: Vec<_> = SQUARES.iter().map(|&s| pairs(s, s, 2)).collect();
    check(|| Studio::new("star").unwrap(), "studio", &cases, &sizes);
}

#[test]
fn doorway_labels_are_disjoint_and_inside() {
    let cases = [
        case("Rusty", &[("disc", "rusty")], &[]),
        case("point", &[("disc", "point")], &[]),
        case("r = 0.3", &[("radius", "0.3")], &[]),
        case("r = 0.5", &[("radius", "0.5")], &[]),
        case(
            "crate above the doorway",
            &[("disc", "rusty"), ("crate", "[2, 2.7]")],
            &[],
        ),
        case("start in the crate", &[("start", "[2, 2.5]")], &[]),
    ];
    let sizes = vec![vec![(300.0, 300.0 * 558.0 / 440.0)], vec![(440.0, 558.0)]];
    check(Doorway::new, "doorway", &cases, &sizes);
}

#[test]
fn torus_slices_labels_are_disjoint_and_inside() {
    let cases = [
        case("workbench3", &[("resolution", "3")], &[]),
        case("no third link", &[("resolution", "3"), ("l3", "0")], &[]),
        case(
            "arm on a slice",
            &[("resolution", "3"), ("q", "[-90, 90, -180]")],
            &[],
        ),
        case(
            "one slice, turned",
            &[("resolution", "3"), ("slices", "1"), ("yaw", "120")],
            &[],
        ),
        case("six slices", &[("resolution", "3"), ("slices", "6")], &[]),
        case(
            "lab",
            &[("resolution", "3"), ("preset", "lab"), ("l3", "0.8")],
            &[],
        ),
        case(
            "block moved",
            &[("resolution", "3")],
            &[("move-obstacle", &[0.0, 0.2, 0.6])],
        ),
    ];
    let sizes = vec![
        vec![(300.0, 300.0), (300.0, 900.0), (300.0, 300.0)],
        vec![(460.0, 460.0), (940.0, 320.0), (460.0, 460.0)],
    ];
    check(
        || TorusSlices::new("workbench3").unwrap(),
        "torus-slices",
        &cases,
        &sizes,
    );
}

#[test]
fn heading_planner_labels_are_disjoint_and_inside() {
    let cases = [
        case("rod at 0°", &[("theta", "0")], &[]),
        case("rod at 90°", &[("theta", "90")], &[]),
        case("rod at 37°", &[("theta", "37")], &[]),
        case(
            "wall moved",
            &[("theta", "60")],
            &[("move", &[1.0, 1.8, 0.0])],
        ),
        case(
            "start in a wall",
            &[("theta", "0")],
            &[("move", &[2.0, 1.0, 0.0])],
        ),
    ];
    let sizes = vec![
        vec![(300.0, 300.0), (300.0, 76.0)],
        vec![(520.0, 520.0), (940.0, 76.0)],
    ];
    check(
        || HeadingPlanner::new("rod").unwrap(),
        "heading-planner",
        &cases,
        &sizes,
    );
}

/// Issue 18.7: with Jᵀ on, no label sits on an arrow: the columns of J, the force and the torque arcs; and
/// (issue 33.12) none on the dashed force ellipse either.
#[test]
fn lens_labels_keep_off_the_arrows() {
    use cspace_wasm::draw::text::segment_hits_box;
    let mut crossings = Vec::new();
    for angle in ["0", "45", "90", "135", "180", "-45", "-90", "-135"] {
        for (t1, t2) in [("45", "90"), ("0", "30"), ("120", "-60"), ("-150", "150")] {
            let mut w = Lens::new();
            Widget::resize(&mut w, &[(360.0, 360.0), (300.0, 300.0)]);
            for (name, value) in [
                ("transpose", "true"),
                ("theta1", t1),
                ("theta2", t2),
                ("force-angle", angle),
            ] {
                Widget::set(&mut w, name, Some(value)).unwrap();
            }
            let mut rec = Recorder::default();
            let look = Look::new(2);
            w.paint(0, &mut rec, &look);
            let p = &look.palette;
            // Arrows and torque arcs are drawn 2.5 px and wider, the dashed force ellipse 1.5 px in the force's colour.
            let marks = rec.lines.iter().filter(|(_, s)| {
                (s.width >= 2.5 && [p.col1, p.col2, p.force].contains(&s.color))
                    || s.color == p.force
            });
            for (line, st) in marks {
                for t in &rec.texts {
                    let [x, y, bw, bh] = t.rect;
                    let inner = [x + 1.0, y + 1.0, bw - 2.0, bh - 2.0];
                    if line.windows(2).any(|s| segment_hits_box(s[0], s[1], inner)) {
                        crossings.push(format!(
                            "θ = ({t1}, {t2}), force at {angle}°: {:?} lies on a {:?} stroke {} px wide",
                            t.text, st.color, st.width
                        ));
                    }
                }
            }
        }
    }
    // No label on an arrow, no σ label on the force ellipse's edge; the others keep off it where a place within
    // 60 px allows (was 65 crossings of it in these 32 poses; the force's own label sits at the arrow's head, which
    // can lie on the edge).
    let (on_arrows, on_edge): (Vec<_>, Vec<_>) =
        crossings.iter().partition(|c| !c.ends_with("1.5 px wide"));
    assert!(
        on_arrows.is_empty(),
        "labels on arrows:\n{}",
        on_arrows
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
    let sigma: Vec<_> = on_edge.iter().filter(|c| c.contains("\"σ")).collect();
    assert!(sigma.is_empty(), "σ labels on the force ellipse: {sigma:?}");
    assert!(
        on_edge.len() <= 6,
        "{} labels on the force ellipse's edge:\n{}",
        on_edge.len(),
        on_edge
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn linkage_labels_are_disjoint_and_inside() {
    let cases = [
        case("crank-rocker", &[], &[]),
        case(
            "non-Grashof at a toggle",
            &[("preset", "non-grashof"), ("config", "[134.09, 0]")],
            &[],
        ),
        case("double-crank", &[("preset", "double-crank")], &[]),
        case(
            "double-rocker with a block",
            &[("preset", "double-rocker"), ("block", "[0.6, 0.9]")],
            &[],
        ),
        case("change point", &[("preset", "change-point")], &[]),
        case(
            "crank-rocker with a block",
            &[("block", "[0.52, 0.68]")],
            &[],
        ),
    ];
    let sizes = vec![
        vec![(340.0, 280.0), (300.0, 300.0), (300.0, 300.0)],
        vec![(460.0, 360.0), (360.0, 360.0), (360.0, 360.0)],
    ];
    check(
        cspace_wasm::linkage::Linkage::new,
        "linkage",
        &cases,
        &sizes,
    );
}

/// Issue 33.12: in the Studio's star mode, at every step and every size, the robot's vertex names keep off the
/// C-obstacle's edges ("r2" sat on one), and the obstacle's names sit inside it, across the corner from the
/// C-obstacle's vertex numbers outside ("o2 2" read as one label).
#[test]
fn studio_vertex_names_keep_off_qo_and_apart_from_its_numbers() {
    use cspace_wasm::draw::text::segment_hits_box;
    for &side in &SQUARES {
        for step in 0..=7 {
            let mut w = Studio::new("star").unwrap();
            let size = pairs(side, side, 2);
            Widget::resize(&mut w, &size);
            Widget::set(&mut w, "mode", Some("star")).unwrap();
            Widget::act(&mut w, "step", &[step as f64]).unwrap();
            let look = Look::new(2);
            let mut rec = Recorder::default();
            w.paint(0, &mut rec, &look);
            let p = &look.palette;
            let rgb = |c: Rgba| (c.0, c.1, c.2);
            let qo: Vec<_> = rec
                .lines
                .iter()
                .filter(|(_, s)| rgb(s.color) == rgb(p.amber))
                .collect();
            assert!(!qo.is_empty(), "step {step}: QO's edges are drawn");
            for t in rec.texts.iter().filter(|t| t.text.starts_with('r')) {
                let [x, y, bw, bh] = t.rect;
                let inner = [x + 1.0, y + 1.0, bw - 2.0, bh - 2.0];
                let on = qo
                    .iter()
                    .any(|(l, _)| l.windows(2).any(|s| segment_hits_box(s[0], s[1], inner)));
                assert!(
                    !on,
                    "{side} px, step {step}: {:?} lies on an edge of QO",
                    t.text
                );
            }
            // The obstacle on screen, from the state a permalink carries (counterclockwise in the world, so
            // clockwise on a screen whose y runs down).
            let state: serde_json::Value = serde_json::from_str(&w.state()).unwrap();
            let corners: Vec<(f64, f64)> = state["obstacle"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| Widget::to_screen(&w, 0, v[0].as_f64().unwrap(), v[1].as_f64().unwrap()))
                .collect();
            let inside = |(px, py): (f64, f64)| {
                (0..corners.len()).all(|i| {
                    let (a, b) = (corners[i], corners[(i + 1) % corners.len()]);
                    (b.0 - a.0) * (py - a.1) - (b.1 - a.1) * (px - a.0) <= 0.0
                })
            };
            let named: Vec<_> = rec
                .texts
                .iter()
                .filter(|t| t.text.starts_with('o'))
                .collect();
            assert_eq!(
                named.len(),
                4,
                "{side} px, step {step}: the obstacle's four names"
            );
            for t in named {
                let [x, y, bw, bh] = t.rect;
                assert!(
                    inside((x + bw / 2.0, y + bh / 2.0)),
                    "{side} px, step {step}: {:?} at {:?} is not inside the obstacle {corners:?}",
                    t.text,
                    t.rect
                );
            }
        }
    }
}

/// Issue 33.12: a block's name never sits under the arm's tip handle or a joint (on the phone "block" did): at
/// every configuration on a 30° grid, on the phone's canvas, the names' boxes keep 7 px clear of each joint.
#[test]
fn morph_block_names_keep_off_the_arms_handles() {
    let mut under = Vec::new();
    for t1 in (-180..180).step_by(30) {
        for t2 in (-180..180).step_by(30) {
            let mut w = Morph::new("workbench").unwrap();
            Widget::resize(&mut w, &[(300.0, 300.0), (300.0, 300.0), (300.0, 300.0)]);
            Widget::set(&mut w, "q", Some(&format!("[{t1}, {t2}]"))).unwrap();
            let mut rec = Recorder::default();
            w.paint(0, &mut rec, &Look::new(3));
            let m = w.model();
            let names: Vec<_> = rec
                .texts
                .iter()
                .filter(|t| m.scene.obstacles.iter().any(|o| o.name == t.text))
                .collect();
            for p in m.joints(m.q) {
                let (x, y) = Widget::to_screen(&w, 0, p.x, p.y);
                let spot = [x - 7.0, y - 7.0, 14.0, 14.0];
                for t in names.iter().filter(|t| overlaps(t.rect, spot)) {
                    under.push(format!(
                        "q = ({t1}, {t2}): {:?} at {:?} covers the joint at ({x:.0}, {y:.0})",
                        t.text, t.rect
                    ));
                }
            }
        }
    }
    assert!(under.is_empty(), "{}", under.join("\n"));
}
