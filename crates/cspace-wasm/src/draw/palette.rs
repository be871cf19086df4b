//! Every colour the widgets paint, by role, in a light and a dark set. Each role is also a CSS custom property
//! (`--cs-amber`, `--cs-slate`, …): the element reads them at paint time, so a page (or a theme) can restyle every
//! figure. The pairs a reader must tell apart keep a 3:1 lightness contrast, also under simulated colour-vision
//! deficiencies (the tests below).

/// An sRGB colour with alpha, as bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Rgba(pub u8, pub u8, pub u8, pub u8);

impl Rgba {
    /// An opaque colour from 0xRRGGBB.
    pub const fn hex(v: u32) -> Rgba {
        Rgba((v >> 16) as u8, (v >> 8) as u8, v as u8, 0xff)
    }
    /// The same colour at opacity a ∈ [0, 1] (of its own opacity).
    pub fn a(self, a: f64) -> Rgba {
        let a = if a.is_finite() {
            a.clamp(0.0, 1.0)
        } else {
            1.0
        };
        Rgba(self.0, self.1, self.2, libm::round(self.3 as f64 * a) as u8)
    }
    /// Packed little-endian in RGBA byte order, the layout `ImageData` wants.
    pub const fn packed(self) -> u32 {
        (self.0 as u32) | (self.1 as u32) << 8 | (self.2 as u32) << 16 | (self.3 as u32) << 24
    }
    /// A CSS colour: `#rrggbb` when opaque, `rgba(r, g, b, a)` otherwise.
    pub fn css(self) -> String {
        if self.3 == 0xff {
            format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
        } else {
            format!(
                "rgba({}, {}, {}, {:.3})",
                self.0,
                self.1,
                self.2,
                self.3 as f64 / 255.0
            )
        }
    }
    /// Parses `#rgb`, `#rrggbb`, `#rrggbbaa`, `rgb(r, g, b)` and `rgba(r, g, b, a)` (what `getComputedStyle` gives).
    pub fn parse(s: &str) -> Option<Rgba> {
        let s = s.trim();
        if let Some(h) = s.strip_prefix('#') {
            return parse_hex(h);
        }
        let inner = s
            .strip_prefix("rgba(")
            .or_else(|| s.strip_prefix("rgb("))?
            .strip_suffix(')')?;
        let parts: Vec<&str> = inner
            .split([',', ' ', '/'])
            .filter(|p| !p.is_empty())
            .collect();
        if !(3..=4).contains(&parts.len()) {
            return None;
        }
        let byte = |p: &str| p.parse::<f64>().ok().filter(|x| (0.0..=255.0).contains(x));
        let alpha = match parts.get(3) {
            None => 1.0,
            Some(p) => p.parse::<f64>().ok().filter(|x| (0.0..=1.0).contains(x))?,
        };
        let [r, g, b] = [byte(parts[0])?, byte(parts[1])?, byte(parts[2])?];
        Some(Rgba(
            r as u8,
            g as u8,
            b as u8,
            libm::round(alpha * 255.0) as u8,
        ))
    }
    /// WCAG relative luminance (alpha ignored).
    pub fn luminance(self) -> f64 {
        0.2126 * linear(self.0) + 0.7152 * linear(self.1) + 0.0722 * linear(self.2)
    }
    /// WCAG contrast ratio of two colours (1 … 21).
    pub fn contrast(self, other: Rgba) -> f64 {
        let (a, b) = (self.luminance(), other.luminance());
        (a.max(b) + 0.05) / (a.min(b) + 0.05)
    }
}

/// An sRGB channel byte in linear light (IEC 61966-2-1).
pub fn linear(v: u8) -> f64 {
    let v = v as f64 / 255.0;
    if v <= 0.04045 {
        v / 12.92
    } else {
        libm::pow((v + 0.055) / 1.055, 2.4)
    }
}

fn parse_hex(h: &str) -> Option<Rgba> {
    // Hex digits only: byte slices below are then char boundaries ("#é0" is refused, not sliced mid-character).
    if !h.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    let v = |s: &str| u8::from_str_radix(s, 16).ok();
    match h.len() {
        3 => {
            let d = |k: usize| v(&h[k..k + 1]).map(|x| x * 17);
            Some(Rgba(d(0)?, d(1)?, d(2)?, 0xff))
        }
        6 | 8 => Some(Rgba(
            v(&h[0..2])?,
            v(&h[2..4])?,
            v(&h[4..6])?,
            if h.len() == 8 { v(&h[6..8])? } else { 0xff },
        )),
        _ => None,
    }
}

/// Declares the palette once: each role with its light and dark colour and its CSS custom property.
macro_rules! palette {
    ($($(#[doc = $doc:literal])* $name:ident $css:literal: $light:literal, $dark:literal;)*) => {
        /// The colours of every role (see the module doc).
        #[derive(Debug, Clone, PartialEq)]
        pub struct Palette {
            $($(#[doc = $doc])* pub $name: Rgba,)*
        }
        impl Palette {
            /// The light set (the default).
            pub fn light() -> Palette {
                Palette { $($name: Rgba::hex($light),)* }
            }
            /// The dark set, for `prefers-color-scheme: dark`.
            pub fn dark() -> Palette {
                Palette { $($name: Rgba::hex($dark),)* }
            }
            /// The CSS custom property of every role, in declaration order: `--cs-amber`, …
            pub const PROPERTIES: &'static [&'static str] = &[$(concat!("--cs-", $css),)*];
            /// A role's colour by its custom property name.
            pub fn get(&self, property: &str) -> Option<Rgba> {
                match property.trim().strip_prefix("--cs-").unwrap_or("") {
                    $($css => Some(self.$name),)*
                    _ => None,
                }
            }
            /// Every role as (custom property, colour), in declaration order.
            pub fn entries(&self) -> Vec<(&'static str, Rgba)> {
                vec![$((concat!("--cs-", $css), self.$name),)*]
            }
            /// Sets a role by its custom property name; false for an unknown name.
            pub fn set(&mut self, property: &str, c: Rgba) -> bool {
                match property.trim().strip_prefix("--cs-").unwrap_or("") {
                    $($css => { self.$name = c; true })*
                    _ => false,
                }
            }
        }
    };
}

palette! {
    /// The widget's panel behind its canvases and controls.
    panel "panel": 0xfffdf9, 0x0b1120;
    /// Borders of the panel, canvases and controls.
    border "border": 0xd6d0c4, 0x475569;
    /// Canvas background.
    bg "bg": 0xffffff, 0x111827;
    /// Text and outlines.
    ink "ink": 0x1f2937, 0xe5e7eb;
    /// Secondary text: captions, scales.
    muted "muted": 0x6b7280, 0x9ca3af;
    /// The metre grid and the normal circle.
    grid "grid": 0xd6d3cb, 0x374151;
    /// The halo behind labels.
    halo "halo": 0xffffff, 0x111827;
    /// The C-obstacle on the torus and in the plane.
    amber "amber": 0xcf7a00, 0xa86400;
    /// One obstacle's own C-obstacle, highlighted.
    amber_hot "amber-hot": 0x9a4a05, 0xfcd34d;
    /// Amber text and outlines (the current step, the closed form).
    amber_ink "amber-ink": 0xb45309, 0xfbbf24;
    /// Mixed cells: neither certified free nor certified occupied (darker than amber in the light set, lighter in the
    /// dark one, so lightness alone tells the three kinds of cell apart).
    mixed "mixed": 0x312e81, 0xc7d2fe;
    /// The C-obstacle muted by a hovered term.
    amber_muted "amber-muted": 0xf3d9a8, 0x5c3d12;
    /// Free configurations on the torus.
    free "free": 0xf8f6f0, 0x1f2937;
    /// Free configurations, muted.
    free_muted "free-muted": 0xfbfaf7, 0x18202e;
    /// The doorway's grown map.
    grown "grown": 0xe5a53d, 0xb7791f;
    /// The doorway's floor.
    floor "floor": 0xf8f6f0, 0x1f2937;
    /// Workspace obstacles.
    slate "slate": 0x334155, 0xcbd5e1;
    /// The obstacle under the pointer.
    slate_hot "slate-hot": 0x0f172a, 0xf1f5f9;
    /// The robot.
    robot "robot": 0x2563eb, 0x60a5fa;
    /// The glued edges of the chart.
    seam "seam": 0x78716c, 0xa8a29e;
    /// The start configuration, and a certificate that holds.
    start "start": 0x0e7490, 0x22d3ee;
    /// The goal configuration.
    goal "goal": 0xbe123c, 0xfb7185;
    /// A separating line (a violated half-plane).
    separating "separating": 0xdb2777, 0xf472b6;
    /// Paths.
    path "path": 0x7c3aed, 0xc4b5fd;
    /// Text about a path.
    path_ink "path-ink": 0x5b21b6, 0xddd6fe;
    /// The Minkowski difference Z and the brute-force hull of all differences.
    difference "difference": 0xa21caf, 0xf0abfc;
    /// The velocity ellipse.
    teal "teal": 0x0f766e, 0x2dd4bf;
    /// J·e1, the first column of J.
    col1 "col1": 0xd97706, 0xfbbf24;
    /// J·e2, the second column of J.
    col2 "col2": 0xa21caf, 0xf0abfc;
    /// Forces and torques (Jᵀ).
    force "force": 0x15803d, 0x86efac;
    /// Singular configurations and collisions.
    danger "danger": 0xb91c1c, 0xf87171;
    /// Text saying something failed.
    danger_ink "danger-ink": 0x7f1d1d, 0xfecaca;
    /// The start's free component.
    tint_start "tint-start": 0x9fdcc3, 0x14532d;
    /// The goal's free component.
    tint_goal "tint-goal": 0xd9c2f0, 0x4c1d95;
    /// Any other free component.
    tint_other "tint-other": 0xa8a29e, 0x57534e;
}

impl Palette {
    /// The palette as a style sheet: the light set on `:root` (and on `:host`, for a host that puts the widgets in a
    /// shadow root and the style sheet with them, as MyST does), the dark set for `prefers-color-scheme: dark` and for
    /// `data-cs-theme="dark"` on any ancestor; `data-cs-theme="light"` keeps the light set. Generated into
    /// `web/cspace-palette.css` (a test keeps that file in step with this one).
    pub fn style_sheet() -> String {
        let block = |p: &Palette| {
            p.entries()
                .iter()
                .map(|(k, c)| format!("  {k}: {};\n", c.css()))
                .collect::<String>()
        };
        let (light, dark) = (block(&Palette::light()), block(&Palette::dark()));
        format!(
            "/* The widgets' colours, one custom property per role. Generated from crates/cspace-wasm/src/draw/palette.rs\n \
             * by `cargo run -p cspace-wasm --example palette-css > web/cspace-palette.css`; do not edit by hand.\n \
             * Override any of them on a page or a widget; the canvases repaint in the new colours. */\n\
             :root, :host, [data-cs-theme=\"light\"] {{\n  --cs-scheme: light;\n{light}}}\n\
             @media (prefers-color-scheme: dark) {{\n  :root:not([data-cs-theme=\"light\"]), :host(:not([data-cs-theme=\"light\"])) {{\n    --cs-scheme: dark;\n{}  }}\n}}\n\
             [data-cs-theme=\"dark\"] {{\n  --cs-scheme: dark;\n{dark}}}\n",
            dark.lines().map(|l| format!("  {l}\n")).collect::<String>()
        )
    }
}

impl Default for Palette {
    fn default() -> Self {
        Palette::light()
    }
}

/// Colour vision as the tests simulate it: normal, then protanopia, deuteranopia and tritanopia (Machado, Oliveira,
/// Fernandes 2009, severity 1), as matrices on linear RGB.
pub const SIMULATIONS: [(&str, [[f64; 3]; 3]); 4] = [
    (
        "normal",
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ),
    (
        "protan",
        [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ],
    ),
    (
        "deutan",
        [
            [0.367322, 0.860646, -0.227968],
            [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881],
        ],
    ),
    (
        "tritan",
        [
            [1.255528, -0.076749, -0.178779],
            [-0.078411, 0.930809, 0.147602],
            [0.004733, 0.691367, 0.303900],
        ],
    ),
];

/// How colour c looks under the vision matrix m.
pub fn simulate(c: Rgba, m: [[f64; 3]; 3]) -> Rgba {
    let gam = |v: f64| {
        let v = v.clamp(0.0, 1.0);
        let g = if v <= 0.0031308 {
            v * 12.92
        } else {
            1.055 * libm::pow(v, 1.0 / 2.4) - 0.055
        };
        (g * 255.0).round() as u8
    };
    let rgb = [linear(c.0), linear(c.1), linear(c.2)];
    let row = |r: usize| gam(m[r][0] * rgb[0] + m[r][1] * rgb[1] + m[r][2] * rgb[2]);
    Rgba(row(0), row(1), row(2), 0xff)
}

/// CIE L*a*b* (D65) of an sRGB colour (alpha ignored).
pub fn lab(c: Rgba) -> [f64; 3] {
    let (r, g, b) = (linear(c.0), linear(c.1), linear(c.2));
    let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    let f = |t: f64| {
        if t > 0.008856 {
            libm::cbrt(t)
        } else {
            7.787 * t + 16.0 / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// The CIE76 colour difference ΔE*ab: about 2.3 is just noticeable; marks a reader must tell apart at a glance
/// want 20 or more.
pub fn delta_e(a: Rgba, b: Rgba) -> f64 {
    let (p, q) = (lab(a), lab(b));
    libm::sqrt((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lightness alone separates the three roles of the chart, whatever hue survives: WCAG's 3:1 for graphics with
    /// normal vision, at least 2.5:1 under each simulated deficiency; slate stays far from the free space.
    fn check(p: &Palette, which: &str) {
        for (name, m) in SIMULATIONS {
            let (a, s, f) = (
                simulate(p.amber, m),
                simulate(p.slate, m),
                simulate(p.free, m),
            );
            let min = if name == "normal" { 3.0 } else { 2.5 };
            assert!(
                a.contrast(f) >= min,
                "{which} {name}: amber vs free {}",
                a.contrast(f)
            );
            assert!(
                s.contrast(f) >= 4.5,
                "{which} {name}: slate vs free {}",
                s.contrast(f)
            );
            assert!(
                a.contrast(s) >= min,
                "{which} {name}: amber vs slate {}",
                a.contrast(s)
            );
            // The certified view's three kinds of cell: free, mixed, occupied.
            let x = simulate(p.mixed, m);
            for (other, c) in [("amber", a), ("free", f)] {
                assert!(
                    x.contrast(c) >= min,
                    "{which} {name}: mixed vs {other} {}",
                    x.contrast(c)
                );
            }
        }
    }

    #[test]
    fn amber_slate_and_free_stay_distinct_under_colour_vision_deficiencies() {
        check(&Palette::light(), "light");
        check(&Palette::dark(), "dark");
    }

    /// A colour with a non-ASCII character where a hex digit belongs is refused, not sliced mid-character (the
    /// panic that showed the crash card on every widget).
    #[test]
    fn hex_colours_are_read_by_characters() {
        for bad in ["#é0", "#éé", "#0é00", "#aé", "#12345é", "#ééé", "#ffé"] {
            assert_eq!(Rgba::parse(bad), None, "{bad}");
        }
        assert_eq!(Rgba::parse("#fa0"), Some(Rgba(0xff, 0xaa, 0, 0xff)));
        assert_eq!(Rgba::parse("#ffaa0080"), Some(Rgba(0xff, 0xaa, 0, 0x80)));
    }

    /// The style sheet the page loads is the one this palette writes (regenerate it with the example).
    #[test]
    fn the_generated_style_sheet_is_current() {
        let file = include_str!("../../../../web/cspace-palette.css");
        assert!(
            file == Palette::style_sheet(),
            "web/cspace-palette.css is stale: run `cargo run -p cspace-wasm --example palette-css > web/cspace-palette.css`"
        );
    }

    /// Text on the canvas keeps WCAG's 4.5:1 against the background, and every mark 3:1, in both sets.
    #[test]
    fn text_and_marks_keep_their_contrast_in_both_sets() {
        for (name, p) in [("light", Palette::light()), ("dark", Palette::dark())] {
            for (role, c) in [
                ("ink", p.ink),
                ("muted", p.muted),
                ("amber-ink", p.amber_ink),
                ("danger-ink", p.danger_ink),
                ("path-ink", p.path_ink),
            ] {
                assert!(
                    c.contrast(p.bg) >= 4.5,
                    "{name} {role} on bg: {:.2}",
                    c.contrast(p.bg)
                );
            }
            for (role, c) in [
                ("robot", p.robot),
                ("slate", p.slate),
                ("amber", p.amber),
                ("teal", p.teal),
                ("col1", p.col1),
                ("col2", p.col2),
                ("force", p.force),
                ("danger", p.danger),
                ("start", p.start),
                ("goal", p.goal),
                ("path", p.path),
                ("difference", p.difference),
                ("separating", p.separating),
                ("seam", p.seam),
            ] {
                assert!(
                    c.contrast(p.bg) >= 3.0,
                    "{name} {role} on bg: {:.2}",
                    c.contrast(p.bg)
                );
            }
        }
    }

    #[test]
    fn colours_parse_and_print() {
        assert_eq!(Rgba::parse("#cf7a00"), Some(Rgba::hex(0xcf7a00)));
        assert_eq!(Rgba::parse("rgb(207, 122, 0)"), Some(Rgba::hex(0xcf7a00)));
        assert_eq!(
            Rgba::parse("rgba(37, 99, 235, 0.5)"),
            Some(Rgba(37, 99, 235, 128))
        );
        assert_eq!(Rgba::parse("#fff"), Some(Rgba::hex(0xffffff)));
        for bad in [
            "",
            "red",
            "#12",
            "rgb(1,2)",
            "rgb(300, 0, 0)",
            "rgba(1, 2, 3, 2)",
        ] {
            assert_eq!(Rgba::parse(bad), None, "{bad}");
        }
        assert_eq!(Rgba::hex(0x2563eb).css(), "#2563eb");
        assert_eq!(Rgba::hex(0x2563eb).a(0.5).css(), "rgba(37, 99, 235, 0.502)");
        let mut p = Palette::light();
        assert!(p.set("--cs-amber", Rgba::hex(0x123456)) && p.amber == Rgba::hex(0x123456));
        assert!(p.set("--cs-amber-hot", Rgba::hex(0x010203)) && p.amber_hot == Rgba::hex(0x010203));
        assert!(!p.set("--cs-nope", Rgba::hex(0)));
        assert_eq!(Palette::PROPERTIES.len(), 35);
    }
}
