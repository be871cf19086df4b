//! The Studio's steppers: star steps, stack slices and GJK iterations, and the stack view's rotation.
use cspace::math::deg;

use super::model::{Mode, StudioModel, SLICES};

impl StudioModel {
    /// The stepper of the current mode: (value, min, max). Star: steps done 0…n_R+n_W; stack: slice 0…23;
    /// GJK: iteration 1…iterations.
    pub fn stepper(&self) -> (usize, usize, usize) {
        match self.mode {
            Mode::Star => (self.step, 0, self.steps()),
            Mode::Stack => (self.slice_index(), 0, SLICES - 1),
            Mode::Gjk => (self.gjk_shown, 1.min(self.trace.len()), self.trace.len()),
        }
    }

    /// Set the current mode's stepper (clamped). True when it changed.
    pub fn set_step(&mut self, k: usize) -> bool {
        let (now, lo, hi) = self.stepper();
        let k = k.clamp(lo, hi);
        if k == now && (self.mode != Mode::Stack || self.on_slice()) {
            return false;
        }
        match self.mode {
            Mode::Star => self.step = k,
            Mode::Gjk => self.gjk_shown = k,
            Mode::Stack => {
                let d = -180.0 + 360.0 * k as f64 / SLICES as f64;
                let _ = self.set_theta_deg(d);
            }
        }
        true
    }

    /// One step forward (the stack wraps around θ; the others stop at their end).
    pub fn step_forward(&mut self) -> bool {
        let (now, _, hi) = self.stepper();
        match self.mode {
            Mode::Stack => {
                let k = if self.on_slice() || self.above_slice(now) {
                    (now + 1) % SLICES
                } else {
                    now
                };
                self.set_step(k)
            }
            _ => now < hi && self.set_step(now + 1),
        }
    }

    /// One step back.
    pub fn step_back(&mut self) -> bool {
        let (now, lo, _) = self.stepper();
        match self.mode {
            Mode::Stack => {
                let k = if self.on_slice() || !self.above_slice(now) {
                    (now + SLICES - 1) % SLICES
                } else {
                    now
                };
                self.set_step(k)
            }
            _ => now > lo && self.set_step(now - 1),
        }
    }

    /// Whether the stepper stands at its end (the element's play loop restarts from the beginning).
    pub fn at_end(&self) -> bool {
        let (now, _, hi) = self.stepper();
        self.mode != Mode::Stack && now >= hi
    }

    fn slice_theta(&self, k: usize) -> f64 {
        -180.0 + 360.0 * k as f64 / SLICES as f64
    }

    /// Whether the heading lies above (counterclockwise of) slice k, the angles compared around the circle.
    fn above_slice(&self, k: usize) -> bool {
        let d = self.theta_deg - self.slice_theta(k);
        let d = d - 360.0 * ((d + 180.0) / 360.0).floor();
        d > 0.0
    }

    /// The stack slice nearest the heading.
    pub fn slice_index(&self) -> usize {
        let f = (self.theta_deg + 180.0) / (360.0 / SLICES as f64);
        (f.round() as i64).rem_euclid(SLICES as i64) as usize
    }

    pub fn on_slice(&self) -> bool {
        let k = self.slice_index();
        let d = self.theta_deg - self.slice_theta(k);
        d.abs() < 1e-9 || (d.abs() - 360.0).abs() < 1e-9
    }

    /// The stack view's rotation about the θ axis, degrees (wrapped).
    pub fn set_yaw_deg(&mut self, d: f64) -> bool {
        if !d.is_finite() {
            return false;
        }
        let d = d - 360.0 * ((d + 180.0) / 360.0).floor();
        let changed = d != self.yaw_deg;
        self.yaw_deg = d;
        changed
    }

    /// The stack view's elevation, degrees, 5…85.
    pub fn set_elevation_deg(&mut self, d: f64) -> bool {
        if !d.is_finite() {
            return false;
        }
        let d = d.clamp(5.0, 85.0);
        let changed = d != self.elevation_deg;
        self.elevation_deg = d;
        changed
    }

    pub fn yaw_deg(&self) -> f64 {
        self.yaw_deg
    }
    pub fn elevation_deg(&self) -> f64 {
        self.elevation_deg
    }

    /// Whether the heading sits exactly on the stack slice at θ (radians).
    pub fn on_slice_at(&self, t: f64) -> bool {
        (deg(t) - self.theta_deg).abs() < 1e-9
    }
}
