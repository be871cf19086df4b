//! Issue 33.6: the arm's base is the pivot symbol, and every arm widget's legend says what it is (it was a filled
//! square in ink, with no legend line, that read as one more obstacle).
#![cfg(not(target_arch = "wasm32"))]

use cspace_wasm::registry;

#[test]
fn every_arm_widget_names_its_base_in_the_legend() {
    for name in ["morph", "lens", "slices"] {
        let e = registry::by_name(name).unwrap();
        let h = (e.open)(e.preset).unwrap();
        let legend = h.legend();
        assert!(
            legend.iter().any(|k| k.text.contains("the arm's base")),
            "{name}: {:?}",
            legend.iter().map(|k| &k.text).collect::<Vec<_>>()
        );
    }
}

/// Issue 33.3: the Studio's reference point (×), which in the star preset is vertex r1, is drawn over the vertex
/// handles, not under r1's.
#[test]
fn the_studio_draws_its_reference_point_over_the_handles() {
    let e = registry::by_name("studio").unwrap();
    let mut h = (e.open)(e.preset).unwrap();
    h.set_sizes(&[400.0; 6]);
    let svg = h.figure_svg(1);
    let last_handle = svg
        .rfind("A4.00 4.00")
        .expect("vertex handles are circles of 4 px");
    let (x, y) = h.to_screen(0, 0.5, 1.3);
    // Path coordinates are written to a tenth of a pixel, without a trailing ".0".
    let tenth = |v: f64| format!("{v:.1}").trim_end_matches(".0").to_string();
    let cross = format!(
        "M{} {}L{} {}",
        tenth(x - 8.0),
        tenth(y),
        tenth(x + 8.0),
        tenth(y)
    );
    let at = svg
        .rfind(&cross)
        .unwrap_or_else(|| panic!("no × at the pose ({x:.2}, {y:.2})"));
    assert!(at > last_handle, "the × is drawn before the last handle");
}

/// Issue 33.14: the Studio's brute-force hull (magenta) is dotted and its separating line (red) dashed, so the two
/// are told apart by their pattern as well as their colour.
#[test]
fn the_brute_force_hull_and_the_separating_line_have_different_patterns() {
    let e = registry::by_name("studio").unwrap();
    let mut h = (e.open)(e.preset).unwrap();
    h.set_sizes(&[400.0; 6]);
    assert!(h.act("brute", &[1.0]).unwrap());
    let svg = h.figure_svg(1);
    let pattern = |colour: &str| -> Vec<String> {
        svg.split("<path")
            .filter(|p| p.contains(&format!("stroke=\"{colour}\"")))
            .filter_map(|p| p.split("stroke-dasharray=\"").nth(1))
            .map(|d| d.split('"').next().unwrap_or("").to_string())
            .collect()
    };
    let (magenta, red) = (pattern("#a21caf"), pattern("#db2777"));
    assert!(
        !magenta.is_empty() && !red.is_empty(),
        "both are drawn: {magenta:?} {red:?}"
    );
    assert!(
        magenta.iter().all(|d| !red.contains(d)),
        "the same pattern: {magenta:?} and {red:?}"
    );
    let legend = h.legend();
    assert!(legend
        .iter()
        .any(|k| k.text.starts_with("dotted, brute force")));
}

/// Issue 33.5: the SE(2) stack's θ labels are drawn haloed over the translucent slices, not under them.
#[test]
fn the_stack_labels_its_headings_over_the_slices() {
    let e = registry::by_name("studio").unwrap();
    let mut h = (e.open)(e.preset).unwrap();
    h.set("mode", Some("stack")).unwrap();
    h.set_sizes(&[400.0; 6]);
    let svg = h.figure_svg(2);
    let stack = &svg[svg.rfind("<g transform=\"translate(").unwrap()..];
    // The panel alone, without the legend under the figure.
    let stack = &stack[..stack.find("<g class=\"cs-legend\"").unwrap_or(stack.len())];
    let last_path = stack.rfind("<path").expect("the slices are paths");
    for label in ["90°", "0°", "-90°"] {
        let at = stack
            .find(&format!(">{label}</text>"))
            .unwrap_or_else(|| panic!("no {label} label"));
        let open = stack[..at].rfind("<text").unwrap();
        assert!(open > last_path, "{label} is drawn before the last slice");
        assert!(
            stack[open..at].contains("paint-order=\"stroke\""),
            "{label} has no halo"
        );
    }
}
