//! The one family of parsers for attribute text: numbers, pairs, vertex lists and boolean attributes. Each says
//! what is wrong and what is accepted.
use serde::Deserialize;

/// A finite number, or `None` (empty text counts as no number).
pub fn number(s: &str) -> Option<f64> {
    let t = s.trim();
    if t.is_empty() {
        return None;
    }
    t.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// A JSON pair of finite numbers, `[a, b]`.
pub fn pair(s: &str) -> Option<[f64; 2]> {
    let [a, b]: [f64; 2] = serde_json::from_str(s.trim()).ok()?;
    (a.is_finite() && b.is_finite()).then_some([a, b])
}

/// A JSON list of `[x, y]` vertices.
///
/// # Errors
/// Invalid JSON or another shape, with an example of the accepted one.
pub fn vertices(what: &str, s: &str) -> Result<Vec<[f64; 2]>, String> {
    let v: serde_json::Value = serde_json::from_str(s).map_err(|e| {
        format!("{what} is not valid JSON ({e}); give a list of [x, y] vertices, e.g. [[0,0],[0.2,0],[0,0.2]]")
    })?;
    Vec::<[f64; 2]>::deserialize(v)
        .map_err(|_| format!("{what} must be a list of [x, y] number pairs, e.g. [[0,0],[0.2,0],[0,0.2]]"))
}

/// A boolean attribute: absent or "false" is off; present (empty), "true" or the attribute's own name is on.
///
/// # Errors
/// Any other value.
pub fn flag(name: &str, v: Option<&str>) -> Result<bool, String> {
    match v.map(|s| s.trim().to_ascii_lowercase()) {
        None => Ok(false),
        Some(s) if s.is_empty() || s == "true" || s == name => Ok(true),
        Some(s) if s == "false" => Ok(false),
        Some(_) => Err(format!(
            "{name} \"{}\" is not accepted; it is a boolean attribute: write {name} (or {name}=\"true\" / \"false\")",
            v.unwrap_or_default()
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parsers_accept_what_they_say_and_nothing_else() {
        assert_eq!(number(" 45 "), Some(45.0));
        assert_eq!(number("NaN"), None);
        assert_eq!(number(""), None);
        assert_eq!(pair("[1, 0.8]"), Some([1.0, 0.8]));
        assert_eq!(pair("[1]"), None);
        assert_eq!(pair("[1,2,3]"), None);
        assert!(vertices("robot", "[[0,0],[1,0],[0,1]]").unwrap().len() == 3);
        assert!(vertices("robot", "{").unwrap_err().contains("not valid JSON"));
        assert!(vertices("robot", "[1,2]").unwrap_err().contains("number pairs"));
        assert_eq!(flag("transpose", Some("")), Ok(true));
        assert_eq!(flag("transpose", Some("False")), Ok(false));
        assert!(flag("transpose", Some("yes")).is_err());
    }
}
