//! The integration lab, printed: `cargo run -p cspace --example workbench_map`.
use cspace::math::deg;
use cspace::raster::{rasterize_fast, Components, TorusGrid};
use cspace::{presets, Scene};

fn bands(s: &Scene) -> Vec<(f64, f64)> {
    let bits = rasterize_fast(s, 0.0);
    let g = TorusGrid::new(s.n1, s.n2);
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut prev = None;
    for i in 0..s.n1 {
        if bits.row_count(i) == s.n2 {
            let d = (deg(g.theta1(i)) * 1e9).round() / 1e9;
            match (prev, out.last_mut()) {
                (Some(p), Some(b)) if p + 1 == i => b.1 = d,
                _ => out.push((d, d)),
            }
            prev = Some(i);
        }
    }
    out
}

fn report(label: &str, s: &Scene) {
    let bits = rasterize_fast(s, 0.0);
    let (mut qo, mut free) = (Components::new(), Components::new());
    qo.compute(&bits, true, true, true);
    free.compute(&bits, false, true, true);
    println!(
        "{label}: QO {} components, {:.1} % occupied; Qfree {} component(s); full-row bands (link 1) {:?}",
        qo.count(),
        bits.percent(),
        free.count(),
        bands(s)
    );
    if let Some(q) = s.query {
        let g = TorusGrid::new(s.n1, s.n2);
        let (si, sj) = g.nearest_cell(q.start);
        let (gi, gj) = g.nearest_cell(q.goal);
        let (a, b) = (free.label_at(si, sj), free.label_at(gi, gj));
        println!(
            "  start (90°, 57°): {}; goal (−90°, 57°): {}; {}",
            a.map_or("in collision".into(), |c| format!("free, component {c}")),
            b.map_or("in collision".into(), |c| format!("free, component {c}")),
            if a.is_some() && a == b {
                "same component"
            } else {
                "different components: no path exists"
            }
        );
    }
}

fn main() {
    let lab = presets::scene("lab").expect("preset");
    report("lab", &lab);
    let mut no_clamp = lab.clone();
    no_clamp.obstacles.retain(|o| o.name != "clamp");
    report("lab without the clamp", &no_clamp);
    let wb = presets::scene("workbench").expect("preset");
    report("default workbench", &wb);
    let nearest = wb
        .polygons()
        .map(|p| p.dist_sq_to_point(cspace::v2(0.0, 0.0)).sqrt())
        .fold(f64::INFINITY, f64::min);
    println!("  nearest obstacle corner {nearest:.2} m from the base > L1 + r = 1.03 m");
}
