//! Canvas plumbing every widget shares: the device pixel ratio it trusts, and an offscreen image that turns an RGBA
//! buffer (one u32 per pixel, the layout `cspace::raster::paint_rgba` writes) into something `drawImage` can scale.
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// Which role a hovered term on the page (`term-cobstacle`, `term-robot`, `term-obstacle`) keeps at full strength;
/// the other roles are muted in every figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Focus {
    #[default]
    All,
    CObstacle,
    Robot,
    Obstacle,
}

impl Focus {
    /// "cobstacle", "robot" or "obstacle"; anything else means no muting.
    pub fn from_role(role: &str) -> Focus {
        match role {
            "cobstacle" => Focus::CObstacle,
            "robot" => Focus::Robot,
            "obstacle" => Focus::Obstacle,
            _ => Focus::All,
        }
    }

    /// The global alpha for drawing `role` while `self` is focused.
    pub fn alpha(self, role: Focus) -> f64 {
        if self == Focus::All || self == role {
            1.0
        } else {
            0.18
        }
    }
}

/// A finite, positive device pixel ratio, at most 4 (anything else counts as 1).
pub fn sane_dpr(dpr: f64) -> f64 {
    if dpr.is_finite() && dpr > 0.0 {
        dpr.min(4.0)
    } else {
        1.0
    }
}

/// An offscreen canvas holding the last uploaded RGBA image, created on first use and resized as needed.
#[derive(Debug, Default)]
pub struct Offscreen {
    canvas: Option<HtmlCanvasElement>,
}

impl Offscreen {
    /// Uploads `w × h` pixels (row-major RGBA u32) and returns the canvas to draw from.
    ///
    /// # Errors
    /// When there is no document or the buffer is shorter than `w × h`.
    pub fn upload(
        &mut self,
        pixels: &[u32],
        w: usize,
        h: usize,
    ) -> Result<HtmlCanvasElement, JsValue> {
        if pixels.len() < w * h || w == 0 || h == 0 {
            return Err("image buffer smaller than its size".into());
        }
        let canvas = match &self.canvas {
            Some(c) if c.width() as usize == w && c.height() as usize == h => c.clone(),
            _ => {
                let doc = web_sys::window()
                    .and_then(|win| win.document())
                    .ok_or("no document")?;
                let c: HtmlCanvasElement = doc.create_element("canvas")?.dyn_into()?;
                c.set_width(w as u32);
                c.set_height(h as u32);
                self.canvas = Some(c.clone());
                c
            }
        };
        let ctx: CanvasRenderingContext2d = canvas
            .get_context("2d")?
            .ok_or("no 2d context")?
            .dyn_into()?;
        let bytes: &[u8] = bytemuck::cast_slice(&pixels[..w * h]);
        let img = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
            wasm_bindgen::Clamped(bytes),
            w as u32,
            h as u32,
        )?;
        ctx.put_image_data(&img, 0.0, 0.0)?;
        Ok(canvas)
    }
}
