//! The attribute check of the Python package (`python/`): `cspace_widgets` sends an attribute to the notebook's
//! element only after [`check`] accepted it, and raises the message otherwise. It runs the element's own handle, so
//! the message is the one the widget's error box would show, and a refused value changes nothing.
//!
//! The package runs it in the widgets' own wasm (the file the page loads), through the plain exports below: with
//! `wasmtime` on CPython, with the browser's `WebAssembly` in Pyodide. They take and give bytes in the module's
//! memory and call nothing of JavaScript's, so any WebAssembly runtime can call them with the wasm-bindgen imports
//! left as traps. That keeps the wheel free of platform code (issue 32.3).
use std::cell::RefCell;

use serde::Deserialize;

use crate::registry::{self, Handle};

/// A handle as the element creates it, before its attributes (`createHandle` in web/*.js): the registry's entry
/// for the tag, on the preset a bare element opens.
fn handle(tag: &str) -> Result<Box<dyn Handle>, String> {
    let entry = registry::by_tag(tag).ok_or_else(|| {
        format!(
            "unknown element \"{tag}\"; one of {}",
            registry::tags().join(", ")
        )
    })?;
    (entry.open)(entry.preset)
}

/// Whether the element `tag`, holding the attributes `current` (`(name, text)` pairs in the element's order, each
/// already accepted), accepts `name` set to `value` (`None`: the attribute removed), as `attributeChangedCallback`
/// does on a mounted element.
///
/// # Errors
/// The widget's message: what is wrong and what is accepted.
pub fn check(
    tag: &str,
    current: &[(String, String)],
    name: &str,
    value: Option<&str>,
) -> Result<(), String> {
    let mut h = handle(tag)?;
    for (n, text) in current {
        // Each was accepted when it was set; a value another one made invalid is the element's business too.
        let _ = h.set(n, Some(text));
    }
    h.set(name, value)
}

/// One question to [`check`], as the package writes it: `{"tag", "current": [[name, text], …], "name", "value"}`.
#[derive(Deserialize)]
struct Question {
    tag: String,
    current: Vec<(String, String)>,
    name: String,
    value: Option<String>,
}

/// [`check`] of a question in JSON.
///
/// # Errors
/// The widget's message, or what is wrong with the question.
pub fn check_json(question: &str) -> Result<(), String> {
    let q: Question = serde_json::from_str(question).map_err(|e| {
        format!("the check's question is not {{\"tag\", \"current\", \"name\", \"value\"}}: {e}")
    })?;
    check(&q.tag, &q.current, &q.name, q.value.as_deref())
}

thread_local! {
    /// The last refusal's message, read through [`cspace_check_message`].
    static MESSAGE: RefCell<String> = const { RefCell::new(String::new()) };
}

/// `len` bytes of the module's memory for a question; the caller frees them with [`cspace_check_free`].
#[no_mangle]
pub extern "C" fn cspace_check_alloc(len: usize) -> *mut u8 {
    let mut bytes = Vec::<u8>::with_capacity(len.max(1));
    let p = bytes.as_mut_ptr();
    std::mem::forget(bytes);
    p
}

/// Frees what [`cspace_check_alloc`] gave.
///
/// # Safety
/// `p` and `len` are what one call of [`cspace_check_alloc`] took and gave, not freed before.
#[no_mangle]
pub unsafe extern "C" fn cspace_check_free(p: *mut u8, len: usize) {
    drop(Vec::from_raw_parts(p, 0, len.max(1)));
}

/// [`check_json`] of the UTF-8 question at `p`: 0 when the value is accepted, otherwise the message's length in
/// bytes, the message then at [`cspace_check_message`] until the next call.
///
/// # Safety
/// `p` holds `len` initialised bytes.
#[no_mangle]
pub unsafe extern "C" fn cspace_check(p: *const u8, len: usize) -> usize {
    let question = std::slice::from_raw_parts(p, len);
    let outcome = std::str::from_utf8(question)
        .map_err(|_| "the check's question is not UTF-8".to_string())
        .and_then(check_json);
    let message = match outcome {
        Ok(()) => String::new(),
        Err(m) if m.is_empty() => "refused".to_string(),
        Err(m) => m,
    };
    let n = message.len();
    MESSAGE.with(|m| *m.borrow_mut() = message);
    n
}

/// Where the last refusal's message starts (its length is what [`cspace_check`] returned).
#[no_mangle]
pub extern "C" fn cspace_check_message() -> *const u8 {
    MESSAGE.with(|m| m.borrow().as_ptr())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ask(
        tag: &str,
        current: &[(&str, &str)],
        name: &str,
        value: Option<&str>,
    ) -> Result<(), String> {
        let current: Vec<_> = current
            .iter()
            .map(|&(n, t)| (n.to_string(), t.to_string()))
            .collect();
        check(tag, &current, name, value)
    }

    #[test]
    fn a_bad_scene_is_refused_with_the_scene_formats_message_and_a_good_one_accepted() {
        let bad = ask("cspace-morph", &[], "scene", Some("{\"arm\": 3}")).unwrap_err();
        let core = cspace::Scene::from_json("{\"arm\": 3}")
            .unwrap_err()
            .to_string();
        assert_eq!(bad, core);
        let good = cspace::presets::scene("micro").unwrap().to_json();
        assert_eq!(ask("cspace-morph", &[], "scene", Some(&good)), Ok(()));
    }

    #[test]
    fn the_current_attributes_apply_first() {
        // `at` exists only with the contacts_f7 pair: refused on the default Studio, accepted after the preset.
        assert!(ask("minkowski-studio", &[], "at", Some("qa")).is_err());
        let current = [("preset", "contacts_f7")];
        assert_eq!(ask("minkowski-studio", &current, "at", Some("qa")), Ok(()));
    }

    #[test]
    fn every_tag_has_a_handle_and_an_unknown_one_says_which_exist() {
        for tag in registry::tags() {
            assert!(handle(tag).is_ok(), "{tag}");
        }
        let e = ask("cspace-nothing", &[], "x", None).unwrap_err();
        assert!(
            e.contains("cspace-morph") && e.contains("heading-planner"),
            "{e}"
        );
    }

    /// The exports as a runtime calls them: bytes in, a length out, the message read at the pointer.
    fn through_the_exports(question: &str) -> String {
        let p = cspace_check_alloc(question.len());
        unsafe {
            std::ptr::copy_nonoverlapping(question.as_ptr(), p, question.len());
            let n = cspace_check(p, question.len());
            cspace_check_free(p, question.len());
            let m = std::slice::from_raw_parts(cspace_check_message(), n);
            String::from_utf8(m.to_vec()).unwrap()
        }
    }

    #[test]
    fn the_exports_answer_a_question_in_json() {
        let q = r#"{"tag": "disc-doorway", "current": [], "name": "radius", "value": "9"}"#;
        let full = ask("disc-doorway", &[], "radius", Some("9")).unwrap_err();
        assert_eq!(through_the_exports(q), full);
        let ok = r#"{"tag": "disc-doorway", "current": [], "name": "radius", "value": "0.2"}"#;
        assert_eq!(through_the_exports(ok), "");
        let removed = r#"{"tag": "disc-doorway", "current": [["radius", "0.2"]], "name": "radius", "value": null}"#;
        assert_eq!(through_the_exports(removed), "");
        assert!(through_the_exports("{\"tag\": 1}").starts_with("the check's question is not"));
    }
}
