//! Work too long for a frame (issue 34.2), done in a Worker on the same wasm. A widget that has such work (the T³
//! raster at 1°, a costly Workbench raster) keeps showing its state and says what it waits for ([`crate::widget::Widget::job`]); the element
//! posts the job's input to a Worker, which calls [`run`] and sends the bytes back to
//! [`crate::widget::Widget::finish_job`]. Where no Worker can start (a page that forbids them, a notebook's inlined
//! module), the element runs [`run`] itself and the work blocks a frame, as it did before.
use serde::Serialize;

/// What a widget hands to a Worker: its number (each new one supersedes the one before), the kind of work for
/// [`run`], what it computes in words, and its input (JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Job {
    pub seq: u32,
    pub kind: &'static str,
    pub what: String,
    pub input: String,
}

/// Every kind of job [`run`] does.
pub const KINDS: [&str; 2] = [crate::slices::model::JOB_KIND, crate::morph::job::JOB_KIND];

/// Runs a job of `kind` on `input`, calling `progress(done, total)` as it goes; the result as bytes.
///
/// # Errors
/// An unknown kind, or an input that is not that kind's (the message says which field).
pub fn run(
    kind: &str,
    input: &str,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<u8>, String> {
    match kind {
        crate::slices::model::JOB_KIND => crate::slices::model::run_job(input, progress),
        crate::morph::job::JOB_KIND => crate::morph::job::run_job(input, progress),
        _ => Err(crate::widget::unknown("job", kind, &KINDS)),
    }
}
