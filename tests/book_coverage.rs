//! Every equation number of the paper appears in the book (`docs/src/`),
//! by number: the list is the paper's own, held here. (That each is also
//! displayed, and mapped to the test that checks it, is not yet asserted:
//! issue 23's coverage table.)

/// The paper's 84 equation numbers, in its order.
const PAPER: [&str; 84] = [
    "1.1", "1.2", "1.3", "1.4a", "1.5a", "1.6", "1.7a", "1.8", "1.9", "1.10", "1.11", "1.12",
    "1.13", "1.14", "1.15", "1.16", "1.17", "1.18", "1.19", "1.20", "1.21", "1.22", "2.1", "2.2",
    "2.3", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9", "2.10", "2.11", "2.12", "2.13", "2.14",
    "2.15", "2.16", "2.17", "2.18", "2.19", "2.20", "2.21", "2.22", "2.23", "2.24", "3.1", "3.2",
    "3.3", "3.4", "3.5", "3.6", "3.7", "3.8", "3.9", "3.10", "3.11", "3.12", "3.13", "3.14",
    "3.15", "3.16", "3.17", "3.18", "3.19", "3.20", "3.21", "4.1", "4.2", "4.3", "4.4", "4.5",
    "4.6", "4.7", "4.8", "4.9", "4.10", "4.11", "4.12", "4.13", "4.14", "1.4b", "1.5b", "1.7b",
];

#[test]
fn every_equation_number_of_the_paper_is_in_the_book() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/src");
    let mut book = String::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            book.push_str(&std::fs::read_to_string(path).unwrap());
        }
    }
    // Each by itself, "(1.13)": a range "(3.3)–(3.5)" names its ends only.
    let missing: Vec<&str> = PAPER
        .iter()
        .copied()
        .filter(|n| !book.contains(&format!("({n})")))
        .collect();
    assert!(
        missing.is_empty(),
        "equations the book never names: {missing:?}"
    );
}
