//! Mutations, as proptest strategies: of the description tree (field by field: keys, values,
//! types, sizes, depth) and of the text (lines and bytes), plus generated valid robots.

use super::tree::Node;
use proptest::prelude::*;

/// Words the loader knows (field names and enum values) and near misses: a renamed key or a
/// replaced value then hits "unknown field" with a did-you-mean, or a valid alternative.
pub const WORDS: &[&str] = &[
    "name",
    "description",
    "serial",
    "parallel",
    "gravity",
    "joints",
    "payload",
    "task",
    "igm",
    "type",
    "theta",
    "d",
    "a",
    "alpha",
    "offset",
    "link",
    "mass",
    "cg",
    "inertia",
    "axis",
    "zero",
    "method",
    "elbow",
    "platform",
    "chains",
    "motion",
    "centre",
    "home",
    "body",
    "repeat",
    "base",
    "rotation",
    "attach",
    "twist",
    "actuated",
    "count",
    "frames",
    "branch",
    "passive",
    "seed",
    "revolute",
    "prismatic",
    "spherical",
    "planar",
    "numeric",
    "planar_prrr",
    "planar_rr",
    "prismatic_distance",
    "positive",
    "negative",
    "below",
    "above",
    "x",
    "y",
    "z",
    "rx",
    "ry",
    "rz",
    "rotated",
    "center",
    "lenght",
    "alpah",
    "Revolute",
    "joint",
    "links",
    "q1",
    "theta1",
    "l",
    "leg",
    "arm",
    "wrist",
];

/// Scalars that stress number parsing and the numeric checks.
pub const EXTREME: &[&str] = &[
    "0",
    "-0",
    "-0.0",
    "1e308",
    "-1e308",
    "1.8e308",
    "1e-308",
    "4.9e-324",
    "1e-400",
    "1e400",
    "99999999999999999999999",
    "-9223372036854775809",
    "18446744073709551616",
    "4294967296",
    "-1",
    "0x1F",
    "0o17",
    "0b101",
    "1_000",
    ".nan",
    ".NaN",
    ".inf",
    "-.inf",
    "+.inf",
    "nan",
    "inf",
    "NaN",
    "~",
    "null",
    "true",
    "no",
    "\"\"",
    "''",
    "90deg",
    "-90deg",
    "1e400deg",
    "1e308deg",
    "nandeg",
    "infdeg",
    "90 deg",
    "1.5rad",
    "90°",
    "deg",
    "rad",
    "°",
    "0.44m",
    "1,5",
    "1.5.5",
    "+",
    "-",
    ".",
    "e5",
    "1e",
    "3.4028235e38",
    "2.5e-16",
    "1e9",
    "1e10",
    "1e6",
    "-1e9",
    "1e-9",
    "6.283185307179586",
    "12.566370614359172",
    "12.6",
    "1000000",
    "\"0.5\"",
    "!!str 0.5",
    "!!float 1",
    "!!int x",
    "&x 1",
    "*x",
    "|\n  text",
    "\"\\u0000\"",
];

/// What to do to the tree.
#[derive(Clone, Debug)]
pub enum TreeMutation {
    /// Remove an entry of a mapping.
    DeleteEntry(usize, usize),
    /// Rename a key: a typo, another known word, or junk.
    RenameKey(usize, usize, KeyEdit),
    /// Repeat an entry (a duplicate key).
    DuplicateEntry(usize, usize),
    /// Replace a node by a scalar.
    ReplaceScalar(usize, String),
    /// Wrap a node in a one-item sequence or mapping (a wrong type).
    Wrap(usize, bool),
    /// Replace a collection by its first scalar, or a scalar by `[]` / `{}`.
    Flatten(usize, bool),
    /// Nest a node this deep in sequences.
    Deepen(usize, usize),
    /// Repeat a sequence's first item (or add mapping entries) this many times.
    Grow(usize, usize),
    /// Copy one node over another.
    Copy(usize, usize),
    /// Add a key (known word or junk) to a mapping.
    AddEntry(usize, String, String),
}

/// A key edit.
#[derive(Clone, Debug)]
pub enum KeyEdit {
    DropChar(usize),
    SwapChars(usize),
    Upper,
    Word(&'static str),
    Junk(String),
}

fn scalar() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => proptest::sample::select(EXTREME).prop_map(str::to_string),
        2 => proptest::sample::select(WORDS).prop_map(str::to_string),
        2 => any::<f64>().prop_map(|v| format!("{v:e}")),
        1 => any::<f64>().prop_map(|v| format!("{v}")),
        1 => any::<i64>().prop_map(|v| v.to_string()),
        1 => (-1000.0..1000.0_f64).prop_map(|v| format!("{v}deg")),
        1 => "[ -~]{0,12}",
        1 => "\\PC{0,6}",
    ]
}

fn key_edit() -> impl Strategy<Value = KeyEdit> {
    prop_oneof![
        any::<usize>().prop_map(KeyEdit::DropChar),
        any::<usize>().prop_map(KeyEdit::SwapChars),
        Just(KeyEdit::Upper),
        proptest::sample::select(WORDS).prop_map(KeyEdit::Word),
        "[a-z_]{0,8}|[ -~]{1,6}".prop_map(KeyEdit::Junk),
    ]
}

/// One tree mutation; indices are reduced modulo the tree's size when applied.
pub fn tree_mutation() -> impl Strategy<Value = TreeMutation> {
    let u = any::<usize>;
    prop_oneof![
        3 => (u(), u()).prop_map(|(m, e)| TreeMutation::DeleteEntry(m, e)),
        3 => (u(), u(), key_edit()).prop_map(|(m, e, k)| TreeMutation::RenameKey(m, e, k)),
        1 => (u(), u()).prop_map(|(m, e)| TreeMutation::DuplicateEntry(m, e)),
        6 => (u(), scalar()).prop_map(|(n, s)| TreeMutation::ReplaceScalar(n, s)),
        2 => (u(), any::<bool>()).prop_map(|(n, b)| TreeMutation::Wrap(n, b)),
        1 => (u(), any::<bool>()).prop_map(|(n, b)| TreeMutation::Flatten(n, b)),
        1 => (u(), prop_oneof![1..8usize, 50..300usize]).prop_map(|(n, d)| TreeMutation::Deepen(n, d)),
        1 => (u(), prop_oneof![0..4usize, 60..70usize, 500..3000usize]).prop_map(|(n, k)| TreeMutation::Grow(n, k)),
        1 => (u(), u()).prop_map(|(a, b)| TreeMutation::Copy(a, b)),
        1 => (u(), proptest::sample::select(WORDS).prop_map(str::to_string), scalar())
            .prop_map(|(m, k, v)| TreeMutation::AddEntry(m, k, v)),
    ]
}

fn edit_key(key: &str, edit: &KeyEdit) -> String {
    let mut chars: Vec<char> = key.chars().collect();
    match edit {
        KeyEdit::DropChar(i) if !chars.is_empty() => {
            chars.remove(i % chars.len());
        }
        KeyEdit::SwapChars(i) if chars.len() > 1 => {
            let i = i % (chars.len() - 1);
            chars.swap(i, i + 1);
        }
        KeyEdit::Upper => return key.to_uppercase(),
        KeyEdit::Word(w) => return (*w).to_string(),
        KeyEdit::Junk(j) => return super::tree::plain_or_quoted(j),
        _ => {}
    }
    chars.into_iter().collect()
}

/// Applies `m` to `tree` (a mutation that does not apply leaves it as it is).
pub fn apply(tree: &mut Node, m: &TreeMutation) {
    let n = tree.count();
    let maps = tree.map_indices();
    fn map_at<'t>(
        tree: &'t mut Node,
        maps: &[usize],
        i: usize,
    ) -> Option<&'t mut Vec<(String, Node)>> {
        if maps.is_empty() {
            return None;
        }
        match tree.nth_mut(maps[i % maps.len()]) {
            Node::Map(entries) if !entries.is_empty() => Some(entries),
            _ => None,
        }
    }
    match m {
        TreeMutation::DeleteEntry(mi, e) => {
            if let Some(entries) = map_at(tree, &maps, *mi) {
                let e = e % entries.len();
                entries.remove(e);
            }
        }
        TreeMutation::RenameKey(mi, e, edit) => {
            if let Some(entries) = map_at(tree, &maps, *mi) {
                let e = e % entries.len();
                entries[e].0 = edit_key(&entries[e].0, edit);
            }
        }
        TreeMutation::DuplicateEntry(mi, e) => {
            if let Some(entries) = map_at(tree, &maps, *mi) {
                let e = e % entries.len();
                let copy = entries[e].clone();
                entries.push(copy);
            }
        }
        TreeMutation::ReplaceScalar(i, s) => *tree.nth_mut(i % n) = Node::Scalar(s.clone()),
        TreeMutation::Wrap(i, seq) => {
            let node = tree.nth_mut(i % n);
            let inner = node.clone();
            *node = if *seq {
                Node::Seq(vec![inner])
            } else {
                Node::Map(vec![("value".into(), inner)])
            };
        }
        TreeMutation::Flatten(i, to_seq) => {
            let node = tree.nth_mut(i % n);
            let replacement = match &*node {
                Node::Scalar(_) if *to_seq => Node::Seq(Vec::new()),
                Node::Scalar(_) => Node::Map(Vec::new()),
                other => Node::Scalar(first_scalar(other).unwrap_or_else(|| "0".into())),
            };
            *node = replacement;
        }
        TreeMutation::Deepen(i, depth) => {
            let node = tree.nth_mut(i % n);
            let mut inner = node.clone();
            for _ in 0..*depth {
                inner = Node::Seq(vec![inner]);
            }
            *node = inner;
        }
        TreeMutation::Grow(i, k) => match tree.nth_mut(i % n) {
            Node::Seq(items) if !items.is_empty() => {
                let first = items[0].clone();
                items.extend(std::iter::repeat_n(first, *k));
            }
            Node::Map(entries) => {
                entries.extend((0..*k).map(|j| (format!("k{j}"), Node::Scalar(j.to_string()))));
            }
            _ => {}
        },
        TreeMutation::Copy(a, b) => {
            let source = tree.nth_mut(a % n).clone();
            if source.count() < 10_000 {
                *tree.nth_mut(b % n) = source;
            }
        }
        TreeMutation::AddEntry(mi, k, v) => {
            if let Some(entries) = map_at(tree, &maps, *mi) {
                entries.push((k.clone(), Node::Scalar(v.clone())));
            }
        }
    }
}

fn first_scalar(node: &Node) -> Option<String> {
    match node {
        Node::Scalar(s) => Some(s.clone()),
        Node::Seq(items) => items.iter().find_map(first_scalar),
        Node::Map(entries) => entries.iter().find_map(|(_, v)| first_scalar(v)),
    }
}

/// What to do to the text.
#[derive(Clone, Debug)]
pub enum TextMutation {
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    Indent(usize, i8),
    InsertToken(usize, usize, &'static str),
    FlipBit(usize, u8),
    InsertBytes(usize, Vec<u8>),
    Truncate(usize),
}

/// YAML syntax that changes a document's structure or meaning.
const TOKENS: &[&str] = &[
    "&a ",
    "*a",
    "!!str ",
    "!!map ",
    "!tag ",
    "---\n",
    "...\n",
    "%YAML 1.2\n",
    "%TAG ! !x\n",
    "? ",
    "|\n",
    ">-\n",
    "\t",
    "{",
    "}",
    "[",
    "]",
    ":",
    ": ",
    "- ",
    "#",
    "'",
    "\"",
    "\\",
    ",",
    "<<: *a\n",
    "<<: {a: 1}\n",
    "\u{feff}",
    "\0",
    "\r",
    "\r\n",
    "\u{2028}",
    "\u{85}",
    "@",
    "`",
    "%",
    "&",
    "*",
    "!",
    "|",
    ">",
    "~",
    " ",
    "  ",
    "\n",
    "&a [*a]",
    "*unknown",
];

pub fn text_mutation() -> impl Strategy<Value = TextMutation> {
    let u = any::<usize>;
    prop_oneof![
        2 => u().prop_map(TextMutation::DeleteLine),
        1 => u().prop_map(TextMutation::DuplicateLine),
        1 => (u(), u()).prop_map(|(a, b)| TextMutation::SwapLines(a, b)),
        2 => (u(), -4..5i8).prop_map(|(l, d)| TextMutation::Indent(l, d)),
        4 => (u(), u(), proptest::sample::select(TOKENS)).prop_map(|(l, c, t)| TextMutation::InsertToken(l, c, t)),
        2 => (u(), 0..8u8).prop_map(|(p, b)| TextMutation::FlipBit(p, b)),
        1 => (u(), proptest::collection::vec(any::<u8>(), 1..8)).prop_map(|(p, b)| TextMutation::InsertBytes(p, b)),
        1 => u().prop_map(TextMutation::Truncate),
    ]
}

/// Applies `m` to the bytes of a text.
pub fn apply_text(bytes: &mut Vec<u8>, m: &TextMutation) {
    let mut lines: Vec<Vec<u8>> = bytes.split(|b| *b == b'\n').map(<[u8]>::to_vec).collect();
    let nl = lines.len();
    let joined = |lines: &[Vec<u8>]| lines.join(&b'\n');
    match m {
        TextMutation::DeleteLine(l) => {
            lines.remove(l % nl);
            *bytes = joined(&lines);
        }
        TextMutation::DuplicateLine(l) => {
            let line = lines[l % nl].clone();
            lines.insert(l % nl, line);
            *bytes = joined(&lines);
        }
        TextMutation::SwapLines(a, b) => {
            lines.swap(a % nl, b % nl);
            *bytes = joined(&lines);
        }
        TextMutation::Indent(l, d) => {
            let line = &mut lines[l % nl];
            if *d >= 0 {
                line.splice(0..0, std::iter::repeat_n(b' ', *d as usize));
            } else {
                let k = line
                    .iter()
                    .take(d.unsigned_abs() as usize)
                    .take_while(|b| **b == b' ')
                    .count();
                line.drain(..k);
            }
            *bytes = joined(&lines);
        }
        TextMutation::InsertToken(l, c, t) => {
            let line = &mut lines[l % nl];
            let at = c % (line.len() + 1);
            line.splice(at..at, t.bytes());
            *bytes = joined(&lines);
        }
        TextMutation::FlipBit(p, b) if !bytes.is_empty() => {
            let p = p % bytes.len();
            bytes[p] ^= 1 << b;
        }
        TextMutation::InsertBytes(p, b) => {
            let p = p % (bytes.len() + 1);
            bytes.splice(p..p, b.iter().copied());
        }
        TextMutation::Truncate(p) => {
            let p = p % (bytes.len() + 1);
            bytes.truncate(p);
        }
        TextMutation::FlipBit(..) => {}
    }
}

/// A valid-looking serial robot: random DH rows, bodies, gravity and task (most are valid;
/// a random task may be uncontrollable, which the validator must say).
pub fn serial_robot() -> impl Strategy<Value = Node> {
    let s = |v: String| Node::Scalar(v);
    let num = |r: std::ops::Range<f64>| r.prop_map(|v| Node::Scalar(format!("{v}")));
    let joint = (
        any::<bool>(),
        num(-1.0..1.0),
        num(-1.0..1.0),
        prop_oneof![
            num(-3.2..3.2),
            (-180..180i32).prop_map(|v| Node::Scalar(format!("{v}deg")))
        ],
        num(0.0..50.0),
        proptest::option::of(num(0.01..1.0)),
    );
    let joints = proptest::collection::vec(joint, 1..8);
    let axes = proptest::sample::subsequence(vec!["x", "y", "z", "rx", "ry", "rz"], 0..4);
    (joints, num(-10.0..10.0), axes, any::<bool>()).prop_map(move |(joints, g, axes, numeric)| {
        let rows: Vec<Node> = joints
            .into_iter()
            .enumerate()
            .map(|(i, (revolute, a, d, alpha, mass, inertia))| {
                let mut row = vec![
                    ("name".to_string(), s(format!("q{}", i + 1))),
                    (
                        "type".into(),
                        s(if revolute { "revolute" } else { "prismatic" }.into()),
                    ),
                    ("a".into(), a),
                    ("alpha".into(), alpha),
                    (if revolute { "d" } else { "theta" }.into(), d),
                ];
                let mut link = vec![("mass".to_string(), mass)];
                if let Some(Node::Scalar(i)) = inertia {
                    let m = format!("[[{i}, 0, 0], [0, {i}, 0], [0, 0, {i}]]");
                    link.push(("inertia".into(), s(m)));
                }
                row.push(("link".into(), Node::Map(link)));
                Node::Map(row)
            })
            .collect();
        let task: Vec<Node> = axes
            .iter()
            .map(|a| Node::Map(vec![("axis".into(), s((*a).into()))]))
            .collect();
        let mut part = vec![
            ("name".to_string(), s("arm".into())),
            (
                "gravity".into(),
                Node::Seq(vec![s("0".into()), g, s("-9.81".into())]),
            ),
            ("joints".into(), Node::Seq(rows)),
        ];
        if !task.is_empty() {
            part.push(("task".into(), Node::Seq(task)));
        }
        if numeric {
            part.push((
                "igm".into(),
                Node::Map(vec![("method".into(), s("numeric".into()))]),
            ));
        }
        Node::Map(vec![
            ("name".into(), s("generated".into())),
            ("serial".into(), Node::Seq(vec![Node::Map(part)])),
        ])
    })
}
