//! The worst error over a set of accuracy cases, and the case it came from.

#![allow(dead_code)]

use crate::reference::Case;

/// The worst error recorded so far, in ε, with its case and the count.
#[derive(Default)]
pub struct Worst {
    pub error: f64,
    pub case: Option<Case>,
    pub count: usize,
}

impl Worst {
    /// Records one case's error; NaN counts as the worst.
    pub fn record(&mut self, error: f64, case: Case) {
        self.count += 1;
        if error.is_nan() || error > self.error {
            self.error = error;
            self.case = Some(case);
        }
    }

    /// Prints the figure (`cargo test -- --nocapture accuracy` shows it) and
    /// asserts at least `min_cases` cases were seen and the worst is within
    /// `bound` ε.
    pub fn check(&self, what: &str, bound: f64, min_cases: usize) {
        eprintln!(
            "accuracy: {what}: worst {:.2} ε over {} cases (bound {bound} ε), at {:?}",
            self.error, self.count, self.case
        );
        assert!(self.count >= min_cases, "{what}: only {} cases", self.count);
        assert!(
            self.error <= bound,
            "{what}: {} ε > {bound} ε at {:?}",
            self.error,
            self.case
        );
    }
}
