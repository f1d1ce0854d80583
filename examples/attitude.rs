//! The four attitude integrators of `hassenpflug::propagation` on a coning
//! motion, whose exact attitude is known in closed form:
//!
//! E^s_r(t) = R_z(Ωt) · R_x(β) · R_z(−Ωt),
//! ω̄^r(t) = Ω · R_z(Ωt) · (0, sin β, cos β − 1), |ω| = 2Ω sin(β/2).
//!
//! With β = 30° and Ω = 1 / (2 sin 15°), |ω| = 1 rad/s; the step is
//! Δt = 0.01 s. Prints, for each method, the attitude error (the angle
//! between the computed and the exact attitude) at the end and at worst over
//! the run, how far the matrix (or the Euler parameters) drifted from a
//! rotation, and the wall time; writes a plot of the attitude error against
//! time to `$CARGO_TARGET_DIR/attitude-error.svg` (default
//! `target/attitude-error.svg`).
//!
//! Run it with `cargo run --release --example attitude -- [steps]`; the
//! number of steps defaults to 1 000 000 (t = 10 000 s).

use std::fmt::Write as _;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use hassenpflug::kinematics::{AngularVelocity, TimeStep};
use hassenpflug::propagation::{
    direct_step, euler_parameters_rk4_step, exponential_step, rkmk4_step,
};
use hassenpflug::{Column, EulerParameters, Rotation, Transform};

hassenpflug::frame! {
    /// The stationary base.
    pub S = "s";
    /// The coning body.
    pub R = "r";
}

const DT: f64 = 0.01;
const DEFAULT_STEPS: u64 = 1_000_000;
/// How many points of each curve go into the plot.
const PLOT_SAMPLES: u64 = 500;
/// The wall time reported is the best of this many timed runs.
const TIMING_REPEATS: u32 = 3;

/// The coning motion: the body axis ē_3 of r sweeps a cone of half angle β
/// about ē_3 of s at the rate Ω.
#[derive(Clone, Copy)]
struct Coning {
    rate: f64,
    beta: f64,
    /// (0, sin β, cos β − 1), computed once: ω̄^r(t) = Ω · R_z(Ωt) · this.
    cone: Column<R>,
}

impl Coning {
    /// Half angle β, with Ω chosen so that |ω| = 2Ω sin(β/2) = 1 rad/s.
    fn with_unit_angular_speed(beta: f64) -> Self {
        Self {
            rate: 1.0 / (2.0 * (beta / 2.0).sin()),
            beta,
            cone: Column::new(0.0, beta.sin(), beta.cos() - 1.0),
        }
    }

    /// The exact E^s_r(t), as a rotation in s.
    fn attitude(self, t: f64) -> Rotation<S> {
        let phase = self.rate * t;
        Rotation::about_e3(phase) * Rotation::about_e1(self.beta) * Rotation::about_e3(-phase)
    }

    /// ω̄^r(t): the angular velocity of r relative to s, in r.
    fn omega(self, t: f64) -> AngularVelocity<R, R, S> {
        AngularVelocity::from_array(
            (Rotation::<R>::about_e3(self.rate * t) * self.cone * self.rate).to_array(),
        )
    }
}

/// What one method produced.
struct Run {
    name: &'static str,
    order: &'static str,
    final_error: f64,
    max_error: f64,
    /// Orthonormality error of the attitude matrix, final and max.
    final_orthonormality: f64,
    max_orthonormality: f64,
    /// |q0² + q̲·q̄ − 1|, final and max, for the Euler parameters only.
    norm: Option<(f64, f64)>,
    time: Duration,
    /// (t, attitude error) at evenly spaced times.
    samples: Vec<(f64, f64)>,
}

/// One step of an integrator: state, t, Δt and the motion to the next state.
type Step<X> = fn(X, f64, TimeStep, Coning) -> X;

/// How one step and the measurements of a state are done.
struct Method<X> {
    name: &'static str,
    order: &'static str,
    start: X,
    step: Step<X>,
    rotation: fn(X) -> Rotation<S>,
    orthonormality: fn(X) -> f64,
    norm: Option<fn(X) -> f64>,
}

fn time_at(k: u64) -> f64 {
    k as f64 * DT
}

impl<X: Copy> Method<X> {
    /// Propagates `steps` steps: [`TIMING_REPEATS`] times timed, with nothing
    /// else in the loop, and once more measuring the errors after every step.
    fn run(&self, coning: Coning, steps: u64) -> Run {
        let dt = TimeStep(DT);
        let mut time = Duration::MAX;
        let mut timed_final = self.start;
        for _ in 0..TIMING_REPEATS {
            let clock = Instant::now();
            let mut x = black_box(self.start);
            for k in 0..steps {
                x = (self.step)(x, time_at(k), dt, coning);
            }
            time = time.min(clock.elapsed());
            timed_final = black_box(x);
        }

        let every = (steps / PLOT_SAMPLES).max(1);
        let mut samples = Vec::with_capacity((steps / every) as usize + 1);
        let (mut max_error, mut max_orthonormality, mut max_norm) = (0.0_f64, 0.0_f64, 0.0_f64);
        let (mut error, mut orthonormality, mut norm) = (0.0, 0.0, 0.0);
        let mut x = self.start;
        for k in 1..=steps {
            x = (self.step)(x, time_at(k - 1), dt, coning);
            let t = time_at(k);
            error = (self.rotation)(x).angle_to(coning.attitude(t));
            orthonormality = (self.orthonormality)(x);
            max_error = max_error.max(error);
            max_orthonormality = max_orthonormality.max(orthonormality);
            if let Some(f) = self.norm {
                norm = f(x).abs();
                max_norm = max_norm.max(norm);
            }
            if k % every == 0 {
                samples.push((t, error));
            }
        }
        // The two passes do the same arithmetic.
        let timed_error = (self.rotation)(timed_final).angle_to(coning.attitude(time_at(steps)));
        assert!(steps == 0 || timed_error == error);

        Run {
            name: self.name,
            order: self.order,
            final_error: error,
            max_error,
            final_orthonormality: orthonormality,
            max_orthonormality,
            norm: self.norm.map(|_| (norm, max_norm)),
            time,
            samples,
        }
    }
}

fn matrix_method(
    name: &'static str,
    order: &'static str,
    coning: Coning,
    step: Step<Transform<S, R>>,
) -> Method<Transform<S, R>> {
    Method {
        name,
        order,
        start: Transform::from_rotation(coning.attitude(0.0)),
        step,
        rotation: Transform::to_rotation,
        orthonormality: Transform::orthonormality_error,
        norm: None,
    }
}

fn runs(coning: Coning, steps: u64) -> Vec<Run> {
    let direct = matrix_method("direct RK4 + polar", "4", coning, |e, t, dt, c| {
        direct_step(e, t, dt, |t| c.omega(t))
    });
    let exponential = matrix_method("exponential midpoint", "2", coning, |e, t, dt, c| {
        exponential_step(e, t, dt, |t| c.omega(t))
    });
    let rkmk = matrix_method("RKMK4", "4", coning, |e, t, dt, c| {
        rkmk4_step(e, t, dt, |t| c.omega(t))
    });
    let quaternion = Method {
        name: "Euler parameters RK4",
        order: "4",
        start: EulerParameters::from_transform(Transform::from_rotation(coning.attitude(0.0))),
        step: |q, t, dt, c| euler_parameters_rk4_step(q, t, dt, |t| c.omega(t)),
        rotation: EulerParameters::to_rotation,
        orthonormality: |q: EulerParameters<S, R>| q.to_transform().orthonormality_error(),
        norm: Some(EulerParameters::norm_error),
    };
    vec![
        direct.run(coning, steps),
        quaternion.run(coning, steps),
        exponential.run(coning, steps),
        rkmk.run(coning, steps),
    ]
}

fn print_table(runs: &[Run]) {
    let eps = f64::EPSILON;
    println!(
        "{:<22} {:>5} {:>11} {:>11} {:>9} {:>9} {:>9} {:>9} {:>11}",
        "method",
        "order",
        "err final",
        "err max",
        "orth fin",
        "orth max",
        "|q|² fin",
        "|q|² max",
        "time"
    );
    println!(
        "{:<22} {:>5} {:>11} {:>11} {:>9} {:>9} {:>9} {:>9} {:>11}",
        "", "", "(rad)", "(rad)", "(ε)", "(ε)", "(ε)", "(ε)", "(indicative)"
    );
    for run in runs {
        let (norm_final, norm_max) = match run.norm {
            Some((f, m)) => (format!("{:.2}", f / eps), format!("{:.2}", m / eps)),
            None => ("—".to_owned(), "—".to_owned()),
        };
        println!(
            "{:<22} {:>5} {:>11.3e} {:>11.3e} {:>9.2} {:>9.2} {:>9} {:>9} {:>9.1} ms",
            run.name,
            run.order,
            run.final_error,
            run.max_error,
            run.final_orthonormality / eps,
            run.max_orthonormality / eps,
            norm_final,
            norm_max,
            run.time.as_secs_f64() * 1e3,
        );
    }
    println!();
    println!("err:  angle between the computed and the exact E^s_r, at t_end and at worst");
    println!("orth: max |(E·Eᵀ − I)_ij|, of E(q) for the Euler parameters");
    println!("|q|²: |q0² + q̲·q̄ − 1|, Euler parameters only");
    println!(
        "time: wall time of the propagation alone (best of {TIMING_REPEATS}, no error checks); \
         indicative only"
    );
}

// ---------------------------------------------------------------------------
// The plot, as hand-written SVG.

const WIDTH: f64 = 900.0;
const HEIGHT: f64 = 600.0;
const LEFT: f64 = 90.0;
const RIGHT: f64 = 680.0;
const TOP: f64 = 60.0;
const BOTTOM: f64 = 530.0;
/// Colour, width, dash pattern and opacity of each curve, in the order of
/// [`runs`]. The Euler parameters are a wide pale band so that RKMK4, whose
/// error is within 3 % of theirs, stays visible on top of them.
const STYLES: [(&str, f64, &str, f64); 4] = [
    ("#0072b2", 1.6, "none", 1.0),
    ("#e69f00", 5.0, "none", 0.6),
    ("#009e73", 1.6, "none", 1.0),
    ("#cc0077", 1.6, "6 4", 1.0),
];

/// A round tick spacing (1, 2 or 5 × 10^k) giving about `count` ticks on
/// [0, span].
fn tick_spacing(span: f64, count: f64) -> f64 {
    let raw = span / count;
    let decade = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * decade)
}

fn tick_label(value: f64, spacing: f64) -> String {
    let decimals = if spacing >= 1.0 {
        0
    } else {
        (-spacing.log10()).ceil() as usize
    };
    format!("{value:.decimals$}")
}

fn plot(runs: &[Run], t_end: f64, coning: Coning, steps: u64) -> String {
    // Decades of the y axis: 1e-16 up to at least 1e-2, and above the data.
    let largest = runs
        .iter()
        .flat_map(|r| r.samples.iter().map(|&(_, e)| e))
        .fold(0.0_f64, f64::max);
    let low = -16_i32;
    let high = if largest > 0.0 {
        (largest.log10().ceil() as i32).clamp(-2, 1)
    } else {
        -2
    };
    let t_end = if t_end > 0.0 { t_end } else { 1.0 };
    let x = |t: f64| LEFT + (RIGHT - LEFT) * t / t_end;
    let y = |e: f64| {
        let decades = e
            .max(10f64.powi(low))
            .log10()
            .clamp(low as f64, high as f64);
        BOTTOM - (BOTTOM - TOP) * (decades - low as f64) / (high - low) as f64
    };

    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif" font-size="13">"#
    );
    let _ = writeln!(
        svg,
        r#"<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>"#
    );
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="28" text-anchor="middle" font-size="17" font-weight="bold">Attitude error of a coning body, Δt = {DT} s, |ω| = 1 rad/s</text>"#,
        (LEFT + RIGHT) / 2.0
    );
    let _ = writeln!(
        svg,
        r##"<text x="{}" y="47" text-anchor="middle" font-size="12" fill="#444">β = {:.0}°, Ω = {:.4} rad/s, {steps} steps; angle between computed and exact attitude</text>"##,
        (LEFT + RIGHT) / 2.0,
        coning.beta.to_degrees(),
        coning.rate
    );

    // Horizontal grid and y ticks, one per decade (labels every second one
    // if the decades are crowded).
    let label_every = if high - low > 18 { 2 } else { 1 };
    for d in low..=high {
        let yy = y(10f64.powi(d));
        let _ = writeln!(
            svg,
            r##"<line x1="{LEFT}" y1="{yy:.1}" x2="{RIGHT}" y2="{yy:.1}" stroke="#e4e4e4"/>"##
        );
        let _ = writeln!(
            svg,
            r##"<line x1="{}" y1="{yy:.1}" x2="{LEFT}" y2="{yy:.1}" stroke="black"/>"##,
            LEFT - 5.0
        );
        if (high - d) % label_every == 0 {
            let _ = writeln!(
                svg,
                r#"<text x="{}" y="{:.1}" text-anchor="end">10<tspan dy="-6" font-size="10">{d}</tspan></text>"#,
                LEFT - 8.0,
                yy + 4.0
            );
        }
    }

    // Vertical grid and x ticks.
    let spacing = tick_spacing(t_end, 8.0);
    let mut k = 0.0;
    while k * spacing <= t_end * (1.0 + 1e-9) {
        let t = k * spacing;
        let xx = x(t);
        let _ = writeln!(
            svg,
            r##"<line x1="{xx:.1}" y1="{TOP}" x2="{xx:.1}" y2="{BOTTOM}" stroke="#e4e4e4"/>"##
        );
        let _ = writeln!(
            svg,
            r##"<line x1="{xx:.1}" y1="{BOTTOM}" x2="{xx:.1}" y2="{}" stroke="black"/>"##,
            BOTTOM + 5.0
        );
        let _ = writeln!(
            svg,
            r#"<text x="{xx:.1}" y="{}" text-anchor="middle">{}</text>"#,
            BOTTOM + 20.0,
            tick_label(t, spacing)
        );
        k += 1.0;
    }

    // Frame and axis titles.
    let _ = writeln!(
        svg,
        r#"<rect x="{LEFT}" y="{TOP}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        RIGHT - LEFT,
        BOTTOM - TOP
    );
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="14">time t (s)</text>"#,
        (LEFT + RIGHT) / 2.0,
        BOTTOM + 45.0
    );
    let _ = writeln!(
        svg,
        r#"<text transform="translate(28 {}) rotate(-90)" text-anchor="middle" font-size="14">attitude error (rad)</text>"#,
        (TOP + BOTTOM) / 2.0
    );

    // The curves, clipped to the chart.
    let _ = writeln!(
        svg,
        r#"<clipPath id="chart"><rect x="{LEFT}" y="{TOP}" width="{}" height="{}"/></clipPath>"#,
        RIGHT - LEFT,
        BOTTOM - TOP
    );
    for (i, run) in runs.iter().enumerate() {
        let (colour, width, dash, opacity) = STYLES[i % STYLES.len()];
        let mut points = String::new();
        for &(t, e) in &run.samples {
            let _ = write!(points, "{:.1},{:.1} ", x(t), y(e));
        }
        let _ = writeln!(
            svg,
            r#"<polyline clip-path="url(#chart)" fill="none" stroke="{colour}" stroke-width="{width}" stroke-dasharray="{dash}" stroke-opacity="{opacity}" stroke-linejoin="round" points="{}"/>"#,
            points.trim_end()
        );
    }

    // The legend, right of the chart.
    let legend_x = RIGHT + 14.0;
    let text_x = legend_x + 32.0;
    let _ = writeln!(
        svg,
        r#"<text x="{legend_x}" y="{}" font-weight="bold">method</text>"#,
        TOP + 12.0
    );
    for (i, run) in runs.iter().enumerate() {
        let (colour, width, dash, opacity) = STYLES[i % STYLES.len()];
        let ly = TOP + 40.0 + 44.0 * i as f64;
        let _ = writeln!(
            svg,
            r#"<line x1="{legend_x}" y1="{ly}" x2="{}" y2="{ly}" stroke="{colour}" stroke-width="{}" stroke-dasharray="{dash}" stroke-opacity="{opacity}"/>"#,
            legend_x + 26.0,
            width.max(2.5)
        );
        let _ = writeln!(
            svg,
            r#"<text x="{text_x}" y="{}">{}</text>"#,
            ly + 4.0,
            run.name
        );
        let _ = writeln!(
            svg,
            r##"<text x="{text_x}" y="{}" font-size="11" fill="#444">order {}, final {:.2e}</text>"##,
            ly + 19.0,
            run.order,
            run.final_error
        );
    }
    let note_y = TOP + 40.0 + 44.0 * runs.len() as f64;
    for (k, line) in [
        "Sampled at evenly spaced",
        "times; zero errors are",
        "drawn on the bottom axis.",
    ]
    .iter()
    .enumerate()
    {
        let _ = writeln!(
            svg,
            r##"<text x="{legend_x}" y="{}" font-size="11" fill="#444">{line}</text>"##,
            note_y + 14.0 * k as f64
        );
    }
    svg.push_str("</svg>\n");
    svg
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let steps: u64 = match std::env::args().nth(1) {
        Some(arg) => arg
            .replace('_', "")
            .parse()
            .map_err(|e| format!("the number of steps, {arg:?}: {e}"))?,
        None => DEFAULT_STEPS,
    };
    let coning = Coning::with_unit_angular_speed(30f64.to_radians());
    let t_end = time_at(steps);
    println!(
        "Coning: β = {:.0}°, Ω = {:.6} rad/s, |ω| = {:.6} rad/s; Δt = {DT} s, {steps} steps, t = {t_end} s",
        coning.beta.to_degrees(),
        coning.rate,
        coning.omega(0.0).norm(),
    );
    println!();

    let runs = runs(coning, steps);
    print_table(&runs);

    let dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("target"));
    std::fs::create_dir_all(&dir)?;
    let path = dir.join("attitude-error.svg");
    std::fs::write(&path, plot(&runs, t_end, coning, steps))?;
    println!();
    println!("plot: {}", path.display());
    Ok(())
}
