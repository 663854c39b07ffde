//! docs/controller.md shows the controller crate as it is: its `[dependencies]` and its
//! `main.rs` are the ones of examples/controller-crate, which CI builds and runs (`.ci/run`),
//! and the `no_std` dependencies are those of agebot-controller-example, which CI builds alone.

use std::path::Path;

fn read(relative: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The fenced blocks of `markdown` whose info string is `lang`, in order.
fn blocks(markdown: &str, lang: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut current: Option<String> = None;
    for line in markdown.lines() {
        match (&mut current, line.trim_end()) {
            (None, fence) if fence == format!("```{lang}") => current = Some(String::new()),
            (Some(block), "```") => {
                out.push(std::mem::take(block));
                current = None;
            }
            (Some(block), _) => {
                block.push_str(line);
                block.push('\n');
            }
            (None, _) => {}
        }
    }
    out
}

/// The `[dependencies]` table of a manifest, up to the next blank line.
fn dependencies(manifest: &str) -> String {
    let start = manifest
        .find("[dependencies]\n")
        .expect("a [dependencies] table");
    let table = &manifest[start..];
    let end = table.find("\n\n").map_or(table.len(), |e| e + 1);
    table[..end].to_string()
}

fn crate_names(table: &str) -> Vec<String> {
    let mut names: Vec<String> = table
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('['))
        .filter_map(|l| l.split_once(" = ").map(|(name, _)| name.trim()))
        // `agebot-rt.workspace = true` is a workspace member's spelling of `agebot-rt = ...`.
        .map(|name| name.trim_end_matches(".workspace").to_string())
        .collect();
    names.sort();
    names
}

#[test]
fn the_pages_std_dependencies_and_controller_are_the_example_crates() {
    let page = read("docs/controller.md");
    let toml = blocks(&page, "toml");
    let rust = blocks(&page, "rust");
    assert_eq!(
        toml[0],
        dependencies(&read("examples/controller-crate/Cargo.toml"))
    );
    let main = read("examples/controller-crate/src/main.rs");
    assert!(
        rust.contains(&main),
        "docs/controller.md does not show examples/controller-crate/src/main.rs as it is"
    );
    assert!(
        // 45 lines until the computed-torque loop on a simulated arm joined it (issue 17).
        main.lines().count() <= 60,
        "the controller grew past a page"
    );
}

#[test]
fn the_pages_no_std_dependencies_are_the_no_std_example_crates() {
    let page = read("docs/controller.md");
    let toml = blocks(&page, "toml");
    assert_eq!(toml.len(), 2, "a std and a no_std [dependencies]");
    assert_eq!(
        crate_names(&toml[1]),
        crate_names(&dependencies(&read("agebot-controller-example/Cargo.toml"))),
    );
    assert_eq!(crate_names(&toml[1]), ["agebot-derive", "agebot-rt"]);
}
