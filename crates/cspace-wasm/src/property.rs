//! One property table per widget (Lit's `PropertyDeclaration`, in Rust): each property's attribute name, the
//! attribute text of its default, and how a text is applied. A widget's `set()` (its attributes, the permalink, the
//! notebook's check), removal back to the default, the unknown-property message and the `properties()` export
//! all read the same table; `web/interface.js` states the same names and defaults, and a test holds the two
//! equal (`tests/e2e/interface.spec.mjs`).
use serde::{Serialize, Serializer};

use crate::widget::unknown;

/// One property of widget `W`.
pub struct Prop<W> {
    /// The attribute's name (and the key of the permalink state).
    pub name: &'static str,
    /// The attribute text a removed attribute goes back to; `None` when the widget decides (a scene's own value,
    /// or nothing to undo).
    pub default: Option<&'static str>,
    /// Applies an attribute text (trimmed), or `None` for a removed attribute without a default text (with one,
    /// it always receives a text: `v.unwrap_or_default()` reads it). A refused text is an error that says what is
    /// accepted, and the previous state stays.
    pub apply: fn(&mut W, Option<&str>) -> Result<(), String>,
}

/// A table row: `prop("theta", Some("0"), |w, v| …)`.
pub const fn prop<W>(
    name: &'static str,
    default: Option<&'static str>,
    apply: fn(&mut W, Option<&str>) -> Result<(), String>,
) -> Prop<W> {
    Prop {
        name,
        default,
        apply,
    }
}

/// What the `properties()` export lists: a name and its default's attribute text (`null`: the widget's own).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct PropInfo {
    pub name: &'static str,
    pub default: Option<&'static str>,
}

/// Sets property `name` of `w` from its attribute text; `None` (the attribute removed) applies the default.
///
/// # Errors
/// An unknown name (with the known ones), or the property's own refusal.
pub fn set<W>(w: &mut W, table: &[Prop<W>], name: &str, value: Option<&str>) -> Result<(), String> {
    let p = table
        .iter()
        .find(|p| p.name == name)
        .ok_or_else(|| unknown("property", name, &names(table)))?;
    (p.apply)(w, value.map(str::trim).or(p.default))
}

/// The table's names, in the order an element applies them.
pub fn names<W>(table: &[Prop<W>]) -> Vec<&'static str> {
    table.iter().map(|p| p.name).collect()
}

/// The table as the `properties()` export lists it.
pub fn info<W>(table: &[Prop<W>]) -> Vec<PropInfo> {
    table
        .iter()
        .map(|p| PropInfo {
            name: p.name,
            default: p.default,
        })
        .collect()
}

/// The permalink state as JSON text (serde, not hand-formatted).
pub fn json<T: Serialize>(state: &T) -> String {
    // A state of numbers, strings, booleans, lists and parsed scenes always serializes.
    serde_json::to_string(state).unwrap_or_else(|_| String::from("{}"))
}

/// A number in a state as a reader writes it: a whole number without ".0" (`45`, not `45.0`), so a permalink
/// reads as before; a non-finite number as `null`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let x = self.0;
        if x.is_finite() && x == libm::trunc(x) && x.abs() < 9.0e15 {
            // Exact: |x| < 2^53 and whole.
            s.serialize_i64(x as i64)
        } else if x.is_finite() {
            s.serialize_f64(x)
        } else {
            s.serialize_none()
        }
    }
}

/// Numbers as [`Num`]s.
pub fn nums<const N: usize>(xs: [f64; N]) -> [Num; N] {
    xs.map(Num)
}

/// An attribute text as a number; NaN when it is not one (every setter refuses NaN with its own message).
pub fn number(text: &str) -> f64 {
    crate::input::number(text).unwrap_or(f64::NAN)
}

/// Applies a number property's text through `apply`; a text that is not a number is refused with `apply`'s own
/// message for it, the text quoted (`radius "" is not accepted; give …`, never `radius NaN …`).
///
/// # Errors
/// `apply`'s refusal.
pub fn with_number<T>(
    text: &str,
    apply: impl FnOnce(f64) -> Result<T, String>,
) -> Result<T, String> {
    let x = number(text);
    apply(x).map_err(|e| {
        if x.is_nan() {
            let e = e.replacen("NaN", &format!("\"{text}\""), 1);
            match unit_suffix(text) {
                Some(unit) => format!("{e} (write the number alone, without \"{unit}\")"),
                None => e,
            }
        } else {
            e
        }
    })
}

/// The unit a reader wrote after a number ("3cm" → "cm", "30 °" → "°"), if the text is a number and a unit.
fn unit_suffix(text: &str) -> Option<&str> {
    let t = text.trim();
    let split = t.find(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))?;
    let (num, unit) = t.split_at(split);
    let unit = unit.trim();
    (crate::input::number(num).is_some()
        && !unit.is_empty()
        && unit
            .chars()
            .all(|c| c.is_alphabetic() || "°%′″".contains(c)))
    .then_some(unit)
}

/// A scene's JSON text as a value inside a state (`null` if it were not JSON).
pub fn raw(json: &str) -> serde_json::Value {
    serde_json::from_str(json).unwrap_or(serde_json::Value::Null)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 32: "3cm" said "thickness NaN"; now the text is quoted and the unit named.
    #[test]
    fn a_number_with_a_unit_is_refused_naming_the_unit() {
        let refuse = |x: f64| -> Result<(), String> {
            Err(format!(
                "thickness {x} is not accepted; give a link radius between 0 and 0.1 m"
            ))
        };
        let e = with_number("3cm", refuse).unwrap_err();
        assert!(
            e.starts_with("thickness \"3cm\" is not accepted")
                && e.ends_with("(write the number alone, without \"cm\")"),
            "{e}"
        );
        assert!(with_number("30 °", refuse)
            .unwrap_err()
            .contains("without \"°\""));
        assert!(!with_number("abc", refuse).unwrap_err().contains("without"));
        assert!(!with_number("0.5", refuse).unwrap_err().contains("without"));
    }

    #[test]
    fn numbers_read_as_a_reader_writes_them() {
        let text = json(&[
            Num(45.0),
            Num(-0.0),
            Num(0.1),
            Num(-2.5),
            Num(f64::NAN),
            Num(1e300),
        ]);
        assert_eq!(text, "[45,0,0.1,-2.5,null,1e+300]");
    }

    struct Dial(f64);
    const TABLE: &[Prop<Dial>] = &[prop("angle", Some("7"), |d, v| {
        d.0 = v
            .and_then(|t| t.parse().ok())
            .ok_or("angle needs a number")?;
        Ok(())
    })];

    #[test]
    fn removal_applies_the_default_and_unknown_names_list_the_known() {
        let mut d = Dial(0.0);
        set(&mut d, TABLE, "angle", Some(" 3 ")).unwrap();
        assert_eq!(d.0, 3.0);
        set(&mut d, TABLE, "angle", None).unwrap();
        assert_eq!(d.0, 7.0);
        let e = set(&mut d, TABLE, "angel", Some("1")).unwrap_err();
        assert!(e.contains("\"angel\"") && e.contains("angle"), "{e}");
        assert_eq!(
            info(TABLE),
            [PropInfo {
                name: "angle",
                default: Some("7")
            }]
        );
    }

    #[test]
    fn a_text_that_is_not_a_number_is_quoted_in_the_refusal() {
        let refuse = |x: f64| -> Result<(), String> {
            Err(format!("radius {x} is not accepted; give metres, 0 to 0.5"))
        };
        assert_eq!(
            with_number("", refuse).unwrap_err(),
            "radius \"\" is not accepted; give metres, 0 to 0.5"
        );
        assert_eq!(
            with_number("0.9", refuse).unwrap_err(),
            "radius 0.9 is not accepted; give metres, 0 to 0.5"
        );
        assert_eq!(with_number("2", |x| Ok::<f64, String>(x * 2.0)), Ok(4.0));
    }
}
