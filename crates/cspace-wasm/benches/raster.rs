//! The rasterizer benchmark (native): one JSON object per line, medians over repeated runs in this process. The
//! frame kernels are the widget crate's `BenchKernel`, the same code the wasm half times under node.
//! `cargo bench -p cspace-wasm --bench raster` (scripts/bench.sh runs it beside the wasm twin and adds the summary).
use std::hint::black_box;
use std::time::Instant;

use cspace::raster::{Components, Engine, Rasterizer};
use cspace::{presets, Arm};
use cspace_wasm::bench::BenchKernel;

fn median_ms(runs: usize, mut f: impl FnMut() -> usize) -> f64 {
    black_box(f());
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let t0 = Instant::now();
            black_box(f());
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn line(scene: &str, n: usize, engine: &str, what: &str, ms: f64, runs: usize) {
    println!(
        "{{\"target\":\"native\",\"scene\":\"{scene}\",\"n\":{n},\"engine\":\"{engine}\",\"what\":\"{what}\",\"median_ms\":{ms:.5},\"runs\":{runs}}}"
    );
}

/// The two-link torus rasters: the fast and per-cell engines on micro and the lab, frames, pixels and paths.
fn two_links() {
    for name in ["micro", "lab"] {
        let scene = presets::scene(name).unwrap();
        let n = scene.n1;
        for (engine, label, runs) in [
            (Engine::Fast, "fast", 400),
            (Engine::PerCell, "per-cell", 12),
        ] {
            let mut k = BenchKernel::new(name, label).unwrap();
            line(
                name,
                n,
                label,
                "raster",
                median_ms(runs, || k.raster()),
                runs,
            );
            line(name, n, label, "frame", median_ms(runs, || k.frame()), runs);
            if engine == Engine::Fast {
                line(
                    name,
                    n,
                    label,
                    "pixels",
                    median_ms(runs, || k.pixels_only()),
                    runs,
                );
                let mut r = Rasterizer::new(n, n);
                let bits = r.rasterize(&scene, 0.0, engine).clone();
                let (mut qo, mut free) = (Components::new(), Components::new());
                let ms = median_ms(runs, || {
                    qo.compute(&bits, true, true, true).count()
                        + free.compute(&bits, false, true, true).count()
                });
                line(name, n, label, "components", ms, runs);
                if name == "lab" {
                    k.raster();
                    line(name, n, label, "path", median_ms(runs, || k.path()), runs);
                }
            }
        }
    }
}

fn three_links() {
    // Exercise 5: three links on T³ (the workbench with a third 0.5 m link), 2° and 1°.
    let scene = presets::scene("workbench").unwrap();
    let arm = Arm::try_new(vec![1.0, 1.0, 0.5], 0.03).unwrap();
    for n in [180usize, 360] {
        let runs = if n == 180 { 5 } else { 3 };
        let ms = median_ms(runs, || {
            cspace::raster3::rasterize3_fast(&arm, 0.03, &scene, [n, n, n])
                .map(|r| r.count())
                .unwrap_or(0)
        });
        line("workbench-3link", n, "fast", "raster3", ms, runs);
        let r3 = cspace::raster3::rasterize3_fast(&arm, 0.03, &scene, [n, n, n]).unwrap();
        let mut c = Components::new();
        let ms = median_ms(runs, || {
            r3.components(true, &mut c) + r3.components(false, &mut c)
        });
        line("workbench-3link", n, "fast", "components3", ms, runs);
    }
    // Exercise 5's widget at 2°: a held block's step and a key's (components counted) against the whole recompute.
    let mut k = cspace_wasm::bench::SlicesKernel::new(2.0).unwrap();
    for (what, runs) in [
        ("t3-drag-step", 40),
        ("t3-key-step", 15),
        ("t3-recompute", 9),
    ] {
        let ms = match what {
            "t3-drag-step" => median_ms(runs, || k.drag_step()),
            "t3-key-step" => median_ms(runs, || k.key_step()),
            _ => median_ms(runs, || k.recompute()),
        };
        line("workbench3", 180, "fast", what, ms, runs);
    }
}

fn translation() {
    // Exercise 6: the rod preset, one heading (decomposition and path) and the 1° strip.
    let k = cspace_wasm::bench::TranslateKernel::default();
    line(
        "rod",
        1,
        "exact",
        "translate-heading",
        median_ms(50, || k.heading()),
        50,
    );
    line(
        "rod",
        360,
        "exact",
        "translate-strip",
        median_ms(9, || k.strip()),
        9,
    );
}

fn certified() {
    // Issue 29: certified cells and the pocket's refinement to depth 3, against the same scene's raster.
    let k = cspace_wasm::bench::CertifyKernel::default();
    line(
        "pocket",
        360,
        "fast",
        "raster",
        median_ms(40, || k.raster()),
        40,
    );
    line(
        "pocket",
        360,
        "exact",
        "certify",
        median_ms(9, || k.certify()),
        9,
    );
    line(
        "pocket",
        2880,
        "exact",
        "refine3",
        median_ms(5, || k.refine(3)),
        5,
    );
}

fn main() {
    two_links();
    three_links();
    translation();
    certified();
}
