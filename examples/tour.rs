//! A walk through the paper, section by section: each quantity printed in the
//! notation with its numbers and the equation it comes from.
//!
//! Run it with `cargo run --example tour`; `cargo run --example tour --
//! --ascii` prints plain ASCII for a terminal whose font lacks the
//! combining marks (x̄ becomes x, ϑ theta, and so on).

use hassenpflug::{Column, Notation, Rotation, Tensor, Transform};

hassenpflug::frame! {
    /// The stationary base of the paper's figure 1.
    S = "s";
    /// The rotating base.
    R = "r";
}

static ASCII: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// `println!`, through [`plain`] when `--ascii` was given.
macro_rules! say {
    ($($arg:tt)*) => {{
        let line = format!($($arg)*);
        if ASCII.load(std::sync::atomic::Ordering::Relaxed) {
            println!("{}", plain(&line));
        } else {
            println!("{line}");
        }
    }};
}

/// The line in ASCII: combining marks dropped (the bar over x̄, the dot
/// over ẋ, the tilde over x̃), Greek letters and the other symbols spelled.
fn plain(line: &str) -> String {
    let mut out = String::with_capacity(line.len());
    for c in line.chars() {
        let word = match c {
            '\u{0300}'..='\u{036f}' => "",
            'ϑ' | 'θ' => "theta",
            'ω' => "omega",
            'Ω' => "Omega",
            'ψ' => "psi",
            'φ' => "phi",
            'π' => "pi",
            'Δ' => "D",
            'ε' => "eps",
            'ā' | 'ã' | 'ȧ' => "a",
            'ē' => "e",
            'ū' => "u",
            'ẋ' => "xdot",
            'Ė' => "Edot",
            '·' => "*",
            '×' => "x",
            '∘' => "o",
            '−' => "-",
            '‖' => "|",
            '≈' => "~",
            '≠' => "!=",
            '√' => "sqrt",
            'ᵀ' => "^T",
            '²' => "^2",
            '₀' => "0",
            '₁' => "1",
            '₂' => "2",
            '⁻' => "^-",
            '¹' => "1",
            '½' => "1/2",
            '…' => "...",
            '–' => "-",
            c if c.is_ascii() => {
                out.push(c);
                continue;
            }
            _ => "?",
        };
        out.push_str(word);
    }
    out
}

/// A section's title, and one sentence on what the types check there,
/// wrapped at 76 characters, for an 80-column terminal.
fn heading(title: &str, why: &str) {
    say!("\n{title}\n{}", "-".repeat(title.chars().count()));
    for line in wrap(why, 76) {
        say!("{line}");
    }
    say!("");
}

/// The words of `text` in lines of at most `width` characters.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split(' ') {
        let line = lines.last_mut().unwrap();
        if !line.is_empty() && columns(line) + 1 + columns(word) > width {
            lines.push(word.to_string());
        } else {
            if !line.is_empty() {
                line.push(' ');
            }
            line.push_str(word);
        }
    }
    lines
}

/// The widest line the tour prints.
const WIDTH: usize = 100;

/// The columns `line` takes as printed: a combining mark takes none, and
/// the ASCII mode spells some glyphs out.
fn columns(line: &str) -> usize {
    if ASCII.load(std::sync::atomic::Ordering::Relaxed) {
        plain(line).chars().count()
    } else {
        let combining = |c: &char| ('\u{300}'..='\u{36f}').contains(c) || *c == '\u{20d7}';
        line.chars().filter(|c| !combining(c)).count()
    }
}

/// A quantity's line with its equation beside it, or, where the two do
/// not fit in `WIDTH` columns, the equation on the next line.
fn beside(line: &str, equation: &str) {
    beside_first(&[line.to_string()], equation);
}

/// A quantity's lines with its equation beside the first, or, where the
/// two do not fit in `WIDTH` columns, on a line below them all, so that a
/// matrix's rows stay together.
fn beside_first(lines: &[String], equation: &str) {
    let first = format!("{:<64}  ({equation})", lines[0]);
    if columns(&first) <= WIDTH {
        say!("{first}");
        lines[1..].iter().for_each(|line| say!("{line}"));
    } else {
        lines.iter().for_each(|line| say!("{line}"));
        say!("    ({equation})");
    }
}

/// Prints a quantity in the notation beside its equation: a matrix over
/// three lines, its columns aligned, and no negative zero (a −0.0000 is a
/// rounding's sign, not a number the paper would print).
fn show(equation: &str, quantity: impl core::fmt::Display) {
    let text = format!("{quantity:.4}");
    let text = without_negative_zero(&text);
    match text.split_once(" = [[") {
        Some((name, rest)) => {
            let rows: Vec<Vec<&str>> = rest
                .trim_end_matches("]]")
                .split("], [")
                .map(|row| row.split(", ").collect())
                .collect();
            let width = rows
                .iter()
                .flatten()
                .map(|x| x.chars().count())
                .max()
                .unwrap_or(0);
            let indent = " ".repeat(name.chars().count() + 3);
            let lines: Vec<String> = rows
                .iter()
                .enumerate()
                .map(|(i, row)| {
                    let cells: Vec<String> = row.iter().map(|x| format!("{x:>width$}")).collect();
                    let lead = if i == 0 {
                        format!("{name} = ")
                    } else {
                        indent.clone()
                    };
                    format!("{lead}[ {} ]", cells.join("  "))
                })
                .collect();
            beside_first(&lines, equation);
        }
        None => beside(&text, equation),
    }
}

/// "-0.0000" where it stands for a number, as "0.0000".
fn without_negative_zero(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find("-0.") {
        let tail = &rest[i + 1..];
        let digits = tail[2..].chars().take_while(char::is_ascii_digit).count();
        let all_zero = digits > 0 && tail[2..2 + digits].chars().all(|c| c == '0');
        let starts_number = i == 0 || !rest[..i].ends_with(|c: char| c.is_ascii_digit());
        out.push_str(&rest[..i]);
        if !(all_zero && starts_number) {
            out.push('-');
        }
        rest = tail;
    }
    out.push_str(rest);
    out
}

fn section_1() -> Result<(), Box<dyn std::error::Error>> {
    heading(
        "1.1 Basic vector notation",
        "A column knows its base: x̄^s + ū^r, or x̲_s · ū^r, does not compile.",
    );
    let x = Column::<S>::new(1.0, 2.0, 2.0);
    let u = Column::<S>::new(0.0, 3.0, -4.0);
    show("1.2", x);
    show("1.3", x.transpose());
    say!("‖x̄‖ = {:.4}  (1.4b)", x.norm());
    say!("x̲ · ū = {:.4}  (1.5b)", x.transpose() * u);
    show("1.6, the dyad x̄ ∘ ū", (x * u.transpose()).named("D"));
    show("1.7a", x.cross(u).named("w"));
    show("1.8, the cross-product tensor", x.tilde().named("x̃"));
    let square = x.tilde() * x.tilde();
    let identity = x * x.transpose() - Tensor::identity() * x.norm_squared();
    show("1.9, x̃·x̃", square.named("x̃²"));
    show("1.9, x̄·x̲ − x² I", identity.named("x̃²"));

    heading(
        "1.2 Vector transformations",
        "E^s_r takes components in r to components in s and nothing else: E^s_r · x̄^s does not compile, and a matrix that is not a rotation is refused.",
    );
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

    heading(
        "1.3 Vector rotations",
        "A rotation R̄ stays within one base; a Transform and a Rotation are different types, so an active turn is never mistaken for a change of base.",
    );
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

    heading(
        "2.1 The general rotation matrix (Rodrigues formula)",
        "The axis is a column of the base the rotation acts in, and a zero or NaN axis is an error, not a silent identity.",
    );
    let axis = Column::<S>::new(1.0, 1.0, 1.0);
    let angle = 2.0 * PI / 3.0;
    let r = Rotation::try_from_axis_angle(axis, angle)?;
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
    show(
        "the axis back, by (4.8)–(4.10), not (2.10)–(2.11)",
        a.named("a"),
    );
    beside(
        &format!("ϑ = {theta:.6} = 2π/3 + {:.1e}", theta - angle),
        "the angle back: 2 atan2(‖q̄‖, q0); (2.10)'s arccos loses digits near 0 and π",
    );
    let (a_pi, theta_pi) =
        Rotation::<S>::try_from_axis_angle(Column::new(1.0, -1.0, 0.0), PI)?.axis_angle();
    show("2.12, a half turn: ā up to sign", a_pi.named("a"));
    say!("ϑ = {theta_pi} = π  (2.12)");

    heading(
        "2.2 Multiple rotations",
        "Products chain only where the bases meet, so the order R̄₂ · R̄₁ is the order the types allow.",
    );
    let r1 = Rotation::<S>::about_e3(FRAC_PI_2);
    let r2 = Rotation::<S>::about_e1(FRAC_PI_2);
    show("2.16, R̄ = R̄₂ · R̄₁", (r2 * r1).named("R"));
    show("2.18, R̄₁ · R̄₂ ≠ R̄₂ · R̄₁", (r1 * r2).named("R"));
    let sum = Rotation::exp(Column::new(FRAC_PI_2, 0.0, FRAC_PI_2));
    say!(
        "angle between e^{{ϑ₂ã₂}}·e^{{ϑ₁ã₁}} and e^{{ϑ₁ã₁+ϑ₂ã₂}}: {:.4} rad  (2.19)",
        (r2 * r1).angle_to(sum)
    );

    heading(
        "2.3 Infinitesimal rotations",
        "The small-angle form is a tensor of its base like any other; the exact exponential is there beside it.",
    );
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
    say!("largest element of e^{{Δϑã}} − (I + Δϑã): {largest:.2e} ≈ ½Δϑ²  (2.20)");
    Ok(())
}

fn section_3() -> Result<(), Box<dyn std::error::Error>> {
    use hassenpflug::kinematics::{
        AngularVelocity, AxisAngleMotion, Derivative, TimeStep, Velocity,
    };

    heading(
        "3.1 Angular velocity",
        "ω̄ names the two frames it relates and the base it is expressed in: ω of r relative to s cannot be added to ω of s relative to q without composing them.",
    );
    let e_sr = Transform::<S, R>::from_rotation(Rotation::about_e3(0.5));
    let w_r = AngularVelocity::<R, R, S>::new(0.0, 0.0, 2.0);
    show("3.8, ω of r relative to s, in r", w_r);
    show("ω̄^s = E^s_r · ω̄^r", e_sr * w_r);
    show("3.6, ω̃^r_r", w_r.tilde().named("ω̃"));
    show(
        "3.10, Ė^s_r = E^s_r · ω̃^r_r",
        e_sr.derivative_from_turning(w_r).named("Ė"),
    );
    show(
        "3.9, Ė^s_r = ω̃^s_s · E^s_r",
        e_sr.derivative_from_reference(e_sr * w_r).named("Ė"),
    );
    show(
        "3.13, ω̄^r from E^r_s · Ė^s_r",
        e_sr.angular_velocity_in_turning(e_sr.derivative_from_turning(w_r)),
    );

    heading(
        "3.2 Rotation kinematics",
        "A derivative knows the base it was taken in: the velocity taken in r and the one taken in s are different types, joined only by the transport theorem (3.12).",
    );
    let x_r = Column::<R>::new(1.0, 0.0, 0.0);
    let apparent = Velocity::<R, R>::new(0.1, 0.0, 0.0);
    show("3.11, x̄^s = E^s_r · x̄^r", e_sr * x_r);
    show("the apparent velocity ẋ^r", apparent);
    show("E^s_r · ẋ^r: still apparent, written in s", e_sr * apparent);
    let absolute: Velocity<S, S> = e_sr * apparent.transport(x_r, w_r);
    show("3.12, ẋ^s = E^s_r · [ẋ^r + ω̃^r_r · x̄^r]", absolute);
    show(
        "d̄^r = ẋ^r · Δt, a displacement",
        (apparent * TimeStep(0.1)).named("d"),
    );

    let axis = Column::<S>::new(0.0, 0.6, 0.8);
    let motion = AxisAngleMotion::<S, R>::try_new(axis, 1.2, Derivative::new(1.0, 0.0, 0.0), 0.5)?;
    show(
        "3.16, ω̄^r from ϑ, ϑ̇, ā, ȧ",
        motion.angular_velocity_in_turning(),
    );
    show("3.16, ω̄^s", motion.angular_velocity_in_reference());
    let w = motion.angular_velocity_in_turning().norm();
    let (theta, rate) = (motion.angle(), motion.axis_rate().norm());
    let rhs = (0.5_f64.powi(2) + 4.0 * (theta / 2.0).sin().powi(2) * rate * rate).sqrt();
    beside(
        &format!("|ω| = {w:.6}, √(ϑ̇² + 4 sin²(ϑ/2) ȧ²) = {rhs:.6}"),
        "3.17, with the square the text loses",
    );
    let back = AxisAngleMotion::try_from_turning(axis, 1.2, motion.angular_velocity_in_turning())?;
    say!("ϑ̇ = a̲ · ω̄^r = {:.6}  (3.18)", back.angle_rate());
    show("3.20, ȧ = K_r · ω̄^r", back.axis_rate().named("a"));
    if let Err(e) =
        AxisAngleMotion::<S, R>::try_from_turning(axis, 0.0, motion.angular_velocity_in_turning())
    {
        for line in wrap(&format!("at ϑ = 0: {e}  (3.20)"), WIDTH) {
            say!("{line}");
        }
    }
    Ok(())
}

fn section_4() -> Result<(), Box<dyn std::error::Error>> {
    use hassenpflug::kinematics::{AngularVelocity, TimeStep};
    use hassenpflug::propagation::{euler_parameters_rk4_step, rkmk4_step};
    use hassenpflug::EulerParameters;

    heading(
        "4.1 General",
        "An integrator takes E^s_r and ω̄^r and gives E^s_r back: the bases of the attitude cannot be swapped on the way.",
    );
    let spin = |t: f64| AngularVelocity::<R, R, S>::new(0.3 * t.cos(), 0.0, 1.0);
    let (mut e, dt) = (Transform::<S, R>::identity(), TimeStep(0.01));
    for i in 0..100 {
        e = rkmk4_step(e, f64::from(i) * 0.01, dt, spin);
    }
    show("4.1 integrated for 1 s (RKMK4)", e);
    say!("|E·Eᵀ − I| = {:.1e}", e.orthonormality_error());

    heading(
        "4.2 Euler symmetric parameters",
        "Parameters are checked unit when made, and the Hamilton product of q^s_r and q^r_q gives q^s_q as E^s_r E^r_q does.",
    );
    let q = EulerParameters::<S, R>::try_from_axis_angle(
        Column::new(1.0, 1.0, 1.0),
        2.0 * core::f64::consts::PI / 3.0,
    )?;
    say!("{q:.4}  (4.2)");
    show("4.3/4.5, E^s_r(q0, q̄)", q.to_transform());
    say!("{:.4}  (4.4, the conjugate)", q.conjugate());
    say!(
        "{:.4}  (4.8–4.11, from E^s_r)",
        EulerParameters::from_transform(q.to_transform())
    );
    say!("q0² + q̲·q̄ − 1 = {:.1e}  (4.6)", q.norm_error());
    let w_r = AngularVelocity::<R, R, S>::new(0.0, 0.0, 1.0);
    let rate = q.derivative_from_turning(w_r);
    say!("q̇ = {:.4?}  (4.13)", rate.to_wxyz());
    say!("[q0 q̲] · q̇ = {:.1e}  (4.14)", q.constraint_rate(rate));
    let mut p = EulerParameters::<S, R>::identity();
    for i in 0..100 {
        p = euler_parameters_rk4_step(p, f64::from(i) * 0.01, dt, spin);
    }
    say!("{p:.4}  (4.13 integrated for 1 s, RK4)");
    say!(
        "angle between the two integrations: {:.1e} rad",
        p.to_rotation().angle_to(e.to_rotation())
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    if std::env::args().any(|a| a == "--ascii") {
        ASCII.store(true, std::sync::atomic::Ordering::Relaxed);
    }
    say!("The Hassenpflug notation, in types: a tour of the paper");
    section_1()?;
    section_2()?;
    section_3()?;
    section_4()?;
    Ok(())
}
