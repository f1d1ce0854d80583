//! The book's pages in `docs/src` and the repository's `README.md`,
//! compiled and run as doctests so that a broken page fails
//! `cargo test --workspace`.
//!
//! They live in this crate, which is never published, rather than in
//! `hassenpflug`: their code uses `hassenpflug_frames`, a dev-dependency by
//! path that `cargo package` strips, so in the unpacked `hassenpflug` they
//! could not compile; and the pages need not be in that package at all.
//! `tests/book.rs` checks that every page is listed here.

#[cfg(doctest)]
mod book {
    macro_rules! pages {
        ($($page:ident = $file:literal;)*) => {
            $(
                #[doc = include_str!(concat!("../../docs/src/", $file))]
                struct $page;
            )*
        };
    }
    #[doc = include_str!("../../README.md")]
    struct Readme;

    pages! {
        Introduction = "introduction.md";
        Symbols = "symbols.md";
        Coverage = "coverage.md";
        Notation = "1-notation.md";
        BasicVectorNotation = "1-1-basic-vector-notation.md";
        VectorTransformations = "1-2-vector-transformations.md";
        VectorRotations = "1-3-vector-rotations.md";
        GeneralRotations = "2-general-rotations.md";
        Rodrigues = "2-1-rodrigues.md";
        MultipleRotations = "2-2-multiple-rotations.md";
        InfinitesimalRotations = "2-3-infinitesimal-rotations.md";
        RotationKinematics = "3-rotation-kinematics.md";
        AngularVelocity = "3-1-angular-velocity.md";
        RotationKinematicsPage = "3-2-rotation-kinematics.md";
        AttitudeDetermination = "4-attitude-determination.md";
        AttitudeGeneral = "4-1-general.md";
        EulerParameters = "4-2-euler-parameters.md";
        AttitudeFromObservations = "4-3-attitude-from-observations.md";
        Frames = "5-frames.md";
        PointsAndPoses = "6-points-and-poses.md";
        CommonMistakes = "common-mistakes.md";
        FrameErrors = "frame-errors.md";
        Translation = "translation.md";
        Accuracy = "accuracy.md";
        Performance = "performance.md";
    }
}
