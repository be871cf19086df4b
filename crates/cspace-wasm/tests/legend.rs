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
