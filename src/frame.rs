//! Bases (frames of reference): the indices of the notation.
//!
//! In x̄^a and E^s_r the letters a, s and r name bases. Here a base is a type
//! that implements [`Frame`]; it is never instantiated, it only tags the
//! quantities expressed in it. Declare bases with [`frame!`](crate::frame!).

/// A base (axis system) that tags columns, rows, tensors and transformations.
///
/// A base is a plain, uninhabited type: it carries no data and costs nothing at
/// run time. Declare one with [`frame!`](crate::frame!) rather than by hand.
///
/// The supertraits are the ones `frame!` derives. They let code generic over
/// a base use what a struct derives: `#[derive(Clone, Copy, Debug,
/// PartialEq)] struct State<F> { x: Column<F> }` is `Clone`, `Debug` and
/// `PartialEq` for every `F: Frame`, because the derives ask those traits of
/// `F`.
///
/// ```
/// use hassenpflug::{Column, Frame};
/// #[derive(Clone, Copy, Debug, PartialEq)]
/// struct State<F> {
///     x: Column<F>,
/// }
/// fn same<F: Frame>(a: &State<F>) -> bool {
///     a.clone() == *a && !format!("{a:?}").is_empty()
/// }
/// hassenpflug::frame! { pub S; }
/// assert!(same(&State::<S> { x: Column::e1() }));
/// ```
pub trait Frame:
    Copy + core::fmt::Debug + Eq + Ord + core::hash::Hash + Send + Sync + 'static
{
    /// The base's symbol, used when printing in the notation: `"s"` prints
    /// as the index of x̄^s and E^s_r.
    const NAME: &'static str;
}

/// Declares bases: uninhabited types that implement [`Frame`].
///
/// Each entry is `visibility Name = "symbol";` or `visibility Name;` (the
/// symbol then defaults to the type's name). Doc comments and attributes on
/// an entry are kept.
///
/// ```
/// hassenpflug::frame! {
///     /// The stationary base.
///     pub S = "s";
///     /// The rotating base (symbol defaults to the type's name).
///     pub R;
/// }
/// use hassenpflug::Frame;
/// assert_eq!(S::NAME, "s");
/// assert_eq!(R::NAME, "R");
/// ```
#[macro_export]
macro_rules! frame {
    (@symbol $name:ident $symbol:expr) => {
        $symbol
    };
    (@symbol $name:ident) => {
        ::core::stringify!($name)
    };
    ($($(#[$attr:meta])* $vis:vis $name:ident $(= $symbol:expr)?;)*) => {
        $(
            $(#[$attr])*
            #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
            $vis enum $name {}
            impl $crate::Frame for $name {
                const NAME: &'static str = $crate::frame!(@symbol $name $($symbol)?);
            }
        )*
    };
}

/// Writes each identifier path of a type's name without its leading
/// modules, keeping the punctuation of generic arguments as it is.
fn write_short(f: &mut core::fmt::Formatter<'_>, full: &str) -> core::fmt::Result {
    let mut rest = full;
    while !rest.is_empty() {
        let end = rest
            .find(['<', '>', ',', ' ', '(', ')', '[', ']', ';', '&'])
            .unwrap_or(rest.len());
        let (path, tail) = rest.split_at(end);
        f.write_str(path.rsplit("::").next().unwrap_or(path))?;
        let mut chars = tail.chars();
        if let Some(c) = chars.next() {
            write!(f, "{c}")?;
        }
        rest = chars.as_str();
    }
    Ok(())
}

/// Writes a tagged type's short name without its scalar, each path
/// shortened to its last segment: `Column<S>` for `Column<S, f64>` and
/// `Column<S, f32>`, `Ned<Airfield>` for `my_crate::Ned<my_crate::Airfield>`,
/// `Columns<S, 64>`. The `Debug` of every tagged type starts so.
pub(crate) fn write_type_without_scalar<X: ?Sized, T: ?Sized>(
    f: &mut core::fmt::Formatter<'_>,
) -> core::fmt::Result {
    let full = core::any::type_name::<X>();
    let scalar = core::any::type_name::<T>();
    let mut depth = 0usize;
    let mut last_comma = None;
    for (i, c) in full.char_indices() {
        match c {
            '<' | '(' | '[' => depth += 1,
            '>' | ')' | ']' => depth = depth.saturating_sub(1),
            ',' if depth == 1 => last_comma = Some(i),
            _ => {}
        }
    }
    // The scalar is the last argument, unless rustc left it out as the
    // default.
    if let Some(i) = last_comma {
        let last = full[i + 1..full.len() - 1].trim();
        if last == scalar {
            write_short(f, &full[..i])?;
            return f.write_str(">");
        }
    }
    write_short(f, full)
}

/// The phantom field of a tagged type. `fn() -> X` keeps the tags from
/// affecting `Send`, `Sync`, `Copy` or variance, and costs nothing.
pub(crate) type Tags<X> = core::marker::PhantomData<fn() -> X>;
