//! A walk through the paper, section by section: each quantity printed in the
//! notation with its numbers and the equation it comes from.
//!
//! Run it with `cargo run --example tour`.

use hassenpflug::{Column, Notation, Rotation, Tensor, Transform};

hassenpflug::frame! {
    /// The stationary base of the paper's figure 1.
    S = "s";
    /// The rotating base.
    R = "r";
}

fn heading(title: &str) {
    println!("\n{title}\n{}", "-".repeat(title.chars().count()));
}

fn show(equation: &str, quantity: impl core::fmt::Display) {
    let text = format!("{quantity:.4}");
    println!("{text:<64}  ({equation})");
}

fn section_1() -> Result<(), Box<dyn std::error::Error>> {
    heading("1.1 Basic vector notation");
    let x = Column::<S>::new(1.0, 2.0, 2.0);
    let u = Column::<S>::new(0.0, 3.0, -4.0);
    show("1.2", x);
    show("1.3", x.transpose());
    println!("‖x̄‖ = {:.4}  (1.4b)", x.norm());
    println!("x̲ · ū = {:.4}  (1.5b)", x.transpose() * u);
    show("1.6, the dyad x̄ ∘ ū", (x * u.transpose()).named("D"));
    show("1.7a", x.cross(u).named("w"));
    show("1.8, the cross-product tensor", x.tilde().named("x̃"));
    let square = x.tilde() * x.tilde();
    let identity = x * x.transpose() - Tensor::identity() * x.norm_squared();
    show("1.9, x̃·x̃", square.named("x̃²"));
    show("1.9, x̄·x̲ − x² I", identity.named("x̃²"));

    heading("1.2 Vector transformations");
    // Base r is base s turned by 30° about ē_3^s.
    let (sin, cos) = 30_f64.to_radians().sin_cos();
    let e_sr =
        Transform::<S, R>::try_from_rows([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])?;
    show("1.13", e_sr);
    let x_r = Column::<R>::new(1.0, 0.0, 0.0);
    show("1.13, x̄^s = E^s_r · x̄^r", e_sr * x_r);
    show(
        "1.14, ē_r1^s, the first column",
        e_sr.column(0).named("e_r1"),
    );
    show("1.15, E^r_s = [E^s_r]ᵀ", e_sr.transpose());
    show(
        "1.15, E^s_r · E^r_s = I",
        (e_sr * e_sr.transpose()).named("I"),
    );

    heading("1.3 Vector rotations");
    let rotation: Rotation<S> = e_sr.to_rotation();
    show("1.21, R̄ = E^s_r", rotation);
    let x_s = Column::<S>::new(1.0, 0.0, 0.0);
    let moved = rotation * x_s;
    show("1.19, x̄_R^s = R̄ · x̄^s", moved.named("x_R"));
    show(
        "1.19, = E^s_r · x̄_R^r with x̄_R^r = x̄^s",
        (e_sr * x_s.retag::<R>()).named("x_R"),
    );
    show(
        "1.20, R^r_r = E^r_s · R^s_s · E^s_r",
        rotation.expressed_in(e_sr.transpose()),
    );
    show("1.22, [R̄]⁻¹ = [R̄]ᵀ", rotation.transpose());
    Ok(())
}

fn section_2() -> Result<(), Box<dyn std::error::Error>> {
    use core::f64::consts::{FRAC_PI_2, PI};

    heading("2.1 The general rotation matrix (Rodrigues formula)");
    let axis = Column::<S>::new(1.0, 1.0, 1.0);
    let angle = 2.0 * PI / 3.0;
    let r = Rotation::from_axis_angle(axis, angle)?;
    show("2.3, ā = (1, 1, 1)/√3, ϑ = 2π/3", r);
    show("2.2, x̄_R^s = R̄ · ē_1", (r * Column::e1()).named("x_R"));
    show("2.4, [R̄]ᵀ", r.transpose());
    show("2.5, E^s_r = R̄", Transform::<S, R>::from_rotation(r));
    let v = axis.try_normalize()? * angle;
    show("2.8, e^{ϑã}", Rotation::exp(v));
    show(
        "2.7, 12 terms of the series",
        Rotation::exp_series(v, 12).named("R"),
    );
    let (a, theta) = r.axis_angle();
    show("2.11/2.12, the axis back", a.named("a"));
    println!("ϑ = {theta:.6} = 2π/3 + {:.1e}  (2.10)", theta - angle);
    let (a_pi, theta_pi) =
        Rotation::<S>::from_axis_angle(Column::new(1.0, -1.0, 0.0), PI)?.axis_angle();
    show("2.12, a half turn: ā up to sign", a_pi.named("a"));
    println!("ϑ = {theta_pi} = π  (2.12)");

    heading("2.2 Multiple rotations");
    let r1 = Rotation::<S>::about_e3(FRAC_PI_2);
    let r2 = Rotation::<S>::about_e1(FRAC_PI_2);
    show("2.16, R̄ = R̄₂ · R̄₁", (r2 * r1).named("R"));
    show("2.18, R̄₁ · R̄₂ ≠ R̄₂ · R̄₁", (r1 * r2).named("R"));
    let sum = Rotation::exp(Column::new(FRAC_PI_2, 0.0, FRAC_PI_2));
    println!(
        "angle between e^{{ϑ₂ã₂}}·e^{{ϑ₁ã₁}} and e^{{ϑ₁ã₁+ϑ₂ã₂}}: {:.4} rad  (2.19)",
        (r2 * r1).angle_to(sum)
    );

    heading("2.3 Infinitesimal rotations");
    let small = Column::<S>::new(1e-3, -2e-3, 5e-4);
    show(
        "2.20, ΔR̄ ≈ I + Δϑ ã",
        Rotation::first_order(small).named("ΔR"),
    );
    let error = Rotation::exp(small).to_tensor() - Rotation::first_order(small);
    let largest = error
        .to_rows()
        .iter()
        .flatten()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    println!("largest element of e^{{Δϑã}} − (I + Δϑã): {largest:.2e} ≈ ½Δϑ²  (2.20)");
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("The Hassenpflug notation, in types: a tour of the paper");
    section_1()?;
    section_2()?;
    Ok(())
}
