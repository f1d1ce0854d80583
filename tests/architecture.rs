//! The layers of `ARCHITECTURE.md`, checked on the source: every path a
//! file of `src/` names through `crate::` (or `$crate::` in a macro) must
//! be in its own layer or a layer above it, and nothing under
//! `src/kernel/` may name anything outside `kernel`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The layer of a module of the crate, by its first path segment, from 0
/// (the kernel) to 4 (the algorithms).
fn layer_of_module(module: &str) -> Option<usize> {
    Some(match module {
        "kernel" => 0,
        "frame" | "scalar" | "notation" | "impls" => 1,
        "vector" | "tensor" | "transform" | "rotation" | "euler_parameters" | "kinematics"
        | "batch" | "orthonormal" | "point" | "pose" | "euler_angles" => 2,
        "wahba" => 4,
        "product" => 3,
        "attitude" | "serde_impls" | "strategies" | "interop" => 4,
        _ => return None,
    })
}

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
        "Pose" | "PoseError" => "pose",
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

#[test]
fn the_parser_sees_a_group_and_a_path() {
    let paths = crate_paths("use crate::{Column, kernel::matrix};\nlet x = crate::frame::Tags;");
    assert_eq!(paths, ["Column", "kernel", "frame"]);
    assert_eq!(code("a // crate::attitude\nb"), "a \nb");
}
