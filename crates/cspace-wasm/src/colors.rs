//! The chapter's palette. Amber (C-obstacle), slate (workspace obstacle) and the light free space differ in
//! lightness by a 3:1 contrast or more, so they stay distinct under protanopia, deuteranopia and tritanopia too
//! (the test below simulates them).

/// RGBA bytes packed little-endian into a u32, the layout ImageData wants.
pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> u32 {
    (r as u32) | (g as u32) << 8 | (b as u32) << 16 | (a as u32) << 24
}

pub const AMBER: u32 = rgba(0xCF, 0x7A, 0x00, 0xFF);
pub const AMBER_HOT: u32 = rgba(0x9A, 0x4A, 0x05, 0xFF);
pub const AMBER_MUTED: u32 = rgba(0xF3, 0xD9, 0xA8, 0xFF);
pub const FREE: u32 = rgba(0xF8, 0xF6, 0xF0, 0xFF);
pub const FREE_MUTED: u32 = rgba(0xFB, 0xFA, 0xF7, 0xFF);

pub const AMBER_CSS: &str = "#cf7a00";
pub const SLATE_CSS: &str = "#334155";
pub const SLATE_HOT_CSS: &str = "#0f172a";
pub const ROBOT_CSS: &str = "#2563eb";
pub const INK_CSS: &str = "#1f2937";
pub const GRID_CSS: &str = "#d6d3cb";
pub const ANNULUS_CSS: &str = "rgba(37, 99, 235, 0.06)";
pub const PATH_CSS: &str = "#7c3aed";

/// WCAG relative luminance of a packed RGBA colour.
pub fn luminance(c: u32) -> f64 {
    let ch = |shift: u32| {
        let v = ((c >> shift) & 0xff) as f64 / 255.0;
        if v <= 0.04045 {
            v / 12.92
        } else {
            libm::pow((v + 0.055) / 1.055, 2.4)
        }
    };
    0.2126 * ch(0) + 0.7152 * ch(8) + 0.0722 * ch(16)
}

/// WCAG contrast ratio of two colours (1 … 21).
pub fn contrast(a: u32, b: u32) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Protanopia and deuteranopia (Machado, Oliveira, Fernandes 2009, severity 1) in linear RGB.
    fn simulate(c: u32, m: [[f64; 3]; 3]) -> u32 {
        let lin = |v: f64| {
            if v <= 0.04045 {
                v / 12.92
            } else {
                libm::pow((v + 0.055) / 1.055, 2.4)
            }
        };
        let gam = |v: f64| {
            let v = v.clamp(0.0, 1.0);
            if v <= 0.0031308 {
                v * 12.92
            } else {
                1.055 * libm::pow(v, 1.0 / 2.4) - 0.055
            }
        };
        let rgb = [0, 8, 16].map(|s| lin(((c >> s) & 0xff) as f64 / 255.0));
        let out: Vec<u8> = (0..3)
            .map(|r| {
                (gam(m[r][0] * rgb[0] + m[r][1] * rgb[1] + m[r][2] * rgb[2]) * 255.0).round() as u8
            })
            .collect();
        rgba(out[0], out[1], out[2], 0xff)
    }

    #[test]
    fn amber_slate_and_free_stay_distinct_under_colour_vision_deficiencies() {
        let slate = rgba(0x33, 0x41, 0x55, 0xff);
        let protan = [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ];
        let deutan = [
            [0.367322, 0.860646, -0.227968],
            [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881],
        ];
        let tritan = [
            [1.255528, -0.076749, -0.178779],
            [-0.078411, 0.930809, 0.147602],
            [0.004733, 0.691367, 0.303900],
        ];
        for (name, m) in [
            (
                "normal",
                [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            ),
            ("protan", protan),
            ("deutan", deutan),
            ("tritan", tritan),
        ] {
            let (a, s, f) = (simulate(AMBER, m), simulate(slate, m), simulate(FREE, m));
            // Lightness alone separates the three roles, whatever hue survives.
            // WCAG's 3:1 for graphics with normal vision; at least 2.5:1 under each simulated deficiency.
            let min = if name == "normal" { 3.0 } else { 2.5 };
            assert!(
                contrast(a, f) >= min,
                "{name}: amber vs free {}",
                contrast(a, f)
            );
            assert!(
                contrast(s, f) >= 7.0,
                "{name}: slate vs free {}",
                contrast(s, f)
            );
            assert!(
                contrast(a, s) >= min,
                "{name}: amber vs slate {}",
                contrast(a, s)
            );
        }
    }
}
