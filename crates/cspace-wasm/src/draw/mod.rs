//! The drawing kit every widget paints with: one [`pen::Pen`] over a [`surface::Surface`] (the browser's canvas,
//! a recorder for tests, or an SVG writer for print), the [`palette::Palette`] of every colour, labels that keep
//! clear of each other ([`text`]), grids and chart frames ([`grid`]), the screen maps ([`view`]) and the raster's
//! pixels ([`cells`]); [`legend`] says what each colour means.
pub mod canvas;
pub mod cells;
pub mod glued;
pub mod grid;
pub mod legend;
pub mod palette;
pub mod pen;
pub mod png;
pub mod surface;
pub mod svg;
pub mod text;
pub mod view;
pub mod workbench;

pub use legend::{key, Key, Mark};
pub use palette::{Palette, Rgba};
pub use pen::{Focus, Pen};
pub use surface::{Align, Font, Stroke, Surface, TextStyle};
pub use text::{fmt_num, trim_num};
pub use view::{ArmViews, Chart, Oblique, View};
