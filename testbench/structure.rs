//! The workspace's structure, checked from its sources (one file above 600
//! lines on purpose: a test binary, its reader, graph and tests together):
//!
//! - no import circle: in every crate of the workspace (its library and
//!   binary targets: spec, golden, rtl, sim, flow, tools and `src/`), the
//!   graph of its modules, one node a file, an edge where a module names
//!   another (`use crate::…`, `use super::…`, `use self::…`, a use or path
//!   through a child module, and `crate::a::b` / `super::a` paths in code),
//!   has no cycle; a failure names each cycle, module by module;
//! - no clap below the command line: no crate of the workspace but the root
//!   (`raytri`, the CLI) depends on clap, directly or through another
//!   crate (`cargo metadata`, normal dependencies).
//!
//! The module graph is read with a small tokenizer (comments, strings and
//! character literals dropped), not a Rust parser: a reference names the
//! module its path reaches (the longest prefix of the path that is a
//! module), so an item used through a re-export counts as a use of the
//! re-exporting module. The unit tests below plant a cycle in a graph and in
//! a small crate on disk, so the check can fail.
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

/// A module path from the crate root (`[]` is the root).
type ModPath = Vec<String>;

/// The module tree and the references of one crate.
#[derive(Default, Debug)]
struct Crate {
    /// Every module (inline ones too) and the file-level module it is in.
    modules: BTreeMap<ModPath, ModPath>,
    /// File-level module → the files' modules it names.
    edges: BTreeMap<ModPath, BTreeSet<ModPath>>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
enum Tok {
    Ident(String),
    /// `::`
    Path,
    Open,
    Close,
    Semi,
    Comma,
    Star,
    /// Anything else that ends a path.
    Other,
}

/// The tokens of Rust source `src`, without comments, strings, character
/// literals and lifetimes.
fn tokens(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        if ch == '/' && c.get(i + 1) == Some(&'/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && c.get(i + 1) == Some(&'*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if ch == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                i += if c[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push(Tok::Other);
        } else if (ch == 'r' || ch == 'b')
            && !c.get(i.wrapping_sub(1)).is_some_and(|p| p.is_alphanumeric() || *p == '_')
            && raw_string_start(&c, i).is_some()
        {
            let (hashes, body) = raw_string_start(&c, i).expect("checked");
            i = body;
            loop {
                if i >= c.len() {
                    break;
                }
                if c[i] == '"' && (0..hashes).all(|k| c.get(i + 1 + k) == Some(&'#')) {
                    i += 1 + hashes;
                    break;
                }
                i += 1;
            }
            out.push(Tok::Other);
        } else if ch == '\'' {
            // A character literal ('x', '\n', '\u{..}') or a lifetime ('a).
            if c.get(i + 1) == Some(&'\\') {
                // The quote, the backslash and the escaped character.
                i += 3;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if c.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1;
                while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                    i += 1;
                }
            }
            out.push(Tok::Other);
        } else if ch.is_alphabetic() || ch == '_' {
            let s = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push(Tok::Ident(c[s..i].iter().collect()));
        } else if ch.is_ascii_digit() {
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push(Tok::Other);
        } else {
            out.push(match ch {
                ':' if c.get(i + 1) == Some(&':') => {
                    i += 1;
                    Tok::Path
                }
                '{' => Tok::Open,
                '}' => Tok::Close,
                ';' => Tok::Semi,
                ',' => Tok::Comma,
                '*' => Tok::Star,
                c if c.is_whitespace() => {
                    i += 1;
                    continue;
                }
                _ => Tok::Other,
            });
            i += 1;
        }
    }
    out
}

/// If a raw (byte) string starts at `i` (`r"`, `r#"`, `br"`, …): its number
/// of `#` and the index of its first character.
fn raw_string_start(c: &[char], i: usize) -> Option<(usize, usize)> {
    let mut j = i;
    if c[j] == 'b' {
        j += 1;
    }
    if c.get(j) != Some(&'r') {
        return None;
    }
    j += 1;
    let mut hashes = 0;
    while c.get(j) == Some(&'#') {
        hashes += 1;
        j += 1;
    }
    (c.get(j) == Some(&'"')).then_some((hashes, j + 1))
}

/// The paths of a use tree starting at `toks[*i]` (after `use`), each as
/// its segments (`*` and `self` resolved to the path before them).
fn use_tree(toks: &[Tok], i: &mut usize, prefix: &[String], out: &mut Vec<Vec<String>>) {
    let mut path = prefix.to_vec();
    loop {
        match toks.get(*i) {
            Some(Tok::Path) => *i += 1,
            Some(Tok::Ident(s)) if s == "self" && !path.is_empty() => {
                *i += 1;
            }
            Some(Tok::Ident(s)) if s == "as" => {
                // `as NAME`: the alias names nothing new.
                *i += 2;
                out.push(path);
                return;
            }
            Some(Tok::Ident(s)) => {
                path.push(s.clone());
                *i += 1;
            }
            Some(Tok::Star) => {
                *i += 1;
                out.push(path);
                return;
            }
            Some(Tok::Open) => {
                *i += 1;
                loop {
                    match toks.get(*i) {
                        Some(Tok::Close) => {
                            *i += 1;
                            return;
                        }
                        Some(Tok::Comma) => *i += 1,
                        None => return,
                        _ => use_tree(toks, i, &path, out),
                    }
                }
            }
            _ => {
                out.push(path);
                return;
            }
        }
    }
}

/// The file of module `name` declared in `file` (`mod name;`).
fn child_file(file: &Path, is_dir_owner: bool, inline: &[String], name: &str) -> Option<PathBuf> {
    let mut dir = file.parent()?.to_path_buf();
    if !is_dir_owner {
        dir.push(file.file_stem()?);
    }
    for m in inline {
        dir.push(m);
    }
    [dir.join(format!("{name}.rs")), dir.join(name).join("mod.rs")].into_iter().find(|p| p.is_file())
}

/// A reference from module `here` (inline modules included): the absolute
/// path it names, or `None` for another crate's.
fn resolve(here: &[String], children: &dyn Fn(&[String], &str) -> bool, path: &[String]) -> Option<Vec<String>> {
    let first = path.first()?;
    let mut at: Vec<String> = here.to_vec();
    let rest = match first.as_str() {
        "crate" => {
            at.clear();
            &path[1..]
        }
        "self" => &path[1..],
        "super" => {
            let mut k = 0;
            while path.get(k).is_some_and(|s| s == "super") {
                at.pop()?;
                k += 1;
            }
            &path[k..]
        }
        name if children(here, name) => path,
        _ => return None,
    };
    at.extend(rest.iter().cloned());
    Some(at)
}

impl Crate {
    /// Reads the crate whose root file is `root`.
    fn read(root: &Path) -> Result<Crate, String> {
        let mut krate = Crate::default();
        // Pass 1: the module tree. Pass 2: the references.
        let mut files: Vec<(PathBuf, ModPath, bool)> = vec![(root.to_path_buf(), vec![], true)];
        let mut k = 0;
        let mut sources = Vec::new();
        while k < files.len() {
            let (file, module, owner) = files[k].clone();
            k += 1;
            let text = std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
            let toks = tokens(&text);
            krate.modules.insert(module.clone(), module.clone());
            let mut inline: Vec<(String, usize)> = Vec::new();
            let mut depth = 0usize;
            for (i, t) in toks.iter().enumerate() {
                match t {
                    Tok::Open => depth += 1,
                    Tok::Close => {
                        depth = depth.saturating_sub(1);
                        if inline.last().is_some_and(|(_, d)| *d == depth) {
                            inline.pop();
                        }
                    }
                    Tok::Ident(m) if m == "mod" && !matches!(i.checked_sub(1).map(|j| &toks[j]), Some(Tok::Path)) => {
                        let Some(Tok::Ident(name)) = toks.get(i + 1) else { continue };
                        let names: Vec<String> = inline.iter().map(|(n, _)| n.clone()).collect();
                        let mut child = module.clone();
                        child.extend(names.iter().cloned());
                        child.push(name.clone());
                        match toks.get(i + 2) {
                            Some(Tok::Semi) => {
                                let f = child_file(&file, owner, &names, name)
                                    .ok_or_else(|| format!("{}: no file for `mod {name};`", file.display()))?;
                                let is_owner = f.file_name().is_some_and(|n| n == "mod.rs");
                                files.push((f, child, is_owner));
                            }
                            Some(Tok::Open) => {
                                krate.modules.insert(child, module.clone());
                                inline.push((name.clone(), depth));
                            }
                            _ => {}
                        }
                    }
                    _ => {}
                }
            }
            sources.push((module, toks));
        }
        for (module, toks) in &sources {
            let children = |here: &[String], name: &str| {
                let mut p = here.to_vec();
                p.push(name.to_string());
                krate.modules.contains_key(&p)
            };
            let mut refs: Vec<(Vec<String>, Vec<String>)> = Vec::new();
            let mut inline: Vec<(String, usize)> = Vec::new();
            let mut depth = 0usize;
            let mut i = 0;
            while i < toks.len() {
                let mut here = module.clone();
                here.extend(inline.iter().map(|(n, _)| n.clone()));
                let after_path = matches!(i.checked_sub(1).map(|j| &toks[j]), Some(Tok::Path));
                match &toks[i] {
                    Tok::Open => depth += 1,
                    Tok::Close => {
                        depth = depth.saturating_sub(1);
                        if inline.last().is_some_and(|(_, d)| *d == depth) {
                            inline.pop();
                        }
                    }
                    Tok::Ident(m) if m == "mod" => {
                        if let (Some(Tok::Ident(name)), Some(Tok::Open)) = (toks.get(i + 1), toks.get(i + 2)) {
                            inline.push((name.clone(), depth));
                            depth += 1;
                            i += 3;
                            continue;
                        }
                    }
                    Tok::Ident(u) if u == "use" && !after_path => {
                        let mut paths = Vec::new();
                        i += 1;
                        use_tree(toks, &mut i, &[], &mut paths);
                        refs.extend(paths.into_iter().map(|p| (here.clone(), p)));
                        continue;
                    }
                    Tok::Ident(s) if !after_path && matches!(toks.get(i + 1), Some(Tok::Path)) => {
                        let mut path = vec![s.clone()];
                        let mut j = i + 1;
                        while let (Some(Tok::Path), Some(Tok::Ident(n))) = (toks.get(j), toks.get(j + 1)) {
                            path.push(n.clone());
                            j += 2;
                        }
                        refs.push((here.clone(), path));
                        i = j;
                        continue;
                    }
                    _ => {}
                }
                i += 1;
            }
            for (here, path) in refs {
                let Some(abs) = resolve(&here, &children, &path) else { continue };
                // The longest prefix that is a module, and the file it is in.
                let Some(target) = (0..=abs.len()).rev().find_map(|n| krate.modules.get(&abs[..n])) else { continue };
                if target != module {
                    krate.edges.entry(module.clone()).or_default().insert(target.clone());
                }
            }
        }
        Ok(krate)
    }
}

/// Every cycle of `edges`, one per strongly connected component of more
/// than one node (or a node naming itself), as the nodes along it with the
/// first repeated at the end.
fn cycles<N: Ord + Clone>(edges: &BTreeMap<N, BTreeSet<N>>) -> Vec<Vec<N>> {
    // Tarjan's strongly connected components.
    struct State<N> {
        index: BTreeMap<N, usize>,
        low: BTreeMap<N, usize>,
        stack: Vec<N>,
        on: BTreeSet<N>,
        sccs: Vec<Vec<N>>,
    }
    fn visit<N: Ord + Clone>(v: &N, edges: &BTreeMap<N, BTreeSet<N>>, s: &mut State<N>) {
        let n = s.index.len();
        s.index.insert(v.clone(), n);
        s.low.insert(v.clone(), n);
        s.stack.push(v.clone());
        s.on.insert(v.clone());
        for w in edges.get(v).into_iter().flatten() {
            if !s.index.contains_key(w) {
                visit(w, edges, s);
                let l = s.low[v].min(s.low[w]);
                s.low.insert(v.clone(), l);
            } else if s.on.contains(w) {
                let l = s.low[v].min(s.index[w]);
                s.low.insert(v.clone(), l);
            }
        }
        if s.low[v] == s.index[v] {
            let mut scc = Vec::new();
            loop {
                let w = s.stack.pop().expect("v is on the stack");
                s.on.remove(&w);
                scc.push(w.clone());
                if &w == v {
                    break;
                }
            }
            s.sccs.push(scc);
        }
    }
    let mut s = State { index: BTreeMap::new(), low: BTreeMap::new(), stack: vec![], on: BTreeSet::new(), sccs: vec![] };
    let nodes: BTreeSet<N> = edges.keys().chain(edges.values().flatten()).cloned().collect();
    for v in &nodes {
        if !s.index.contains_key(v) {
            visit(v, edges, &mut s);
        }
    }
    let mut out = Vec::new();
    for scc in s.sccs {
        let inside: BTreeSet<N> = scc.iter().cloned().collect();
        let start = inside.iter().next().expect("non-empty").clone();
        let self_loop = edges.get(&start).is_some_and(|e| e.contains(&start));
        if scc.len() < 2 && !self_loop {
            continue;
        }
        // A shortest way back to `start` inside the component (breadth first).
        let mut prev: BTreeMap<N, N> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([start.clone()]);
        let mut last = None;
        'search: while let Some(v) = queue.pop_front() {
            for w in edges.get(&v).into_iter().flatten().filter(|w| inside.contains(*w)) {
                if *w == start {
                    last = Some(v.clone());
                    break 'search;
                }
                if !prev.contains_key(w) {
                    prev.insert(w.clone(), v.clone());
                    queue.push_back(w.clone());
                }
            }
        }
        // From `start` to `last` (whose edge closes the cycle), then back.
        let mut way = vec![last.expect("a component has a cycle through each node")];
        while way.last() != Some(&start) {
            let v = prev[way.last().expect("non-empty")].clone();
            way.push(v);
        }
        way.reverse();
        way.push(start);
        out.push(way);
    }
    out.sort();
    out
}

fn show(m: &ModPath) -> String {
    if m.is_empty() {
        "crate".into()
    } else {
        format!("crate::{}", m.join("::"))
    }
}

/// The workspace's metadata (`cargo metadata`, with the dependency graph).
fn metadata() -> Value {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--offline"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cannot run cargo metadata");
    assert!(out.status.success(), "cargo metadata failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON")
}

/// Each workspace crate's name and root files (library and binaries).
fn workspace_roots(meta: &Value) -> Vec<(String, PathBuf)> {
    let members: BTreeSet<&str> = meta["workspace_members"].as_array().unwrap().iter().filter_map(|m| m.as_str()).collect();
    let mut out = Vec::new();
    for p in meta["packages"].as_array().unwrap() {
        if !members.contains(p["id"].as_str().unwrap_or("")) {
            continue;
        }
        for t in p["targets"].as_array().unwrap() {
            let kinds: Vec<&str> = t["kind"].as_array().unwrap().iter().filter_map(|k| k.as_str()).collect();
            if kinds.iter().any(|k| *k == "lib" || *k == "bin") {
                let name = format!("{} ({} {})", p["name"].as_str().unwrap(), kinds.join(","), t["name"].as_str().unwrap());
                out.push((name, PathBuf::from(t["src_path"].as_str().unwrap())));
            }
        }
    }
    out
}

#[test]
fn no_import_circle_in_any_crate() {
    let meta = metadata();
    let roots = workspace_roots(&meta);
    for want in ["raytri-spec", "raytri-golden", "raytri-rtl", "raytri-sim", "raytri-flow", "raytri-tools", "raytri (lib", "raytri (bin"] {
        assert!(roots.iter().any(|(n, _)| n.starts_with(want)), "no crate {want} among {roots:?}");
    }
    let mut found = BTreeSet::new();
    for (name, root) in &roots {
        let krate = Crate::read(root).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(krate.modules.len() > 1 || name.starts_with("raytri-tools"), "{name}: read no module but the root");
        for c in cycles(&krate.edges) {
            found.insert(format!("{name}: {}", c.iter().map(show).collect::<Vec<_>>().join(" -> ")));
        }
    }
    assert!(
        found.is_empty(),
        "import circles (each module names the next; break each by moving what they share to a module of its own):\n{}",
        found.iter().map(|c| c.as_str()).collect::<Vec<_>>().join("\n")
    );
}

#[test]
fn no_clap_below_the_command_line() {
    let meta = metadata();
    let members: BTreeSet<&str> = meta["workspace_members"].as_array().unwrap().iter().filter_map(|m| m.as_str()).collect();
    let name_of: BTreeMap<&str, &str> =
        meta["packages"].as_array().unwrap().iter().map(|p| (p["id"].as_str().unwrap(), p["name"].as_str().unwrap())).collect();
    // Normal (not dev, not build) dependencies of each package.
    let mut deps: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for n in meta["resolve"]["nodes"].as_array().unwrap() {
        let normal = n["deps"].as_array().unwrap().iter().filter(|d| {
            d["dep_kinds"].as_array().unwrap().iter().any(|k| k["kind"].is_null())
        });
        deps.insert(n["id"].as_str().unwrap(), normal.map(|d| d["pkg"].as_str().unwrap()).collect());
    }
    let mut checked = 0;
    for m in &members {
        if name_of[m] == "raytri" {
            continue;
        }
        checked += 1;
        // Breadth first over its dependencies, remembering the way.
        let mut via: BTreeMap<&str, &str> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([*m]);
        while let Some(p) = queue.pop_front() {
            for &d in deps.get(p).into_iter().flatten() {
                if d != *m && !via.contains_key(d) {
                    via.insert(d, p);
                    queue.push_back(d);
                }
            }
        }
        if let Some(&clap) = via.keys().find(|d| name_of[**d].starts_with("clap")) {
            let mut way = vec![name_of[clap]];
            let mut p = clap;
            while p != *m {
                p = via[p];
                way.push(name_of[p]);
            }
            way.reverse();
            panic!("{} depends on clap (the command line's library): {}", name_of[m], way.join(" -> "));
        }
    }
    assert!(checked >= 6, "checked only {checked} crates below the command line");
}

#[cfg(test)]
mod finder {
    use super::*;

    fn graph(e: &[(&'static str, &'static str)]) -> BTreeMap<&'static str, BTreeSet<&'static str>> {
        let mut g: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
        for &(a, b) in e {
            g.entry(a).or_default().insert(b);
        }
        g
    }

    #[test]
    fn finds_a_planted_cycle_and_none_in_a_tree() {
        let g = graph(&[("dut", "rti_driver"), ("rti_driver", "fpu_driver"), ("fpu_driver", "dut"), ("fpu_driver", "verilog"), ("dut", "verilog")]);
        assert_eq!(cycles(&g), vec![vec!["dut", "rti_driver", "fpu_driver", "dut"]]);
        let g = graph(&[("a", "b"), ("b", "c"), ("a", "c"), ("c", "d")]);
        assert!(cycles(&g).is_empty());
        let g = graph(&[("a", "a")]);
        assert_eq!(cycles(&g), vec![vec!["a", "a"]]);
        let g = graph(&[("a", "b"), ("b", "a"), ("c", "d"), ("d", "c")]);
        assert_eq!(cycles(&g).len(), 2);
    }

    #[test]
    fn reads_references_and_skips_comments_and_strings() {
        let t = tokens("use crate::a::{b, c::{self, D}}; // crate::x::y\n let s = \"super::z\"; let r = r#\"self::q\"#; 'a'; '\\n'; x::<u8>");
        let mut i = 1;
        let mut paths = Vec::new();
        use_tree(&t, &mut i, &[], &mut paths);
        assert_eq!(paths, vec![vec!["crate", "a", "b"], vec!["crate", "a", "c"], vec!["crate", "a", "c", "D"]]);
        let idents: Vec<&Tok> = t.iter().filter(|t| matches!(t, Tok::Ident(s) if s == "x" || s == "super" || s == "self" || s == "q")).collect();
        assert_eq!(idents, vec![&Tok::Ident("self".into()), &Tok::Ident("x".into())]);
    }

    /// A crate on disk with the harness' old circle (dut → rti_driver →
    /// fpu_driver → dut, through `use super::`, `crate::` in code and a child
    /// module path), and the same crate with the circle broken.
    #[test]
    fn finds_a_planted_circle_in_a_crate() {
        let dir = std::env::temp_dir().join(format!("raytri-structure-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("host")).unwrap();
        let write = |f: &str, t: &str| std::fs::write(dir.join(f), t).unwrap();
        write("lib.rs", "//! crate::fpu_driver in a comment\npub mod dut;\npub mod rti_driver;\npub mod fpu_driver;\npub mod verilog;\npub mod host;\n");
        write("dut.rs", "use super::rti_driver::{self, Trace};\npub enum Backend { Native }\n#[cfg(test)]\nmod tests { use super::*; }\n");
        write("rti_driver.rs", "pub fn waivers() -> &'static str { crate::fpu_driver::WAIVERS }\n");
        write("fpu_driver.rs", "pub const WAIVERS: &str = \"crate::verilog\";\npub fn run(b: crate::dut::Backend) {}\n");
        write("verilog.rs", "mod inner { use super::*; pub fn f() { super::super::host::line::g() } }\n");
        write("host/mod.rs", "pub mod line;\n");
        write("host/line.rs", "use crate::verilog as v;\npub fn g() {}\n");
        let k = Crate::read(&dir.join("lib.rs")).unwrap();
        let m = |s: &str| -> ModPath { if s.is_empty() { vec![] } else { s.split("::").map(String::from).collect() } };
        assert!(k.modules.contains_key(&m("host::line")) && k.modules[&m("verilog::inner")] == m("verilog"));
        assert_eq!(k.edges[&m("verilog")], BTreeSet::from([m("host::line")]));
        assert_eq!(k.edges[&m("host::line")], BTreeSet::from([m("verilog")]));
        let found = cycles(&k.edges);
        assert_eq!(found, vec![vec![m("dut"), m("rti_driver"), m("fpu_driver"), m("dut")], vec![m("host::line"), m("verilog"), m("host::line")]]);
        // Broken: the waivers beside the runner, the back end on its own.
        write("lib.rs", "pub mod backend;\npub mod dut;\npub mod rti_driver;\npub mod fpu_driver;\npub mod verilog;\n");
        write("backend.rs", "pub enum Backend { Native }\n");
        write("dut.rs", "use super::rti_driver::{self, Trace};\npub use super::backend::Backend;\n");
        write("rti_driver.rs", "pub fn waivers() -> &'static str { crate::verilog::WAIVERS }\n");
        write("fpu_driver.rs", "pub fn run(b: crate::backend::Backend) {}\n");
        write("verilog.rs", "pub const WAIVERS: &str = \"\";\n");
        let k = Crate::read(&dir.join("lib.rs")).unwrap();
        assert!(cycles(&k.edges).is_empty(), "{:?}", k.edges);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
