//! The public API of `hassenpflug` and `hassenpflug-frames` as text, one
//! line per public item, sorted: `api/hassenpflug.txt` and
//! `api/hassenpflug-frames.txt`.
//!
//! ```text
//! cargo run -p api-snapshot -- bless   # rewrite api/*.txt
//! cargo run -p api-snapshot -- check   # exit 1, with a diff, if they differ
//! ```
//!
//! Each crate is documented by `cargo rustdoc -p <crate> --lib` with every
//! feature (the strategies and the interop conversions are in the
//! snapshot; the kernel, public only under `--cfg hassenpflug_internals`,
//! is not), as rustdoc JSON (`RUSTC_BOOTSTRAP=1`,
//! `-Z unstable-options --output-format json`, private items not
//! documented) into `target/api-snapshot`, a target directory of its own
//! so that the normal build is not invalidated. The JSON is read as written
//! for [`FORMAT_VERSION`]; another toolchain writes another format, and
//! then `check` prints a line saying "skipped" and why, and exits 0 (the CI
//! toolchain, 1.95, writes this one, so CI really checks).
//!
//! An item's path is the one a user names it by: from the crate root
//! through public modules and `pub use` re-exports (items behind
//! `#[doc(hidden)]` are not in the JSON, so not here). An item reached by
//! several paths is written in full at the shortest one, and each other
//! path is a `use <path> = <shortest>` line. The lines, by kind:
//!
//! - `mod`, `struct`, `enum`, `union`, `trait`, `type`, `const`, `static`,
//!   `macro`: the item, with its generics and where-bounds (`const` and
//!   `static` with their types);
//! - `field`, `variant`: a struct's public fields, an enum's variants;
//! - `fn`: a free function or an inherent method, `fn path::Type::name<…>(
//!   params) -> ret where …`;
//! - `impl`: an inherent impl block's header (its bounds), and each trait
//!   implemented on a public type or for a public trait, `impl<…> Trait for
//!   Type`, with its associated types; auto-trait impls (`Send`, `Sync`,
//!   `Unpin`, `UnwindSafe`, `RefUnwindSafe`) and blanket impls (`From<T>
//!   for T`, `Into`, `Borrow`, `Any`, `ToOwned`, `TryFrom`, `TryInto`,
//!   `CloneToUninit`, …) are left out;
//! - `trait-fn`, `trait-const`, `trait-type`: a trait's items (`{ .. }`
//!   after a provided method).
//!
//! Types are written with the path a user names them by, without the
//! crate's own name; the standard library's by their name alone; other
//! crates' as `crate::Name` (`hassenpflug`'s by its snapshot's paths).

use serde_json::{Map, Value};
use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The rustdoc JSON `format_version` this tool reads (rustc 1.95).
const FORMAT_VERSION: u64 = 57;

/// The features each crate is documented with, as the header says.
const FEATURES: &str = "every feature";

/// (package, crate name, snapshot file), the core first: the frames
/// crate's types name the core's by the core's paths.
const CRATES: &[(&str, &str, &str)] = &[
    ("hassenpflug", "hassenpflug", "api/hassenpflug.txt"),
    (
        "hassenpflug-frames",
        "hassenpflug_frames",
        "api/hassenpflug-frames.txt",
    ),
];

fn main() -> ExitCode {
    let mode = std::env::args().nth(1).unwrap_or_default();
    if mode != "bless" && mode != "check" {
        eprintln!("usage: cargo run -p api-snapshot -- bless|check");
        return ExitCode::from(2);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let root = root.canonicalize().unwrap_or(root);
    match run(&root, mode == "bless") {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(message) => {
            eprintln!("api-snapshot: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Generates every snapshot, then writes them (`bless`) or compares them
/// with the committed files; `Ok(false)` when one differs.
fn run(root: &Path, bless: bool) -> Result<bool, String> {
    let target = root.join("target/api-snapshot");
    let mut core_paths = HashMap::new();
    let mut same = true;
    for &(package, crate_name, file) in CRATES {
        let json = rustdoc_json(root, &target, package, crate_name)?;
        let version = json["format_version"].as_u64().unwrap_or(0);
        if version != FORMAT_VERSION {
            let rustc = Command::new("rustc")
                .arg("--version")
                .output()
                .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
                .unwrap_or_default();
            let why = format!(
                "{rustc} writes rustdoc JSON format {version}, \
                 this tool reads format {FORMAT_VERSION} (rustc 1.95, the CI toolchain)"
            );
            if bless {
                return Err(format!("cannot bless: {why}"));
            }
            println!("api-snapshot: skipped: {why}");
            return Ok(true);
        }
        let api = Api::new(&json, crate_name, &core_paths);
        let text = api.render();
        if crate_name == "hassenpflug" {
            core_paths = api.definition_to_public();
        }
        let path = root.join(file);
        if bless {
            std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
            std::fs::write(&path, &text).map_err(|e| format!("{}: {e}", path.display()))?;
            println!(
                "api-snapshot: wrote {file} ({} lines)",
                text.lines().count()
            );
        } else {
            let old = std::fs::read_to_string(&path).unwrap_or_else(|_| {
                println!("api-snapshot: {file} is missing");
                String::new()
            });
            if old == text {
                println!("api-snapshot: {file} is the public API of {package}");
            } else {
                same = false;
                println!("api-snapshot: the public API of {package} differs from {file}:");
                print!("{}", diff(file, &old, &text));
            }
        }
    }
    if !same {
        println!(
            "api-snapshot: if the change is meant, run `cargo run -p api-snapshot -- bless`, \
             commit api/*.txt, and list the change in CHANGELOG.md"
        );
    }
    Ok(same)
}

/// Runs rustdoc for `package` and reads its JSON.
fn rustdoc_json(
    root: &Path,
    target: &Path,
    package: &str,
    crate_name: &str,
) -> Result<Value, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .env("RUSTC_BOOTSTRAP", "1")
        .env("CARGO_TARGET_DIR", target)
        .args([
            "rustdoc",
            "--quiet",
            "-p",
            package,
            "--lib",
            "--all-features",
        ])
        .args(["--", "-Z", "unstable-options", "--output-format", "json"])
        .status()
        .map_err(|e| format!("cannot run cargo rustdoc: {e}"))?;
    if !status.success() {
        return Err(format!("cargo rustdoc -p {package} failed ({status})"));
    }
    let file: PathBuf = target.join("doc").join(format!("{crate_name}.json"));
    let text = std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", file.display()))
}

/// A unified-style diff of two snapshots: the common head and tail
/// skipped, the middle by the longest common subsequence (or, if it is too
/// long for that, all removed then all added).
fn diff(file: &str, old: &str, new: &str) -> String {
    let a: Vec<&str> = old.lines().collect();
    let b: Vec<&str> = new.lines().collect();
    let head = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let tail = a[head..]
        .iter()
        .rev()
        .zip(b[head..].iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let (am, bm) = (&a[head..a.len() - tail], &b[head..b.len() - tail]);
    let mut ops: Vec<(char, &str)> = Vec::new();
    if am.len().saturating_mul(bm.len()) > 16_000_000 {
        ops.extend(am.iter().map(|l| ('-', *l)));
        ops.extend(bm.iter().map(|l| ('+', *l)));
    } else {
        // lcs[i][j]: the longest common subsequence of am[i..] and bm[j..].
        let w = bm.len() + 1;
        let mut lcs = vec![0u32; (am.len() + 1) * w];
        for i in (0..am.len()).rev() {
            for j in (0..bm.len()).rev() {
                lcs[i * w + j] = if am[i] == bm[j] {
                    lcs[(i + 1) * w + j + 1] + 1
                } else {
                    lcs[(i + 1) * w + j].max(lcs[i * w + j + 1])
                };
            }
        }
        let (mut i, mut j) = (0, 0);
        while i < am.len() || j < bm.len() {
            if i < am.len() && j < bm.len() && am[i] == bm[j] {
                ops.push((' ', am[i]));
                i += 1;
                j += 1;
            } else if i < am.len() && (j == bm.len() || lcs[(i + 1) * w + j] >= lcs[i * w + j + 1])
            {
                ops.push(('-', am[i]));
                i += 1;
            } else {
                ops.push(('+', bm[j]));
                j += 1;
            }
        }
    }
    let mut out = format!("--- {file} (committed)\n+++ {file} (the current API)\n");
    let (mut line_a, mut line_b) = (head + 1, head + 1);
    let mut k = 0;
    while k < ops.len() {
        if ops[k].0 == ' ' {
            line_a += 1;
            line_b += 1;
            k += 1;
            continue;
        }
        let start = k;
        while k < ops.len() && ops[k].0 != ' ' {
            k += 1;
        }
        let removed = ops[start..k].iter().filter(|o| o.0 == '-').count();
        let added = k - start - removed;
        let _ = writeln!(out, "@@ -{line_a},{removed} +{line_b},{added} @@");
        for (sign, line) in &ops[start..k] {
            let _ = writeln!(out, "{sign}{line}");
        }
        line_a += removed;
        line_b += added;
    }
    out
}

/// The sort key of a line: the item's path (by segments), the group of the
/// line under it (0 the item, 1 its fields and variants, 2 its inherent
/// impl headers, 3 its methods and associated items, 4 its trait impls),
/// then the text.
type Key = (Vec<String>, u8, String);

/// One crate's rustdoc JSON, with the public paths of its items.
struct Api<'a> {
    index: &'a Map<String, Value>,
    paths: &'a Map<String, Value>,
    crates: &'a Map<String, Value>,
    crate_name: &'a str,
    /// The core's definition paths (`hassenpflug::kernel::…`) to their
    /// public ones, for the frames crate's signatures.
    core_paths: &'a HashMap<String, String>,
    /// Every public path of every reachable item, by id.
    reached: BTreeMap<String, BTreeSet<Vec<String>>>,
    /// The shortest public path of each reachable item.
    canonical: HashMap<String, Vec<String>>,
}

impl<'a> Api<'a> {
    fn new(json: &'a Value, crate_name: &'a str, core_paths: &'a HashMap<String, String>) -> Self {
        static EMPTY: std::sync::OnceLock<Map<String, Value>> = std::sync::OnceLock::new();
        let empty = EMPTY.get_or_init(Map::new);
        let mut api = Api {
            index: json["index"].as_object().unwrap_or(empty),
            paths: json["paths"].as_object().unwrap_or(empty),
            crates: json["external_crates"].as_object().unwrap_or(empty),
            crate_name,
            core_paths,
            reached: BTreeMap::new(),
            canonical: HashMap::new(),
        };
        let root = id_of(&json["root"]);
        api.walk(&root, &[crate_name.to_string()], &mut Vec::new());
        for (id, paths) in &api.reached {
            let best = paths
                .iter()
                .min_by(|x, y| x.len().cmp(&y.len()).then_with(|| x.cmp(y)))
                .unwrap();
            api.canonical.insert(id.clone(), best.clone());
        }
        api
    }

    fn item(&self, id: &str) -> Option<&'a Value> {
        self.index.get(id)
    }

    /// Records the items of module `id` under `prefix`, following public
    /// modules and re-exports (`stack`: the modules being walked, against
    /// a glob cycle).
    fn walk(&mut self, id: &str, prefix: &[String], stack: &mut Vec<String>) {
        if stack.iter().any(|m| m == id) {
            return;
        }
        stack.push(id.to_string());
        let items: Vec<String> = self
            .item(id)
            .and_then(|m| m["inner"]["module"]["items"].as_array())
            .map(|a| a.iter().map(id_of).collect())
            .unwrap_or_default();
        for child in items {
            let Some(item) = self.item(&child) else {
                continue;
            };
            if item["visibility"] != "public" {
                continue;
            }
            let inner = &item["inner"];
            if let Some(u) = inner.get("use") {
                let target = id_of(&u["id"]);
                let target_item = self.item(&target);
                if u["is_glob"] == true {
                    if target_item.is_some_and(|t| t["inner"].get("module").is_some()) {
                        self.walk(&target, prefix, stack);
                    }
                    continue;
                }
                let path = extend(prefix, u["name"].as_str().unwrap_or("?"));
                match target_item {
                    Some(t) => {
                        if t["inner"].get("module").is_some() {
                            self.reached
                                .entry(target.clone())
                                .or_default()
                                .insert(path.clone());
                            self.walk(&target, &path, stack);
                        } else {
                            self.reached.entry(target).or_default().insert(path);
                        }
                    }
                    // A re-export of another crate's item (or of a
                    // primitive): a line of its own, keyed by the use.
                    None => {
                        self.reached.entry(child.clone()).or_default().insert(path);
                    }
                }
                continue;
            }
            let Some(name) = item["name"].as_str() else {
                continue;
            };
            let path = extend(prefix, name);
            if let Some(m) = inner.get("module") {
                if m["is_stripped"] == true {
                    continue;
                }
                self.reached
                    .entry(child.clone())
                    .or_default()
                    .insert(path.clone());
                self.walk(&child, &path, stack);
            } else {
                self.reached.entry(child).or_default().insert(path);
            }
        }
        stack.pop();
    }

    /// The core crate's definition paths to its public paths.
    fn definition_to_public(&self) -> HashMap<String, String> {
        let mut map = HashMap::new();
        for (id, path) in &self.canonical {
            if let Some(p) = self.paths.get(id) {
                map.insert(join(&p["path"]), path.join("::"));
            }
        }
        map
    }

    /// The snapshot's text.
    fn render(&self) -> String {
        let mut lines: BTreeSet<(Key, String)> = BTreeSet::new();
        let mut impls_done: HashSet<String> = HashSet::new();
        let mut ids: Vec<&String> = self.reached.keys().collect();
        // Types before traits, so that an impl is listed under its type.
        ids.sort_by_key(|id| {
            let is_trait = self
                .item(id)
                .is_some_and(|i| i["inner"].get("trait").is_some());
            (is_trait, (*id).clone())
        });
        for id in ids {
            let canonical = &self.canonical[id];
            for path in &self.reached[id] {
                if path != canonical {
                    let line = format!("use {} = {}", path.join("::"), canonical.join("::"));
                    lines.insert(((path.clone(), 0, String::new()), line));
                }
            }
            let item = &self.index[id.as_str()];
            self.render_item(item, canonical, &mut lines, &mut impls_done);
        }
        let mut out = format!(
            "# The public API of {} ({FEATURES}), one line per item.\n\
             # Generated by `cargo run -p api-snapshot -- bless`; CI runs `-- check`.\n",
            self.crate_name
        );
        for (_, line) in lines {
            out.push_str(&line);
            out.push('\n');
        }
        out
    }

    fn render_item(
        &self,
        item: &Value,
        path: &[String],
        lines: &mut BTreeSet<(Key, String)>,
        impls_done: &mut HashSet<String>,
    ) {
        let p = path.join("::");
        let mut add = |group: u8, member: &str, line: String| {
            lines.insert(((path.to_vec(), group, member.to_string()), line));
        };
        let (kind, inner) = match item["inner"].as_object().and_then(|o| o.iter().next()) {
            Some((k, v)) => (k.as_str(), v),
            None => return,
        };
        let non_exhaustive = if item["attrs"]
            .as_array()
            .is_some_and(|a| a.iter().any(|x| x == "non_exhaustive"))
        {
            " #[non_exhaustive]"
        } else {
            ""
        };
        match kind {
            "module" => add(0, "", format!("mod {p}")),
            "use" => {
                let u = inner;
                let source = self
                    .paths
                    .get(&id_of(&u["id"]))
                    .map(|e| self.external_path(e))
                    .unwrap_or_else(|| u["source"].as_str().unwrap_or("?").to_string());
                add(0, "", format!("use {p} = {source}"));
            }
            "function" => add(0, "", self.function("fn", &p, inner)),
            "struct" | "union" => {
                let (g, w) = self.generics(&inner["generics"]);
                let body = match (&inner["kind"], inner.get("fields")) {
                    (Value::String(s), _) if s == "unit" => ";".to_string(),
                    (Value::Object(o), _) if o.contains_key("tuple") => {
                        let fields: Vec<String> = o["tuple"]
                            .as_array()
                            .into_iter()
                            .flatten()
                            .map(|f| match self.item(&id_of(f)) {
                                Some(f) => format!("pub {}", self.ty(&f["inner"]["struct_field"])),
                                None => "_".to_string(),
                            })
                            .collect();
                        format!("({})", fields.join(", "))
                    }
                    _ => {
                        let stripped = inner["kind"]["plain"]["has_stripped_fields"] == true
                            || inner["has_stripped_fields"] == true;
                        if stripped {
                            " { .. }".to_string()
                        } else {
                            String::new()
                        }
                    }
                };
                add(0, "", format!("{kind} {p}{g}{body}{w}{non_exhaustive}"));
                let fields = inner["kind"]["plain"]["fields"]
                    .as_array()
                    .or_else(|| inner["fields"].as_array());
                for f in fields.into_iter().flatten() {
                    if let Some(f) = self.item(&id_of(f)) {
                        let name = f["name"].as_str().unwrap_or("?");
                        let ty = self.ty(&f["inner"]["struct_field"]);
                        add(1, name, format!("field {p}::{name}: {ty}"));
                    }
                }
                self.impls(inner, path, lines, impls_done);
            }
            "enum" => {
                let (g, w) = self.generics(&inner["generics"]);
                let stripped = if inner["has_stripped_variants"] == true {
                    " { .. }"
                } else {
                    ""
                };
                add(0, "", format!("enum {p}{g}{w}{stripped}{non_exhaustive}"));
                for v in inner["variants"].as_array().into_iter().flatten() {
                    if let Some(v) = self.item(&id_of(v)) {
                        let name = v["name"].as_str().unwrap_or("?");
                        let line = format!("variant {p}::{name}{}", self.variant(v));
                        lines.insert(((path.to_vec(), 1, name.to_string()), line));
                    }
                }
                self.impls(inner, path, lines, impls_done);
            }
            "trait" => {
                let (g, w) = self.generics(&inner["generics"]);
                let bounds = self.bounds(&inner["bounds"]);
                let bounds = if bounds.is_empty() {
                    String::new()
                } else {
                    format!(": {bounds}")
                };
                let prefix = match (inner["is_unsafe"] == true, inner["is_auto"] == true) {
                    (true, true) => "unsafe auto ",
                    (true, false) => "unsafe ",
                    (false, true) => "auto ",
                    (false, false) => "",
                };
                add(0, "", format!("{prefix}trait {p}{g}{bounds}{w}"));
                for i in inner["items"].as_array().into_iter().flatten() {
                    let Some(i) = self.item(&id_of(i)) else {
                        continue;
                    };
                    let name = i["name"].as_str().unwrap_or("?");
                    let ip = format!("{p}::{name}");
                    let inner = &i["inner"];
                    let line = if let Some(f) = inner.get("function") {
                        let body = if f["has_body"] == true { " { .. }" } else { "" };
                        format!("{}{body}", self.function("trait-fn", &ip, f))
                    } else if let Some(c) = inner.get("assoc_const") {
                        let default = if c["value"].is_null() { "" } else { " = .." };
                        format!("trait-const {ip}: {}{default}", self.ty(&c["type"]))
                    } else if let Some(t) = inner.get("assoc_type") {
                        let (g, w) = self.generics(&t["generics"]);
                        let b = self.bounds(&t["bounds"]);
                        let b = if b.is_empty() {
                            String::new()
                        } else {
                            format!(": {b}")
                        };
                        let d = if t["type"].is_null() {
                            String::new()
                        } else {
                            format!(" = {}", self.ty(&t["type"]))
                        };
                        format!("trait-type {ip}{g}{b}{w}{d}")
                    } else {
                        continue;
                    };
                    lines.insert(((path.to_vec(), 3, name.to_string()), line));
                }
                let impls = inner["implementations"].as_array().into_iter().flatten();
                for i in impls {
                    self.trait_impl(&id_of(i), path, lines, impls_done);
                }
            }
            "type_alias" => {
                let (g, w) = self.generics(&inner["generics"]);
                add(
                    0,
                    "",
                    format!("type {p}{g}{w} = {}", self.ty(&inner["type"])),
                );
            }
            "constant" => add(0, "", format!("const {p}: {}", self.ty(&inner["type"]))),
            "static" => {
                let m = if inner["is_mutable"] == true {
                    "mut "
                } else {
                    ""
                };
                add(0, "", format!("static {m}{p}: {}", self.ty(&inner["type"])));
            }
            "macro" => add(0, "", format!("macro {p}!")),
            "proc_macro" => add(
                0,
                "",
                format!("proc-macro {p} ({})", inner["kind"].as_str().unwrap_or("?")),
            ),
            "trait_alias" => add(0, "", format!("trait-alias {p}")),
            "extern_type" => add(0, "", format!("type {p} (extern)")),
            _ => {}
        }
    }

    /// A variant's fields (and discriminant), after its name.
    fn variant(&self, v: &Value) -> String {
        let inner = &v["inner"]["variant"];
        let field = |f: &Value| -> Option<(String, String)> {
            let f = self.item(&id_of(f))?;
            Some((
                f["name"].as_str().unwrap_or("?").to_string(),
                self.ty(&f["inner"]["struct_field"]),
            ))
        };
        let mut out = match &inner["kind"] {
            Value::Object(o) if o.contains_key("tuple") => {
                let fs: Vec<String> = o["tuple"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .map(|f| field(f).map(|(_, t)| t).unwrap_or_else(|| "_".into()))
                    .collect();
                format!("({})", fs.join(", "))
            }
            Value::Object(o) if o.contains_key("struct") => {
                let s = &o["struct"];
                let mut fs: Vec<String> = s["fields"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(field)
                    .map(|(n, t)| format!("{n}: {t}"))
                    .collect();
                if s["has_stripped_fields"] == true {
                    fs.push("..".into());
                }
                format!(" {{ {} }}", fs.join(", "))
            }
            _ => String::new(),
        };
        if let Some(d) = inner["discriminant"]["expr"].as_str() {
            let _ = write!(out, " = {d}");
        }
        out
    }

    /// The inherent impl blocks and trait impls of a struct, enum or union.
    fn impls(
        &self,
        inner: &Value,
        path: &[String],
        lines: &mut BTreeSet<(Key, String)>,
        impls_done: &mut HashSet<String>,
    ) {
        let p = path.join("::");
        for i in inner["impls"].as_array().into_iter().flatten() {
            let id = id_of(i);
            let Some(imp) = self.item(&id) else { continue };
            let imp_inner = &imp["inner"]["impl"];
            if !imp_inner["trait"].is_null() {
                self.trait_impl(&id, path, lines, impls_done);
                continue;
            }
            if !impls_done.insert(id) {
                continue;
            }
            let (g, w) = self.generics(&imp_inner["generics"]);
            let header = format!("impl{g} {}{w}", self.ty(&imp_inner["for"]));
            lines.insert(((path.to_vec(), 2, String::new()), header));
            for m in imp_inner["items"].as_array().into_iter().flatten() {
                let Some(m) = self.item(&id_of(m)) else {
                    continue;
                };
                if m["visibility"] != "public" {
                    continue;
                }
                let name = m["name"].as_str().unwrap_or("?");
                let mp = format!("{p}::{name}");
                let line = if let Some(f) = m["inner"].get("function") {
                    self.function("fn", &mp, f)
                } else if let Some(c) = m["inner"].get("assoc_const") {
                    format!("const {mp}: {}", self.ty(&c["type"]))
                } else {
                    continue;
                };
                lines.insert(((path.to_vec(), 3, name.to_string()), line));
            }
        }
    }

    /// A trait impl, unless it is an auto-trait or blanket impl.
    fn trait_impl(
        &self,
        id: &str,
        path: &[String],
        lines: &mut BTreeSet<(Key, String)>,
        impls_done: &mut HashSet<String>,
    ) {
        let Some(imp) = self.item(id) else { return };
        let i = &imp["inner"]["impl"];
        if i["is_synthetic"] == true || !i["blanket_impl"].is_null() {
            return;
        }
        // Derived `PartialEq`'s unstable marker: noise.
        if i["trait"]["path"]
            .as_str()
            .is_some_and(|p| p.ends_with("StructuralPartialEq"))
        {
            return;
        }
        if !impls_done.insert(id.to_string()) {
            return;
        }
        let (g, w) = self.generics(&i["generics"]);
        let unsafety = if i["is_unsafe"] == true {
            "unsafe "
        } else {
            ""
        };
        let not = if i["is_negative"] == true { "!" } else { "" };
        let mut line = format!(
            "{unsafety}impl{g} {not}{} for {}{w}",
            self.path_of(&i["trait"]),
            self.ty(&i["for"])
        );
        let mut assoc = Vec::new();
        for m in i["items"].as_array().into_iter().flatten() {
            let Some(m) = self.item(&id_of(m)) else {
                continue;
            };
            if let Some(t) = m["inner"].get("assoc_type") {
                let name = m["name"].as_str().unwrap_or("?");
                assoc.push(format!("type {name} = {};", self.ty(&t["type"])));
            }
        }
        if !assoc.is_empty() {
            let _ = write!(line, " {{ {} }}", assoc.join(" "));
        }
        lines.insert(((path.to_vec(), 4, String::new()), line));
    }

    /// `{kind} {path}<…>(params) -> ret where …`.
    fn function(&self, kind: &str, path: &str, f: &Value) -> String {
        let h = &f["header"];
        let mut q = String::new();
        if h["is_const"] == true {
            q.push_str("const ");
        }
        if h["is_async"] == true {
            q.push_str("async ");
        }
        if h["is_unsafe"] == true {
            q.push_str("unsafe ");
        }
        match &h["abi"] {
            Value::String(s) if s == "Rust" => {}
            Value::String(s) => {
                let _ = write!(q, "extern \"{s}\" ");
            }
            Value::Object(o) => {
                if let Some(k) = o.keys().next() {
                    let _ = write!(q, "extern \"{k}\" ");
                }
            }
            _ => {}
        }
        let (g, w) = self.generics(&f["generics"]);
        let sig = &f["sig"];
        let params: Vec<String> = sig["inputs"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|pair| {
                let name = pair[0].as_str().unwrap_or("_");
                let ty = &pair[1];
                if name == "self" {
                    if ty["generic"] == "Self" {
                        return "self".into();
                    }
                    let r = &ty["borrowed_ref"];
                    if r["type"]["generic"] == "Self" {
                        let lt = r["lifetime"]
                            .as_str()
                            .map(|l| format!("{l} "))
                            .unwrap_or_default();
                        let m = if r["is_mutable"] == true { "mut " } else { "" };
                        return format!("&{lt}{m}self");
                    }
                }
                format!("{name}: {}", self.ty(ty))
            })
            .collect();
        let ret = if sig["output"].is_null() {
            String::new()
        } else {
            format!(" -> {}", self.ty(&sig["output"]))
        };
        let dots = if sig["is_c_variadic"] == true {
            ", ..."
        } else {
            ""
        };
        format!("{q}{kind} {path}{g}({}{dots}){ret}{w}", params.join(", "))
    }

    /// `<params>` and ` where …` of a generics block (synthetic `impl
    /// Trait` parameters are shown in the parameters' types).
    fn generics(&self, g: &Value) -> (String, String) {
        let params: Vec<String> = g["params"]
            .as_array()
            .into_iter()
            .flatten()
            .filter(|p| p["kind"]["type"]["is_synthetic"] != true)
            .map(|p| self.generic_param(p))
            .collect();
        let params = if params.is_empty() {
            String::new()
        } else {
            format!("<{}>", params.join(", "))
        };
        let preds: Vec<String> = g["where_predicates"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|w| {
                if let Some(b) = w.get("bound_predicate") {
                    format!(
                        "{}{}: {}",
                        self.hrtb(&b["generic_params"]),
                        self.ty(&b["type"]),
                        self.bounds(&b["bounds"])
                    )
                } else if let Some(l) = w.get("lifetime_predicate") {
                    let o: Vec<&str> = l["outlives"]
                        .as_array()
                        .into_iter()
                        .flatten()
                        .filter_map(Value::as_str)
                        .collect();
                    format!(
                        "{}: {}",
                        l["lifetime"].as_str().unwrap_or("'_"),
                        o.join(" + ")
                    )
                } else if let Some(e) = w.get("eq_predicate") {
                    format!("{} = {}", self.ty(&e["lhs"]), self.term(&e["rhs"]))
                } else {
                    "?".into()
                }
            })
            .collect();
        let preds = if preds.is_empty() {
            String::new()
        } else {
            format!(" where {}", preds.join(", "))
        };
        (params, preds)
    }

    fn generic_param(&self, p: &Value) -> String {
        let name = p["name"].as_str().unwrap_or("?");
        let k = &p["kind"];
        if let Some(l) = k.get("lifetime") {
            let o: Vec<&str> = l["outlives"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(Value::as_str)
                .collect();
            if o.is_empty() {
                name.to_string()
            } else {
                format!("{name}: {}", o.join(" + "))
            }
        } else if let Some(t) = k.get("type") {
            let b = self.bounds(&t["bounds"]);
            let mut s = if b.is_empty() {
                name.to_string()
            } else {
                format!("{name}: {b}")
            };
            if !t["default"].is_null() {
                let _ = write!(s, " = {}", self.ty(&t["default"]));
            }
            s
        } else if let Some(c) = k.get("const") {
            let mut s = format!("const {name}: {}", self.ty(&c["type"]));
            if let Some(d) = c["default"].as_str() {
                let _ = write!(s, " = {d}");
            }
            s
        } else {
            name.to_string()
        }
    }

    /// `for<'a> ` of higher-ranked bounds.
    fn hrtb(&self, params: &Value) -> String {
        let ps: Vec<String> = params
            .as_array()
            .into_iter()
            .flatten()
            .map(|p| self.generic_param(p))
            .collect();
        if ps.is_empty() {
            String::new()
        } else {
            format!("for<{}> ", ps.join(", "))
        }
    }

    fn bounds(&self, bounds: &Value) -> String {
        let bs: Vec<String> = bounds
            .as_array()
            .into_iter()
            .flatten()
            .map(|b| {
                if let Some(t) = b.get("trait_bound") {
                    let m = match t["modifier"].as_str() {
                        Some("maybe") => "?",
                        Some("maybe_const") => "~const ",
                        _ => "",
                    };
                    format!(
                        "{}{m}{}",
                        self.hrtb(&t["generic_params"]),
                        self.path_of(&t["trait"])
                    )
                } else if let Some(o) = b.get("outlives") {
                    o.as_str().unwrap_or("'_").to_string()
                } else if let Some(u) = b.get("use") {
                    let args: Vec<String> = u
                        .as_array()
                        .into_iter()
                        .flatten()
                        .map(|a| match a {
                            Value::String(s) => s.clone(),
                            Value::Object(o) => o
                                .values()
                                .next()
                                .and_then(Value::as_str)
                                .unwrap_or("?")
                                .to_string(),
                            _ => "?".into(),
                        })
                        .collect();
                    format!("use<{}>", args.join(", "))
                } else {
                    "?".into()
                }
            })
            .collect();
        bs.join(" + ")
    }

    fn term(&self, t: &Value) -> String {
        if let Some(ty) = t.get("type") {
            self.ty(ty)
        } else if let Some(c) = t.get("constant") {
            c["expr"].as_str().unwrap_or("?").to_string()
        } else {
            "?".into()
        }
    }

    /// A path (of a type or trait) with its generic arguments.
    fn path_of(&self, p: &Value) -> String {
        let id = id_of(&p["id"]);
        let name = self.name_of(&id, p["path"].as_str().unwrap_or("?"));
        format!("{name}{}", self.args(&p["args"]))
    }

    /// How a user names item `id` (`written`: the path as the source
    /// wrote it, when nothing better is known).
    fn name_of(&self, id: &str, written: &str) -> String {
        if let Some(c) = self.canonical.get(id) {
            return c[1..].join("::");
        }
        match self.paths.get(id) {
            Some(e) => self.external_path(e),
            None => written.to_string(),
        }
    }

    /// An item of the `paths` table as a user names it: the standard
    /// library's by name, the core's by its public path, others' as
    /// `crate::Name`.
    fn external_path(&self, e: &Value) -> String {
        let segs: Vec<&str> = e["path"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(Value::as_str)
            .collect();
        let last = segs.last().copied().unwrap_or("?");
        let krate = self
            .crates
            .get(&e["crate_id"].to_string())
            .and_then(|c| c["name"].as_str())
            .unwrap_or_else(|| segs.first().copied().unwrap_or("?"));
        if e["crate_id"] == 0 {
            return segs[1..].join("::");
        }
        match krate {
            "core" | "alloc" | "std" => last.to_string(),
            // serde's traits are defined in serde_core and named from serde.
            "serde_core" => format!("serde::{last}"),
            "hassenpflug" => self
                .core_paths
                .get(&segs.join("::"))
                .cloned()
                .unwrap_or_else(|| segs.join("::")),
            _ => format!("{krate}::{last}"),
        }
    }

    fn args(&self, a: &Value) -> String {
        if let Some(ab) = a.get("angle_bracketed") {
            let mut parts: Vec<String> = ab["args"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|g| {
                    if let Some(l) = g.get("lifetime") {
                        l.as_str().unwrap_or("'_").to_string()
                    } else if let Some(t) = g.get("type") {
                        self.ty(t)
                    } else if let Some(c) = g.get("const") {
                        c["expr"].as_str().unwrap_or("?").to_string()
                    } else {
                        "_".into()
                    }
                })
                .collect();
            for c in ab["constraints"].as_array().into_iter().flatten() {
                let name = format!(
                    "{}{}",
                    c["name"].as_str().unwrap_or("?"),
                    self.args(&c["args"])
                );
                let b = &c["binding"];
                if let Some(eq) = b.get("equality") {
                    parts.push(format!("{name} = {}", self.term(eq)));
                } else if let Some(bs) = b.get("constraint") {
                    parts.push(format!("{name}: {}", self.bounds(bs)));
                }
            }
            if parts.is_empty() {
                String::new()
            } else {
                format!("<{}>", parts.join(", "))
            }
        } else if let Some(p) = a.get("parenthesized") {
            let inputs: Vec<String> = p["inputs"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|t| self.ty(t))
                .collect();
            let out = if p["output"].is_null() {
                String::new()
            } else {
                format!(" -> {}", self.ty(&p["output"]))
            };
            format!("({}){out}", inputs.join(", "))
        } else if a.get("return_type_notation").is_some() {
            "(..)".into()
        } else {
            String::new()
        }
    }

    /// A type as a user writes it.
    fn ty(&self, t: &Value) -> String {
        let Some((kind, v)) = t.as_object().and_then(|o| o.iter().next()) else {
            return match t.as_str() {
                Some("infer") => "_".into(),
                _ => "?".into(),
            };
        };
        match kind.as_str() {
            "resolved_path" => self.path_of(v),
            "generic" | "primitive" => v.as_str().unwrap_or("?").to_string(),
            "tuple" => {
                let ts: Vec<String> = v
                    .as_array()
                    .into_iter()
                    .flatten()
                    .map(|t| self.ty(t))
                    .collect();
                if ts.len() == 1 {
                    format!("({},)", ts[0])
                } else {
                    format!("({})", ts.join(", "))
                }
            }
            "slice" => format!("[{}]", self.ty(v)),
            "array" => format!(
                "[{}; {}]",
                self.ty(&v["type"]),
                v["len"].as_str().unwrap_or("?")
            ),
            "pat" => self.ty(&v["type"]),
            "impl_trait" => format!("impl {}", self.bounds(v)),
            "raw_pointer" => {
                let m = if v["is_mutable"] == true {
                    "mut"
                } else {
                    "const"
                };
                format!("*{m} {}", self.ty(&v["type"]))
            }
            "borrowed_ref" => {
                let lt = v["lifetime"]
                    .as_str()
                    .map(|l| format!("{l} "))
                    .unwrap_or_default();
                let m = if v["is_mutable"] == true { "mut " } else { "" };
                format!("&{lt}{m}{}", self.ty(&v["type"]))
            }
            "qualified_path" => {
                let name = format!(
                    "{}{}",
                    v["name"].as_str().unwrap_or("?"),
                    self.args(&v["args"])
                );
                if v["trait"].is_null() {
                    format!("{}::{name}", self.ty(&v["self_type"]))
                } else {
                    format!(
                        "<{} as {}>::{name}",
                        self.ty(&v["self_type"]),
                        self.path_of(&v["trait"])
                    )
                }
            }
            "dyn_trait" => {
                let mut parts: Vec<String> = v["traits"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .map(|p| {
                        format!(
                            "{}{}",
                            self.hrtb(&p["generic_params"]),
                            self.path_of(&p["trait"])
                        )
                    })
                    .collect();
                if let Some(l) = v["lifetime"].as_str() {
                    parts.push(l.to_string());
                }
                format!("dyn {}", parts.join(" + "))
            }
            "function_pointer" => {
                let sig = &v["sig"];
                let params: Vec<String> = sig["inputs"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .map(|pair| self.ty(&pair[1]))
                    .collect();
                let ret = if sig["output"].is_null() {
                    String::new()
                } else {
                    format!(" -> {}", self.ty(&sig["output"]))
                };
                let unsafety = if v["header"]["is_unsafe"] == true {
                    "unsafe "
                } else {
                    ""
                };
                format!(
                    "{}{unsafety}fn({}){ret}",
                    self.hrtb(&v["generic_params"]),
                    params.join(", ")
                )
            }
            _ => "?".into(),
        }
    }
}

/// An id of the JSON (a number) as the `index`'s key.
fn id_of(v: &Value) -> String {
    match v {
        Value::Number(n) => n.to_string(),
        Value::String(s) => s.clone(),
        _ => String::new(),
    }
}

fn extend(prefix: &[String], name: &str) -> Vec<String> {
    let mut p = prefix.to_vec();
    p.push(name.to_string());
    p
}

fn join(v: &Value) -> String {
    let segs: Vec<&str> = v
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_str)
        .collect();
    segs.join("::")
}
