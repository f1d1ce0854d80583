//! Every page of the book is compiled as a doctest; this checks that none is
//! left out of the list in `book/src/lib.rs` (the `hassenpflug-book` crate,
//! never published, whose doctests they are).

use std::fs;

#[test]
fn every_book_page_is_a_doctest() {
    let lib = fs::read_to_string("book/src/lib.rs").expect("book/src/lib.rs");
    let mut pages = 0;
    for entry in fs::read_dir("docs/src").expect("docs/src") {
        let name = entry
            .expect("entry")
            .file_name()
            .into_string()
            .expect("utf-8");
        if name.ends_with(".md") && name != "SUMMARY.md" {
            pages += 1;
            assert!(
                lib.contains(&format!("\"{name}\"")),
                "docs/src/{name} is not listed in book/src/lib.rs's `book` module, so its code is not tested"
            );
        }
    }
    assert!(pages >= 15, "expected the book's pages, found {pages}");
}

#[test]
fn summary_lists_every_page() {
    let summary = fs::read_to_string("docs/src/SUMMARY.md").expect("SUMMARY.md");
    for entry in fs::read_dir("docs/src").expect("docs/src") {
        let name = entry
            .expect("entry")
            .file_name()
            .into_string()
            .expect("utf-8");
        if name.ends_with(".md") && name != "SUMMARY.md" {
            assert!(
                summary.contains(&format!("({name})")),
                "{name} is missing from SUMMARY.md"
            );
        }
    }
}
