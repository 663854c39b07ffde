//! A YAML document as a tree the fuzzer can mutate, and its block and flow renderings.
//!
//! Scalars and keys keep their text exactly as it will be written (`90deg`, `.nan`, `"a b"`),
//! so a mutation can put any text there, including text no serializer would produce.

use serde_json::Value;

/// A YAML node: the structure of a description, with scalars as raw text.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// A mapping, in order (duplicate keys allowed: the fuzzer makes them on purpose).
    Map(Vec<(String, Node)>),
    /// A sequence.
    Seq(Vec<Node>),
    /// A scalar, as written.
    Scalar(String),
}

impl Node {
    /// The tree of a parsed document (numbers and words stay plain, other strings quoted).
    pub fn from_json(v: &Value) -> Self {
        match v {
            Value::Null => Self::Scalar("~".into()),
            Value::Bool(b) => Self::Scalar(b.to_string()),
            Value::Number(n) => Self::Scalar(n.to_string()),
            Value::String(s) => Self::Scalar(plain_or_quoted(s)),
            Value::Array(items) => Self::Seq(items.iter().map(Self::from_json).collect()),
            Value::Object(map) => Self::Map(
                map.iter()
                    .map(|(k, v)| (plain_or_quoted(k), Self::from_json(v)))
                    .collect(),
            ),
        }
    }

    /// The number of nodes (pre-order), for choosing one by index.
    pub fn count(&self) -> usize {
        1 + match self {
            Self::Map(entries) => entries.iter().map(|(_, v)| v.count()).sum(),
            Self::Seq(items) => items.iter().map(Self::count).sum(),
            Self::Scalar(_) => 0,
        }
    }

    /// The `n`-th node in pre-order (`n < count()`).
    pub fn nth_mut(&mut self, n: usize) -> &mut Self {
        if n == 0 {
            return self;
        }
        let mut n = n - 1;
        let children: Vec<&mut Self> = match self {
            Self::Map(entries) => entries.iter_mut().map(|(_, v)| v).collect(),
            Self::Seq(items) => items.iter_mut().collect(),
            Self::Scalar(_) => Vec::new(),
        };
        for child in children {
            let c = child.count();
            if n < c {
                return child.nth_mut(n);
            }
            n -= c;
        }
        unreachable!("node index out of range")
    }

    /// The indices (pre-order) of the mappings of the tree.
    pub fn map_indices(&self) -> Vec<usize> {
        let mut out = Vec::new();
        let mut index = 0;
        self.collect_maps(&mut index, &mut out);
        out
    }

    fn collect_maps(&self, index: &mut usize, out: &mut Vec<usize>) {
        if matches!(self, Self::Map(_)) {
            out.push(*index);
        }
        *index += 1;
        match self {
            Self::Map(entries) => entries.iter().for_each(|(_, v)| v.collect_maps(index, out)),
            Self::Seq(items) => items.iter().for_each(|v| v.collect_maps(index, out)),
            Self::Scalar(_) => {}
        }
    }

    /// Block style (`key: value` lines, `- ` items), with flow style for scalars' neighbours.
    pub fn block(&self) -> String {
        let mut out = String::new();
        self.write_block(0, &mut out);
        if out.is_empty() {
            out = self.flow();
            out.push('\n');
        }
        out
    }

    fn write_block(&self, indent: usize, out: &mut String) {
        let pad = " ".repeat(indent);
        match self {
            Self::Map(entries) => {
                for (k, v) in entries {
                    if v.is_collection() {
                        out.push_str(&format!("{pad}{k}:\n"));
                        v.write_block(indent + 2, out);
                    } else {
                        out.push_str(&format!("{pad}{k}: {}\n", v.flow()));
                    }
                }
            }
            Self::Seq(items) => {
                for item in items {
                    if item.is_collection() {
                        // "- " then the item's first line, the rest indented under it.
                        let mut inner = String::new();
                        item.write_block(indent + 2, &mut inner);
                        out.push_str(&format!("{pad}- {}", &inner[indent + 2..]));
                    } else {
                        out.push_str(&format!("{pad}- {}\n", item.flow()));
                    }
                }
            }
            Self::Scalar(s) => out.push_str(&format!("{pad}{s}\n")),
        }
    }

    /// True for a non-empty mapping or sequence (empty ones are written `{}` / `[]`).
    fn is_collection(&self) -> bool {
        match self {
            Self::Map(e) => !e.is_empty(),
            Self::Seq(i) => !i.is_empty(),
            Self::Scalar(_) => false,
        }
    }

    /// Flow style: `{k: v, ...}`, `[a, b]`.
    pub fn flow(&self) -> String {
        match self {
            Self::Map(entries) => {
                let items: Vec<String> = entries
                    .iter()
                    .map(|(k, v)| format!("{k}: {}", v.flow()))
                    .collect();
                format!("{{{}}}", items.join(", "))
            }
            Self::Seq(items) => {
                let items: Vec<String> = items.iter().map(Self::flow).collect();
                format!("[{}]", items.join(", "))
            }
            Self::Scalar(s) => s.clone(),
        }
    }
}

/// A string as a YAML scalar: plain when it is a word, a number or an angle, quoted otherwise.
pub fn plain_or_quoted(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_alphanumeric() || "_.+-° ".contains(c))
        && !s.starts_with([' ', '-'])
        && !s.ends_with(' ');
    if plain {
        s.to_string()
    } else {
        serde_json::to_string(s).unwrap_or_else(|_| "\"\"".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_and_flow_renderings_parse_back_to_the_same_tree() {
        let text = std::fs::read_to_string(super::super::repo("robots/agebot.yaml")).unwrap();
        let v: Value = serde_saphyr::from_str(&text).unwrap();
        let tree = Node::from_json(&v);
        for rendered in [tree.block(), tree.flow()] {
            let back: Value = serde_saphyr::from_str(&rendered).unwrap();
            assert_eq!(back, v, "{rendered}");
        }
    }
}
