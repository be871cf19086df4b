//! The chapter's palette. Amber (C-obstacle) and slate (workspace obstacle) stay distinct under the common
//! colour-vision deficiencies (they differ in lightness as well as hue); free space is a light warm grey.

/// RGBA bytes packed little-endian into a u32, the layout ImageData wants.
pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> u32 {
    (r as u32) | (g as u32) << 8 | (b as u32) << 16 | (a as u32) << 24
}

pub const AMBER: u32 = rgba(0xE0, 0x8E, 0x0B, 0xFF);
pub const AMBER_HOT: u32 = rgba(0xB4, 0x53, 0x09, 0xFF);
pub const AMBER_MUTED: u32 = rgba(0xF3, 0xD9, 0xA8, 0xFF);
pub const FREE: u32 = rgba(0xF8, 0xF6, 0xF0, 0xFF);
pub const FREE_MUTED: u32 = rgba(0xFB, 0xFA, 0xF7, 0xFF);

pub const AMBER_CSS: &str = "#e08e0b";
pub const SLATE_CSS: &str = "#475569";
pub const SLATE_HOT_CSS: &str = "#1e293b";
pub const ROBOT_CSS: &str = "#2563eb";
pub const INK_CSS: &str = "#1f2937";
pub const GRID_CSS: &str = "#d6d3cb";
pub const ANNULUS_CSS: &str = "rgba(37, 99, 235, 0.06)";
pub const PATH_CSS: &str = "#7c3aed";
