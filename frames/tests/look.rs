//! Azimuth, elevation and range in every frame that states its look axes:
//! each axis where its convention says (checked on the axes themselves),
//! the round trip, and the frames of one site agreeing to the bit.

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use hassenpflug::Point;
use hassenpflug_frames::look::{Along, LookAxes};
use hassenpflug_frames::{AzElRange, AzElRangeError, Enu, Flu, Frd, Ned, Optical};
use hassenpflug_test_support::SplitMix64;

hassenpflug_frames::site! { pub Pad = "pad"; }
hassenpflug_frames::body! { pub Ship = "ship"; pub Camera = "camera"; }
hassenpflug::frame! {
    /// A gimbal: ē₁ along the boresight, ē₂ to the right, ē₃ down.
    pub Gimbal = "gimbal";
}

impl LookAxes for Gimbal {
    const AHEAD: Along = Along::E1;
    const RIGHT: Along = Along::E2;
    const UP: Along = Along::MinusE3;
}

/// (azimuth, elevation) of a point, exactly at the quarter turns.
fn az_el<F: LookAxes>(x: [f64; 3]) -> (f64, f64) {
    let look = AzElRange::try_from_point(Point::<F>::from_array(x)).unwrap();
    (look.azimuth(), look.elevation())
}

#[test]
fn each_axis_is_where_its_convention_says() {
    // Ahead: (0, 0); right: (π/2, 0); up: (0, π/2); behind: π; left: 3π/2.
    type Look = fn([f64; 3]) -> (f64, f64);
    let cases: [(&str, [[f64; 3]; 3], Look); 6] = [
        // [ahead, right, up] in each frame's components.
        (
            "enu",
            [[0., 1., 0.], [1., 0., 0.], [0., 0., 1.]],
            az_el::<Enu<Pad>>,
        ),
        (
            "ned",
            [[1., 0., 0.], [0., 1., 0.], [0., 0., -1.]],
            az_el::<Ned<Pad>>,
        ),
        (
            "frd",
            [[1., 0., 0.], [0., 1., 0.], [0., 0., -1.]],
            az_el::<Frd<Ship>>,
        ),
        (
            "flu",
            [[1., 0., 0.], [0., -1., 0.], [0., 0., 1.]],
            az_el::<Flu<Ship>>,
        ),
        (
            "optical",
            [[0., 0., 1.], [1., 0., 0.], [0., -1., 0.]],
            az_el::<Optical<Camera>>,
        ),
        (
            "gimbal",
            [[1., 0., 0.], [0., 1., 0.], [0., 0., -1.]],
            az_el::<Gimbal>,
        ),
    ];
    for (name, [ahead, right, up], look) in cases {
        assert_eq!(look(ahead), (0.0, 0.0), "{name}: ahead");
        assert_eq!(look(right), (FRAC_PI_2, 0.0), "{name}: right");
        assert_eq!(look(up).1, FRAC_PI_2, "{name}: up");
        assert_eq!(look(ahead.map(|x| -x)).0, PI, "{name}: behind");
        assert_eq!(look(right.map(|x| -x)).0, 3.0 * FRAC_PI_2, "{name}: left");
        let half: [f64; 3] = core::array::from_fn(|i| ahead[i] + right[i]);
        assert_eq!(look(half).0, FRAC_PI_4, "{name}: between ahead and right");
    }
}

#[test]
fn round_trips_in_every_frame() {
    fn check<F: LookAxes>(rng: &mut SplitMix64) {
        for _ in 0..10_000 {
            let (az, el) = (rng.uniform(0.0, 2.0 * PI), rng.uniform(-1.5, 1.5));
            let range = 10f64.powf(rng.uniform(-3.0, 8.0));
            let look = AzElRange::<F>::try_new(az, el, range).unwrap();
            let back = AzElRange::try_from_point(look.to_point()).unwrap();
            let eps = f64::EPSILON;
            assert!(
                (back.azimuth() - az).abs() <= 4.0 * eps * az.max(1.0),
                "{}",
                F::NAME
            );
            assert!((back.elevation() - el).abs() <= 4.0 * eps, "{}", F::NAME);
            assert!(
                (back.range() - range).abs() <= 4.0 * eps * range,
                "{}",
                F::NAME
            );
            let unit = look.direction();
            assert!((unit.norm() - 1.0).abs() <= 2.0 * eps);
            assert!((look.to_point().to_column() - unit * range).norm() <= 4.0 * eps * range);
        }
    }
    let mut rng = SplitMix64::new(31);
    check::<Enu<Pad>>(&mut rng);
    check::<Ned<Pad>>(&mut rng);
    check::<Frd<Ship>>(&mut rng);
    check::<Flu<Ship>>(&mut rng);
    check::<Optical<Camera>>(&mut rng);
    check::<Gimbal>(&mut rng);
}

/// One point of a site in NED and in ENU has one look, to the bit; the
/// conversion between the two keeps the numbers.
#[test]
fn a_sites_two_bases_agree() {
    let mut rng = SplitMix64::new(32);
    for _ in 0..10_000 {
        let [n, e, d] = [rng.signed(), rng.signed(), rng.signed()].map(|x| x * 1e4);
        let in_ned = AzElRange::try_from_point(Point::<Ned<Pad>>::new(n, e, d)).unwrap();
        let in_enu = AzElRange::try_from_point(Point::<Enu<Pad>>::new(e, n, -d)).unwrap();
        assert_eq!(AzElRange::<Enu<Pad>>::from(in_ned), in_enu);
        assert_eq!(
            AzElRange::<Ned<Pad>>::from(in_enu).to_point(),
            in_ned.to_point()
        );
    }
    // A NaN is named by its index in the frame's own order.
    let nan = f64::NAN;
    assert_eq!(
        AzElRange::try_from_point(Point::<Optical<Camera>>::new(1.0, 2.0, nan)),
        Err(AzElRangeError::NotFinite { index: 2 })
    );
}
