//! Planner parameters: the keys a built-in planner takes (`potential:k_rep=2,influence=4`),
//! each with its default and meaning in the [`catalogue`](crate::catalogue), and the resolved
//! [`Settings`] a planner is built from. A planner with no keys takes an empty list.

use std::fmt;
use std::str::FromStr;

/// One key a planner takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// The key, as written after the planner's name (`k_rep`).
    pub key: &'static str,
    /// Its value when the key is not given, as text (`25`).
    pub default: &'static str,
    /// What it sets, with its unit and the values it accepts.
    pub meaning: &'static str,
}

/// A key's value that does not parse or breaks the key's contract.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BadValue {
    /// The key at fault.
    pub key: &'static str,
    /// What is wrong with its value.
    pub problem: String,
}

impl fmt::Display for BadValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.key, self.problem)
    }
}

/// Every key of one planner with its value: the given ones, and the defaults for the rest, in
/// the order the planner documents its keys.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Settings {
    values: Vec<(&'static str, String)>,
}

impl Settings {
    /// Resolves `given` (`key`, `value` pairs) against `keys`. `Err` names a key that `keys`
    /// does not hold (with every key it does) or a key given twice.
    pub fn resolve(keys: &'static [Key], given: &[(String, String)]) -> Result<Settings, String> {
        for (k, (key, _)) in given.iter().enumerate() {
            if !keys.iter().any(|d| d.key == key) {
                return Err(format!("unknown key `{key}` ({})", known_keys(keys)));
            }
            if given[..k].iter().any(|(other, _)| other == key) {
                return Err(format!("key `{key}` is given twice"));
            }
        }
        let values = keys
            .iter()
            .map(|d| {
                let given = given.iter().find(|(key, _)| key == d.key);
                let value = given.map_or(d.default.to_string(), |(_, v)| v.trim().to_string());
                (d.key, value)
            })
            .collect();
        Ok(Settings { values })
    }

    /// The value of `key` parsed as a `T`; `Err` names the key and the text that did not parse.
    /// A key the settings do not hold is a programming error of the planner's entry, reported the
    /// same way.
    pub fn get<T: FromStr>(&self, key: &'static str) -> Result<T, BadValue> {
        let Some((_, text)) = self.values.iter().find(|(k, _)| *k == key) else {
            return Err(BadValue {
                key,
                problem: "not a key of this planner".into(),
            });
        };
        text.parse().map_err(|_| BadValue {
            key,
            problem: format!("`{text}` is not a valid value"),
        })
    }

    /// The resolved settings as `key=value` joined by `,` (empty for a planner without keys).
    pub fn text(&self) -> String {
        let pairs: Vec<String> = self
            .values
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        pairs.join(",")
    }
}

/// "known keys: a, b" or "it takes no keys".
pub fn known_keys(keys: &[Key]) -> String {
    if keys.is_empty() {
        return "it takes no keys".into();
    }
    let names: Vec<&str> = keys.iter().map(|k| k.key).collect();
    format!("known keys: {}", names.join(", "))
}

/// `key`, `value` pairs as a spec gives them.
pub type Given = Vec<(String, String)>;

/// Splits `NAME:key=value,key=value` into the name and its `key`, `value` pairs; a bare `NAME`
/// has none. `Err` for an empty key or a pair without `=`.
pub fn split_spec(spec: &str) -> Result<(&str, Given), String> {
    let Some((name, list)) = spec.split_once(':') else {
        return Ok((spec.trim(), Vec::new()));
    };
    let pairs = list
        .split(',')
        .map(|pair| match pair.split_once('=') {
            Some((k, v)) if !k.trim().is_empty() && !v.trim().is_empty() => {
                Ok((k.trim().to_string(), v.trim().to_string()))
            }
            _ => Err(format!("`{pair}` is not key=value")),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok((name.trim(), pairs))
}

#[cfg(test)]
mod tests {
    use super::*;

    const KEYS: &[Key] = &[
        Key {
            key: "a",
            default: "1",
            meaning: "a number",
        },
        Key {
            key: "b",
            default: "x",
            meaning: "a word",
        },
    ];

    #[test]
    fn defaults_fill_the_keys_not_given() {
        let s = Settings::resolve(KEYS, &[("b".into(), "y".into())]).unwrap();
        assert_eq!(s.text(), "a=1,b=y");
        assert_eq!(s.get::<u32>("a"), Ok(1));
        assert!(s.get::<u32>("b").unwrap_err().to_string().contains("`y`"));
    }

    #[test]
    fn unknown_and_repeated_keys_are_refused() {
        let err = Settings::resolve(KEYS, &[("c".into(), "1".into())]).unwrap_err();
        assert!(err.contains("unknown key `c` (known keys: a, b)"), "{err}");
        let twice = [("a".into(), "1".into()), ("a".into(), "2".into())];
        assert!(Settings::resolve(KEYS, &twice).is_err());
        let none = Settings::resolve(&[], &[("a".into(), "1".into())]).unwrap_err();
        assert!(none.contains("it takes no keys"), "{none}");
    }

    #[test]
    fn specs_split_into_a_name_and_pairs() {
        assert_eq!(split_spec("astar").unwrap(), ("astar", vec![]));
        let (name, pairs) = split_spec("potential: k_rep=2 ,influence=4").unwrap();
        assert_eq!(name, "potential");
        assert_eq!(pairs[0], ("k_rep".to_string(), "2".to_string()));
        assert_eq!(pairs[1], ("influence".to_string(), "4".to_string()));
        assert!(split_spec("potential:k_rep").is_err());
        assert!(split_spec("potential:").is_err());
        assert!(split_spec("potential:=2").is_err());
    }
}
