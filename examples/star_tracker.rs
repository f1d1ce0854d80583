//! A star tracker on a turning spacecraft: five catalogue stars, known in
//! the inertial base n, seen in the body base b with 5 arcseconds of noise;
//! the attitude E^n_b recovered at each of a few instants by each solver of
//! `hassenpflug::wahba`, and compared with the truth.
//!
//! The spacecraft turns at a constant ω̄^b, so its true attitude is
//! E^n_b(t) = E^n_b(0) · e^{t ω̃^b}. Each star's measured direction is
//! b̄ᵢ = E^b_n r̄ᵢ plus noise across it, σ = 5″ per axis, and each weight
//! is 1/σ², so the covariance P returned is the estimate's: the RMS error
//! angle it predicts, √tr P, is printed beside the error actually made.
//!
//! Run with `cargo run --example star_tracker`.

use hassenpflug::wahba::{self, Attitude, Observation};
use hassenpflug::{Column, EulerParameters, Rotation, Transform};

hassenpflug::frame! {
    /// The inertial base: the catalogue's.
    pub Inertial = "n";
    /// The spacecraft's body base.
    pub Body = "b";
}

/// A reproducible stream of Gaussian numbers (SplitMix64 and Box–Muller).
/// The tests draw from the one SplitMix64 of the test-support crate; an
/// example is a self-contained program for users of the published crate,
/// which cannot depend on that unpublished one, so it keeps these lines.
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (((z ^ (z >> 31)) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn gaussian(&mut self) -> f64 {
        (-2.0 * self.uniform().ln()).sqrt() * (core::f64::consts::TAU * self.uniform()).cos()
    }
}

/// Right ascension and declination (degrees) to a unit direction in n.
fn star(ra: f64, dec: f64) -> Column<Inertial> {
    let (ra, dec) = (ra.to_radians(), dec.to_radians());
    Column::new(dec.cos() * ra.cos(), dec.cos() * ra.sin(), dec.sin())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Sirius, Canopus, Arcturus, Vega, Capella (J2000, rounded).
    let catalogue = [
        ("Sirius", star(101.287, -16.716)),
        ("Canopus", star(95.988, -52.696)),
        ("Arcturus", star(213.915, 19.182)),
        ("Vega", star(279.235, 38.784)),
        ("Capella", star(79.172, 45.998)),
    ];
    let sigma = (5.0f64 / 3600.0).to_radians();
    let start: Transform<Inertial, Body> =
        EulerParameters::try_normalize_wxyz([0.8, 0.2, -0.4, 0.4])?.to_transform();
    let omega = Column::<Body>::new(0.01, -0.02, 0.03); // rad/s
    let mut noise = Noise(2026);
    println!(
        "σ = 5″ per axis on each of {} stars; errors in arcseconds\n",
        catalogue.len()
    );
    println!(
        "{:>6}  {:>10} {:>10} {:>10} {:>10}   RMS from the covariance, √tr P",
        "t (s)", "q-method", "QUEST", "SVD", "TRIAD"
    );
    for step in 0..6 {
        let t = 20.0 * f64::from(step);
        let truth = start * Transform::<Body, Body>::from_rotation(Rotation::exp(omega * t));
        let seen: Vec<Observation<Inertial, Body>> = catalogue
            .iter()
            .map(|&(_, r)| {
                let b = truth.transpose() * r;
                let n = Column::<Body>::new(noise.gaussian(), noise.gaussian(), noise.gaussian())
                    * sigma;
                Observation::try_new(r, b + n - b * b.dot(n), 1.0 / (sigma * sigma))
            })
            .collect::<Result<_, _>>()?;
        let error = |a: &Attitude<Inertial, Body>| {
            a.transform()
                .to_rotation()
                .angle_to(truth.to_rotation())
                .to_degrees()
                * 3600.0
        };
        let q = wahba::q_method(&seen)?;
        let quest = wahba::quest(&seen)?;
        let svd = wahba::svd(&seen)?;
        let triad = wahba::triad(seen[0], seen[1])?;
        let p = q.covariance().to_rows();
        // The error angle's RMS that the covariance predicts: √tr P.
        let expected = (p[0][0] + p[1][1] + p[2][2]).sqrt().to_degrees() * 3600.0;
        println!(
            "{t:>6.0}  {:>10.3} {:>10.3} {:>10.3} {:>10.3}   {expected:.3}",
            error(&q),
            error(&quest),
            error(&svd),
            error(&triad)
        );
        // The three optimal solvers are one estimator.
        let apart = q
            .transform()
            .to_rotation()
            .angle_to(svd.transform().to_rotation());
        assert!(apart < 1e-12, "q-method and SVD differ by {apart} rad");
    }
    println!("\nTRIAD uses two stars, the others all five: the optimal three agree to rounding.");
    Ok(())
}
