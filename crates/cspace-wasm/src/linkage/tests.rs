//! The four-bar widget against issue 31's pinned table, and its drags, keys, Play and block.
use cspace::math::{cos, rad, sin};
use cspace::v2;

use super::handle::Linkage;
use super::model::{Item, LinkageModel};
use crate::widget::Widget;

fn preset(name: &str) -> LinkageModel {
    let mut m = LinkageModel::new();
    m.set_preset(name).unwrap();
    m
}

#[test]
fn the_pinned_table_holds_in_the_widget() {
    let rows: [(&str, &str, usize, [bool; 2]); 5] = [
        ("crank-rocker", "crank-rocker", 2, [true, false]),
        ("non-grashof", "non-Grashof", 1, [false, false]),
        ("double-crank", "double-crank", 2, [true, true]),
        ("double-rocker", "double-rocker", 2, [false, false]),
        ("change-point", "change point", 1, [true, false]),
    ];
    for (p, class, n, wraps) in rows {
        let r = preset(p).readout();
        assert_eq!((r.class, r.components), (class, n), "{p}");
        assert!(
            r.circuits.iter().all(|c| c.wraps == wraps),
            "{p}: {:?}",
            r.circuits
        );
        assert!(
            r.closure_error.abs() < 1e-9,
            "{p}: closure {}",
            r.closure_error
        );
    }
    let cr = preset("crank-rocker").readout();
    let t4 = cr
        .circuits
        .iter()
        .map(|c| c.theta4.unwrap())
        .collect::<Vec<_>>();
    assert!(
        t4.iter()
            .any(|r| (r[0] - 38.625).abs() < 5e-4 && (r[1] - 135.951).abs() < 5e-4),
        "{t4:?}"
    );
    let ng = preset("non-grashof").readout();
    assert_eq!(ng.limits.len(), 2);
    assert!(
        ng.limits.iter().all(|l| (l.abs() - 134.094).abs() < 5e-4),
        "{:?}",
        ng.limits
    );
    let dr = preset("double-rocker").readout();
    let mut lim: Vec<f64> = dr.limits.iter().map(|l| l.abs()).collect();
    lim.sort_by(f64::total_cmp);
    assert!(
        (lim[0] - 44.049).abs() < 5e-4 && (lim[3] - 141.375).abs() < 5e-4,
        "{lim:?}"
    );
    assert_eq!(preset("double-crank").readout().limits, Vec::<f64>::new());
    let g: Vec<i64> = cr.gruebler.iter().map(|m| m.m).collect();
    assert_eq!(g, [1, 1, 2], "Grübler: four-bar, figure 3.9, five-bar");
}

/// The 2026 report: a crank-rocker whose crank is dragged through a full turn stays on its circuit (a solver that
/// jumps to the mirror assembly would change circuits).
#[test]
fn dragging_the_crank_round_stays_on_its_circuit() {
    let mut m = preset("crank-rocker");
    let start = m.readout();
    let slack = 0.03;
    let a = v2(start.a[0], start.a[1]);
    assert_eq!(m.pointer_down(a, slack), Some(Item::Crank));
    for k in 0..=720 {
        let t = rad(60.0 + 0.5 * k as f64);
        assert!(m.pointer_move(v2(0.5 * cos(t), 0.5 * sin(t)), slack));
        let r = m.readout();
        assert_eq!(r.circuit, start.circuit, "step {k}");
        assert!(
            cspace::math::wrap_pi(rad(r.theta2) - t).abs() < 1e-6,
            "step {k}: θ2 {} follows",
            r.theta2
        );
        assert!(r.closure_error.abs() < 1e-9);
    }
    m.release();
}

/// Pulling the rocker's tip onto the mirror assembly's tip is refused in words, and the circuit stays.
#[test]
fn a_pull_toward_the_other_assembly_is_refused_with_the_sentence() {
    let mut m = preset("crank-rocker");
    let r0 = m.readout();
    let ghost = m.mirror().unwrap();
    let gb = m.bar().joints(ghost).b;
    assert_eq!(
        m.pointer_down(v2(r0.b[0], r0.b[1]), 0.03),
        Some(Item::Rocker)
    );
    m.pointer_move(gb, 0.03);
    let r = m.readout();
    assert_eq!(r.circuit, r0.circuit);
    assert!(
        r.notice
            .as_deref()
            .unwrap_or("")
            .contains("the other assembly"),
        "{:?}",
        r.notice
    );
}

/// Play drives the non-Grashof crank to its limit, stops there with the toggle sentence, and drives it back.
#[test]
fn play_stops_at_a_toggle_and_drives_back() {
    let mut m = preset("non-grashof");
    m.set_playing(true);
    let mut frames = 0;
    while m.playing && frames < 1000 {
        m.play_step(1.0 / 60.0);
        frames += 1;
    }
    let r = m.readout();
    assert!(
        r.at_toggle && (r.theta2 - 134.094).abs() < 1e-3,
        "stopped at θ2 {}",
        r.theta2
    );
    assert!(
        r.notice
            .as_deref()
            .unwrap_or("")
            .starts_with("Toggle at θ2 = 134.1°"),
        "{:?}",
        r.notice
    );
    m.set_playing(true);
    m.play_step(1.0 / 60.0);
    assert!(m.readout().theta2 < 134.0, "driven back");
}

/// A block cuts the curve into arcs; Play stops where a link first meets it.
#[test]
fn a_block_cuts_arcs_and_stops_play() {
    let mut m = preset("crank-rocker");
    m.set_block(Some(v2(0.52, 0.68)));
    let r = m.readout();
    assert!(
        r.blocked_arcs >= 1 && r.free_arcs >= 1,
        "{} blocked, {} free",
        r.blocked_arcs,
        r.free_arcs
    );
    m.set_playing(true);
    let mut frames = 0;
    while m.playing && frames < 2000 {
        m.play_step(1.0 / 60.0);
        frames += 1;
    }
    let r = m.readout();
    assert!(!r.collision, "stopped just short of the block");
    assert!(
        r.notice.as_deref().unwrap_or("").starts_with("Blocked"),
        "{:?}",
        r.notice
    );
}

/// The permalink state sets the same state back; bad values are refused in words and change nothing.
#[test]
fn state_round_trips_and_bad_values_are_refused() {
    let mut w = Linkage::new();
    Widget::set(&mut w, "preset", Some("double-rocker")).unwrap();
    Widget::set(&mut w, "block", Some("[0.3, 0.9]")).unwrap();
    Widget::set(&mut w, "config", Some("[100, 20]")).unwrap();
    let s = w.state();
    let v: serde_json::Value = serde_json::from_str(&s).unwrap();
    let mut back = Linkage::new();
    for k in ["preset", "lengths", "config", "block"] {
        let t = match &v[k] {
            serde_json::Value::String(t) => t.clone(),
            other => other.to_string(),
        };
        Widget::set(&mut back, k, Some(&t)).unwrap();
    }
    assert_eq!(back.state(), s);
    for (k, bad) in [
        ("lengths", "[1, 2, 3]"),
        ("lengths", "[1, 0.1, 0.1, 5]"),
        ("lengths", "[NaN, 1, 1, 1]"),
        ("config", "[1e308, 0]"),
        ("config", "nope"),
        ("block", "[1e9, 0]"),
        ("preset", "triple"),
    ] {
        let e = Widget::set(&mut w, k, Some(bad)).unwrap_err();
        assert!(e.contains("not accepted"), "{k} {bad}: {e}");
        assert_eq!(w.state(), s, "{k} {bad} changed nothing");
    }
}
