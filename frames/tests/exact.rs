//! The constant transformations between axis conventions are exact in every
//! element, and so are their products: `assert_eq!` throughout.

use hassenpflug::{Column, Transform};
use hassenpflug_frames::{Enu, Flu, Frd, Ned, Optical, Site};

hassenpflug_frames::site! {
    /// A site.
    pub Here = "here";
    /// A second site, to check the constants at any site.
    pub Airfield = "airfield";
}

hassenpflug_frames::body! {
    /// A body.
    pub Uav = "uav";
    /// A second body, to check the constants of any body.
    pub Camera = "camera";
}

const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Every element is 0 or ±1, each row and column has one nonzero, and the
/// determinant is +1 exactly: a proper signed permutation.
fn assert_signed_permutation<S, R>(e: Transform<S, R>) {
    let rows = e.to_rows();
    for i in 0..3 {
        assert_eq!(rows[i].iter().filter(|x| **x != 0.0).count(), 1, "{rows:?}");
        assert_eq!((0..3).filter(|&k| rows[k][i] != 0.0).count(), 1, "{rows:?}");
        assert!(
            rows[i].iter().all(|x| [0.0, 1.0, -1.0].contains(x)),
            "{rows:?}"
        );
    }
    assert_eq!(e.determinant(), 1.0, "{rows:?}");
    assert_eq!(e.orthonormality_error(), 0.0, "{rows:?}");
    assert!(Transform::<S, R>::try_from_rows(rows).is_ok());
}

#[test]
fn every_constant_is_a_proper_signed_permutation() {
    assert_signed_permutation(<Ned<Here>>::FROM_ENU);
    assert_signed_permutation(<Enu<Here>>::FROM_NED);
    assert_signed_permutation(Ned::<Airfield>::FROM_ENU);
    assert_signed_permutation(Frd::<Uav>::FROM_FLU);
    assert_signed_permutation(Flu::<Uav>::FROM_FRD);
    assert_signed_permutation(Flu::<Uav>::FROM_OPTICAL);
    assert_signed_permutation(Optical::<Uav>::FROM_FLU);
    assert_signed_permutation(Frd::<Uav>::FROM_OPTICAL);
    assert_signed_permutation(Optical::<Uav>::FROM_FRD);
}

#[test]
fn the_matrices_are_the_documented_ones() {
    assert_eq!(
        <Ned<Here>>::FROM_ENU.to_rows(),
        [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]
    );
    assert_eq!(
        Frd::<Uav>::FROM_FLU.to_rows(),
        [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]
    );
    assert_eq!(
        Flu::<Uav>::FROM_OPTICAL.to_rows(),
        [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]
    );
    assert_eq!(
        Frd::<Uav>::FROM_OPTICAL.to_rows(),
        [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    );
}

#[test]
fn round_trips_are_the_identity_exactly() {
    assert_eq!(
        (<Ned<Here>>::FROM_ENU * <Enu<Here>>::FROM_NED).to_rows(),
        IDENTITY
    );
    assert_eq!(
        (<Enu<Here>>::FROM_NED * <Ned<Here>>::FROM_ENU).to_rows(),
        IDENTITY
    );
    assert_eq!(
        (Enu::<Airfield>::FROM_NED * Ned::<Airfield>::FROM_ENU).to_rows(),
        IDENTITY
    );
    assert_eq!(
        (Frd::<Uav>::FROM_FLU * Flu::<Uav>::FROM_FRD).to_rows(),
        IDENTITY
    );
    assert_eq!(
        (Flu::<Uav>::FROM_OPTICAL * Optical::<Uav>::FROM_FLU).to_rows(),
        IDENTITY
    );
    assert_eq!(
        (Optical::<Uav>::FROM_FLU * Flu::<Uav>::FROM_OPTICAL).to_rows(),
        IDENTITY
    );
    assert_eq!(
        (Frd::<Uav>::FROM_OPTICAL * Optical::<Uav>::FROM_FRD).to_rows(),
        IDENTITY
    );
    // And the column NED → ENU → NED comes back bit for bit.
    let x = Column::<Ned<Here>>::new(0.1, -2.5e-300, 7.0e300);
    assert_eq!(<Ned<Here>>::FROM_ENU * (<Enu<Here>>::FROM_NED * x), x);
}

#[test]
fn transposes_are_inverses() {
    assert_eq!(<Ned<Here>>::FROM_ENU.transpose(), <Enu<Here>>::FROM_NED);
    assert_eq!(Frd::<Uav>::FROM_FLU.transpose(), Flu::<Uav>::FROM_FRD);
    assert_eq!(
        Flu::<Uav>::FROM_OPTICAL.transpose(),
        Optical::<Uav>::FROM_FLU
    );
    assert_eq!(
        Frd::<Uav>::FROM_OPTICAL.transpose(),
        Optical::<Uav>::FROM_FRD
    );
}

#[test]
fn compositions_agree() {
    // E^frd_optical = E^frd_flu · E^flu_optical, and the other ways round.
    assert_eq!(
        Frd::<Uav>::FROM_FLU * Flu::<Uav>::FROM_OPTICAL,
        Frd::<Uav>::FROM_OPTICAL
    );
    assert_eq!(
        Optical::<Uav>::FROM_FLU * Flu::<Uav>::FROM_FRD,
        Optical::<Uav>::FROM_FRD
    );
    assert_eq!(
        Flu::<Uav>::FROM_FRD * Frd::<Uav>::FROM_OPTICAL,
        Flu::<Uav>::FROM_OPTICAL
    );
    assert_eq!(
        Optical::<Uav>::FROM_FRD * Frd::<Uav>::FROM_FLU,
        Optical::<Uav>::FROM_FLU
    );
}

#[test]
fn axes_point_where_the_names_say() {
    // FLU's left is FRD's −right; FLU's up is FRD's −down.
    assert_eq!(
        (Frd::<Camera>::FROM_FLU * Column::<Flu<Camera>>::new(0.0, 1.0, 0.0)).to_array(),
        [0.0, -1.0, 0.0]
    );
    assert_eq!(
        (Frd::<Camera>::FROM_FLU * Column::<Flu<Camera>>::new(0.0, 0.0, 1.0)).to_array(),
        [0.0, 0.0, -1.0]
    );
    // The optical axis (z) is forward; image right (x) is FRD right; image
    // down (y) is FRD down.
    assert_eq!(
        Frd::<Camera>::FROM_OPTICAL * Column::<Optical<Camera>>::e3(),
        Column::<Frd<Camera>>::e1()
    );
    assert_eq!(
        Frd::<Camera>::FROM_OPTICAL * Column::<Optical<Camera>>::e1(),
        Column::<Frd<Camera>>::e2()
    );
    assert_eq!(
        Frd::<Camera>::FROM_OPTICAL * Column::<Optical<Camera>>::e2(),
        Column::<Frd<Camera>>::e3()
    );
    assert_eq!(
        Flu::<Camera>::FROM_OPTICAL * Column::<Optical<Camera>>::e1(),
        -Column::<Flu<Camera>>::e2()
    );
    assert_eq!(
        Flu::<Camera>::FROM_OPTICAL * Column::<Optical<Camera>>::e2(),
        -Column::<Flu<Camera>>::e3()
    );
    // ENU's east is NED's east; ENU's up is NED's −down.
    assert_eq!(
        <Ned<Here>>::FROM_ENU * Column::<Enu<Here>>::e1(),
        Column::<Ned<Here>>::e2()
    );
    assert_eq!(
        <Ned<Here>>::FROM_ENU * Column::<Enu<Here>>::e2(),
        Column::<Ned<Here>>::e1()
    );
    assert_eq!(
        <Ned<Here>>::FROM_ENU * Column::<Enu<Here>>::e3(),
        -Column::<Ned<Here>>::e3()
    );
}

#[test]
fn constants_are_usable_in_const_context() {
    const E: Transform<Ned<Airfield>, Enu<Airfield>> = Ned::<Airfield>::FROM_ENU;
    assert_eq!(E.to_rows()[2][2], -1.0);
}

#[test]
fn site_symbols() {
    use hassenpflug::Frame;
    assert_eq!(<Ned<Here>>::NAME, "ned(here)");
    assert_eq!(<Enu<Here>>::NAME, "enu(here)");
    assert_eq!(<Ned<Airfield>>::NAME, "ned(airfield)");
    assert_eq!(<Enu<Airfield>>::NAME, "enu(airfield)");
    assert_eq!(Airfield::NAME, "airfield");
    assert_eq!(
        format!("{}", Ned::<Airfield>::FROM_ENU),
        "E^ned(airfield)_enu(airfield) = [[0, 1, 0], [1, 0, 0], [0, 0, -1]]"
    );
    assert_eq!(
        format!("{}", Frd::<Uav>::FROM_FLU),
        "E^frd(uav)_flu(uav) = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]"
    );
}

#[test]
fn body_symbols() {
    use hassenpflug::Frame;
    use hassenpflug_frames::Body;
    assert_eq!(Uav::NAME, "uav");
    assert_eq!(<Frd<Uav>>::NAME, "frd(uav)");
    assert_eq!(<Flu<Camera>>::NAME, "flu(camera)");
    assert_eq!(<Optical<Camera>>::NAME, "optical(camera)");
    // The constants belong to every body, exact for each.
    assert_eq!(
        Frd::<Uav>::FROM_FLU.to_rows(),
        Frd::<Camera>::FROM_FLU.to_rows()
    );
}
