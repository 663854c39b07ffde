//! One test per class of bad input: each must give a clear, located error, never a panic.

mod common;

use agebot_model::description::LoadError;
use agebot_model::diagnostics::Diagnostic;
use agebot_model::model::Robot;

/// A valid one-part robot; tests change one thing in it.
const VALID: &str = "name: r
serial:
  - name: arm
    gravity: [0, 0, -9.81]
    joints:
      - name: q1
        type: revolute
        a: 0.5
        link: {mass: 2, cg: [0.1, 0, 0], inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
      - name: q2
        type: prismatic
        alpha: 90deg
        link: {mass: 1}
    task: [{axis: x}, {axis: z}]
";

fn errors(text: &str) -> Vec<Diagnostic> {
    match Robot::from_str("test.yaml", text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(LoadError::Invalid { diagnostics, .. }) => diagnostics,
        Err(e) => panic!("unexpected {e}"),
    }
}

/// The single error of `text`, checked for a message fragment, its field path and its line.
fn one_error(text: &str, message: &str, path: &str, line: u32) -> Diagnostic {
    let all = errors(text);
    assert_eq!(all.len(), 1, "{all:#?}");
    let d = all.into_iter().next().unwrap();
    assert!(
        d.message.contains(message),
        "message {:?} lacks {message:?}",
        d.message
    );
    assert_eq!(d.path, path);
    assert_eq!(d.location.map(|l| l.line), Some(line), "{d:?}");
    d
}

#[test]
fn the_valid_fixture_is_valid() {
    assert!(Robot::from_str("test.yaml", VALID).is_ok());
}

#[test]
fn syntax_error_has_line_and_column() {
    let d = one_error(
        &VALID.replace("a: 0.5", "a: [0.5"),
        "",
        "serial[0].joints[0].a",
        8,
    );
    assert!(d.location.unwrap().column > 0);
}

#[test]
fn type_error_names_the_field() {
    one_error(
        &VALID.replace("mass: 1}", "mass: heavy}"),
        "",
        "serial[0].joints[1].link.mass",
        13,
    );
}

#[test]
fn unknown_field_suggests_the_nearest() {
    let d = one_error(
        &VALID.replace("a: 0.5", "lenght: 0.5"),
        "unknown field `lenght`",
        "serial[0].joints[0].lenght",
        8,
    );
    assert!(d.message.contains("expected one of"), "{}", d.message);
    let d = one_error(
        &VALID.replace("alpha: 90deg", "alpah: 90deg"),
        "unknown field `alpah`",
        "serial[0].joints[1].alpah",
        12,
    );
    assert_eq!(d.help.as_deref(), Some("did you mean `alpha`?"));
}

#[test]
fn unknown_joint_type_suggests_the_nearest() {
    let d = one_error(
        &VALID.replace("type: prismatic", "type: prismatik"),
        "unknown variant `prismatik`",
        "serial[0].joints[1].type",
        11,
    );
    assert_eq!(d.help.as_deref(), Some("did you mean `prismatic`?"));
}

#[test]
fn negative_mass_is_rejected() {
    one_error(
        &VALID.replace("mass: 1}", "mass: -1}"),
        "negative",
        "serial[0].joints[1].link.mass",
        13,
    );
}

#[test]
fn non_symmetric_inertia_is_rejected() {
    one_error(
        &VALID.replace("[[1, 0, 0]", "[[1, 0.5, 0]"),
        "not symmetric",
        "serial[0].joints[0].link.inertia",
        9,
    );
}

#[test]
fn non_positive_definite_inertia_is_rejected() {
    one_error(
        &VALID.replace("[0, 0, 1]]", "[0, 0, -1]]"),
        "not positive semi-definite",
        "serial[0].joints[0].link.inertia",
        9,
    );
}

#[test]
fn wrong_vector_length_is_rejected() {
    one_error(
        &VALID.replace("gravity: [0, 0, -9.81]", "gravity: [0, -9.81]"),
        "needs 3 numbers, found 2",
        "serial[0].gravity",
        4,
    );
    one_error(
        &VALID.replace("cg: [0.1, 0, 0]", "cg: [0.1, 0]"),
        "needs 3 numbers",
        "serial[0].joints[0].link.cg",
        9,
    );
}

#[test]
fn a_task_coordinate_the_chain_cannot_control_is_rejected() {
    // q1 turns about z0 and q2 slides along z0 (joint 1 has alpha = 0): the flange never
    // turns about x0.
    let d = one_error(
        &VALID.replace("{axis: z}]", "{axis: rx}]"),
        "cannot move its flange along task axis `rx`",
        "serial[0].task[1].axis",
        14,
    );
    assert!(d.help.is_some());
}

#[test]
fn duplicate_names_are_rejected_at_the_second() {
    let d = one_error(
        &VALID.replace("name: q2", "name: q1"),
        "duplicate joint name `q1`",
        "serial[0].joints[1].name",
        10,
    );
    assert!(d.message.contains("line 6"), "{}", d.message);
}

#[test]
fn non_finite_numbers_are_rejected() {
    one_error(
        &VALID.replace("a: 0.5", "a: .nan"),
        "finite",
        "serial[0].joints[0].a",
        8,
    );
    one_error(
        &VALID.replace("mass: 1}", "mass: .inf}"),
        "finite",
        "serial[0].joints[1].link.mass",
        13,
    );
    one_error(
        &VALID.replace("[0.1, 0, 0]", "[0.1, .inf, 0]"),
        "finite",
        "serial[0].joints[0].link.cg[1]",
        9,
    );
}

#[test]
fn angle_units_on_lengths_and_degrees_without_unit_are_rejected() {
    one_error(
        &VALID.replace("a: 0.5", "a: 90deg"),
        "angle unit",
        "serial[0].joints[0].a",
        8,
    );
    let d = one_error(
        &VALID.replace("alpha: 90deg", "alpha: 90"),
        "looks like degrees",
        "serial[0].joints[1].alpha",
        12,
    );
    assert_eq!(
        d.help.as_deref(),
        Some("angles are in radians; write `90deg` for degrees")
    );
}

#[test]
fn the_variable_of_a_joint_cannot_be_fixed() {
    let d = one_error(
        &VALID.replace("type: revolute", "type: revolute\n        theta: 0.2"),
        "`theta` is the variable",
        "serial[0].joints[0].theta",
        8,
    );
    assert!(d.help.unwrap().contains("offset"));
}

#[test]
fn every_error_of_a_file_is_reported_sorted_by_line() {
    let text = VALID
        .replace("mass: 1}", "mass: -1}")
        .replace("[0, 0, 1]]", "[0, 0, -1]]")
        .replace("gravity: [0, 0, -9.81]", "gravity: [0, 0]");
    let all = errors(&text);
    let lines: Vec<u32> = all.iter().map(|d| d.location.unwrap().line).collect();
    assert_eq!(lines, [4, 9, 13], "{all:#?}");
}

#[test]
fn closed_form_igm_on_the_wrong_chain_is_rejected() {
    let text = VALID.replace(
        "task: [{axis: x}, {axis: z}]",
        "task: [{axis: x}, {axis: z}]\n    igm: {method: planar_prrr}",
    );
    one_error(&text, "does not apply", "serial[0].igm.method", 15);
}

fn load_file(bytes: &[u8], name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("agebot-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    let result = Robot::from_path(&path);
    std::fs::remove_file(&path).unwrap();
    result.expect_err("must be rejected").to_string()
}

#[test]
fn empty_binary_and_huge_files_are_rejected_with_a_message() {
    assert!(load_file(b"", "empty.yaml").contains("error"));
    assert!(load_file(&[0xff, 0xfe, 0x00, 0x81, 0x92], "binary.yaml").contains("not UTF-8"));
    let huge = vec![b'#'; (agebot_model::model::MAX_FILE_BYTES + 1) as usize];
    assert!(load_file(&huge, "huge.yaml").contains("limited to"));
}

#[test]
fn a_directory_and_a_missing_file_are_rejected() {
    let dir = Robot::from_path(common::repo_path("robots"))
        .unwrap_err()
        .to_string();
    assert!(dir.contains("directory"), "{dir}");
    let missing = Robot::from_path("no/such/robot.yaml")
        .unwrap_err()
        .to_string();
    assert!(missing.contains("no/such/robot.yaml"), "{missing}");
}

#[test]
fn alias_bombs_and_deep_nesting_are_refused_quickly() {
    let mut bomb = String::from("a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n");
    for i in 1..12 {
        let prev = format!("*a{}", i - 1);
        bomb += &format!("a{i}: &a{i} [{}]\n", [prev.as_str(); 10].join(", "));
    }
    bomb += "name: r\n";
    let start = std::time::Instant::now();
    assert!(Robot::from_str("bomb.yaml", &bomb).is_err());
    let deep = format!("name: {}x{}\n", "[".repeat(10_000), "]".repeat(10_000));
    assert!(Robot::from_str("deep.yaml", &deep).is_err());
    // Not a timing assertion on speed, a guard against a hang: a second is 1000x the need.
    assert!(start.elapsed().as_secs() < 10);
}

/// `a: .nan` is the catalogue's "is not a finite number" (docs/errors.md), not the parser's
/// "rejected by the configured policy", which names its own API.
#[test]
fn non_finite_numbers_are_reported_in_the_catalogues_words() {
    for (from, to, value, path, line) in [
        ("a: 0.5", "a: .nan", ".nan", "serial[0].joints[0].a", 8),
        (
            "alpha: 90deg",
            "alpha: -.inf",
            "-.inf",
            "serial[0].joints[1].alpha",
            12,
        ),
    ] {
        let d = one_error(
            &VALID.replace(from, to),
            "is not a finite number",
            path,
            line,
        );
        assert_eq!(d.message, format!("`{value}` is not a finite number"));
        assert!(!d.message.contains("policy"), "{d:?}");
        assert!(
            d.help.as_deref().is_some_and(|h| h.contains("finite")),
            "{d:?}"
        );
    }
}

/// A missing field is reported at the mapping that lacks it (its first key, `- name: arm`),
/// not at the mapping's last key where the parser noticed (`task:` here).
#[test]
fn a_missing_field_is_reported_where_its_mapping_starts() {
    let d = one_error(
        &VALID.replace("    gravity: [0, 0, -9.81]\n", ""),
        "missing field `gravity`",
        "serial[0]",
        3,
    );
    assert_eq!(d.location.map(|l| l.column), Some(5), "{d:?}");
    // Inside a joint: the joint's first line.
    let d = one_error(
        &VALID.replace("        type: prismatic\n", ""),
        "missing field `type`",
        "serial[0].joints[1]",
        10,
    );
    assert_eq!(d.location.map(|l| l.column), Some(9), "{d:?}");
}

/// A unit that is neither a length's (none) nor an angle's gets the hint of the field's kind:
/// `alpha` is an angle (`-90grad` wants `deg` or radians), `a` a length in metres.
#[test]
fn a_wrong_unit_gets_the_hint_of_the_fields_kind() {
    let d = one_error(
        &VALID.replace("alpha: 90deg", "alpha: -90grad"),
        "found `-90grad`",
        "serial[0].joints[1].alpha",
        12,
    );
    assert!(
        d.message
            .contains("an angle: radians as a plain number, or with its unit: `90deg`"),
        "{d:?}"
    );
    assert!(!d.message.contains("metres"), "{d:?}");
    let d = one_error(
        &VALID.replace("a: 0.5", "a: 0.44m"),
        "found `0.44m`",
        "serial[0].joints[0].a",
        8,
    );
    assert!(
        d.message.ends_with("(lengths are plain numbers in metres)"),
        "{d:?}"
    );
}

/// A key indented two spaces too deep (issue 22): the parser reports it where it noticed, as
/// "did not find expected key" or as a value that swallowed the line; the help names the line
/// that is wrong and the indentation it needs, and the field path has no `?`.
#[test]
fn a_misindented_key_gets_the_indentation_it_needs() {
    let after_flow = one_error(
        &VALID.replace("0, 0, 1]]}\n", "0, 0, 1]]}\n          d: 0.1\n"),
        "did not find expected key",
        "serial[0].joints[0]",
        10,
    );
    assert_eq!(
        after_flow.help.as_deref(),
        Some(
            "line 10 (`d:`) is indented 10 spaces, 2 more than `link:` on line 9: indent it 8 spaces to continue that mapping"
        )
    );
    let after_plain = one_error(
        &VALID.replace("        alpha: 90deg\n", "          alpha: 90deg\n"),
        "unknown variant `prismatic alpha`",
        "serial[0].joints[1].type",
        11,
    );
    assert_eq!(
        after_plain.help.as_deref(),
        Some(
            "line 12 (`alpha:`) is indented 10 spaces, 2 more than `type:` on line 11, so YAML read it as the rest of this value: indent it 8 spaces, like `type:`"
        )
    );
}
