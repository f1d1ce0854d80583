//! The book accounts for every equation of the paper. The paper's list of
//! equation numbers is held here, each with the named test that checks what
//! the library computes for it, or with the reason no test can; and the
//! book's table of them (`docs/src/coverage.md`) is this list. Each number
//! must be named in the book's text, typeset in a display
//! (`<div class="math">` holding "(N)"), and its test must exist and name
//! the number. `HASSENPFLUG_BLESS=1 cargo test --test book_coverage`
//! rewrites the book's table from the list.

use std::fs;
use std::path::Path;

/// What checks an equation: a test, by file and function name, or the
/// reason none can.
enum Check {
    Test(&'static str, &'static str),
    Why(&'static str),
}
use Check::{Test, Why};

const VECTORS: &str = "tests/vectors.rs";
const TRANSFORMATIONS: &str = "tests/transformations.rs";
const ROTATIONS: &str = "tests/rotations.rs";
const KINEMATICS: &str = "tests/kinematics.rs";
const PARAMETERS: &str = "tests/euler_parameters.rs";
const INTEGRATION: &str = "tests/integration.rs";

/// The paper's 84 equation numbers, in its order, and what checks each.
const PAPER: [(&str, Check); 84] = [
    ("1.1", Test(VECTORS, "unit_columns_of_the_base")),
    ("1.2", Test(VECTORS, "unit_columns_of_the_base")),
    ("1.3", Test(VECTORS, "transpose_column_row")),
    ("1.4a", Test(TRANSFORMATIONS, "transform_preserves_lengths_and_angles")),
    ("1.4b", Test(VECTORS, "norm_is_root_of_row_times_column")),
    ("1.5a", Test(VECTORS, "dot_is_cosine_of_angle")),
    ("1.5b", Test(VECTORS, "dot_is_row_times_column")),
    ("1.6", Test(VECTORS, "dyad_elements")),
    ("1.7a", Test(VECTORS, "cross_components")),
    ("1.7b", Test(VECTORS, "dot_is_cosine_of_angle")),
    ("1.8", Test(VECTORS, "tilde_times_column_is_cross")),
    ("1.9", Test(VECTORS, "unit_columns_of_the_base")),
    ("1.10", Test(VECTORS, "unit_columns_of_the_base")),
    (
        "1.11",
        Why("a definition in the geometric unit vectors of a base, which the library never holds: a `Column<S>` is the components in base s by its type; the consequence, (1.13), is tested"),
    ),
    ("1.12", Test(ROTATIONS, "rows_of_a_rounded_exact_rotation_are_orthonormal_1_12")),
    ("1.13", Test(TRANSFORMATIONS, "components_round_trip")),
    ("1.14", Test(TRANSFORMATIONS, "columns_and_rows")),
    ("1.15", Test(TRANSFORMATIONS, "transpose_is_inverse")),
    ("1.16", Test(ROTATIONS, "turned_unit_vectors_are_the_columns_of_the_transformation_1_17_1_18")),
    ("1.17", Test(ROTATIONS, "turned_unit_vectors_are_the_columns_of_the_transformation_1_17_1_18")),
    ("1.18", Test(ROTATIONS, "turned_unit_vectors_are_the_columns_of_the_transformation_1_17_1_18")),
    ("1.19", Test(ROTATIONS, "rotated_vector_against_the_vector_form_of_2_1")),
    ("1.20", Test(TRANSFORMATIONS, "expressed_in_is_1_20")),
    ("1.21", Test(TRANSFORMATIONS, "in_rotated_base_is_expressed_in")),
    ("1.22", Test(ROTATIONS, "the_general_inverse_of_a_rotation_is_its_transpose_1_22")),
    ("2.1", Test(ROTATIONS, "rodrigues_matches_the_vector_form")),
    ("2.2", Test(ROTATIONS, "rodrigues_matches_the_vector_form")),
    ("2.3", Test(ROTATIONS, "rodrigues_matches_the_vector_form")),
    ("2.4", Test(ROTATIONS, "transpose_is_the_opposite_angle")),
    ("2.5", Test(ROTATIONS, "passive_reading_and_retagging")),
    (
        "2.6",
        Why("the Taylor series of sin and cos: the library calls `sin` and `cos` (of `std` or `libm`) and sums no series; the series return regrouped as (2.7), which is tested"),
    ),
    ("2.7", Test(ROTATIONS, "exp_series_converges_to_the_closed_form")),
    ("2.8", Test(ROTATIONS, "exp_series_converges_to_the_closed_form")),
    ("2.9", Test(ROTATIONS, "turned_unit_vectors_are_the_columns_of_the_transformation_1_17_1_18")),
    ("2.10", Test(ROTATIONS, "trace_and_skew_part_of_the_matrix_give_angle_and_axis_2_10_2_11")),
    ("2.11", Test(ROTATIONS, "trace_and_skew_part_of_the_matrix_give_angle_and_axis_2_10_2_11")),
    ("2.12", Test(ROTATIONS, "eigenvalues_one_and_e_to_the_plus_minus_i_theta_2_12")),
    ("2.13", Test(ROTATIONS, "composition_is_the_matrix_product")),
    ("2.14", Test(ROTATIONS, "composition_is_the_matrix_product")),
    ("2.15", Test(ROTATIONS, "composition_is_the_matrix_product")),
    ("2.16", Test(ROTATIONS, "composition_is_the_matrix_product")),
    ("2.17", Test(ROTATIONS, "composition_is_the_matrix_product")),
    ("2.18", Test(ROTATIONS, "composition_is_the_matrix_product")),
    ("2.19", Test(ROTATIONS, "rotations_about_different_axes_neither_commute_nor_add")),
    ("2.20", Test(ROTATIONS, "first_order_and_commutation_errors_fall_as_the_square")),
    ("2.21", Test(ROTATIONS, "first_order_and_commutation_errors_fall_as_the_square")),
    ("2.22", Test(ROTATIONS, "first_order_and_commutation_errors_fall_as_the_square")),
    ("2.23", Test(ROTATIONS, "first_order_and_commutation_errors_fall_as_the_square")),
    ("2.24", Test(ROTATIONS, "infinitesimal_rotations_add_in_any_order")),
    ("3.1", Test(KINEMATICS, "three_small_turns_about_the_axes_are_one_cross_tensor_3_1_to_3_4")),
    ("3.2", Test(KINEMATICS, "three_small_turns_about_the_axes_are_one_cross_tensor_3_1_to_3_4")),
    ("3.3", Test(KINEMATICS, "three_small_turns_about_the_axes_are_one_cross_tensor_3_1_to_3_4")),
    ("3.4", Test(KINEMATICS, "three_small_turns_about_the_axes_are_one_cross_tensor_3_1_to_3_4")),
    ("3.5", Test(KINEMATICS, "a_vector_fixed_in_the_turning_base_moves_by_omega_cross_x_3_5_to_3_8")),
    ("3.6", Test(KINEMATICS, "a_vector_fixed_in_the_turning_base_moves_by_omega_cross_x_3_5_to_3_8")),
    ("3.7", Test(KINEMATICS, "a_vector_fixed_in_the_turning_base_moves_by_omega_cross_x_3_5_to_3_8")),
    ("3.8", Test(KINEMATICS, "a_vector_fixed_in_the_turning_base_moves_by_omega_cross_x_3_5_to_3_8")),
    ("3.9", Test(KINEMATICS, "transformation_rate_matches_finite_differences")),
    ("3.10", Test(KINEMATICS, "transformation_rate_matches_finite_differences")),
    ("3.11", Test(KINEMATICS, "transport_theorem_matches_finite_differences")),
    ("3.12", Test(KINEMATICS, "transport_theorem_matches_finite_differences")),
    ("3.13", Test(KINEMATICS, "transformation_rate_matches_finite_differences")),
    ("3.14", Test(KINEMATICS, "unit_axis_identities_3_14")),
    ("3.15", Test(KINEMATICS, "axis_angle_rates_along_the_motion")),
    ("3.16", Test(KINEMATICS, "axis_angle_rates_along_the_motion")),
    ("3.17", Test(KINEMATICS, "norm_of_angular_velocity_3_17")),
    ("3.18", Test(KINEMATICS, "angle_rate_3_18")),
    ("3.19", Test(KINEMATICS, "axial_part_3_19")),
    ("3.20", Test(KINEMATICS, "axis_angle_rates_along_the_motion")),
    ("3.21", Test(KINEMATICS, "mixed_base_tensors_3_21")),
    ("4.1", Test(INTEGRATION, "convergence_order_of_each_method")),
    ("4.2", Test(PARAMETERS, "from_axis_angle_is_4_2")),
    ("4.3", Test(PARAMETERS, "element_form_4_5_is_4_3")),
    ("4.4", Test(PARAMETERS, "conjugate_is_the_transpose_4_4")),
    ("4.5", Test(PARAMETERS, "element_form_4_5_is_4_3")),
    ("4.6", Test(PARAMETERS, "every_constructor_is_unit_4_6")),
    ("4.7", Test(PARAMETERS, "the_sign_does_not_matter_4_7")),
    ("4.8", Test(PARAMETERS, "from_transform_takes_each_of_the_four_columns")),
    ("4.9", Test(PARAMETERS, "from_transform_takes_each_of_the_four_columns")),
    ("4.10", Test(PARAMETERS, "from_transform_takes_each_of_the_four_columns")),
    ("4.11", Test(PARAMETERS, "from_transform_takes_each_of_the_four_columns")),
    ("4.12", Test(PARAMETERS, "rate_matches_a_finite_difference_of_a_known_motion")),
    ("4.13", Test(PARAMETERS, "rate_matches_a_finite_difference_of_a_known_motion")),
    ("4.14", Test(PARAMETERS, "the_rate_keeps_the_constraint_4_14")),
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The book's chapters in the order of `SUMMARY.md`, each with its text.
fn chapters() -> Vec<(String, String)> {
    let summary = fs::read_to_string(root().join("docs/src/SUMMARY.md")).unwrap();
    summary
        .split("](")
        .skip(1)
        .map(|rest| rest.split(')').next().unwrap().to_string())
        .map(|file| {
            let text = fs::read_to_string(root().join("docs/src").join(&file)).unwrap();
            (file, text)
        })
        .collect()
}

/// The LaTeX of each display, `<div class="math">…</div>`, of a chapter.
fn displays(text: &str) -> Vec<&str> {
    text.split("<div class=\"math\">")
        .skip(1)
        .map(|rest| rest.split("</div>").next().unwrap())
        .collect()
}

/// The chapter that first displays equation `n`, by SUMMARY's order.
fn displayed_in(n: &str, chapters: &[(String, String)]) -> Option<String> {
    let label = format!("({n})");
    chapters
        .iter()
        .find(|(_, text)| displays(text).iter().any(|d| d.contains(&label)))
        .map(|(file, _)| file.clone())
}

/// The text of test `name` in `file`: its doc comment and attributes and
/// its body, up to the next test or function. None if `file` has no
/// `#[test]` function of that name.
fn test_text(file: &str, name: &str) -> Option<String> {
    let source = fs::read_to_string(root().join(file)).ok()?;
    let lines: Vec<&str> = source.lines().collect();
    let is_fn = |line: &str, name: Option<&str>| {
        let line = line.trim_start();
        let line = line.strip_prefix("pub ").unwrap_or(line);
        match (line.strip_prefix("fn "), name) {
            (Some(rest), Some(name)) => rest
                .strip_prefix(name)
                .is_some_and(|r| r.starts_with('(') || r.starts_with('<')),
            (Some(_), None) => true,
            (None, _) => false,
        }
    };
    let at = lines.iter().position(|l| is_fn(l, Some(name)))?;
    let mut start = at;
    while start > 0 {
        let above = lines[start - 1].trim_start();
        if !(above.starts_with("//") || above.starts_with("#[")) {
            break;
        }
        start -= 1;
    }
    if !lines[start..at].iter().any(|l| l.trim() == "#[test]") {
        return None;
    }
    let end = (at + 1..lines.len())
        .find(|&i| {
            let l = lines[i].trim_start();
            l == "#[test]" || l.starts_with("///") || is_fn(lines[i], None)
        })
        .unwrap_or(lines.len());
    Some(lines[start..end].join("\n"))
}

/// The section number a chapter's title starts with, or its title.
fn section(file: &str, chapters: &[(String, String)]) -> String {
    let text = &chapters.iter().find(|(f, _)| f == file).unwrap().1;
    let title = text.lines().next().unwrap().trim_start_matches("# ");
    title.split(' ').next().unwrap().to_string()
}

/// The book's table of the equations, as `docs/src/coverage.md` holds it.
fn table(chapters: &[(String, String)]) -> String {
    let mut out = String::from("| Equation | Displayed in | Checked by |\n|---|---|---|\n");
    for (n, check) in &PAPER {
        let shown = match displayed_in(n, chapters) {
            Some(file) => format!("[§{}]({file})", section(&file, chapters)),
            None => "(nowhere)".to_string(),
        };
        let checked = match check {
            // A test's name may break anywhere (docs/theme/book.css): the
            // names are long and have no spaces.
            Test(file, name) => format!("<code class=\"test-name\">{name}</code> in `{file}`"),
            Why(reason) => format!("no test: {reason}"),
        };
        out.push_str(&format!("| ({n}) | {shown} | {checked} |\n"));
    }
    out
}

const BEGIN: &str =
    "<!-- the table below is tests/book_coverage.rs's list: do not edit by hand -->\n";
const END: &str = "<!-- end of the table -->";

#[test]
fn the_list_holds_each_number_of_the_paper_once() {
    let mut numbers: Vec<&str> = PAPER.iter().map(|(n, _)| *n).collect();
    numbers.sort_unstable();
    numbers.dedup();
    assert_eq!(numbers.len(), 84);
}

#[test]
fn every_equation_number_of_the_paper_is_in_the_book() {
    let book: String = chapters().into_iter().map(|(_, text)| text).collect();
    // Each by itself, "(1.13)": a range "(3.3)–(3.5)" names its ends only.
    let missing: Vec<&str> = PAPER
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| !book.contains(&format!("({n})")))
        .collect();
    assert!(
        missing.is_empty(),
        "equations the book never names: {missing:?}"
    );
}

#[test]
fn every_equation_of_the_paper_is_displayed() {
    let chapters = chapters();
    let missing: Vec<&str> = PAPER
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| displayed_in(n, &chapters).is_none())
        .collect();
    assert!(
        missing.is_empty(),
        "equations no display of the book shows (a <div class=\"math\"> holding \"(N)\"): {missing:?}"
    );
}

#[test]
fn every_equation_has_its_test_or_the_reason_none_can() {
    let mut wrong = Vec::new();
    for (n, check) in &PAPER {
        match check {
            Test(file, name) => match test_text(file, name) {
                None => wrong.push(format!("({n}): no #[test] fn {name} in {file}")),
                Some(text) if !text.contains(&format!("({n})")) => {
                    wrong.push(format!("({n}): {file}'s {name} does not name ({n})"))
                }
                Some(_) => {}
            },
            Why(reason) => {
                if reason.len() < 40 {
                    wrong.push(format!("({n}): no test, and no reason worth the name"));
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

#[test]
fn the_books_table_is_the_list() {
    let path = root().join("docs/src/coverage.md");
    let page = fs::read_to_string(&path).unwrap();
    let expected = table(&chapters());
    let (before, rest) = page.split_once(BEGIN).expect("the table's opening marker");
    let (current, after) = rest.split_once(END).expect("the table's closing marker");
    if current != expected {
        if std::env::var_os("HASSENPFLUG_BLESS").is_some() {
            fs::write(&path, format!("{before}{BEGIN}{expected}{END}{after}")).unwrap();
        } else {
            panic!(
                "docs/src/coverage.md's table is not the list in tests/book_coverage.rs; \
                 HASSENPFLUG_BLESS=1 cargo test --test book_coverage rewrites it. Expected:\n{expected}"
            );
        }
    }
}
