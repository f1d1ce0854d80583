//! The trybuild suite: `ui-tests/fail/*.rs` must not compile, each with the
//! error in its `.stderr`; `ui-tests/pass/*.rs` must compile and run.
//!
//! The `.stderr` files are exact for the compiler's wording, so the suite runs
//! only on the toolchain they were made with (rustc 1.95) and is skipped,
//! loudly, on any other. Regenerate them with
//! `TRYBUILD=overwrite cargo test --test ui`.

use std::io::Write as _;
use std::process::Command;

/// The minor version the `.stderr` files were generated with.
const STDERR_RUSTC: &str = "rustc 1.95.";

/// The output of `$RUSTC --version` (or `rustc --version`), e.g. `rustc 1.95.0 (..)`.
fn rustc_version() -> Result<String, String> {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let output = Command::new(&rustc)
        .arg("--version")
        .output()
        .map_err(|e| format!("could not run `{} --version`: {e}", rustc.to_string_lossy()))?;
    if !output.status.success() {
        return Err(format!(
            "`{} --version` failed: {}",
            rustc.to_string_lossy(),
            output.status
        ));
    }
    Ok(String::from_utf8_lossy(&output.stdout).trim().to_owned())
}

/// Says why the suite did not run, on the real stderr: libtest captures
/// `eprintln!` of a passing test, and this message must not be swallowed.
fn skip(why: &str) {
    let _ = writeln!(
        std::io::stderr(),
        "\n*** skipped ui tests: .stderr files are exact for rustc 1.95, {why} ***\n"
    );
}

#[test]
fn ui() {
    // The messages list the impls a type has; the optional features add
    // some, so the files are for the default features alone.
    if cfg!(any(feature = "serde", feature = "proptest")) {
        let _ = writeln!(
            std::io::stderr(),
            "\n*** skipped ui tests: .stderr files are for the default features; run them without --all-features ***\n"
        );
        return;
    }
    match rustc_version() {
        Ok(version) if version.starts_with(STDERR_RUSTC) => {}
        Ok(version) => {
            skip(&format!("found {version}"));
            return;
        }
        Err(why) => {
            skip(&why);
            return;
        }
    }

    let t = trybuild::TestCases::new();
    t.compile_fail("ui-tests/fail/*.rs");
    t.pass("ui-tests/pass/*.rs");
}
