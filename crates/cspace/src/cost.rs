//! What a computation will cost, estimated from its input before it runs, and the budgets the callers set (issue 35):
//! a scene that each limit allows can still be too much together (256 obstacles of 600 vertices on a 1,440² raster
//! took 1.2 s natively and about 2 s of a page's main thread). Over budget is a refusal that names the estimate and
//! the limit, never a frozen page.
//!
//! The fast rasterizer's work grows with its columns times the obstacles' edges (measured natively: 1.21 s for
//! 1,440 × 153,600 = 2.2 × 10⁸ column–edges, linear in both); the per-cell engine's with cells times edges (4.9 s
//! for 180² × 6,400 = 2.1 × 10⁸).
use alloc::format;
use alloc::string::String;

use crate::scene::Scene;

/// Column–edge tests a page may spend on one raster (about 0.08 s natively, under 0.2 s in wasm).
pub const PAGE_RASTER_BUDGET: f64 = 1.5e7;
/// Column–edge tests the command spends without `--max-cost` (about 10 s natively).
pub const COMMAND_RASTER_BUDGET: f64 = 2e9;
/// Cell–edge tests the per-cell engine spends in the command without `--max-cost` (it is the slow oracle: 2.1 × 10⁸
/// took 4.9 s, so this is about 10 s).
pub const COMMAND_PER_CELL_BUDGET: f64 = 4e8;

/// The obstacles' edges in a scene (one per vertex of each convex polygon).
pub fn edges(scene: &Scene) -> usize {
    scene.obstacles.iter().map(|o| o.polygon.len()).sum()
}

/// The fast rasterizer's estimate for a scene: its columns (θ1 cells) times its obstacles' edges.
pub fn raster_cost(scene: &Scene) -> f64 {
    scene.n1 as f64 * edges(scene) as f64
}

/// The per-cell engine's estimate: every cell times every edge.
pub fn per_cell_cost(scene: &Scene) -> f64 {
    scene.n1 as f64 * scene.n2 as f64 * edges(scene) as f64
}

/// The T³ rasterizer's estimate at n cells an axis: its θ1 columns times its θ3 slices times the obstacles' edges
/// (each slice is a planar raster of the first two links and the third's tip).
pub fn t3_cost(scene: &Scene, n: usize) -> f64 {
    (n * n) as f64 * edges(scene) as f64
}

/// The most the T³ widget's rasters take at n cells an axis: one bit raster per obstacle, their union, and while a
/// block is held the union of the others and the held one's (issue 35.3: a 9 KB scene at 1° took wasm memory to
/// 1.8 GB). An obstacle's raster is kept as its occupied rows, so this bound is met only by obstacles whose
/// C-obstacles cross every (θ1, θ2) row; a block's takes a fraction.
pub fn t3_bytes(scene: &Scene, n: usize) -> f64 {
    (scene.obstacles.len() + 3) as f64 * (n * n * n) as f64 / 8.0
}

/// The T³ rasters' memory a page may hold, bytes.
pub const PAGE_T3_BYTES: f64 = 256.0 * 1024.0 * 1024.0;

/// Ok when the T³ rasters fit the page's memory budget; otherwise the estimate and the limit.
///
/// # Errors
/// The refusal in words.
pub fn t3_fits(scene: &Scene, n: usize) -> Result<(), String> {
    let bytes = t3_bytes(scene, n);
    if bytes <= PAGE_T3_BYTES {
        return Ok(());
    }
    Err(format!(
        "this scene needs about {:.0} MB of T³ rasters ({} obstacles, {n}³ cells each); the page allows {:.0} MB: use fewer obstacles or a coarser resolution",
        bytes / 1e6,
        scene.obstacles.len(),
        PAGE_T3_BYTES / 1e6
    ))
}

/// T³ column–slice–edge tests a page may spend (the Workbench's at 1°: 360² × 16 = 2.1 × 10⁶).
pub const PAGE_T3_BUDGET: f64 = 5e7;

/// The edges of a translation scene's C-obstacles: each obstacle's grown by the robot's (the star algorithm's
/// sum of vertex counts), what the trapezoid decomposition of one heading works through.
pub fn translation_edges(scene: &crate::translate::TranslationScene) -> usize {
    let m = scene.robot.len();
    scene.obstacles.iter().map(|o| o.polygon.len() + m).sum()
}

/// A sweep's estimate: headings × E³ for E C-obstacle edges (measured natively: 32 crossing bars, E = 256, took
/// 4.3 s for 360 headings; 16 bars 0.45 s, 8 bars 0.05 s: the decomposition grows as about the cube of E).
pub fn sweep_cost(scene: &crate::translate::TranslationScene, headings: usize) -> f64 {
    let e = translation_edges(scene) as f64;
    headings as f64 * e * e * e
}

/// The heading planner's budget for its strip of 360 headings (9 crossing bars: about 0.2 s natively, spread over
/// the frames after an edit, a bounded number of decompositions a frame).
pub const PAGE_SWEEP_BUDGET: f64 = 1.5e8;
/// `cspace translate --sweep`'s budget without `--max-cost` (about 10 s natively).
pub const COMMAND_SWEEP_BUDGET: f64 = 1.5e10;

/// Ok when a sweep's estimate is within `budget`; otherwise the estimate, its terms and the limit.
///
/// # Errors
/// The refusal in words.
pub fn sweep_within(
    scene: &crate::translate::TranslationScene,
    headings: usize,
    budget: f64,
    who: &str,
) -> Result<(), String> {
    let cost = sweep_cost(scene, headings);
    if cost <= budget {
        return Ok(());
    }
    Err(format!(
        "this scene needs about {} decomposition steps ({headings} headings × {}³ C-obstacle edges); {who} allow {}: use fewer obstacles or fewer vertices",
        sci(cost),
        translation_edges(scene),
        sci(budget)
    ))
}

/// Certified cells (§3.2.2): one classification places the arm, then tests its links against each obstacle's
/// bounding circle and, near it, its edges; its work is counted as 64 + obstacles + edges cell–edge tests (the lab:
/// 84). Measured natively, a test costs about 3 ns on scenes of many edges (26 obstacles of 400 vertices on 90²
/// refined 4 levels: 2.4 × 10⁹ in 6.8 s), more on the presets, where placing the arm dominates.
pub fn certify_unit(scene: &Scene) -> f64 {
    (64 + scene.obstacles.len() + edges(scene)) as f64
}

/// The coarse pass of certified cells: every cell classified once. Refinement adds its classifications ×
/// [`certify_unit`], counted as it goes: how many mixed cells split, and how often, is known only as it runs.
pub fn certify_cost(scene: &Scene) -> f64 {
    scene.n1 as f64 * scene.n2 as f64 * certify_unit(scene)
}

/// Cell–edge tests a page spends on one certificate, coarse pass and refinement, a step a frame (a few seconds of
/// frames in wasm; the lab at 1° refined 4 levels takes 4 × 10⁷).
pub const PAGE_CERTIFY_BUDGET: f64 = 8e8;
/// `cspace raster --certify`'s budget without `--max-cost` (about 10 s natively).
pub const COMMAND_CERTIFY_BUDGET: f64 = 3e9;
/// Bytes of the refinement's two bit grids of fine cells, `(n1 2^depth) × (n2 2^depth)` bits each, allocated when
/// its coarse pass holds.
pub fn refine_bytes(scene: &Scene, depth: u32) -> f64 {
    let s = f64::from(1u32 << depth.min(16));
    2.0 * (scene.n1 as f64 * s) * (scene.n2 as f64 * s) / 8.0
}

/// The memory a page's certificate may hold in fine cells (wasm memory is never given back): 1,440² refined 3
/// levels (33 MB) fits, refined 4 (133 MB) does not.
pub const PAGE_REFINE_BYTES: f64 = 64.0 * 1024.0 * 1024.0;

/// Cell–edge tests the refinement of one coarse cell may take at worst (its 4 + 16 + … + 4^depth classifications):
/// the smallest piece of work a frame can do, so it must fit one (about 0.1 s in wasm).
pub const PAGE_CERTIFY_CELL_MAX: f64 = 2e7;

/// Ok when `cost` is within `budget`; otherwise what it needs, what is allowed, and what to lower.
///
/// # Errors
/// The refusal in words.
pub fn within(what: &str, cost: f64, budget: f64, scene: &Scene) -> Result<(), String> {
    if cost <= budget {
        return Ok(());
    }
    // Digits enough that the estimate and the limit read apart ("1.51 × 10⁷ … allow 1.50 × 10⁷", not 1.5 and 1.5).
    let digits = (1..4)
        .find(|&d| sci_to(cost, d) != sci_to(budget, d))
        .unwrap_or(4);
    Err(format!(
        "this scene needs about {} {what} ({} × {} raster, {} obstacle edges); {} allow {}: lower the raster's resolution, the number of obstacles or their vertices",
        sci_to(cost, digits),
        scene.n1,
        scene.n2,
        edges(scene),
        if budget == PAGE_RASTER_BUDGET || budget == PAGE_T3_BUDGET || budget == PAGE_CERTIFY_BUDGET { "the page's widgets" } else { "the command's defaults" },
        sci_to(budget, digits)
    ))
}

/// A large number as "3.1 × 10^8" (digits, then the power of ten in superscript).
pub fn sci(x: f64) -> String {
    sci_to(x, 1)
}

/// [`sci`] with `digits` decimals in the mantissa.
fn sci_to(x: f64, digits: usize) -> String {
    if !(x.is_finite() && x > 0.0) {
        return format!("{x}");
    }
    let mut e = crate::math::floor(libm::log10(x));
    let mut m = x / libm::pow(10.0, e);
    // 9.96 at one decimal is "10.0": carry into the power.
    if format!("{m:.digits$}").starts_with("10") {
        m /= 10.0;
        e += 1.0;
    }
    let sup: String = format!("{}", e as i64)
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹']
                [d.to_digit(10).unwrap_or(0) as usize],
        })
        .collect();
    format!("{m:.digits$} × 10{sup}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_presets_are_far_within_the_page_and_a_hostile_scene_is_refused_in_words() {
        for name in crate::presets::SCENE_PRESETS {
            let s = crate::presets::scene(name).unwrap();
            assert!(
                raster_cost(&s) * 100.0 < PAGE_RASTER_BUDGET,
                "{name}: {}",
                raster_cost(&s)
            );
        }
        let mut s = crate::presets::scene("lab").unwrap();
        let big = crate::polygon::ConvexPolygon::try_new(
            (0..600)
                .map(|k| {
                    let a = k as f64 * core::f64::consts::TAU / 600.0;
                    crate::math::v2(1.3 + 0.3 * crate::math::cos(a), 0.3 * crate::math::sin(a))
                })
                .collect(),
        )
        .unwrap();
        s.obstacles = (0..256)
            .map(|k| crate::scene::Obstacle {
                name: alloc::format!("o{k}"),
                polygon: big.clone(),
            })
            .collect();
        (s.n1, s.n2) = (1440, 1440);
        let e = within("column–edge tests", raster_cost(&s), PAGE_RASTER_BUDGET, &s).unwrap_err();
        assert!(
            e.contains("2.2 × 10⁸ column–edge tests") && e.contains("allow 1.5 × 10⁷"),
            "{e}"
        );
        assert!(within(
            "column–edge tests",
            raster_cost(&s),
            COMMAND_RASTER_BUDGET,
            &s
        )
        .is_ok());
        assert_eq!(sci(3.1e11), "3.1 × 10¹¹");
    }

    /// Just over a limit, the estimate and the limit read apart (they both read "1.5 × 10⁷" before).
    #[test]
    fn an_estimate_just_over_its_limit_is_written_with_digits_enough_to_differ() {
        let s = crate::presets::scene("lab").unwrap();
        let e = within("tests", 1.51e7, PAGE_RASTER_BUDGET, &s).unwrap_err();
        assert!(
            e.contains("about 1.51 × 10⁷ tests") && e.contains("allow 1.50 × 10⁷"),
            "{e}"
        );
        assert_eq!(sci(9.96e7), "1.0 × 10⁸");
        assert_eq!(sci(3.1e11), "3.1 × 10¹¹");
    }
}
