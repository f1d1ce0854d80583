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
/// PartialEq)] struct State<F: Frame> { x: Column<F> }` is `Clone`, `Debug`
/// and `PartialEq` for every `F: Frame`, because the derives ask those
/// traits of `F` (and `Debug` prints the base by its [`NAME`](Frame::NAME),
/// so the struct declares `F: Frame`).
///
/// ```
/// use hassenpflug::{Column, Frame};
/// #[derive(Clone, Copy, Debug, PartialEq)]
/// struct State<F: Frame> {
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

/// What the `Debug` of a tagged type prints for each of its type
/// arguments: a base's [`Frame::NAME`], a derivative order's name. Sealed:
/// the trait sits in a private module, so it bounds the `Debug` impls
/// without being a name users can implement or call.
mod tag {
    pub trait DebugTag {
        const TAG: &'static str;
    }

    impl<F: super::Frame> DebugTag for F {
        const TAG: &'static str = F::NAME;
    }
}

pub(crate) use tag::DebugTag;

/// Writes `Name<tag, tag, ..>`: a tagged type's name as its `Debug`
/// prints it, the scalar left out (`Column<s>` for `Column<S, f64>` with
/// `frame! { S = "s"; }`), each base by its [`Frame::NAME`], which this
/// crate controls, rather than by `core::any::type_name`, whose format std
/// does not promise.
pub(crate) fn write_tagged(
    f: &mut core::fmt::Formatter<'_>,
    name: &str,
    tags: &[&str],
) -> core::fmt::Result {
    f.write_str(name)?;
    f.write_str("<")?;
    for (i, tag) in tags.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        f.write_str(tag)?;
    }
    f.write_str(">")
}

/// The phantom field of a tagged type. `fn() -> X` keeps the tags from
/// affecting `Send`, `Sync`, `Copy` or variance, and costs nothing.
pub(crate) type Tags<X> = core::marker::PhantomData<fn() -> X>;
