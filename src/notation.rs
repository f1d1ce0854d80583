//! Printing quantities in the notation.
//!
//! `Display` writes a quantity the way the paper typesets it, in Unicode: a
//! column as `x̄^r = [..]` (bar above, base as superscript), a row as
//! `x̲_r = [..]` (bar below, base as subscript), a tensor as `X^a_b = [..]`, a
//! transformation as `E^s_r = [..]` and a rotation as `R^s_s = [..]`. The
//! formatter's width and precision apply to every element: `{:.3}` prints
//! three decimals, `{:8.3}` aligns the columns of a matrix.
//! [`Notation::named`] prints under another symbol; a column's bar goes
//! over the symbol's stem, the part before any subscript, so `"x_R"`
//! prints as `x̄_R^s` and `"tip"` as `t̅i̅p̅^s` (a joining bar over each
//! letter of a stem of more than one).
//!
//! ```
//! use hassenpflug::{Column, Notation};
//! hassenpflug::frame! { pub R = "r"; }
//! let w = Column::<R>::new(0.0, 0.0, 2.5);
//! assert_eq!(format!("{w}"), "x̄^r = [0, 0, 2.5]");
//! assert_eq!(format!("{:.1}", w.named("ω")), "ω̄^r = [0.0, 0.0, 2.5]");
//! assert_eq!(format!("{}", w.named("tip")), "t\u{305}i\u{305}p\u{305}^r = [0, 0, 2.5]");
//! ```

use core::fmt::{self, Display, Formatter};

/// A quantity that prints in the notation under a chosen symbol.
pub trait Notation {
    /// The symbol `Display` uses: `x` for columns and rows, `X` for tensors,
    /// `E` for transformations, `R` for rotations.
    const SYMBOL: &'static str;

    /// Writes the quantity as `symbol` with its bases and elements.
    ///
    /// # Errors
    /// Only those of the formatter.
    fn fmt_named(&self, symbol: &str, f: &mut Formatter<'_>) -> fmt::Result;

    /// The quantity printed under `symbol`: `x.named("ω")` shows `ω̄^r = [..]`.
    #[must_use]
    fn named<'a>(&'a self, symbol: &'a str) -> Named<'a, Self> {
        Named {
            quantity: self,
            symbol,
        }
    }

    /// The symbol of the LaTeX rendering: `x`, `X`, `E`, `R`, `\omega`.
    const LATEX_SYMBOL: &'static str;

    /// Writes the quantity in LaTeX, in the Hassenpflug typography, as
    /// `symbol` with its bases and elements.
    ///
    /// # Errors
    /// Only those of the formatter.
    fn fmt_latex(&self, symbol: &str, f: &mut Formatter<'_>) -> fmt::Result;

    /// The LaTeX rendering: a column is `\overline{x}^{a}`, a row
    /// `\underline{x}_{a}`, a tensor `\underline{\overline{X}}^{a}_{b}`, each
    /// followed by ` = ` and a `bmatrix` of its elements.
    #[must_use]
    fn latex(&self) -> Latex<'_, Self> {
        self.latex_named(Self::LATEX_SYMBOL)
    }

    /// The LaTeX rendering under another symbol, such as `\tilde{x}` for a
    /// cross-product tensor or `\omega` for an angular velocity.
    #[must_use]
    fn latex_named<'a>(&'a self, symbol: &'a str) -> Latex<'a, Self> {
        Latex {
            quantity: self,
            symbol,
        }
    }
}

/// A quantity rendered as LaTeX; made by [`Notation::latex`].
#[derive(Debug, Clone, Copy)]
pub struct Latex<'a, Q: ?Sized> {
    quantity: &'a Q,
    symbol: &'a str,
}

impl<Q: Notation + ?Sized> Display for Latex<'_, Q> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        self.quantity.fmt_latex(self.symbol, f)
    }
}

/// Writes a base's symbol as a LaTeX index: one letter as it is, a longer
/// name upright (`\mathrm{ned}`), so that it does not read as a product.
pub(crate) fn write_latex_base(f: &mut Formatter<'_>, name: &str) -> fmt::Result {
    if name.chars().count() > 1 {
        write!(f, "\\mathrm{{{name}}}")
    } else {
        f.write_str(name)
    }
}

/// `^{a}` for a base.
pub(crate) fn write_latex_upper(f: &mut Formatter<'_>, name: &str) -> fmt::Result {
    f.write_str("^{")?;
    write_latex_base(f, name)?;
    f.write_str("}")
}

/// `_{a}` for a base.
pub(crate) fn write_latex_lower(f: &mut Formatter<'_>, name: &str) -> fmt::Result {
    f.write_str("_{")?;
    write_latex_base(f, name)?;
    f.write_str("}")
}

/// Writes ` = \begin{bmatrix} .. \end{bmatrix}` with the rows given, each
/// element with the formatter's own options.
pub(crate) fn write_latex_matrix<T: Display, const C: usize>(
    f: &mut Formatter<'_>,
    rows: &[[T; C]],
) -> fmt::Result {
    f.write_str(" = \\begin{bmatrix} ")?;
    for (i, row) in rows.iter().enumerate() {
        if i > 0 {
            f.write_str(" \\\\ ")?;
        }
        for (j, x) in row.iter().enumerate() {
            if j > 0 {
                f.write_str(" & ")?;
            }
            Display::fmt(x, f)?;
        }
    }
    f.write_str(" \\end{bmatrix}")
}

/// A column of elements as a LaTeX `bmatrix`.
pub(crate) fn write_latex_column<T: Display>(f: &mut Formatter<'_>, items: &[T]) -> fmt::Result {
    f.write_str(" = \\begin{bmatrix} ")?;
    for (i, x) in items.iter().enumerate() {
        if i > 0 {
            f.write_str(" \\\\ ")?;
        }
        Display::fmt(x, f)?;
    }
    f.write_str(" \\end{bmatrix}")
}

/// A quantity with the symbol it prints under; made by [`Notation::named`].
#[derive(Debug, Clone, Copy)]
pub struct Named<'a, Q: ?Sized> {
    quantity: &'a Q,
    symbol: &'a str,
}

impl<Q: Notation + ?Sized> Display for Named<'_, Q> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        self.quantity.fmt_named(self.symbol, f)
    }
}

/// Combining macron: the bar above a column's symbol.
pub(crate) const OVERBAR: char = '\u{0304}';
/// Combining low line: the bar below a row's symbol.
pub(crate) const UNDERBAR: char = '\u{0332}';

/// Combining overline: the bar above each letter of a symbol of more than
/// one, which joins into one bar (t̅i̅p̅, not t̄ip).
const JOINED_OVERBAR: char = '\u{0305}';

/// A symbol with its bar: over (or under) the whole stem, the part before
/// any `_` (a subscript is not barred: x̄_R), with `marks` (the dots of a
/// derivative) on its first letter. A stem of one letter takes `bar`
/// itself; a longer one a joining bar under or over every letter, so that
/// `tip` prints as t̅i̅p̅ and `x_R` as x̄_R.
pub(crate) struct Barred<'a> {
    pub(crate) symbol: &'a str,
    pub(crate) marks: &'a str,
    pub(crate) bar: char,
}

impl Display for Barred<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let end = self.symbol.find('_').unwrap_or(self.symbol.len());
        let (stem, rest) = self.symbol.split_at(end);
        let joined = stem.chars().count() > 1;
        let bar = match self.bar {
            OVERBAR if joined => JOINED_OVERBAR,
            bar => bar,
        };
        for (i, c) in stem.chars().enumerate() {
            write!(f, "{c}")?;
            if i == 0 {
                f.write_str(self.marks)?;
            }
            write!(f, "{bar}")?;
        }
        f.write_str(rest)
    }
}

/// [`Barred`] with a bar above: a column's symbol.
pub(crate) fn over(symbol: &str) -> Barred<'_> {
    Barred {
        symbol,
        marks: "",
        bar: OVERBAR,
    }
}

/// Writes `[a, b, c]`, each element with the formatter's own options.
pub(crate) fn write_list<T: Display>(f: &mut Formatter<'_>, items: &[T]) -> fmt::Result {
    f.write_str("[")?;
    for (i, x) in items.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        Display::fmt(x, f)?;
    }
    f.write_str("]")
}

/// Writes `[[..], [..], [..]]`.
pub(crate) fn write_rows<T: Display>(f: &mut Formatter<'_>, rows: &[[T; 3]; 3]) -> fmt::Result {
    f.write_str("[")?;
    for (i, row) in rows.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        write_list(f, row)?;
    }
    f.write_str("]")
}

/// Writes `[[..], [..], [..]]`, the rows of a matrix stored by columns.
pub(crate) fn write_columns_as_rows<T: Display>(
    f: &mut Formatter<'_>,
    columns: &[[T; 3]; 3],
) -> fmt::Result {
    write_rows(f, &rows_of(columns))
}

/// ` = \begin{bmatrix} .. \end{bmatrix}` of a matrix stored by columns.
pub(crate) fn write_latex_columns<T: Display>(
    f: &mut Formatter<'_>,
    columns: &[[T; 3]; 3],
) -> fmt::Result {
    write_latex_matrix(f, &rows_of(columns))
}

/// The rows of a matrix stored by columns, borrowed element by element.
pub(crate) fn rows_of<T>(columns: &[[T; 3]; 3]) -> [[&T; 3]; 3] {
    core::array::from_fn(|i| core::array::from_fn(|j| &columns[j][i]))
}

/// `Display` for a type that implements [`Notation`].
macro_rules! display_by_notation {
    ($ty:ident < $($tag:ident),+ >) => {
        impl<$($tag: $crate::Frame,)+ T: core::fmt::Display> core::fmt::Display for $ty<$($tag,)+ T> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                $crate::Notation::fmt_named(self, <Self as $crate::Notation>::SYMBOL, f)
            }
        }
    };
}
pub(crate) use display_by_notation;
