//! The set-up a new machine needs. A new machine has the Rust toolchain,
//! gcc/g++/make and python3, and nothing else; the main job
//! (`cargo run --release -- demo`) must build there. This test reads the
//! build graph of the default `raytri` binary from `cargo metadata` and fails
//! when a crate in it has a build step that runs a tool such a machine lacks
//! (CMake, Meson, Ninja, autotools, pkg-config) — whether or not that tool
//! happens to be installed on the machine running the test.
use serde_json::Value;
use std::collections::{BTreeSet, HashMap, HashSet};
use std::process::Command;

/// Tools a new machine lacks, and how a build step shows it runs them: a
/// build dependency on the crate that wraps the tool, or the tool's name as
/// a string literal in the build script (`Command::new("cmake")`).
const ABSENT: [(&str, &[&str], &[&str]); 5] = [
    ("CMake", &["cmake"], &["\"cmake\""]),
    ("Meson", &["meson", "meson-next"], &["\"meson\""]),
    ("Ninja", &[], &["\"ninja\""]),
    (
        "autotools",
        &["autotools"],
        &["\"autoreconf\"", "\"./configure\"", "\"configure\""],
    ),
    ("pkg-config", &["pkg-config", "pkgconf"], &["\"pkg-config\""]),
];

/// The host's target triple (`rustc -vV`), whose dependencies count.
fn host() -> String {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    let out = Command::new(rustc).arg("-vV").output().expect("run rustc -vV");
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    text.lines()
        .find_map(|l| l.strip_prefix("host: "))
        .expect("rustc -vV names the host")
        .trim()
        .to_string()
}

/// `cargo metadata` of this package with `features` (empty: the defaults).
fn metadata(features: &[&str]) -> Value {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let mut cmd = Command::new(cargo);
    cmd.args(["metadata", "--format-version", "1", "--locked"]);
    cmd.args(["--filter-platform", &host()]);
    if !features.is_empty() {
        cmd.args(["--features", &features.join(",")]);
    }
    cmd.current_dir(env!("CARGO_MANIFEST_DIR"));
    let out = cmd.output().expect("run cargo metadata");
    assert!(
        out.status.success(),
        "cargo metadata failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON")
}

/// The package ids `from` reaches through normal and build dependencies
/// (transitively, `from` included; no dev-dependencies).
fn reach(meta: &Value, from: &str) -> HashSet<String> {
    let nodes: HashMap<&str, &Value> = meta["resolve"]["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| (n["id"].as_str().unwrap(), n))
        .collect();
    let mut seen: HashSet<String> = HashSet::new();
    let mut todo = vec![from.to_string()];
    while let Some(id) = todo.pop() {
        if !seen.insert(id.clone()) {
            continue;
        }
        for d in nodes[id.as_str()]["deps"].as_array().unwrap() {
            let kinds = d["dep_kinds"].as_array().unwrap();
            if kinds.iter().any(|k| k["kind"].is_null() || k["kind"] == "build") {
                todo.push(d["pkg"].as_str().unwrap().to_string());
            }
        }
    }
    seen
}

/// The names of the packages that workspace member `member` reaches.
fn reached_by(meta: &Value, member: &str) -> BTreeSet<String> {
    let packages = meta["packages"].as_array().unwrap();
    let name_of = |id: &str| -> String {
        packages.iter().find(|p| p["id"] == id).map(|p| p["name"].as_str().unwrap().to_string()).unwrap()
    };
    let id = packages
        .iter()
        .find(|p| p["name"] == member)
        .unwrap_or_else(|| panic!("no workspace member {member}"))["id"]
        .as_str()
        .unwrap()
        .to_string();
    reach(meta, &id).iter().map(|i| name_of(i)).collect()
}

/// The roles stay apart: the golden models reach neither Rust-HDL nor the
/// RTL nor the harness, and the RTL does not reach the golden models, so
/// neither can take its answers from the other. The compiler enforces it
/// (a crate can only name what its manifest depends on); this keeps the
/// manifests honest.
#[test]
fn golden_and_rtl_are_independent() {
    let meta = metadata(&["softfloat"]);
    let golden = reached_by(&meta, "raytri-golden");
    for forbidden in ["rust-hdl", "raytri-rtl", "raytri-sim", "raytri-flow"] {
        assert!(!golden.contains(forbidden), "raytri-golden reaches {forbidden}: {golden:?}");
    }
    let rtl = reached_by(&meta, "raytri-rtl");
    assert!(rtl.contains("rust-hdl"), "the walk is broken: raytri-rtl does not reach rust-hdl");
    for forbidden in ["raytri-golden", "raytri-sim", "raytri-flow"] {
        assert!(!rtl.contains(forbidden), "raytri-rtl reaches {forbidden}: {rtl:?}");
    }
    println!(
        "setup: raytri-golden reaches {} packages, none of them rust-hdl or the RTL; raytri-rtl reaches {}, not the golden models",
        golden.len(),
        rtl.len()
    );
}

/// The packages the `raytri` binary's build reaches (normal and build
/// dependencies, transitively; no dev-dependencies), each with the tools a
/// new machine lacks that its build step runs.
fn offenders(meta: &Value) -> (usize, Vec<String>) {
    let packages: HashMap<&str, &Value> = meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p["id"].as_str().unwrap(), p))
        .collect();
    let root = meta["resolve"]["root"].as_str().expect("a root package");
    let seen = reach(meta, root);
    let mut found = BTreeSet::new();
    for id in &seen {
        let p = packages[id.as_str()];
        let name = p["name"].as_str().unwrap();
        // Build dependencies of this package on a tool-wrapping crate.
        for d in p["dependencies"].as_array().unwrap() {
            if d["kind"] == "build" {
                for (tool, crates, _) in ABSENT {
                    if crates.contains(&d["name"].as_str().unwrap()) {
                        found.insert(format!(
                            "{name}: its build depends on the `{}` crate ({tool})",
                            d["name"].as_str().unwrap()
                        ));
                    }
                }
            }
        }
        // Its build script, read as text.
        for t in p["targets"].as_array().unwrap() {
            if t["kind"].as_array().unwrap().iter().any(|k| k == "custom-build") {
                let path = t["src_path"].as_str().unwrap();
                let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
                for (tool, _, literals) in ABSENT {
                    if let Some(l) = literals.iter().find(|l| text.contains(**l)) {
                        found.insert(format!("{name}: its build script {path} runs {tool} ({l})"));
                    }
                }
            }
        }
    }
    (seen.len(), found.into_iter().collect())
}

#[test]
fn default_binary_builds_without_tools_a_new_machine_lacks() {
    let (n, bad) = offenders(&metadata(&[]));
    println!(
        "setup: the default raytri build graph has {n} crates; none runs CMake, Meson, Ninja, autotools or pkg-config"
    );
    assert!(n > 20, "only {n} crates reached: the graph walk is broken");
    assert!(
        bad.is_empty(),
        "the default `raytri` build needs a tool a new machine lacks (cargo run --release -- demo would fail there):\n  {}\n\
         Put such a dependency behind a cargo feature the default build does not enable, as `softfloat` is.",
        bad.join("\n  ")
    );
}

/// The check can fail: with the `softfloat` feature the graph has SoftFloat's
/// `c99` dependency, whose build script runs CMake.
#[test]
fn the_check_sees_cmake_under_the_softfloat_feature() {
    let (_, bad) = offenders(&metadata(&["softfloat"]));
    assert!(
        bad.iter().any(|b| b.starts_with("c99:") && b.contains("CMake")),
        "c99's CMake build not detected under --features softfloat: {bad:?}"
    );
    println!("setup: under --features softfloat the check flags: {}", bad.join("; "));
}

/// `./test.sh` installs from `tools.tsv`, the list `raytri_tools` looks up:
/// the script really reads that file and builds with the oracle on.
#[test]
fn test_script_installs_from_the_tool_list() {
    let script = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/test.sh")).unwrap();
    assert!(script.contains("tools.tsv"), "test.sh does not read tools.tsv");
    assert!(
        script.contains("--features softfloat"),
        "test.sh does not build the SoftFloat oracle"
    );
    let cmake = raytri_tools::entry("cmake");
    assert_eq!(cmake.package, "cmake");
}
