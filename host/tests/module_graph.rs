//! The host's modules import each other without circles.
//!
//! The graph: one node per module file under `host/src/` (`a/b.rs` and `a/b/mod.rs` are
//! `a::b`); an edge from a module to every other module its code names by a `crate::` or
//! `super::` path (in `use` lines and inline paths, comments skipped), resolved to the deepest
//! module the path reaches; a path may also start at a child module (`stress::late` in `plot`). A module naming one of its own ancestors is not an edge: that is
//! how a module is split into files (the child works for its parent). Any other circle (a
//! module reaching itself through its siblings, cousins or descendants) fails this test with
//! the circle printed. The `granshear_io` library's modules (`scene`, `output::checkpoint`)
//! are the same files, so one graph covers the library and the binary.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module path of a source file relative to `src` (`main.rs` and `lib.rs` are the root).
fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().expect("a file name");
    let stem = last.trim_end_matches(".rs");
    if !matches!(stem, "mod" | "main" | "lib") {
        parts.push(stem.to_string());
    }
    parts
}

/// The paths a line names after `crate::`, (a chain of) `super::` or the name of a child
/// module of `here` (`stress::late` in `plot`), made absolute; `use a::{b, c}` groups give one
/// path per member's first segment.
fn named_paths(line: &str, here: &[String], modules: &BTreeSet<Vec<String>>) -> Vec<Vec<String>> {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let chars: Vec<char> = line.chars().collect();
    let mut found = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let word: String = chars[i..].iter().take_while(|&&c| ident(c)).collect();
        let at_start = i == 0 || !(ident(chars[i - 1]) || chars[i - 1] == ':');
        if word.is_empty() || !at_start || !chars[i + word.len()..].starts_with(&[':', ':']) {
            i += word.len().max(1);
            continue;
        }
        let mut child = here.to_vec();
        child.push(word.clone());
        let mut base = match word.as_str() {
            "crate" => Vec::new(),
            "super" => here[..here.len().saturating_sub(1)].to_vec(),
            _ if modules.contains(&child) => child,
            _ => {
                i += word.len();
                continue;
            }
        };
        let mut j = i + word.len() + 2;
        loop {
            let seg: String = chars[j..].iter().take_while(|&&c| ident(c)).collect();
            if seg.is_empty() {
                if chars.get(j) == Some(&'{') {
                    let close = chars[j..]
                        .iter()
                        .position(|&c| c == '}')
                        .map_or(chars.len(), |k| j + k);
                    let inner: String = chars[j + 1..close].iter().collect();
                    for m in inner.split(',') {
                        let first: String = m.trim().chars().take_while(|&c| ident(c)).collect();
                        if !first.is_empty() && first != "self" {
                            let mut p = base.clone();
                            p.push(first);
                            found.push(p);
                        }
                    }
                    j = close;
                }
                found.push(base);
                break;
            }
            j += seg.len();
            if seg == "super" {
                base.pop();
            } else {
                base.push(seg);
            }
            if chars[j..].starts_with(&[':', ':']) {
                j += 2;
            } else {
                found.push(base);
                break;
            }
        }
        i = j.max(i + 1);
    }
    found
}

/// The deepest known module on `path`.
fn resolve(path: &[String], modules: &BTreeSet<Vec<String>>) -> Vec<String> {
    (0..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|p| modules.contains(p))
        .unwrap_or_default()
}

/// A circle through `start` in `graph`, if any (depth-first search).
fn circle(
    graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
    node: &Vec<String>,
    stack: &mut Vec<Vec<String>>,
    done: &mut BTreeSet<Vec<String>>,
) -> Option<Vec<Vec<String>>> {
    if let Some(k) = stack.iter().position(|n| n == node) {
        let mut c = stack[k..].to_vec();
        c.push(node.clone());
        return Some(c);
    }
    if done.contains(node) {
        return None;
    }
    stack.push(node.clone());
    for next in graph.get(node).into_iter().flatten() {
        if let Some(c) = circle(graph, next, stack, done) {
            return Some(c);
        }
    }
    stack.pop();
    done.insert(node.clone());
    None
}

fn graph_of(src: &Path) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let mut files = Vec::new();
    sources(src, &mut files);
    let modules: BTreeSet<Vec<String>> = files
        .iter()
        .map(|f| module_of(f.strip_prefix(src).expect("under src")))
        .collect();
    let mut graph: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    for f in &files {
        let rel = f.strip_prefix(src).expect("under src");
        let here = module_of(rel);
        let text = std::fs::read_to_string(f).expect("a readable source file");
        let edges = graph.entry(here.clone()).or_default();
        for line in text.lines() {
            let code = line.split("//").next().unwrap_or("");
            for p in named_paths(code, &here, &modules) {
                let to = resolve(&p, &modules);
                let ancestor = here.starts_with(&to);
                if !ancestor {
                    edges.insert(to);
                }
            }
        }
    }
    graph
}

#[test]
fn the_host_modules_have_no_import_circles() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph = graph_of(&src);
    assert!(
        graph.len() > 40,
        "only {} modules found under {}",
        graph.len(),
        src.display()
    );
    let mut done = BTreeSet::new();
    for node in graph.keys() {
        if let Some(c) = circle(&graph, node, &mut Vec::new(), &mut done) {
            let names: Vec<String> = c
                .iter()
                .map(|m| format!("crate::{}", m.join("::")))
                .collect();
            panic!("import circle: {}", names.join(" -> "));
        }
    }
}

#[test]
fn the_check_finds_a_circle_and_resolves_paths() {
    // A circle through siblings is found; a child naming its parent is not an edge.
    let dir = std::env::temp_dir().join(format!("granshear-module-graph-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("a")).expect("temp dir");
    std::fs::write(dir.join("main.rs"), "mod a;\nmod b;\n").expect("write");
    std::fs::write(dir.join("a/mod.rs"), "mod x;\nfn g() { x::f(); }\n").expect("write");
    std::fs::write(
        dir.join("a/x.rs"),
        "use super::g; // the parent: no edge\nuse crate::b::{h, k};\n",
    )
    .expect("write");
    std::fs::write(dir.join("b.rs"), "fn q() { crate::a::x::f(); }\n").expect("write");
    let graph = graph_of(&dir);
    let a_x = vec!["a".to_string(), "x".to_string()];
    let b = vec!["b".to_string()];
    assert_eq!(graph[&vec!["a".to_string()]], BTreeSet::from([a_x.clone()]));
    assert_eq!(graph[&a_x], BTreeSet::from([b.clone()]));
    assert_eq!(graph[&b], BTreeSet::from([a_x.clone()]));
    let found = circle(&graph, &b, &mut Vec::new(), &mut BTreeSet::new());
    assert_eq!(found, Some(vec![b.clone(), a_x, b]));
    std::fs::remove_dir_all(&dir).expect("clean up");
}
