//! The widgets' attribute checks for the Python package (`python/`): `cspace_widgets` sends an attribute to the
//! notebook's element only after [`check`] accepted it, and raises the message otherwise. The check runs the
//! element's own handle (the code the page runs as wasm, built here natively), so the message is the one the
//! widget's error box would show, and a refused value changes nothing.
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use cspace_wasm::registry::{self, Handle};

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

/// Whether the element `tag`, holding the attributes `current` (a JSON list of `[name, text]` pairs, in the
/// element's order, each already accepted), accepts `name` set to `value` (`None`: the attribute removed), as
/// `attributeChangedCallback` does on a mounted element.
///
/// # Errors
/// The widget's message: what is wrong and what is accepted.
pub fn check(tag: &str, current: &str, name: &str, value: Option<&str>) -> Result<(), String> {
    let current: Vec<(String, String)> = serde_json::from_str(current).map_err(|e| {
        format!("the current attributes are not a JSON list of [name, text] pairs: {e}")
    })?;
    let mut h = handle(tag)?;
    for (n, text) in &current {
        // Each was accepted when it was set; a value another one made invalid is the element's business too.
        let _ = h.set(n, Some(text));
    }
    h.set(name, value)
}

/// Text from a C string; `None` for a null pointer.
///
/// # Safety
/// `p` is null or a NUL-terminated string that lives for the call.
unsafe fn text<'a>(p: *const c_char) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    CStr::from_ptr(p)
        .to_str()
        .map(Some)
        .map_err(|_| "the text is not UTF-8".to_string())
}

/// The C ABI of [`check`] (ctypes): writes the message, NUL-terminated and cut to `cap` bytes, into `out` and
/// returns its full length in bytes; 0 when the value is accepted. `value` null removes the attribute.
///
/// # Safety
/// `tag`, `current` and `name` are NUL-terminated strings, `value` is one or null, and `out` holds `cap` bytes.
#[no_mangle]
pub unsafe extern "C" fn cspace_check(
    tag: *const c_char,
    current: *const c_char,
    name: *const c_char,
    value: *const c_char,
    out: *mut u8,
    cap: usize,
) -> usize {
    let run = || -> Result<(), String> {
        let need = |p| text(p)?.ok_or_else(|| "a null argument".to_string());
        check(need(tag)?, need(current)?, need(name)?, text(value)?)
    };
    let message = match catch_unwind(AssertUnwindSafe(run)) {
        Ok(Ok(())) => return 0,
        Ok(Err(m)) => m,
        Err(_) => "the check failed inside the widget (a bug; please report it)".to_string(),
    };
    if cap > 0 && !out.is_null() {
        let n = message.len().min(cap - 1);
        std::ptr::copy_nonoverlapping(message.as_ptr(), out, n);
        *out.add(n) = 0;
    }
    message.len().max(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_scene_is_refused_with_the_scene_formats_message_and_a_good_one_accepted() {
        let bad = check("cspace-morph", "[]", "scene", Some("{\"arm\": 3}")).unwrap_err();
        let core = cspace::Scene::from_json("{\"arm\": 3}")
            .unwrap_err()
            .to_string();
        assert_eq!(bad, core);
        let good = cspace::presets::scene("micro").unwrap().to_json();
        assert_eq!(check("cspace-morph", "[]", "scene", Some(&good)), Ok(()));
    }

    #[test]
    fn the_current_attributes_apply_first() {
        // `at` exists only with the contacts_f7 pair: refused on the default Studio, accepted after the preset.
        assert!(check("minkowski-studio", "[]", "at", Some("qa")).is_err());
        let current = r#"[["preset", "contacts_f7"]]"#;
        assert_eq!(check("minkowski-studio", current, "at", Some("qa")), Ok(()));
    }

    #[test]
    fn every_tag_has_a_handle_and_an_unknown_one_says_which_exist() {
        for tag in registry::tags() {
            assert!(handle(tag).is_ok(), "{tag}");
        }
        let e = check("cspace-nothing", "[]", "x", None).unwrap_err();
        assert!(
            e.contains("cspace-morph") && e.contains("heading-planner"),
            "{e}"
        );
    }

    #[test]
    fn the_c_abi_writes_the_message_cut_to_the_buffer() {
        let s = |t: &str| std::ffi::CString::new(t).unwrap();
        let (tag, cur, name, value) = (s("disc-doorway"), s("[]"), s("radius"), s("9"));
        let mut out = [0u8; 16];
        let n = unsafe {
            cspace_check(
                tag.as_ptr(),
                cur.as_ptr(),
                name.as_ptr(),
                value.as_ptr(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        let full = check("disc-doorway", "[]", "radius", Some("9")).unwrap_err();
        assert_eq!(n, full.len());
        assert_eq!(&out[..15], &full.as_bytes()[..15]);
        assert_eq!(out[15], 0);
        let ok = s("0.2");
        let n = unsafe {
            cspace_check(
                tag.as_ptr(),
                cur.as_ptr(),
                name.as_ptr(),
                ok.as_ptr(),
                out.as_mut_ptr(),
                16,
            )
        };
        assert_eq!(n, 0);
    }
}
