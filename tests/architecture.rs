//! The layers of `ARCHITECTURE.md`, checked on the source: every path a
//! file of `src/` names through `crate::` (or `$crate::` in a macro) must
//! be in its own layer or a layer above it; nothing under `src/kernel/`
//! may name anything outside `kernel`; the edges are named by nothing; and
//! the modules' imports form no cycle except the one the data types are
//! allowed (a type's methods return the others' types).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The layer of a module of the crate, by its first path segment, from 0
/// (the kernel) to 5 (the edges).
fn layer_of_module(module: &str) -> Option<usize> {
    Some(match module {
        "kernel" => 0,
        "frame" | "scalar" | "notation" | "impls" => 1,
        "vector" | "tensor" | "transform" | "rotation" | "euler_parameters" | "kinematics"
        | "batch" | "orthonormal" | "point" | "pose" | "euler_angles" => 2,
        "product" => 3,
        "propagation" | "wahba" => 4,
        "serde_impls" | "strategies" | "interop" => EDGES,
        _ => return None,
    })
}

/// The layer of the data types, whose files may name each other.
const DATA_TYPES: usize = 2;

/// The layer of the edges (serde, strategies, interop): they reach every
/// type through its public constructors and nothing names them.
const EDGES: usize = 5;

/// The module of an item re-exported at the crate root.
fn module_of_root_item(item: &str) -> Option<&'static str> {
    Some(match item {
        "Column" | "Row" | "NormalizeError" => "vector",
        "Tensor" => "tensor",
        "Transform" => "transform",
        "Rotation" | "AxisAngleError" => "rotation",
        "EulerParameters" | "EulerParametersError" | "EulerParametersRate" => "euler_parameters",
        "Frame" | "frame" => "frame",
        "Scalar" => "scalar",
        "Notation" | "Latex" | "Named" => "notation",
        "RotationMatrixError" | "TOLERANCE_IN_EPSILON" => "orthonormal",
        "Point" => "point",
        "Pose" | "PoseError" | "RigidMotion" => "pose",
        _ => return None,
    })
}

/// The layer of a file of `src/`, or `None` for `lib.rs`, which declares
/// the modules.
fn layer_of_file(relative: &Path) -> Option<usize> {
    let first = relative.components().next()?.as_os_str().to_str()?;
    let module = first.strip_suffix(".rs").unwrap_or(first);
    if module == "lib" {
        return None;
    }
    layer_of_module(module).or_else(|| panic!("{relative:?} is in no layer: add it to the map"))
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a file without its comments (doc comments name items for
/// links, which is no import).
fn code(text: &str) -> String {
    text.lines()
        .map(|line| match line.find("//") {
            Some(i) => &line[..i],
            None => line,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The first segments of every path after `crate::`, with the items of a
/// `crate::{a, b::c}` group each counted.
fn crate_paths(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        let after = &rest[i + "crate::".len()..];
        if let Some(group) = after.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for item in group[..end].split(',') {
                let head = item.trim().split("::").next().unwrap_or("").trim();
                if !head.is_empty() {
                    out.push(head.to_owned());
                }
            }
        } else {
            let head: String = after
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            out.push(head);
        }
        rest = after;
    }
    out
}

#[test]
fn every_file_imports_only_its_own_layer_or_the_layers_above() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut violations = BTreeMap::new();
    let mut checked = 0;
    for path in &all {
        let relative = path.strip_prefix(&src).unwrap();
        let Some(layer) = layer_of_file(relative) else {
            continue;
        };
        let text = std::fs::read_to_string(path).unwrap();
        for head in crate_paths(&code(&text)) {
            checked += 1;
            let module = module_of_root_item(&head).unwrap_or(&head);
            let target = layer_of_module(module)
                .unwrap_or_else(|| panic!("{relative:?} names crate::{head}, in no layer"));
            let in_kernel = layer == 0;
            if target > layer || (in_kernel && module != "kernel") {
                violations
                    .entry(relative.display().to_string())
                    .or_insert_with(Vec::new)
                    .push(head);
            }
        }
    }
    assert!(
        checked > 100,
        "only {checked} paths found: the parser is broken"
    );
    assert!(
        violations.is_empty(),
        "imports that run up the layers: {violations:?}"
    );
}

#[test]
fn the_kernel_names_nothing_outside_itself() {
    let kernel = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/kernel");
    let mut all = Vec::new();
    files(&kernel, &mut all);
    assert!(all.len() >= 8);
    for path in all {
        let text = code(&std::fs::read_to_string(&path).unwrap());
        for head in crate_paths(&text) {
            assert_eq!(head, "kernel", "{path:?} names crate::{head}");
        }
        assert!(
            !text.contains("super::super"),
            "{path:?} climbs out of the kernel"
        );
    }
}

/// The node of a file in the import graph: its module by the first path
/// segment, and each file of the kernel on its own (`kernel::vector`), as
/// the kernel must be acyclic file by file.
fn node_of_file(relative: &Path) -> Option<String> {
    let mut parts = relative
        .components()
        .map(|c| c.as_os_str().to_str().unwrap());
    let first = parts.next()?;
    let module = first.strip_suffix(".rs").unwrap_or(first);
    match module {
        "lib" => None,
        "kernel" => {
            let file = parts.next()?;
            Some(format!(
                "kernel::{}",
                file.strip_suffix(".rs").unwrap_or(file)
            ))
        }
        _ => Some(module.to_owned()),
    }
}

/// Every module's imports: `crate::` paths (a root item counted as its
/// module) and, inside the kernel, `super::` paths between its files.
fn import_graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for path in &all {
        let relative = path.strip_prefix(&src).unwrap();
        let Some(node) = node_of_file(relative) else {
            continue;
        };
        let text = code(&std::fs::read_to_string(path).unwrap());
        let targets = graph.entry(node.clone()).or_default();
        if node.starts_with("kernel::") {
            let mut rest = text.as_str();
            while let Some(i) = rest.find("super::") {
                rest = &rest[i + "super::".len()..];
                let file: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !file.is_empty() && file != "super" {
                    targets.insert(format!("kernel::{file}"));
                }
            }
        }
        for head in crate_paths(&text) {
            let module = module_of_root_item(&head).unwrap_or(&head);
            // `crate::kernel::x` inside the kernel is its file x; from
            // outside, the kernel is below everything and closes no cycle.
            if module != "kernel" && !node.starts_with("kernel::") {
                targets.insert(module.to_owned());
            }
        }
        targets.remove(&node);
    }
    graph
}

/// The strongly connected components of more than one node (Tarjan):
/// each is a set of modules that import one another in a circle.
fn cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<BTreeSet<String>> {
    struct Search<'a> {
        graph: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        found: Vec<BTreeSet<String>>,
    }
    impl<'a> Search<'a> {
        fn visit(&mut self, v: &'a str) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            for w in self.graph.get(v).into_iter().flatten() {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let low = self.low[v].min(self.low[w]);
                    self.low.insert(v, low);
                } else if self.stack.contains(&w) {
                    let low = self.low[v].min(self.index[w]);
                    self.low.insert(v, low);
                }
            }
            if self.low[v] == self.index[v] {
                let mut component = BTreeSet::new();
                while let Some(w) = self.stack.pop() {
                    component.insert(w.to_owned());
                    if w == v {
                        break;
                    }
                }
                if component.len() > 1 {
                    self.found.push(component);
                }
            }
        }
    }
    let mut search = Search {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        found: Vec::new(),
    };
    for v in graph.keys() {
        if !search.index.contains_key(v.as_str()) {
            search.visit(v);
        }
    }
    search.found
}

fn layer_of_node(node: &str) -> usize {
    let module = node.split("::").next().unwrap();
    layer_of_module(module).unwrap_or_else(|| panic!("{node} is in no layer"))
}

#[test]
fn no_import_cycle_except_among_the_data_types() {
    let graph = import_graph();
    assert!(
        graph.keys().filter(|n| n.starts_with("kernel::")).count() >= 12,
        "the kernel's files are missing from {graph:?}"
    );
    let bad: Vec<_> = cycles(&graph)
        .into_iter()
        .filter(|c| c.iter().any(|n| layer_of_node(n) != DATA_TYPES))
        .collect();
    assert!(bad.is_empty(), "import cycles: {bad:?}");
}

#[test]
fn the_edges_are_named_by_nothing_outside_them() {
    let graph = import_graph();
    for (node, targets) in &graph {
        if layer_of_node(node) == EDGES {
            continue;
        }
        for target in targets {
            assert_ne!(
                layer_of_node(target),
                EDGES,
                "{node} names the edge {target}"
            );
        }
    }
}

/// The names of the error types a file defines: `pub enum XError` and
/// `pub struct XError`.
fn error_types_defined(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    for keyword in ["pub enum ", "pub struct "] {
        let mut rest = code;
        while let Some(i) = rest.find(keyword) {
            rest = &rest[i + keyword.len()..];
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if name.ends_with("Error") {
                out.push(name);
            }
        }
    }
    out
}

#[test]
fn every_public_error_is_defined_in_kernel_error() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    let mut in_kernel = Vec::new();
    for path in &all {
        let relative = path.strip_prefix(&src).unwrap();
        let defined = error_types_defined(&code(&std::fs::read_to_string(path).unwrap()));
        if relative == Path::new("kernel/error.rs") {
            in_kernel = defined;
        } else {
            assert!(
                defined.is_empty(),
                "{relative:?} defines {defined:?}: define errors in src/kernel/error.rs and re-export them"
            );
        }
    }
    assert!(
        in_kernel.len() >= 9 && in_kernel.iter().any(|e| e == "WahbaError"),
        "kernel/error.rs defines only {in_kernel:?}"
    );
    assert_eq!(
        error_types_defined("pub enum AError<T> {}\npub struct B;\npub struct CError {}"),
        ["AError", "CError"]
    );
}

#[test]
fn the_cycle_finder_finds_a_circle_and_only_a_circle() {
    let graph = |edges: &[(&str, &str)]| {
        let mut g: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for (a, b) in edges {
            g.entry((*a).to_owned())
                .or_default()
                .insert((*b).to_owned());
            g.entry((*b).to_owned()).or_default();
        }
        g
    };
    let circle = graph(&[("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")]);
    let found = cycles(&circle);
    assert_eq!(found.len(), 1);
    assert_eq!(found[0], ["a", "b", "c"].map(String::from).into());
    assert!(cycles(&graph(&[("a", "b"), ("b", "c"), ("a", "c")])).is_empty());
    let kernel = import_graph();
    assert!(kernel["kernel::quaternion"].contains("kernel::vector"));
    assert!(kernel["vector"].contains("tensor"));
}

#[test]
fn the_parser_sees_a_group_and_a_path() {
    let paths = crate_paths("use crate::{Column, kernel::matrix};\nlet x = crate::frame::Tags;");
    assert_eq!(paths, ["Column", "kernel", "frame"]);
    assert_eq!(code("a // crate::propagation\nb"), "a \nb");
}
