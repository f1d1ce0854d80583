//! The naming rule of `ARCHITECTURE.md` ("## Naming"), checked on the
//! public-API snapshot (`api/hassenpflug.txt`, `api/hassenpflug-frames.txt`,
//! written by `cargo run -p api-snapshot -- bless`, checked against the
//! code in CI by `-- check`): every public function or inherent method
//! that returns `Result<..>` is named `try_*`, every one that returns
//! `Option<..>` is named `try_*` or `checked_*`, unless it is on
//! [`EXCEPTIONS`]. Trait methods (`trait-fn` lines, trait impls) are
//! exempt: their names are the trait's. A stale exception (naming no
//! function, or one that keeps the rule anyway) fails too.

use std::collections::BTreeSet;
use std::path::Path;

/// The snapshots the rule is checked on.
const SNAPSHOTS: &[&str] = &["api/hassenpflug.txt", "api/hassenpflug-frames.txt"];

/// Functions allowed to break the rule, each with why: a name from the
/// literature for a computation whose failure is part of its answer, not
/// a fallible constructor or conversion.
const EXCEPTIONS: &[(&str, &str)] = &[
    // The record helpers for other crates' `Serialize`/`Deserialize`
    // impls follow serde's own names, whose `serialize` and `deserialize`
    // return `Result` too.
    (
        "hassenpflug::serde_impls::save",
        "serde's convention: a serialize step returns Result",
    ),
    (
        "hassenpflug::serde_impls::load",
        "serde's convention: a deserialize step returns Result",
    ),
    // Wahba's problem: the solvers keep their names from the literature
    // (Davenport's q-method, Shuster's QUEST, Markley's SVD method, TRIAD);
    // `try_quest` names no method anyone knows. Each can fail on the data
    // (too few or parallel observations, a non-unique optimum).
    (
        "hassenpflug::wahba::q_method",
        "Davenport's q-method, named as in the literature; fails on the data",
    ),
    (
        "hassenpflug::wahba::quest",
        "Shuster's QUEST, named as in the literature; fails on the data",
    ),
    (
        "hassenpflug::wahba::svd",
        "Markley's SVD method, named as in the literature; fails on the data",
    ),
    (
        "hassenpflug::wahba::triad",
        "the TRIAD method, named as in the literature; fails on parallel pairs",
    ),
    (
        "hassenpflug::wahba::register",
        "point-set registration (Horn/Kabsch), a solver; fails on degenerate point sets",
    ),
];

/// What a function must be named by the rule, from its return type.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Returns {
    Result,
    Option,
    Other,
}

impl Returns {
    fn keeps_rule(self, name: &str) -> bool {
        match self {
            Returns::Result => name.starts_with("try_"),
            Returns::Option => name.starts_with("try_") || name.starts_with("checked_"),
            Returns::Other => true,
        }
    }
}

/// A `fn` line of a snapshot: the function's path and what it returns
/// (`None` for any other line: items, `trait-fn`, impls).
fn parse(line: &str) -> Option<(String, Returns)> {
    let mut rest = line;
    loop {
        if let Some(r) = ["const ", "async ", "unsafe "]
            .iter()
            .find_map(|q| rest.strip_prefix(q))
        {
            rest = r;
        } else if let Some(r) = rest.strip_prefix("extern \"") {
            rest = r.split_once("\" ")?.1;
        } else {
            break;
        }
    }
    let rest = rest.strip_prefix("fn ")?;
    let end = rest.find(['<', '('])?;
    let path = rest[..end].to_string();
    // The parameters' closing parenthesis, then ` -> ` and the type.
    let open = rest.find('(')?;
    let mut depth = 0usize;
    let mut close = None;
    for (i, c) in rest[open..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    close = Some(open + i);
                    break;
                }
            }
            _ => {}
        }
    }
    let after = &rest[close? + 1..];
    let returns = match after.strip_prefix(" -> ") {
        Some(ty) if ty.starts_with("Result<") => Returns::Result,
        Some(ty) if ty.starts_with("Option<") => Returns::Option,
        _ => Returns::Other,
    };
    Some((path, returns))
}

#[test]
fn public_functions_returning_result_or_option_are_named_try_or_checked() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut functions = Vec::new();
    for file in SNAPSHOTS {
        let text = std::fs::read_to_string(root.join(file)).unwrap_or_else(|e| {
            panic!("{file}: {e} (write it with `cargo run -p api-snapshot -- bless`)")
        });
        functions.extend(
            text.lines()
                .filter(|l| !l.starts_with('#'))
                .filter_map(parse),
        );
    }
    assert!(
        functions.len() > 100,
        "only {} public functions found in {SNAPSHOTS:?}: is the snapshot's format the one this test reads?",
        functions.len()
    );
    let excepted: BTreeSet<&str> = EXCEPTIONS.iter().map(|(path, _)| *path).collect();
    let mut offenders = Vec::new();
    for (path, returns) in &functions {
        let name = path.rsplit("::").next().unwrap_or(path);
        if !returns.keeps_rule(name) && !excepted.contains(path.as_str()) {
            let wanted = match returns {
                Returns::Result => "try_*",
                _ => "try_* or checked_*",
            };
            offenders.push(format!(
                "  {path} returns {returns:?}<..>: name it {wanted}"
            ));
        }
    }
    let mut stale = Vec::new();
    for (path, why) in EXCEPTIONS {
        let found: Vec<Returns> = functions
            .iter()
            .filter(|(p, _)| p == path)
            .map(|(_, r)| *r)
            .collect();
        let name = path.rsplit("::").next().unwrap_or(path);
        if found.is_empty() {
            stale.push(format!("  {path} ({why}): no such public function"));
        } else if found.iter().all(|r| r.keeps_rule(name)) {
            stale.push(format!("  {path} ({why}): keeps the rule now"));
        }
    }
    offenders.dedup();
    let mut message = String::new();
    if !offenders.is_empty() {
        message += &format!(
            "{} public functions break the naming rule (ARCHITECTURE.md, \"## Naming\"):\n{}\n",
            offenders.len(),
            offenders.join("\n")
        );
    }
    if !stale.is_empty() {
        message += &format!(
            "stale entries of EXCEPTIONS (tests/naming.rs), remove them:\n{}\n",
            stale.join("\n")
        );
    }
    assert!(message.is_empty(), "\n{message}");
}

#[test]
fn the_parser_reads_the_snapshot_lines() {
    assert_eq!(
        parse("fn hassenpflug::Rotation::try_from_axis_angle(axis: Column<S, T>, angle: T) -> Result<Self, AxisAngleError>"),
        Some(("hassenpflug::Rotation::try_from_axis_angle".into(), Returns::Result))
    );
    assert_eq!(
        parse("const fn hassenpflug::Tensor::try_inverse<U>(self, f: impl Fn(T) -> (T, T)) -> Option<Tensor<B, A, T>> where U: Copy"),
        Some(("hassenpflug::Tensor::try_inverse".into(), Returns::Option))
    );
    assert_eq!(
        parse("fn hassenpflug::Column::dot(self, other: Self) -> T"),
        Some(("hassenpflug::Column::dot".into(), Returns::Other))
    );
    assert_eq!(
        parse("fn hassenpflug::Column::set(&mut self, f: fn() -> Result<(), ()>)"),
        Some(("hassenpflug::Column::set".into(), Returns::Other))
    );
    assert_eq!(
        parse("trait-fn hassenpflug::Notation::fmt_named(&self, symbol: &str, f: &mut Formatter<'_>) -> Result"),
        None
    );
    assert_eq!(parse("impl Clone for Column<A, T>"), None);
}
