//! The layering of docs/decisions.md#d-io-8: no two modules use each other, in the library
//! and in the command line, at the top level (`ship`, `broaching`) and one level down
//! (`risk::longterm`, `commands::spectrum`). A cycle fails here with the pair named.
//!
//! The module graph is read from the sources: every `crate::a::b` path and `super::x` path
//! outside comments and `#[cfg(test)]` modules is an edge.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module path of a source file, cut to `depth` parts (`risk/longterm.rs` → `risk::longterm`).
fn module_of(rel: &Path, depth: usize) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .with_extension("")
        .iter()
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|l| l == "mod") {
        parts.pop();
    }
    parts.truncate(depth);
    parts
}

/// The identifiers of a path that starts at byte `at` of `line` (`a::b::C` → [a, b, C]).
fn path_at(line: &str, at: usize) -> Vec<String> {
    line[at..]
        .split("::")
        .map(|s| {
            s.chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect::<String>()
        })
        .take_while(|s| !s.is_empty())
        .collect()
}

fn graph(src: &Path, depth: usize) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut g: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(src).unwrap();
        if rel == Path::new("lib.rs") || rel == Path::new("main.rs") {
            continue;
        }
        let me = module_of(rel, depth);
        let text = std::fs::read_to_string(&f).unwrap();
        let code = text.split("#[cfg(test)]").next().unwrap();
        for line in code.lines().filter(|l| !l.trim_start().starts_with("//")) {
            for (at, _) in line.match_indices("crate::") {
                let mut t = path_at(line, at + "crate::".len());
                t.retain(|s| s.chars().next().is_some_and(|c| c.is_ascii_lowercase()));
                t.truncate(depth);
                if !t.is_empty() && !t.starts_with(&me) && !me.starts_with(&t) {
                    g.entry(me.clone()).or_default().insert(t);
                }
            }
            for (at, _) in line.match_indices("super::") {
                if at > 0 && line.as_bytes()[at - 1] == b':' {
                    continue;
                }
                let name = path_at(line, at + "super::".len());
                let Some(first) = name
                    .first()
                    .filter(|s| s.chars().next().is_some_and(|c| c.is_ascii_lowercase()))
                else {
                    continue;
                };
                let full = module_of(rel, usize::MAX);
                let mut parent = full[..full.len().saturating_sub(1)].to_vec();
                parent.push(first.clone());
                parent.truncate(depth);
                if parent != me {
                    g.entry(me.clone()).or_default().insert(parent);
                }
            }
        }
    }
    g
}

fn cycles(src: &Path, depth: usize) -> Vec<String> {
    let g = graph(src, depth);
    let mut found = Vec::new();
    for (a, uses) in &g {
        for b in uses {
            if a < b && g.get(b).is_some_and(|u| u.contains(a)) {
                found.push(format!("{} <-> {}", a.join("::"), b.join("::")));
            }
        }
    }
    found
}

#[test]
fn no_module_uses_a_module_that_uses_it() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for src in [root.join("src"), root.join("../searisk-cli/src")] {
        for depth in [1, 2] {
            let c = cycles(&src, depth);
            assert!(c.is_empty(), "{}: module cycles {c:?}", src.display());
        }
    }
}

#[test]
fn the_graph_reader_sees_a_cycle() {
    // The oracle of the test above, on a two-file tree with a cycle and a commented-out edge.
    let dir = std::env::temp_dir().join(format!("searisk-arch-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("b")).unwrap();
    std::fs::write(dir.join("a.rs"), "use crate::b::x::Y;\n// use crate::c;\n").unwrap();
    std::fs::write(dir.join("b/mod.rs"), "pub mod x;\n").unwrap();
    std::fs::write(dir.join("b/x.rs"), "use crate::a::Z;\n").unwrap();
    std::fs::write(dir.join("c.rs"), "").unwrap();
    assert_eq!(cycles(&dir, 1), vec!["a <-> b".to_string()]);
    assert!(!graph(&dir, 1)[&vec!["a".to_string()]].contains(&vec!["c".to_string()]));
    std::fs::remove_dir_all(&dir).unwrap();
}
