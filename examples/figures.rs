//! The book's figures, drawn from the library's own numbers: every arrow
//! is a `Column` or a `Point` the library computed, projected to the page.
//!
//! `cargo run --example figures` writes them to `docs/src/figures/`;
//! `cargo run --example figures -- --check` regenerates them in memory and
//! fails if a committed file differs (CI runs that).
//!
//! The projection is an oblique one, the same for every figure: ē_1 of the
//! drawing's base points down-left, ē_2 right, ē_3 up.

use std::fmt::Write as _;
use std::path::Path;

use hassenpflug::{Column, Point, Pose, Rotation, Transform};
use hassenpflug_frames::{Geodetic, LocalLevel};

hassenpflug::frame! {
    /// The stationary base.
    pub S = "s";
    /// The turned base.
    pub R = "r";
}

hassenpflug_frames::site! {
    /// The site of figure 6.
    pub Site = "site" at (50.0, 10.0, 0.0);
}

/// An SVG drawing in progress, 400 × 320, with arrows and labels.
struct Figure {
    body: String,
    scale: f64,
    /// Seen from above, ē_3 towards the reader (for motions in a plane).
    top: bool,
}

impl Figure {
    fn new(scale: f64) -> Self {
        Figure {
            body: String::new(),
            scale,
            top: false,
        }
    }

    fn from_above(scale: f64) -> Self {
        Figure {
            body: String::new(),
            scale,
            top: true,
        }
    }

    /// The page position of a point given in the drawing's base.
    fn at(&self, p: [f64; 3]) -> (f64, f64) {
        let (x, y, z) = (p[0], p[1], p[2]);
        if self.top {
            return (200.0 + self.scale * x, 160.0 - self.scale * y);
        }
        (
            200.0 + self.scale * (y - 0.5 * x),
            190.0 - self.scale * (z - 0.35 * x),
        )
    }

    fn arrow(&mut self, from: [f64; 3], to: [f64; 3], colour: &str, label: &str) {
        let (x1, y1) = self.at(from);
        let (x2, y2) = self.at(to);
        let _ = writeln!(
            self.body,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="2" marker-end="url(#head-{colour})"/>"#
        );
        if !label.is_empty() {
            let (dx, dy) = (x2 - x1, y2 - y1);
            let n = (dx * dx + dy * dy).sqrt().max(1.0);
            self.label_at(x2 + 12.0 * dx / n, y2 + 12.0 * dy / n + 4.0, colour, label);
        }
    }

    /// An arrow labelled at its middle, beside it (for arrows that share
    /// a tip).
    fn arrow_mid(&mut self, from: [f64; 3], to: [f64; 3], colour: &str, label: &str, side: f64) {
        self.arrow(from, to, colour, "");
        let (x1, y1) = self.at(from);
        let (x2, y2) = self.at(to);
        let (dx, dy) = (x2 - x1, y2 - y1);
        let n = (dx * dx + dy * dy).sqrt().max(1.0);
        self.label_at(
            0.5 * (x1 + x2) - side * 14.0 * dy / n,
            0.5 * (y1 + y2) + side * 14.0 * dx / n + 4.0,
            colour,
            label,
        );
    }

    fn dashed(&mut self, from: [f64; 3], to: [f64; 3], colour: &str) {
        let (x1, y1) = self.at(from);
        let (x2, y2) = self.at(to);
        let _ = writeln!(
            self.body,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{colour}" stroke-width="1" stroke-dasharray="4 3"/>"#
        );
    }

    fn path(&mut self, points: &[[f64; 3]], colour: &str) {
        let mut d = String::new();
        for (i, p) in points.iter().enumerate() {
            let (x, y) = self.at(*p);
            let _ = write!(d, "{}{x:.1},{y:.1} ", if i == 0 { "M" } else { "L" });
        }
        let _ = writeln!(
            self.body,
            r#"<path d="{}" fill="none" stroke="{colour}" stroke-width="1.2"/>"#,
            d.trim_end()
        );
    }

    fn text(&mut self, at: [f64; 3], colour: &str, text: &str) {
        let (x, y) = self.at(at);
        self.label_at(x, y, colour, text);
    }

    /// A label at page position (x, y).
    fn label_at(&mut self, x: f64, y: f64, colour: &str, text: &str) {
        let _ = writeln!(
            self.body,
            r#"<text x="{x:.1}" y="{y:.1}" fill="{colour}" font-family="serif" font-size="15" text-anchor="middle">{}</text>"#,
            indices(text)
        );
    }

    fn caption(&mut self, text: &str) {
        let _ = writeln!(
            self.body,
            r#"<text x="200" y="308" font-family="sans-serif" font-size="12" text-anchor="middle" fill="black">{}</text>"#,
            indices(text)
        );
    }

    /// The base's three unit vectors, drawn from `origin` in the
    /// drawing's base, with names `names`.
    fn base(&mut self, origin: [f64; 3], axes: [[f64; 3]; 3], colour: &str, names: [&str; 3]) {
        for (axis, name) in axes.iter().zip(names) {
            let tip = [
                origin[0] + axis[0],
                origin[1] + axis[1],
                origin[2] + axis[2],
            ];
            self.arrow(origin, tip, colour, name);
        }
    }

    fn finish(self) -> String {
        let mut svg = String::from(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="400" height="320" viewBox="0 0 400 320">
<defs>
"#,
        );
        for colour in ["black", "steelblue", "firebrick", "darkgreen", "darkorange"] {
            let _ = writeln!(
                svg,
                r#"<marker id="head-{colour}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="{colour}"/></marker>"#
            );
        }
        svg.push_str("</defs>\n<rect width=\"400\" height=\"320\" fill=\"white\"/>\n");
        svg.push_str(&self.body);
        svg.push_str("</svg>\n");
        svg
    }
}

const ORIGIN: [f64; 3] = [0.0, 0.0, 0.0];

fn columns_of<A, B>(e: Transform<A, B>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|j| e.column(j).to_array())
}

/// Figure 1(a): bases s and r, r turned by 40° about ē_3 of s, and one
/// vector x⃗ with its components in each, x̄^s = E^s_r x̄^r (1.13).
fn bases() -> String {
    let e_sr = Transform::<S, R>::from_rotation(Rotation::about_e3(40f64.to_radians()));
    let x_r = Column::<R>::new(1.4, 0.3, 0.9);
    let x_s: Column<S> = e_sr * x_r;
    let mut f = Figure::new(95.0);
    f.base(
        ORIGIN,
        columns_of(Transform::<S, S>::identity()),
        "black",
        ["ē_s1", "ē_s2", "ē_s3"],
    );
    f.base(
        ORIGIN,
        columns_of(e_sr),
        "steelblue",
        ["ē_r1", "ē_r2", "ē_r3"],
    );
    let x = x_s.to_array();
    f.arrow(ORIGIN, x, "firebrick", "x⃗");
    f.dashed([x[0], x[1], 0.0], x, "firebrick");
    f.dashed(ORIGIN, [x[0], x[1], 0.0], "firebrick");
    f.caption("1(a): one vector, two bases: x̄^s = E^s_r · x̄^r (1.13)");
    f.finish()
}

/// Figure 1(b): an active turn within s, x̄_R^s = R̄ x̄^s (1.19), beside the
/// passive change of base of the same numbers.
fn active() -> String {
    let r = Rotation::<S>::about_e3(60f64.to_radians());
    let x = Column::<S>::new(1.2, 0.2, 0.8);
    let turned = r * x;
    let mut f = Figure::new(95.0);
    f.base(
        ORIGIN,
        columns_of(Transform::<S, S>::identity()),
        "black",
        ["ē_1", "ē_2", "ē_3"],
    );
    f.arrow(ORIGIN, x.to_array(), "firebrick", "x̄");
    f.arrow(ORIGIN, turned.to_array(), "darkgreen", "x̄_R");
    let arc: Vec<[f64; 3]> = (0..=20)
        .map(|k| {
            (Rotation::<S>::about_e3(60f64.to_radians() * f64::from(k) / 20.0)
                * Column::new(0.6, 0.1, 0.4))
            .to_array()
        })
        .collect();
    f.path(&arc, "darkgreen");
    f.caption("1(b): a rotation turns the vector in one base: x̄_R^s = R̄ · x̄^s (1.19)");
    f.finish()
}

/// Figure 2(a): the rotation about ā through ϑ (2.1): x⃗ sweeps a cone
/// about ā; the part along ā stays.
fn about_an_axis() -> String {
    let axis = Column::<S>::new(0.3, 0.4, 1.0)
        .try_normalize()
        .unwrap_or(Column::e3());
    let x = Column::<S>::new(1.1, -0.2, 0.4);
    let theta = 100f64.to_radians();
    let cone: Vec<[f64; 3]> = (0..=40)
        .map(|k| {
            let r = Rotation::try_from_axis_angle(axis, theta * f64::from(k) / 40.0)
                .unwrap_or_default();
            (r * x).to_array()
        })
        .collect();
    let turned = (Rotation::try_from_axis_angle(axis, theta).unwrap_or_default() * x).to_array();
    let along = (axis * axis.dot(x)).to_array();
    let mut f = Figure::new(105.0);
    f.arrow(ORIGIN, (axis * 1.5).to_array(), "black", "ā");
    f.arrow(ORIGIN, x.to_array(), "firebrick", "x̄");
    f.arrow(ORIGIN, turned, "darkgreen", "x̄_R");
    f.path(&cone, "darkgreen");
    f.dashed(along, x.to_array(), "firebrick");
    f.dashed(along, turned, "darkgreen");
    f.text([along[0] + 0.1, along[1] - 0.25, along[2]], "black", "ϑ");
    f.caption("2(a): R̄(ā, ϑ) turns x̄ about ā through ϑ (2.1)–(2.3)");
    f.finish()
}

/// Figure 2(b): two turns, R̄₁ then R̄₂ (2.16), against R̄₁ after R̄₂:
/// the order matters.
fn two_turns() -> String {
    let r1 = Rotation::<S>::about_e3(90f64.to_radians());
    let r2 = Rotation::<S>::about_e1(90f64.to_radians());
    // Off every axis, so that no two of the four arrows coincide.
    let x = Column::<S>::new(1.3, 0.0, 0.9);
    let (x_r, x_rr, x_other) = (r1 * x, r2 * (r1 * x), r1 * (r2 * x));
    let mut f = Figure::new(90.0);
    f.base(
        ORIGIN,
        columns_of(Transform::<S, S>::identity()),
        "black",
        ["ē_1", "ē_2", "ē_3"],
    );
    f.arrow(ORIGIN, x.to_array(), "firebrick", "x̄");
    f.arrow(ORIGIN, x_r.to_array(), "darkorange", "R̄₁x̄");
    f.arrow(ORIGIN, x_rr.to_array(), "darkgreen", "R̄₂R̄₁x̄");
    f.arrow(ORIGIN, x_other.to_array(), "steelblue", "R̄₁R̄₂x̄");
    f.caption("2(b): R̄₂ · R̄₁ (2.16) is not R̄₁ · R̄₂");
    f.finish()
}

/// Chapter 6: a pose and a point, r̄^s_P = E^s_r r̄^r_P + r̄^s_{O_r}.
fn pose_and_point() -> String {
    let e_sr = Transform::<S, R>::from_rotation(Rotation::about_e3(35f64.to_radians()));
    let pose = Pose::new(e_sr, Point::<S>::new(-0.2, 1.7, -0.3));
    let p_r = Point::<R>::new(-0.2, -0.7, 1.2);
    let p_s: Point<S> = pose * p_r;
    let origin = pose.origin().to_array();
    let mut f = Figure::new(70.0);
    f.base(
        ORIGIN,
        columns_of(Transform::<S, S>::identity()),
        "black",
        ["ē_s1", "ē_s2", "ē_s3"],
    );
    let axes = columns_of(e_sr).map(|c| c.map(|v| 0.6 * v));
    f.base(origin, axes, "steelblue", ["ē_r1", "ē_r2", "ē_r3"]);
    f.arrow_mid(ORIGIN, origin, "darkorange", "r̄^s_O", 1.0);
    f.arrow_mid(ORIGIN, p_s.to_array(), "firebrick", "r̄^s_P", 1.0);
    f.arrow_mid(origin, p_s.to_array(), "darkgreen", "r̄^r_P", -1.0);
    f.text(p_s.to_array(), "black", "P");
    f.caption("6: the pose X^s_r = (E^s_r, r̄^s_O): r̄^s_P = E^s_r · r̄^r_P + r̄^s_O");
    f.finish()
}

/// Chapter 5: NED and ENU at a site, with ECEF's axes, in ECEF (scaled:
/// the Earth's radius is 1.6 on the page).
fn site_axes() -> String {
    let site = LocalLevel::<Site>::fixed();
    let radius = 6_378_137.0;
    let o = (site.origin() - Point::origin())
        .to_array()
        .map(|v| 1.6 * v / radius);
    // N and n, E and e point alike: lengths far apart keep their labels apart.
    let ned: [[f64; 3]; 3] = columns_of(site.ecef_from_ned()).map(|c| c.map(|v| 0.95 * v));
    let enu: [[f64; 3]; 3] = columns_of(site.ecef_from_enu()).map(|c| c.map(|v| 0.45 * v));
    let mut f = Figure::new(70.0);
    f.base(
        ORIGIN,
        [[2.2, 0.0, 0.0], [0.0, 2.2, 0.0], [0.0, 0.0, 2.2]],
        "black",
        ["x ecef", "y", "z"],
    );
    let equator: Vec<[f64; 3]> = (0..=72)
        .map(|k| {
            let a = f64::from(k) * 5f64.to_radians();
            [1.6 * a.cos(), 1.6 * a.sin(), 0.0]
        })
        .collect();
    f.path(&equator, "gray");
    let geodetic = Geodetic::try_from_degrees(50.0, 10.0, 0.0).unwrap_or(site.geodetic());
    // From 30° S to the pole: further south it would cross the caption.
    let meridian: Vec<[f64; 3]> = (0..=24)
        .map(|k| {
            let lat = (f64::from(k) * 5.0 - 30.0).to_radians();
            let (sl, cl) = geodetic.longitude().sin_cos();
            [1.6 * lat.cos() * cl, 1.6 * lat.cos() * sl, 1.6 * lat.sin()]
        })
        .collect();
    f.path(&meridian, "gray");
    f.base(o, ned, "firebrick", ["N", "E", "D"]);
    f.base(o, [enu[0], enu[1], enu[2]], "darkgreen", ["e", "n", "u"]);
    f.caption("5: NED and ENU at 50° N, 10° E: the columns of E^ecef_ned, E^ecef_enu");
    f.finish()
}

/// The turntable of `examples/turntable.rs`: a bead in a radial groove,
/// x̄^r(t) = (r0 + A sin νt, 0, 0), seen from the turntable (a line) and
/// from the room (x̄^s = E^s_r(t) · x̄^r(t), a rosette), over one turn.
fn turntable() -> String {
    let (omega, r0, amp, nu) = (2.0, 0.5, 0.2, 3.0);
    let times: Vec<f64> = (0..=200)
        .map(|k| f64::from(k) * core::f64::consts::PI / 200.0)
        .collect();
    let in_room: Vec<[f64; 3]> = times
        .iter()
        .map(|&t| {
            let e_sr = Transform::<S, R>::from_rotation(Rotation::about_e3(omega * t));
            let x_r = Column::<R>::new(r0 + amp * (nu * t).sin(), 0.0, 0.0);
            (e_sr * x_r).to_array().map(|v| 2.0 * v)
        })
        .collect();
    let on_table: Vec<[f64; 3]> = times
        .iter()
        .map(|&t| [2.0 * (r0 + amp * (nu * t).sin()), 0.0, 0.0])
        .collect();
    let mut f = Figure::from_above(80.0);
    f.arrow(ORIGIN, [1.7, 0.0, 0.0], "black", "ē_s1");
    f.arrow(ORIGIN, [0.0, 1.5, 0.0], "black", "ē_s2");
    f.path(&in_room, "firebrick");
    f.path(&on_table, "darkgreen");
    f.text([-1.2, 1.3, 0.0], "firebrick", "x̄^s(t)");
    f.text([1.0, -0.25, 0.0], "darkgreen", "x̄^r(t)");
    f.caption("the bead on the table (green) and in the room (red): x̄^s = E^s_r · x̄^r");
    f.finish()
}

/// The coning motion of section 4.1: E^s_r(t) = R₃(Ωt) R₁(β) R₃(−Ωt), the
/// body axis ē_3 of r sweeping a cone of half angle β = 30° about ē_3 of s.
fn coning() -> String {
    let beta = 30f64.to_radians();
    let at = |phase: f64| -> Transform<S, R> {
        Transform::from_rotation(
            Rotation::about_e3(phase) * Rotation::about_e1(beta) * Rotation::about_e3(-phase),
        )
    };
    let tips: Vec<[f64; 3]> = (0..=72)
        .map(|k| {
            (at(f64::from(k) * 5f64.to_radians()) * Column::<R>::e3())
                .to_array()
                .map(|v| 1.4 * v)
        })
        .collect();
    let mut f = Figure::new(95.0);
    f.base(
        ORIGIN,
        [[1.2, 0.0, 0.0], [0.0, 1.2, 0.0], [0.0, 0.0, 1.6]],
        "black",
        ["ē_s1", "ē_s2", "ē_s3"],
    );
    f.path(&tips, "steelblue");
    for k in 0..4 {
        let tip = (at(f64::from(k) * core::f64::consts::FRAC_PI_2) * Column::<R>::e3())
            .to_array()
            .map(|v| 1.4 * v);
        f.dashed(ORIGIN, tip, "steelblue");
    }
    let now = (at(0.6) * Column::<R>::e3()).to_array().map(|v| 1.4 * v);
    f.arrow(ORIGIN, now, "steelblue", "ē_r3");
    f.caption("coning: ē_3 of r sweeps a cone of 30° about ē_3 of s (section 4.1)");
    f.finish()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    type Draw = fn() -> String;
    let figures: [(&str, Draw); 8] = [
        ("1a-bases.svg", bases),
        ("1b-active.svg", active),
        ("2a-about-an-axis.svg", about_an_axis),
        ("2b-two-turns.svg", two_turns),
        ("5-site-axes.svg", site_axes),
        ("6-pose-and-point.svg", pose_and_point),
        ("3-turntable.svg", turntable),
        ("4-coning.svg", coning),
    ];
    let check = std::env::args().any(|a| a == "--check");
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/src/figures");
    std::fs::create_dir_all(&dir)?;
    let mut stale = Vec::new();
    for (name, draw) in figures {
        let svg = draw();
        let path = dir.join(name);
        if check {
            if std::fs::read_to_string(&path).ok().as_deref() != Some(svg.as_str()) {
                stale.push(name);
            }
        } else {
            std::fs::write(&path, svg)?;
            println!("wrote {}", path.display());
        }
    }
    if !stale.is_empty() {
        return Err(format!("figures differ from what the code draws: {stale:?} (run `cargo run --example figures`)").into());
    }
    if check {
        println!("every figure is what the code draws");
    }
    Ok(())
}

/// A label with its indices set as in the notation: "E^s_r" with s raised
/// and r lowered, small. An index is the run of letters and digits after
/// `^` or `_`.
fn indices(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        let shift = match c {
            '^' => "super",
            '_' => "sub",
            _ => {
                out.push(c);
                continue;
            }
        };
        let mut index = String::new();
        while let Some(&next) = chars.peek() {
            if !next.is_alphanumeric() {
                break;
            }
            index.push(next);
            chars.next();
        }
        let _ = write!(
            out,
            r#"<tspan baseline-shift="{shift}" font-size="70%">{index}</tspan>"#
        );
    }
    out
}
