//! Parameter paths into a robot description: `serial.arm.joints.theta2.a`,
//! `parallel.wrist.chains.leg.attach[0]`, `mounts.wrist.xyz[2]`.
//!
//! The description is edited as a tree (the YAML read as a generic value), so a path can name
//! any number of the file. A segment is a key of a mapping, optionally followed by `[k]`
//! (the k-th element of a list); in a list of named entries (parts, joints, chains, mounts) a
//! segment selects the entry whose `name` (or, for a mount, `part`) it is. The last key of a
//! path may be missing from its mapping (a DH field left at 0): setting it writes it.

use serde_json::Value;

/// One step of a path.
#[derive(Clone, Debug, PartialEq)]
enum Step {
    /// A key of a mapping, or the name of an entry of a list.
    Key(String),
    /// An element of a list.
    Index(usize),
}

/// A parsed parameter path.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamPath {
    text: String,
    steps: Vec<Step>,
}

impl ParamPath {
    /// Parses `a.b[2].c`.
    ///
    /// # Errors
    /// A message saying what is wrong with the path's syntax.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut steps = Vec::new();
        for segment in text.split('.') {
            let (key, mut rest) = match segment.find('[') {
                Some(i) => (&segment[..i], &segment[i..]),
                None => (segment, ""),
            };
            if key.is_empty() {
                return Err(format!("`{text}` has an empty segment"));
            }
            steps.push(Step::Key(key.to_string()));
            while let Some(inner) = rest.strip_prefix('[') {
                let Some(close) = inner.find(']') else {
                    return Err(format!("`{text}`: `[` without `]`"));
                };
                let index = inner[..close]
                    .trim()
                    .parse::<usize>()
                    .map_err(|_| format!("`{text}`: `[{}]` is not an index", &inner[..close]))?;
                steps.push(Step::Index(index));
                rest = &inner[close + 1..];
            }
            if !rest.is_empty() {
                return Err(format!("`{text}`: unexpected `{rest}`"));
            }
        }
        Ok(Self {
            text: text.to_string(),
            steps,
        })
    }

    /// The path as written.
    #[must_use]
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// Sets the number the path names in `tree` to `value`.
    ///
    /// # Errors
    /// A message naming the first segment that does not resolve, and what is there instead.
    pub fn set(&self, tree: &mut Value, value: f64) -> Result<(), String> {
        let number = serde_json::Number::from_f64(value)
            .ok_or_else(|| format!("`{}`: {value} is not a finite number", self.text))?;
        let (last, init) = self.steps.split_last().expect("a parsed path has a step");
        let mut node = tree;
        let mut walked = String::new();
        for step in init {
            node = self.descend(node, step, &walked)?;
            push_step(&mut walked, step);
        }
        match (last, node) {
            (Step::Key(k), Value::Object(map)) => {
                match map.get(k) {
                    None | Some(Value::Number(_) | Value::String(_)) => {}
                    Some(other) => {
                        return Err(format!(
                            "`{}` names {}, not a number",
                            self.text,
                            kind(other)
                        ));
                    }
                }
                map.insert(k.clone(), Value::Number(number));
                Ok(())
            }
            (Step::Index(i), Value::Array(list)) => match list.get_mut(*i) {
                Some(slot @ (Value::Number(_) | Value::String(_))) => {
                    *slot = Value::Number(number);
                    Ok(())
                }
                Some(other) => Err(format!(
                    "`{}` names {}, not a number",
                    self.text,
                    kind(other)
                )),
                None => Err(format!(
                    "`{}`: `{walked}` has {} elements, no [{i}]",
                    self.text,
                    list.len()
                )),
            },
            (_, other) => Err(format!("`{}`: `{walked}` is {}", self.text, kind(other))),
        }
    }

    /// The number the path names in `tree`, in SI units (`90deg` read as radians); `None`
    /// when the path does not resolve, names no number, or names a field the file leaves out.
    #[must_use]
    pub fn get(&self, tree: &Value) -> Option<f64> {
        let mut copy = tree.clone();
        let mut node = &mut copy;
        let mut walked = String::new();
        for step in &self.steps {
            node = self.descend(node, step, &walked).ok()?;
            push_step(&mut walked, step);
        }
        match node {
            Value::Number(n) => n.as_f64(),
            Value::String(s) => crate::description::Quantity::parse(s).map(|q| q.si()),
            _ => None,
        }
    }

    fn descend<'v>(
        &self,
        node: &'v mut Value,
        step: &Step,
        walked: &str,
    ) -> Result<&'v mut Value, String> {
        let here = if walked.is_empty() {
            "the file"
        } else {
            walked
        };
        match (step, node) {
            (Step::Key(k), Value::Object(map)) => {
                let keys: Vec<String> = map.keys().cloned().collect();
                map.get_mut(k).ok_or_else(|| {
                    format!(
                        "`{}`: no `{k}` in {here} (it has {})",
                        self.text,
                        keys.join(", ")
                    )
                })
            }
            (Step::Key(k), Value::Array(list)) => {
                let names: Vec<String> = list.iter().filter_map(entry_name).collect();
                list.iter_mut()
                    .find(|e| entry_name(e).as_deref() == Some(k.as_str()))
                    .ok_or_else(|| {
                        format!(
                            "`{}`: no entry named `{k}` in {here} (its entries: {})",
                            self.text,
                            names.join(", ")
                        )
                    })
            }
            (Step::Index(i), Value::Array(list)) => {
                let n = list.len();
                list.get_mut(*i)
                    .ok_or_else(|| format!("`{}`: {here} has {n} elements, no [{i}]", self.text))
            }
            (_, other) => Err(format!("`{}`: {here} is {}", self.text, kind(other))),
        }
    }
}

fn push_step(walked: &mut String, step: &Step) {
    match step {
        Step::Key(k) if walked.is_empty() => walked.push_str(k),
        Step::Key(k) => {
            walked.push('.');
            walked.push_str(k);
        }
        Step::Index(i) => walked.push_str(&format!("[{i}]")),
    }
}

/// The name an entry of a list goes by: its `name`, or a mount's `part`.
fn entry_name(v: &Value) -> Option<String> {
    let map = v.as_object()?;
    map.get("name")
        .or_else(|| map.get("part"))
        .and_then(Value::as_str)
        .map(str::to_string)
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "empty",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "a mapping",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree() -> Value {
        serde_json::json!({
            "serial": [{"name": "arm", "joints": [{"name": "t1", "a": 0.5}, {"name": "t2", "alpha": "90deg"}]}],
            "mounts": [{"part": "wrist", "xyz": [0, 0, 0.1]}]
        })
    }

    #[test]
    fn paths_select_named_entries_keys_and_indices() {
        let mut t = tree();
        ParamPath::parse("serial.arm.joints.t1.a")
            .unwrap()
            .set(&mut t, 0.7)
            .unwrap();
        ParamPath::parse("serial.arm.joints.t2.d")
            .unwrap()
            .set(&mut t, 0.2)
            .unwrap();
        ParamPath::parse("serial.arm.joints.t2.alpha")
            .unwrap()
            .set(&mut t, 1.0)
            .unwrap();
        ParamPath::parse("mounts.wrist.xyz[2]")
            .unwrap()
            .set(&mut t, 0.3)
            .unwrap();
        assert_eq!(t["serial"][0]["joints"][0]["a"], 0.7);
        assert_eq!(t["serial"][0]["joints"][1]["d"], 0.2);
        assert_eq!(t["serial"][0]["joints"][1]["alpha"], 1.0);
        assert_eq!(t["mounts"][0]["xyz"][2], 0.3);
        let get = |p: &str| ParamPath::parse(p).unwrap().get(&tree());
        assert_eq!(get("serial.arm.joints.t1.a"), Some(0.5));
        assert_eq!(get("serial.arm.joints.t2.alpha"), Some(90f64.to_radians()));
        assert_eq!(get("mounts.wrist.xyz[2]"), Some(0.1));
        assert_eq!(get("serial.arm.joints.t2.d"), None);
    }

    #[test]
    fn a_wrong_path_says_what_is_there() {
        let mut t = tree();
        let e = ParamPath::parse("serial.arm.joints.t3.a")
            .unwrap()
            .set(&mut t, 1.0)
            .unwrap_err();
        assert!(
            e.contains("no entry named `t3`") && e.contains("t1, t2"),
            "{e}"
        );
        let e = ParamPath::parse("serial.arm.joints")
            .unwrap()
            .set(&mut t, 1.0)
            .unwrap_err();
        assert!(e.contains("a list, not a number"), "{e}");
        let e = ParamPath::parse("mounts.wrist.xyz[5]")
            .unwrap()
            .set(&mut t, 1.0)
            .unwrap_err();
        assert!(e.contains("3 elements, no [5]"), "{e}");
        assert!(ParamPath::parse("serial..a").is_err());
        assert!(ParamPath::parse("xyz[a]").is_err());
    }
}
