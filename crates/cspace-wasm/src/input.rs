//! The one family of parsers for attribute text: numbers, pairs, vertex lists and boolean attributes. Each says
//! what is wrong and what is accepted.

/// A finite number, or `None` (empty text counts as no number).
pub fn number(s: &str) -> Option<f64> {
    let t = s.trim();
    if t.is_empty() {
        return None;
    }
    t.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// A JSON pair of finite numbers, `[a, b]`, each read exactly as Rust (and JavaScript) read a number.
pub fn pair(s: &str) -> Option<[f64; 2]> {
    pair_items(s.trim().strip_prefix('[')?.strip_suffix(']')?)
}

/// A JSON list of `[x, y]` vertices, every number read exactly as Rust (and JavaScript) read it.
///
/// # Errors
/// Invalid JSON or another shape, with an example of the accepted one.
pub fn vertices(what: &str, s: &str) -> Result<Vec<[f64; 2]>, String> {
    if let Some(v) = exact_pairs(s) {
        return Ok(v);
    }
    match serde_json::from_str::<serde::de::IgnoredAny>(s) {
        Ok(_) => Err(format!("{what} must be a list of [x, y] number pairs, e.g. [[0,0],[0.2,0],[0,0.2]]")),
        Err(e) => Err(format!(
            "{what} is not valid JSON ({e}); give a list of [x, y] vertices, e.g. [[0,0],[0.2,0],[0,0.2]]"
        )),
    }
}

/// `[[x, y], …]` with finite numbers (JSON's number syntax is a subset of Rust's float syntax), or `None`.
fn exact_pairs(s: &str) -> Option<Vec<[f64; 2]>> {
    let inner = s.trim().strip_prefix('[')?.strip_suffix(']')?.trim();
    if inner.is_empty() {
        return Some(Vec::new());
    }
    let mut out = Vec::new();
    let mut rest = inner;
    loop {
        let open = rest.strip_prefix('[')?;
        let close = open.find(']')?;
        let p = pair_items(&open[..close])?;
        out.push(p);
        rest = open[close + 1..].trim_start();
        if rest.is_empty() {
            return Some(out);
        }
        rest = rest.strip_prefix(',')?.trim_start();
    }
}

/// "a, b" as two JSON numbers.
fn pair_items(s: &str) -> Option<[f64; 2]> {
    let (a, b) = s.split_once(',')?;
    Some([json_number(a)?, json_number(b)?])
}

/// A number as JSON writes it (no leading +), finite.
fn json_number(t: &str) -> Option<f64> {
    let t = t.trim();
    let ok = t
        .bytes()
        .all(|c| c.is_ascii_digit() || b"+-.eE".contains(&c))
        && !t.starts_with('+');
    ok.then(|| number(t)).flatten()
}

/// A JSON list of exactly N finite numbers, `[a, b, …]`.
pub fn list<const N: usize>(s: &str) -> Option<[f64; N]> {
    let items: Vec<&str> = s
        .trim()
        .strip_prefix('[')?
        .strip_suffix(']')?
        .split(',')
        .collect();
    if items.len() != N {
        return None;
    }
    let mut out = [0.0; N];
    for (o, t) in out.iter_mut().zip(items) {
        *o = json_number(t)?;
    }
    Some(out)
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

/// `{"name": [x, y], …}`: obstacle centres by name, as the `centres` property takes them (all or nothing: any bad
/// entry refuses the whole text). Returns (obstacle index, centre) pairs.
///
/// # Errors
/// Invalid JSON, a name the scene does not have, or a centre that is not a pair of finite numbers.
pub fn centres(text: &str, names: &[&str]) -> Result<Vec<(usize, [f64; 2])>, String> {
    let bad = || {
        format!(
            "centres \"{text}\" is not accepted; give {{\"name\": [x, y], …}} in metres for obstacles among: {}",
            names.join(", ")
        )
    };
    let v: serde_json::Value = serde_json::from_str(text).map_err(|_| bad())?;
    let obj = v.as_object().ok_or_else(bad)?;
    let mut moves = Vec::new();
    for (name, at) in obj {
        let k = names.iter().position(|n| n == name).ok_or_else(|| {
            format!(
                "centres: no obstacle is called \"{name}\"; the scene has: {}",
                names.join(", ")
            )
        })?;
        let xy = at
            .as_array()
            .filter(|a| a.len() == 2)
            .and_then(|a| Some([a[0].as_f64()?, a[1].as_f64()?]))
            .filter(|p| p.iter().all(|c| c.is_finite()))
            .ok_or_else(bad)?;
        moves.push((k, xy));
    }
    Ok(moves)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parsers_accept_what_they_say_and_nothing_else() {
        assert_eq!(
            (number(" 45 "), number("NaN"), number("")),
            (Some(45.0), None, None)
        );
        assert_eq!(
            (pair("[1, 0.8]"), pair("[1]"), pair("[1,2,3]")),
            (Some([1.0, 0.8]), None, None)
        );
        let ok = vertices("robot", " [ [0.1, -2e-3] , [1e2,0] ] ").unwrap();
        assert_eq!(ok, vec![[0.1, -0.002], [100.0, 0.0]]);
        assert_eq!(vertices("robot", "[]").unwrap(), Vec::<[f64; 2]>::new());
        let refusals = [
            ("{", "not valid JSON"),
            ("[[0,0],[1,0],[NaN,1]]", "not valid JSON"),
            ("[1,2]", "number pairs"),
            ("[[\"a\",\"b\"],[1,0],[0,1]]", "number pairs"),
            ("[[1,2,3]]", "number pairs"),
        ];
        for (text, words) in refusals {
            let e = vertices("robot", text).unwrap_err();
            assert!(e.contains(words) && e.starts_with("robot"), "{text}: {e}");
        }
        assert_eq!(flag("transpose", Some("")), Ok(true));
        assert_eq!(flag("transpose", Some("False")), Ok(false));
        assert!(flag("transpose", Some("yes")).is_err());
    }
}
