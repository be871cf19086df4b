//! Where the doorway's per-drag time goes (§4.3's disc in the room): each piece of the full readout, timed natively.
//! `cargo run --release -p cspace --example doorway_timing`
use cspace::doorway::*;
use std::time::Instant;

fn time<T>(name: &str, n: usize, mut f: impl FnMut() -> T) {
    let t0 = Instant::now();
    for _ in 0..n {
        std::hint::black_box(f());
    }
    println!(
        "{name:>24}: {:.3} ms",
        t0.elapsed().as_secs_f64() * 1e3 / n as f64
    );
}

fn main() {
    let room = Room::preset().with_crate_at(cspace::v2(2.1, 3.7));
    let r = 0.11;
    time("readout_full", 20, || readout_full(&room, r));
    time("free_components", 20, || {
        free_components(&room, r, READOUT_CELL)
    });
    time("shortest_path", 20, || shortest_path(&room, r));
    time("free_area", 20, || free_area(&room, r));
    time("closing_radius", 20, || closing_radius(&room, 1e-12));
    time("grown_outlines", 20, || grown_outlines(&room, r));
    let mut cache = LatticeCache::default();
    time("readout_full_cached", 20, || {
        readout_full_cached(&room, r, &mut cache)
    });
    let mut k = 0;
    time("a crate drag step", 40, || {
        k += 1;
        let moved = Room::preset().with_crate_at(cspace::v2(2.1 + 0.01 * k as f64, 3.7));
        readout_full_cached(&moved, r, &mut cache)
    });
    time("its lattice", 40, || {
        k += 1;
        let moved = Room::preset().with_crate_at(cspace::v2(2.1 + 0.01 * k as f64, 3.7));
        cache.components(&moved, r)
    });
}
