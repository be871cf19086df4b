//! (in progress: see the issue)
