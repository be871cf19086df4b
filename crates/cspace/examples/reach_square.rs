//! The micro-example, printed: `cargo run -p cspace --example reach_square`.
use cspace::jacobian::{det, jacobian2};
use cspace::math::{atan, deg, rad, FRAC_PI_2};
use cspace::raster::{rasterize_fast, Components};
use cspace::{presets, T2};

fn main() {
    let s = presets::scene("micro").expect("preset");
    let verdict = |d1: f64, d2: f64| {
        if s.collides(&T2::from_deg(d1, d2).angles()) {
            "collision"
        } else {
            "free"
        }
    };
    println!(
        "q=(0°,0°) {}   q=(0°,13°) {}   q=(0°,15°) {}",
        verdict(0.0, 0.0),
        verdict(0.0, 13.0),
        verdict(0.0, 15.0)
    );
    let tip = s.arm.tip(&[rad(45.0), rad(-90.0)]);
    let elbow = s.arm.joints(&[FRAC_PI_2, 0.0])[1];
    let nearest = s.obstacles[0].polygon.dist_sq_to_point(elbow).sqrt();
    let all_free = (-180..180).all(|d| !s.collides(&T2::from_deg(90.0, d as f64).angles()));
    println!(
        "q=(45°,-90°) {} (tip ({:.4}, {:.4}))   q=(90°,*) {} (nearest square point {nearest:.3} m > L2)",
        verdict(45.0, -90.0),
        tip.x,
        tip.y,
        if all_free { "free" } else { "collision" }
    );
    let bits = rasterize_fast(&s, 0.0);
    let row: Vec<i64> = (0..360)
        .filter(|&j| bits.get(180, j))
        .map(|j| j as i64 - 180)
        .collect();
    let (mut lo, mut hi) = (rad(14.0), rad(15.0));
    for _ in 0..80 {
        let m = 0.5 * (lo + hi);
        if s.collides(&[0.0, m]) {
            lo = m
        } else {
            hi = m
        }
    }
    println!(
        "row θ1=0°: {} occupied cells (θ2 = {}°…{}°); bisected half-width {lo:.10} rad = {:.2}° (atan(1/4) = {:.10})",
        bits.row_count(180),
        row[0],
        row[row.len() - 1],
        deg(lo),
        atan(0.25)
    );
    let rows: Vec<i64> = (0..360)
        .filter(|&i| bits.row_count(i) > 0)
        .map(|i| i as i64 - 180)
        .collect();
    let extent = rows[rows.len() - 1];
    println!(
        "θ1 extent: rows {}°…{}° occupied; rows ±{extent}° hold {} and {} cell; rows ±{}° hold {} and {}",
        rows[0],
        extent,
        bits.row_count((180 + extent) as usize),
        bits.row_count((180 - extent) as usize),
        extent + 1,
        bits.row_count((181 + extent) as usize),
        bits.row_count((179 - extent) as usize)
    );
    let mut c = Components::new();
    println!(
        "occupied: {} of 129600 cells ({:.2} %); components on T²: {}; touches a seam: {}",
        bits.count(),
        bits.percent(),
        c.compute(&bits, true, true, true).count(),
        bits.touches_seam()
    );
    let j = jacobian2(&cspace::Arm::choset(), [rad(45.0), rad(90.0)]);
    let x = j * nalgebra::Vector2::new(1.0, 0.0);
    println!(
        "Jacobian at (45°,90°): [[{:.4}, {:.4}], [{:.4}, {:.4}]]  det = {:.4}  J·(1,0) = ({:.4}, {:.4})",
        j[(0, 0)],
        j[(0, 1)],
        j[(1, 0)].abs(),
        j[(1, 1)],
        det(&j),
        x.x,
        x.y.abs()
    );
}
