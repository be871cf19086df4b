//! Growing a convex polygon by a disc, WO ⊕ B_r (Choset §3.2.1, Derivation 1): the closed-form area and the chord
//! polygon that draws it. The doorway's crate and the chapter's inflation example both use these.
use alloc::vec::Vec;

use crate::math::Vec2;
use crate::math::{atan2, ceil, unit, PI, TAU};
use crate::polygon::{angle_between, signed_area, ConvexPolygon, MAX_COORD};

/// NaN and negative radii become 0; radii above 1e6 m become 1e6 m.
pub fn sane_radius(r: f64) -> f64 {
    if r.is_nan() || r <= 0.0 {
        0.0
    } else {
        r.min(MAX_COORD)
    }
}

/// Area of poly ⊕ B_r = area + r · perimeter + π r² (Derivation 1, step 3). NaN or negative r counts as 0.
pub fn inflated_area(poly: &ConvexPolygon, r: f64) -> f64 {
    let r = sane_radius(r);
    poly.area() + r * poly.perimeter() + PI * r * r
}

/// The chord polygon of poly ⊕ B_r, counterclockwise: at each vertex the arc from the incoming edge's normal to the
/// outgoing edge's normal is split into ceil(turn / (2π/N)) equal chords, both arc ends included. It lies inside the
/// true inflation, so its area climbs to the closed form from below. r ≤ 0 or NaN gives the polygon's own vertices;
/// N is clamped to [1, 65536].
pub fn inflate_chords(poly: &ConvexPolygon, r: f64, chords_per_turn: usize) -> Vec<Vec2> {
    let r = sane_radius(r);
    if r == 0.0 {
        return poly.vertices().to_vec();
    }
    let n_turn = chords_per_turn.clamp(1, 1 << 16);
    let step = TAU / n_turn as f64;
    let n = poly.len();
    let mut out = Vec::new();
    for i in 0..n {
        let v = poly.vertex(i);
        let (n0, n1) = (poly.normal(i + n - 1), poly.normal(i));
        let turn = angle_between(n0, n1);
        if turn <= 1e-15 {
            out.push(v + n1 * r);
            continue;
        }
        let k = (ceil(turn / step - 1e-9) as usize).max(1);
        let (t0, dt) = (atan2(n0.y, n0.x), turn / k as f64);
        out.push(v + n0 * r);
        for j in 1..k {
            out.push(v + unit(t0 + j as f64 * dt) * r);
        }
        out.push(v + n1 * r);
    }
    out
}

/// Shoelace area of [`inflate_chords`]; below [`inflated_area`], increasing to it with N.
pub fn inflate_chord_area(poly: &ConvexPolygon, r: f64, chords_per_turn: usize) -> f64 {
    signed_area(&inflate_chords(poly, r, chords_per_turn))
}
