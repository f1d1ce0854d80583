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

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("The Hassenpflug notation, in types: a tour of the paper");
    section_1()?;
    Ok(())
}
