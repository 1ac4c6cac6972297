//! `cargo xtask figures`: the paper's Figures 1–6 (SPEC §5) as standalone SVG files,
//! computed by the core crate.
//!
//! One open zig-zag polygon ([`POLYGON`]) is used for all six, as in the paper:
//!
//! 1. α = 0: the α-B polygon `P`, its equivalent Bézier polygon `V = P·M(α)`, and the
//!    constructions of `V1`, `V5` (edge ratios) and `V3` (parallelogram on `P3`, eq. 8).
//! 2. α-B curves for α = 0, 1/4, 2/4, 3/4, 1 (curve 1 Wang-Ball, curve 5 Said-Ball).
//! 3. The geometric drawing method at α = 1, t = 1/2: `P`, `V` and every de Casteljau level.
//! 4. β = 0: the β-B polygon `Q`, its Bézier polygon `V = Q·N(β)`, the constructions of
//!    `V1`, `V5` (edge ratios) and `V2`, `V4` (parallelograms, eq. 16–17).
//! 5. β-B curves for β = 0, 1/3, 2/3, 1 (curve 1 Said-Ball, curve 4 Bézier).
//! 6. The geometric drawing method at β = 0, t = 1/2.
//!
//! Every drawn point comes from the library: curves as cubic Bézier `C` paths within
//! [`CUBIC_TOL`] page units of the curve (the core's `Curve::to_cubics` on the curve in page
//! coordinates), `V` from `to_bezier`, the
//! constructions from `construction::{alpha_geometry, beta_geometry}` and the triangles from
//! `construction(t)`. The SVG markup carries `class` and `data-*` attributes (`curve`,
//! `data-param`, `data-level`) so tests can find each element.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use ballcurve::construction::{alpha_geometry, beta_geometry};
use ballcurve::glam::DVec2;
use ballcurve::{AlphaCurve, BetaCurve, Curve, Family};

use crate::Result;

/// The control polygon of every figure: an open zig-zag spanning the page, like the paper's
/// (not mirror-symmetric, so that the parallelogram of eq. 8 does not degenerate).
pub const POLYGON: [(f64, f64); 7] = [
    (0.0, 0.5),
    (1.4, 4.4),
    (3.0, 0.3),
    (4.1, 4.8),
    (6.0, 0.2),
    (7.6, 3.9),
    (9.0, 1.0),
];

/// Hausdorff tolerance of the cubic pieces of each drawn curve, in page units (px): the
/// coordinates are printed with 4 decimals (≤ 0.00008 more), so every path is within 0.01 px.
pub const CUBIC_TOL: f64 = 0.005;

/// The paper's α values of Figure 2.
pub const FIG2_ALPHAS: [(f64, &str); 5] = [
    (0.0, "0"),
    (0.25, "1/4"),
    (0.5, "2/4"),
    (0.75, "3/4"),
    (1.0, "1"),
];

/// The paper's β values of Figure 5.
pub const FIG5_BETAS: [(f64, &str); 4] = [
    (0.0, "0"),
    (1.0 / 3.0, "1/3"),
    (2.0 / 3.0, "2/3"),
    (1.0, "1"),
];

/// Where the figures go: `target/figures/` under the repository root.
pub fn figures_dir(root: &Path) -> PathBuf {
    root.join("target").join("figures")
}

/// Writes `fig1.svg … fig6.svg` into `out_dir` (created if missing).
pub fn run(out_dir: &Path) -> Result {
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    for (name, svg) in all()? {
        let path = out_dir.join(name);
        std::fs::write(&path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    println!(
        "figures: wrote fig1.svg … fig6.svg to {}",
        out_dir.display()
    );
    Ok(())
}

/// `cargo xtask figures`: writes the figures to `target/figures/` under `root` and copies
/// Figures 2 and 5 to `docs/` (the README shows them). Returns the figures directory.
pub fn generate(root: &Path) -> Result<PathBuf> {
    let dir = figures_dir(root);
    run(&dir)?;
    let docs = root.join("docs");
    std::fs::create_dir_all(&docs).map_err(|e| format!("cannot create {}: {e}", docs.display()))?;
    for name in ["fig2.svg", "fig5.svg"] {
        std::fs::copy(dir.join(name), docs.join(name))
            .map_err(|e| format!("cannot copy {name} to {}: {e}", docs.display()))?;
    }
    println!(
        "figures: copied fig2.svg and fig5.svg to {}",
        docs.display()
    );
    Ok(dir)
}

/// The six figures as `(file name, SVG text)`.
pub fn all() -> Result<Vec<(&'static str, String)>> {
    Ok(vec![
        ("fig1.svg", fig1()?),
        ("fig2.svg", fig2()?),
        ("fig3.svg", fig3()?),
        ("fig4.svg", fig4()?),
        ("fig5.svg", fig5()?),
        ("fig6.svg", fig6()?),
    ])
}

fn polygon() -> [DVec2; 7] {
    POLYGON.map(|(x, y)| DVec2::new(x, y))
}

fn err(e: ballcurve::Error) -> String {
    format!("figures: {e}")
}

// ---------------------------------------------------------------------------------------
// Colours and styles

const INK: &str = "#222222";
const BEZIER: &str = "#1f6fb4";
const CURVE: &str = "#c0282d";
const CONSTRUCT: &str = "#2a9d3c";
/// Distinct colours for families of curves (colour-blind safe order).
const PALETTE: [&str; 6] = [
    "#0072b2", "#e69f00", "#009e73", "#cc79a7", "#d55e00", "#56b4e9",
];
/// de Casteljau levels 1, 2, …: hues apart from the Bézier polygon's blue and the curve's red.
const LEVELS: [&str; 5] = ["#e69f00", "#009e73", "#cc79a7", "#7b52ab", "#56b4e9"];

// ---------------------------------------------------------------------------------------
// A small SVG writer with a world → page transform (y up in the world, down on the page).

/// Page width in SVG user units; the height follows the drawing's aspect ratio.
const WIDTH: f64 = 880.0;
const MARGIN: f64 = 46.0;
const TITLE_H: f64 = 40.0;
const LEGEND_ROW: f64 = 22.0;

struct Svg {
    body: String,
    scale: f64,
    min: DVec2,
    max_y: f64,
    plot_h: f64,
    legend: Vec<(String, &'static str, &'static str)>,
}

impl Svg {
    /// A page that fits all of `extent` (world points).
    fn new(extent: &[DVec2]) -> Self {
        let mut min = DVec2::splat(f64::INFINITY);
        let mut max = DVec2::splat(f64::NEG_INFINITY);
        for p in extent {
            min = min.min(*p);
            max = max.max(*p);
        }
        let span = (max - min).max(DVec2::splat(1e-9));
        let scale = (WIDTH - 2.0 * MARGIN) / span.x;
        Svg {
            body: String::new(),
            scale,
            min,
            max_y: max.y,
            plot_h: span.y * scale,
            legend: Vec::new(),
        }
    }

    /// Page coordinates of a world point.
    fn map(&self, p: DVec2) -> (f64, f64) {
        (
            MARGIN + (p.x - self.min.x) * self.scale,
            TITLE_H + MARGIN + (self.max_y - p.y) * self.scale,
        )
    }

    fn line(&mut self, a: DVec2, b: DVec2, color: &str, width: f64, dash: Option<&str>) {
        let (x1, y1) = self.map(a);
        let (x2, y2) = self.map(b);
        let dash = dash.map_or(String::new(), |d| format!(" stroke-dasharray=\"{d}\""));
        let _ = writeln!(
            self.body,
            "  <line x1=\"{x1:.2}\" y1=\"{y1:.2}\" x2=\"{x2:.2}\" y2=\"{y2:.2}\" stroke=\"{color}\" stroke-width=\"{width}\"{dash}/>"
        );
    }

    /// An open polyline through `pts` as a `<path>` with `attrs` (class, data-*).
    fn path(&mut self, pts: &[DVec2], color: &str, width: f64, dash: Option<&str>, attrs: &str) {
        let mut d = String::new();
        for (i, p) in pts.iter().enumerate() {
            let (x, y) = self.map(*p);
            let _ = write!(d, "{}{x:.2},{y:.2}", if i == 0 { "M" } else { " L" });
        }
        let dash = dash.map_or(String::new(), |d| format!(" stroke-dasharray=\"{d}\""));
        let _ = writeln!(
            self.body,
            "  <path {attrs} d=\"{d}\" fill=\"none\" stroke=\"{color}\" stroke-width=\"{width}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"{dash}/>"
        );
    }

    /// The curve `c` as a `<path>` of cubic Bézier pieces (`M … C …`) within [`CUBIC_TOL`]
    /// page units: the core's `to_cubics` on the curve whose control points are the page
    /// points of `c`'s (the same curve mapped, since the map is affine and every basis sums
    /// to 1), with `attrs` (class, data-*).
    fn curve(&mut self, c: &Curve<DVec2>, color: &str, width: f64, attrs: &str) -> Result<()> {
        let pts: Vec<DVec2> = c
            .points()
            .iter()
            .map(|p| {
                let (x, y) = self.map(*p);
                DVec2::new(x, y)
            })
            .collect();
        let page = Curve::new(c.family(), &pts).map_err(err)?;
        let mut d = String::new();
        page.to_cubics(CUBIC_TOL, |[a, b, e, f]| {
            if d.is_empty() {
                let _ = write!(d, "M{:.4},{:.4}", a.x, a.y);
            }
            let _ = write!(
                d,
                " C{:.4},{:.4} {:.4},{:.4} {:.4},{:.4}",
                b.x, b.y, e.x, e.y, f.x, f.y
            );
        })
        .map_err(err)?;
        let _ = writeln!(
            self.body,
            "  <path {attrs} d=\"{d}\" fill=\"none\" stroke=\"{color}\" stroke-width=\"{width}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>"
        );
        Ok(())
    }

    fn dot(&mut self, p: DVec2, r: f64, fill: &str, stroke: &str) {
        let (x, y) = self.map(p);
        let _ = writeln!(
            self.body,
            "  <circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{r}\" fill=\"{fill}\" stroke=\"{stroke}\" stroke-width=\"1.2\"/>"
        );
    }

    /// A label made of `(base, subscript)` parts (subscript may be empty) at `p`, shifted by
    /// `(dx, dy)` page units.
    fn label(&mut self, p: DVec2, parts: &[(&str, &str)], dx: f64, dy: f64, color: &str) {
        let (x, y) = self.map(p);
        let mut text = String::new();
        // After a subscript the next part moves back up to the baseline.
        let mut lowered = false;
        for (base, sub) in parts {
            let up = if lowered { " dy=\"-4\"" } else { "" };
            let _ = write!(text, "<tspan{up}>{}</tspan>", esc(base));
            lowered = !sub.is_empty();
            if lowered {
                let _ = write!(
                    text,
                    "<tspan dy=\"4\" font-size=\"11\">{}</tspan>",
                    esc(sub)
                );
            }
        }
        let _ = writeln!(
            self.body,
            "  <text x=\"{:.2}\" y=\"{:.2}\" fill=\"{color}\" font-size=\"15\" font-style=\"italic\" text-anchor=\"middle\">{}</text>",
            x + dx,
            y + dy,
            text
        );
    }

    /// Plain text at page coordinates.
    fn note(&mut self, x: f64, y: f64, text: &str, size: f64, color: &str, anchor: &str) {
        let _ = writeln!(
            self.body,
            "  <text x=\"{x:.2}\" y=\"{y:.2}\" fill=\"{color}\" font-size=\"{size}\" text-anchor=\"{anchor}\">{}</text>",
            esc(text)
        );
    }

    /// A legend entry: `text`, drawn as a line sample of `color` (`dash` = SVG dash array or
    /// "" for solid; `color` "" for a continuation line without a sample).
    fn legend(&mut self, text: impl Into<String>, color: &'static str, dash: &'static str) {
        self.legend.push((text.into(), color, dash));
    }

    /// Labels polygon vertices `name_0 … name_6`, above peaks and below valleys; a vertex
    /// where `also` (another polygon, e.g. `V`) coincides is labelled `P_i = V_i`.
    fn vertex_labels(
        &mut self,
        pts: &[DVec2],
        name: &str,
        color: &str,
        also: Option<(&[DVec2], &str)>,
    ) {
        let up = peaks(pts);
        for (i, p) in pts.iter().enumerate() {
            let i_text = i.to_string();
            let mut parts = vec![(name, i_text.as_str())];
            if let Some((other, other_name)) = also {
                if other.get(i).is_some_and(|q| q.distance(*p) < 1e-9) {
                    parts.push((" = ", ""));
                    parts.push((other_name, i_text.as_str()));
                }
            }
            let dy = if up[i] { -11.0 } else { 22.0 };
            self.label(*p, &parts, 0.0, dy, color);
        }
    }

    fn finish(self, title: &str, caption: &str) -> String {
        let rows = self.legend.len() as f64;
        let legend_y = TITLE_H + MARGIN + self.plot_h + 34.0;
        let height = legend_y + rows * LEGEND_ROW + 26.0;
        let mut out = String::new();
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {WIDTH} {height:.0}\" width=\"{WIDTH}\" height=\"{height:.0}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">"
        );
        let _ = writeln!(out, "  <title>{}</title>", esc(title));
        let _ = writeln!(out, "  <desc>{}</desc>", esc(caption));
        let _ = writeln!(
            out,
            "  <rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>"
        );
        let _ = writeln!(
            out,
            "  <text x=\"{MARGIN}\" y=\"28\" fill=\"{INK}\" font-size=\"18\" font-weight=\"bold\">{}</text>",
            esc(title)
        );
        out.push_str(&self.body);
        let _ = writeln!(out, "  <g class=\"legend\">");
        for (k, (text, color, dash)) in self.legend.iter().enumerate() {
            let y = legend_y + k as f64 * LEGEND_ROW;
            let dash = if dash.is_empty() {
                String::new()
            } else {
                format!(" stroke-dasharray=\"{dash}\"")
            };
            if !color.is_empty() {
                let _ = writeln!(
                out,
                "    <line x1=\"{MARGIN}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"{color}\" stroke-width=\"3\"{dash}/>",
                y - 5.0,
                MARGIN + 34.0,
                y - 5.0
            );
            }
            let _ = writeln!(
                out,
                "    <text x=\"{:.2}\" y=\"{y:.2}\" fill=\"{INK}\" font-size=\"14\">{}</text>",
                MARGIN + 44.0,
                esc(text)
            );
        }
        let _ = writeln!(out, "  </g>");
        let _ = writeln!(out, "</svg>");
        out
    }
}

/// Escapes text for XML content and attribute values.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Whether vertex `i` of the zig-zag is a peak (label above) or a valley (label below).
fn peaks(pts: &[DVec2]) -> Vec<bool> {
    (0..pts.len())
        .map(|i| {
            let prev = pts.get(i.wrapping_sub(1)).or(pts.get(i + 1));
            let next = pts.get(i + 1).or(pts.get(i.wrapping_sub(1)));
            match (prev, next) {
                (Some(a), Some(b)) => pts[i].y >= (a.y + b.y) / 2.0,
                _ => true,
            }
        })
        .collect()
}

/// Draws a control polygon `name_i` with its vertices and labels; vertices where the Bézier
/// polygon `v` coincides are labelled `name_i = V_i`.
fn control_polygon(svg: &mut Svg, pts: &[DVec2], name: &str, v: Option<&[DVec2]>) {
    svg.path(pts, INK, 1.6, None, "class=\"control-polygon\"");
    for p in pts {
        svg.dot(*p, 4.0, "#ffffff", INK);
    }
    svg.vertex_labels(pts, name, INK, v.map(|v| (v, "V")));
}

/// Draws the Bézier polygon `V` (dashed) with its vertices, labelled on the inner side
/// except where a vertex coincides with the control polygon `p` (labelled there).
fn bezier_polygon(svg: &mut Svg, v: &[DVec2], p: &[DVec2]) {
    svg.path(v, BEZIER, 1.4, Some("7 4"), "class=\"bezier-polygon\"");
    let up = peaks(v);
    for (i, q) in v.iter().enumerate() {
        svg.dot(*q, 3.2, BEZIER, BEZIER);
        if p.get(i).is_some_and(|pi| pi.distance(*q) < 1e-9) {
            continue;
        }
        // inner side, a little to the right: below peaks, above valleys
        let dy = if up[i] { 26.0 } else { -14.0 };
        svg.label(*q, &[("V", &i.to_string())], 14.0, dy, BEZIER);
    }
}

/// The control polygon `pts` (named `name`), the Bézier polygon `v` and the curve `c` over
/// them: the common layers of the construction figures (1 and 4).
fn polygons_and_curve(
    svg: &mut Svg,
    pts: &[DVec2],
    name: &str,
    v: &[DVec2],
    c: &Curve<DVec2>,
) -> Result<()> {
    control_polygon(svg, pts, name, Some(v));
    bezier_polygon(svg, v, pts);
    svg.curve(c, CURVE, 2.6, "class=\"curve\" data-param=\"0\"")
}

/// The constructed points `rings`, ringed (they coincide with Bézier vertices), and the
/// ratios `r1 : r2` at `v1` and `r2 : r1` at `v5` in which they divide their edges.
fn construction_marks(svg: &mut Svg, rings: &[DVec2], v1: DVec2, v5: DVec2, (r1, r2): (f64, f64)) {
    for q in rings {
        svg.dot(*q, 7.0, "none", CONSTRUCT);
    }
    let (x, y) = svg.map(v1);
    svg.note(
        x - 12.0,
        y,
        &format!("{r1:.0} : {r2:.0}"),
        13.0,
        CONSTRUCT,
        "end",
    );
    let (x, y) = svg.map(v5);
    svg.note(
        x + 12.0,
        y,
        &format!("{r2:.0} : {r1:.0}"),
        13.0,
        CONSTRUCT,
        "start",
    );
}

/// The parallelogram on `o` with edges along `da` and `db` whose far corner is `corner`
/// (the paper's reading of eq. 8, 16, 17): the edges are the components of `corner − o`
/// along `da` and `db`, so the drawing uses the library's `V` point and no retyped weights.
fn parallelogram(svg: &mut Svg, o: DVec2, da: DVec2, db: DVec2, corner: DVec2) {
    let w = corner - o;
    let det = da.perp_dot(db);
    if det.abs() < 1e-12 {
        return;
    }
    let a = da * (w.perp_dot(db) / det);
    let b = db * (da.perp_dot(w) / det);
    let corners = [o, o + a, o + a + b, o + b, o];
    svg.path(
        &corners,
        CONSTRUCT,
        1.2,
        Some("3 3"),
        "class=\"construction\"",
    );
}

// ---------------------------------------------------------------------------------------
// The figures

fn fig1() -> Result<String> {
    let alpha = 0.0;
    let p = polygon();
    let c = AlphaCurve::new(p, alpha).map_err(err)?;
    let v = c.to_bezier();
    let g = alpha_geometry(&p, alpha);
    let mut extent: Vec<DVec2> = p.to_vec();
    extent.extend_from_slice(&v);
    let mut svg = Svg::new(&extent);

    // V3 (eq. 8): parallelogram on P3 with edges along Q1′ − P3 and Q2′ − P3.
    svg.line(p[0], p[6], CONSTRUCT, 1.0, Some("2 4"));
    svg.line(p[1], p[5], CONSTRUCT, 1.0, Some("2 4"));
    svg.line(p[3], g.q1, CONSTRUCT, 1.0, Some("2 4"));
    svg.line(p[3], g.q2, CONSTRUCT, 1.0, Some("2 4"));
    parallelogram(&mut svg, p[3], g.q1 - p[3], g.q2 - p[3], g.v3);
    for (q, sub) in [(g.q1, "1"), (g.q2, "2")] {
        svg.dot(q, 3.5, CONSTRUCT, CONSTRUCT);
        svg.label(q, &[("Q", sub), ("′", "")], 18.0, 16.0, CONSTRUCT);
    }

    polygons_and_curve(&mut svg, &p, "P", &v, &c.to_curve())?;

    // V1, V5 (eq. 7b, 7f) and V3 from the construction, ringed to show they coincide with V.
    construction_marks(&mut svg, &[g.v1, g.v3, g.v5], g.v1, g.v5, g.ratio);

    svg.legend("control polygon P₀…P₆ of the α-B curve", INK, "");
    svg.legend(
        "equivalent Bézier polygon V = P·M(α), eq. (6)–(7)",
        BEZIER,
        "7 4",
    );
    svg.legend("α-B curve, α = 0 (sextic Wang-Ball)", CURVE, "");
    svg.legend(
        "constructions: V₁ divides P₀P₁ in (1+α) : (2−α) = 1 : 2, V₅ divides P₅P₆ in 2 : 1, eq. (7);",
        CONSTRUCT,
        "3 3",
    );
    svg.legend(
        "V₃ = P₃ + (2−2α)/5·(Q₁′−P₃) + (1−α)/5·(Q₂′−P₃), Q₁′ = (P₀+P₆)/2, Q₂′ = (P₁+P₅)/2, eq. (8)",
        "",
        "",
    );
    Ok(svg.finish(
        "Figure 1. The geometric meaning of the shape parameter α (α = 0)",
        "Tu & Yan 2022, Figure 1: α-B control polygon P, its Bézier polygon V and the constructions of V1, V3, V5.",
    ))
}

fn fig2() -> Result<String> {
    curve_family(
        &FamilyFigure {
            family: Family::Alpha,
            symbol: "α",
            letter: "P",
            params: &FIG2_ALPHAS,
            classic: [(0, "sextic Wang-Ball"), (4, "sextic Said-Ball")],
        },
        "Figure 2. α-B curves for α = 0, 1/4, 2/4, 3/4, 1",
        "Tu & Yan 2022, Figure 2: as α grows the α-B curve approaches its control polygon.",
    )
}

/// Figures 2 and 5: what differs between the α and β families of curves.
struct FamilyFigure {
    /// The family at a parameter value.
    family: fn(f64) -> Family,
    /// `"α"` or `"β"`.
    symbol: &'static str,
    /// Control point letter, `"P"` or `"Q"`.
    letter: &'static str,
    /// The paper's parameter values and their printed form.
    params: &'static [(f64, &'static str)],
    /// Curves (by index) that are classic curves, with their names.
    classic: [(usize, &'static str); 2],
}

/// One polygon, the family's curves at the paper's parameter values, and a legend.
fn curve_family(f: &FamilyFigure, title: &str, caption: &str) -> Result<String> {
    let p = polygon();
    let mut svg = Svg::new(&p);
    control_polygon(&mut svg, &p, f.letter, None);
    for (k, (param, text)) in f.params.iter().enumerate() {
        let c = Curve::new((f.family)(*param), &p).map_err(err)?;
        let color = PALETTE[k % PALETTE.len()];
        svg.curve(
            &c,
            color,
            2.2,
            &format!(
                "class=\"curve\" data-param=\"{param}\" data-label=\"{}\"",
                k + 1
            ),
        )?;
        let name = match f.classic.iter().find(|(i, _)| *i == k) {
            Some((_, name)) => format!(" ({name})"),
            None => String::new(),
        };
        svg.legend(
            format!("curve {}: {} = {text}{name}", k + 1, f.symbol),
            color,
            "",
        );
    }
    svg.legend(format!("control polygon {0}₀…{0}₆", f.letter), INK, "");
    Ok(svg.finish(title, caption))
}

/// Draws the de Casteljau triangle levels 1 … n−1 and the curve point (level n).
fn triangle(svg: &mut Svg, levels: &[Vec<DVec2>]) {
    let n = levels.len().saturating_sub(1);
    for (k, level) in levels.iter().enumerate().skip(1) {
        let color = LEVELS[(k - 1) % LEVELS.len()];
        if k < n {
            svg.path(
                level,
                color,
                1.3,
                None,
                &format!("class=\"casteljau-level\" data-level=\"{k}\""),
            );
            for q in level {
                svg.dot(*q, 2.8, color, color);
            }
        }
    }
}

fn drawing_method(
    p: [DVec2; 7],
    v: [DVec2; 7],
    levels: Vec<Vec<DVec2>>,
    curve: &Curve<DVec2>,
    name: &str,
    point_name: &str,
    curve_text: String,
) -> Result<Svg> {
    let mut extent = p.to_vec();
    extent.extend_from_slice(&v);
    let mut svg = Svg::new(&extent);
    control_polygon(&mut svg, &p, name, Some(&v));
    bezier_polygon(&mut svg, &v, &p);
    svg.curve(curve, CURVE, 2.4, "class=\"curve\"")?;
    triangle(&mut svg, &levels);
    let point = levels.last().and_then(|l| l.first()).copied();
    if let Some(pt) = point {
        svg.dot(pt, 6.0, CURVE, INK);
        svg.label(pt, &[(point_name, "")], 0.0, 26.0, CURVE);
    }
    svg.legend(format!("control polygon {name}₀…{name}₆"), INK, "");
    svg.legend("equivalent Bézier polygon V (level 0)", BEZIER, "7 4");
    for k in 1..levels.len().saturating_sub(1) {
        svg.legend(
            format!("de Casteljau level {k} at t = 1/2 ({} points)", 7 - k),
            LEVELS[(k - 1) % LEVELS.len()],
            "",
        );
    }
    svg.legend(curve_text, CURVE, "");
    Ok(svg)
}

fn fig3() -> Result<String> {
    let p = polygon();
    let c = AlphaCurve::new(p, 1.0).map_err(err)?;
    let tri = c.construction(0.5);
    let levels = (0..=6).map(|k| tri.level(k).to_vec()).collect();
    let svg = drawing_method(
        p,
        c.to_bezier(),
        levels,
        &c.to_curve(),
        "P",
        "p(1/2)",
        "α-B curve, α = 1 (sextic Said-Ball); the last level is the point p(1/2)".into(),
    )?;
    Ok(svg.finish(
        "Figure 3. Geometric drawing of the α-B curve (α = 1, t = 1/2)",
        "Tu & Yan 2022, Figure 3: compute V = P·M(1), then six levels of de Casteljau at t = 1/2.",
    ))
}

fn fig4() -> Result<String> {
    let beta = 0.0;
    let q = polygon();
    let c = BetaCurve::new(q, beta).map_err(err)?;
    let v = c.to_bezier();
    let g = beta_geometry(&q, beta);
    let mut extent = q.to_vec();
    extent.extend_from_slice(&v);
    let mut svg = Svg::new(&extent);

    // V2 (eq. 16): parallelogram on Q1 with edges along Q0 − Q1 and Q2 − Q1;
    // V4 (eq. 17) mirrors it on Q5.
    parallelogram(&mut svg, q[1], q[0] - q[1], q[2] - q[1], g.v2);
    parallelogram(&mut svg, q[5], q[4] - q[5], q[6] - q[5], g.v4);

    polygons_and_curve(&mut svg, &q, "Q", &v, &c.to_curve())?;
    construction_marks(&mut svg, &[g.v1, g.v2, g.v4, g.v5], g.v1, g.v5, g.ratio);

    svg.legend("control polygon Q₀…Q₆ of the β-B curve", INK, "");
    svg.legend(
        "equivalent Bézier polygon V = Q·N(β), eq. (14)–(15)",
        BEZIER,
        "7 4",
    );
    svg.legend("β-B curve, β = 0 (sextic Said-Ball)", CURVE, "");
    svg.legend(
        "constructions: V₁ divides Q₀Q₁ in (2+β) : (1−β) = 2 : 1, V₅ divides Q₅Q₆ in 1 : 2, eq. (15);",
        CONSTRUCT,
        "3 3",
    );
    svg.legend(
        "V₂ = Q₁ + (1−β)/15·(Q₀−Q₁) + (10+5β)/15·(Q₂−Q₁), V₄ likewise on Q₅, eq. (16)–(17); V₃ = Q₃",
        "",
        "",
    );
    Ok(svg.finish(
        "Figure 4. The geometric meaning of the shape parameter β (β = 0)",
        "Tu & Yan 2022, Figure 4: β-B control polygon Q, its Bézier polygon V and the constructions of V1, V2, V4, V5.",
    ))
}

fn fig5() -> Result<String> {
    curve_family(
        &FamilyFigure {
            family: Family::Beta,
            symbol: "β",
            letter: "Q",
            params: &FIG5_BETAS,
            classic: [(0, "sextic Said-Ball"), (3, "sextic Bézier")],
        },
        "Figure 5. β-B curves for β = 0, 1/3, 2/3, 1",
        "Tu & Yan 2022, Figure 5: as β grows the β-B curve approaches its control polygon.",
    )
}

fn fig6() -> Result<String> {
    let q = polygon();
    let c = BetaCurve::new(q, 0.0).map_err(err)?;
    let tri = c.construction(0.5);
    let levels = (0..=6).map(|k| tri.level(k).to_vec()).collect();
    let svg = drawing_method(
        q,
        c.to_bezier(),
        levels,
        &c.to_curve(),
        "Q",
        "q(1/2)",
        "β-B curve, β = 0 (sextic Said-Ball); the last level is the point q(1/2)".into(),
    )?;
    Ok(svg.finish(
        "Figure 6. Geometric drawing of the β-B curve (β = 0, t = 1/2)",
        "Tu & Yan 2022, Figure 6: compute V = Q·N(0), then six levels of de Casteljau at t = 1/2.",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A minimal XML well-formedness check: balanced, properly nested tags, quoted and
    /// unique attributes, known entities, one root element. Returns the root's name.
    fn check_xml(text: &str) -> std::result::Result<String, String> {
        let mut stack: Vec<String> = Vec::new();
        let mut root = None;
        let mut rest = text;
        let check_entities = |s: &str| -> std::result::Result<(), String> {
            for (i, _) in s.match_indices('&') {
                let tail = &s[i + 1..];
                let end = tail
                    .find(';')
                    .ok_or(format!("unterminated entity in {s:?}"))?;
                let name = &tail[..end];
                let numeric = name
                    .strip_prefix('#')
                    .is_some_and(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()));
                if !numeric && !["amp", "lt", "gt", "quot", "apos"].contains(&name) {
                    return Err(format!("unknown entity &{name};"));
                }
            }
            Ok(())
        };
        while let Some(open) = rest.find('<') {
            let content = &rest[..open];
            if stack.is_empty() && !content.trim().is_empty() {
                return Err(format!("text outside the root: {content:?}"));
            }
            check_entities(content)?;
            rest = &rest[open..];
            if let Some(r) = rest.strip_prefix("<!--") {
                rest = &r[r.find("-->").ok_or("unterminated comment")? + 3..];
                continue;
            }
            if let Some(r) = rest.strip_prefix("<?") {
                rest = &r[r.find("?>").ok_or("unterminated declaration")? + 2..];
                continue;
            }
            let close = rest.find('>').ok_or("unterminated tag")?;
            let tag = &rest[1..close];
            rest = &rest[close + 1..];
            if let Some(name) = tag.strip_prefix('/') {
                match stack.pop() {
                    Some(open) if open == name.trim() => {}
                    other => return Err(format!("</{name}> closes {other:?}")),
                }
                continue;
            }
            let self_closing = tag.ends_with('/');
            let tag = tag.trim_end_matches('/');
            let name_end = tag.find(char::is_whitespace).unwrap_or(tag.len());
            let name = &tag[..name_end];
            if name.is_empty()
                || !name
                    .chars()
                    .all(|c| c.is_alphanumeric() || c == '-' || c == ':')
            {
                return Err(format!("bad element name {name:?}"));
            }
            let mut attrs = tag[name_end..].trim();
            let mut seen = Vec::new();
            while !attrs.is_empty() {
                let eq = attrs
                    .find('=')
                    .ok_or(format!("attribute without value in <{name}>"))?;
                let key = attrs[..eq].trim();
                if key.is_empty() || key.contains(char::is_whitespace) || seen.contains(&key) {
                    return Err(format!("bad or repeated attribute {key:?} in <{name}>"));
                }
                seen.push(key);
                let after = attrs[eq + 1..].trim_start();
                let value = after
                    .strip_prefix('"')
                    .ok_or(format!("unquoted {key} in <{name}>"))?;
                let end = value
                    .find('"')
                    .ok_or(format!("unterminated {key} in <{name}>"))?;
                if value[..end].contains('<') {
                    return Err(format!("'<' in attribute {key}"));
                }
                check_entities(&value[..end])?;
                attrs = value[end + 1..].trim_start();
            }
            if stack.is_empty() {
                if root.is_some() {
                    return Err("more than one root element".into());
                }
                root = Some(name.to_string());
            }
            if !self_closing {
                stack.push(name.to_string());
            }
        }
        if !rest.trim().is_empty() || !stack.is_empty() {
            return Err(format!("unclosed elements {stack:?}"));
        }
        root.ok_or_else(|| "no root element".into())
    }

    #[test]
    fn the_checker_rejects_malformed_xml() {
        assert_eq!(check_xml("<svg><g/></svg>"), Ok("svg".into()));
        for bad in [
            "<svg><g></svg>",
            "<svg></g>",
            "<svg a=1></svg>",
            "<svg a=\"1\" a=\"2\"/>",
            "<svg>&nbsp;</svg>",
            "<svg/><svg/>",
            "<svg>",
            "text<svg/>",
        ] {
            assert!(check_xml(bad).is_err(), "{bad}");
        }
    }

    /// The elements `<tag …>` of `svg` whose attributes contain `marker`.
    fn elements<'a>(svg: &'a str, tag: &str, marker: &str) -> Vec<&'a str> {
        svg.split(&format!("<{tag} "))
            .skip(1)
            .filter_map(|s| s.split('>').next())
            .filter(|attrs| attrs.contains(marker))
            .collect()
    }

    fn attr<'a>(element: &'a str, name: &str) -> Option<&'a str> {
        let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
        let len = element[start..].find('"')?;
        Some(&element[start..start + len])
    }

    /// The points of a path `d` made of `M x,y L x,y …` or `M x,y C x,y x,y x,y …`, in
    /// order (the first is the start, the last the end).
    fn path_points(d: &str) -> Vec<(f64, f64)> {
        d.split(['M', 'L', 'C', ' '])
            .filter(|s| !s.trim().is_empty())
            .map(|s| {
                let (x, y) = s.trim().split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect()
    }

    /// The cubic pieces of a `M x,y C x,y x,y x,y …` path.
    fn cubic_pieces(d: &str) -> Vec<[(f64, f64); 4]> {
        assert!(
            d.starts_with('M') && d.contains(" C"),
            "not a cubic path: {d}"
        );
        let pts = path_points(d);
        assert_eq!((pts.len() - 1) % 3, 0, "{d}");
        (0..(pts.len() - 1) / 3)
            .map(|k| [pts[3 * k], pts[3 * k + 1], pts[3 * k + 2], pts[3 * k + 3]])
            .collect()
    }

    /// `m + 1` points of each cubic piece (Bernstein form), in order.
    fn sample_pieces(pieces: &[[(f64, f64); 4]], m: usize) -> Vec<(f64, f64)> {
        let mut out = Vec::new();
        for p in pieces {
            for j in 0..=m {
                let u = j as f64 / m as f64;
                let s = 1.0 - u;
                let w = [s * s * s, 3.0 * s * s * u, 3.0 * s * u * u, u * u * u];
                let x = (0..4).map(|i| w[i] * p[i].0).sum();
                let y = (0..4).map(|i| w[i] * p[i].1).sum();
                out.push((x, y));
            }
        }
        out
    }

    /// Distance from `q` to the segment `a`–`b`.
    fn seg_dist(q: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let l2 = dx * dx + dy * dy;
        let u = if l2 > 0.0 {
            (((q.0 - a.0) * dx + (q.1 - a.1) * dy) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        dist(q, (a.0 + u * dx, a.1 + u * dy))
    }

    /// The largest distance from a point of `from` to the polyline `to`, both running the
    /// same way along one curve: each point is searched in a window around the previous
    /// point's nearest segment.
    fn one_sided(from: &[(f64, f64)], to: &[(f64, f64)]) -> f64 {
        let (mut cursor, mut worst) = (0_usize, 0.0_f64);
        for q in from {
            let lo = cursor.saturating_sub(300);
            let hi = (cursor + 300).min(to.len() - 1);
            let (k, d) = (lo..hi).map(|k| (k, seg_dist(*q, to[k], to[k + 1]))).fold(
                (cursor, f64::INFINITY),
                |b, c| if c.1 < b.1 { c } else { b },
            );
            cursor = k;
            worst = worst.max(d);
        }
        worst
    }

    fn dist(a: (f64, f64), b: (f64, f64)) -> f64 {
        ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
    }

    /// Runs [`run`] into a fresh directory (one per caller: tests run in parallel) and reads
    /// the six files back.
    fn written(tag: &str) -> Vec<(String, String)> {
        let dir = std::env::temp_dir().join(format!("xtask-figures-{tag}-{}", std::process::id()));
        run(&dir).unwrap();
        let mut out = Vec::new();
        for i in 1..=6 {
            let name = format!("fig{i}.svg");
            out.push((
                name.clone(),
                std::fs::read_to_string(dir.join(&name)).unwrap(),
            ));
        }
        std::fs::remove_dir_all(&dir).unwrap();
        out
    }

    #[test]
    fn six_well_formed_standalone_svgs() {
        for (name, svg) in written("xml") {
            assert_eq!(check_xml(&svg), Ok("svg".to_string()), "{name}");
            assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 "));
            assert_eq!(
                elements(&svg, "path", "class=\"control-polygon\"").len(),
                1,
                "{name}"
            );
            let curves = elements(&svg, "path", "class=\"curve\"");
            assert!(!curves.is_empty(), "{name}");
            for c in curves {
                assert!(!cubic_pieces(attr(c, "d").unwrap()).is_empty(), "{name}");
            }
            assert!(svg.contains("class=\"legend\""), "{name}");
        }
    }

    #[test]
    fn figure2_five_distinct_curves_sharing_the_end_points() {
        let figs = written("fig2");
        let svg = &figs[1].1;
        let polygon = path_points(attr(elements(svg, "path", "control-polygon")[0], "d").unwrap());
        assert_eq!(polygon.len(), 7);
        let curves: Vec<Vec<(f64, f64)>> = elements(svg, "path", "class=\"curve\"")
            .into_iter()
            .map(|c| path_points(attr(c, "d").unwrap()))
            .collect();
        let params: Vec<&str> = elements(svg, "path", "class=\"curve\"")
            .into_iter()
            .map(|c| attr(c, "data-param").unwrap())
            .collect();
        assert_eq!(params, ["0", "0.25", "0.5", "0.75", "1"]);
        assert_eq!(curves.len(), 5);
        for c in &curves {
            // p(0) = P0 and p(1) = P6 (to the printed precision of 0.01)
            assert!(
                dist(c[0], polygon[0]) < 0.011,
                "{:?} vs {:?}",
                c[0],
                polygon[0]
            );
            assert!(dist(c[c.len() - 1], polygon[6]) < 0.011);
        }
        let sampled: Vec<Vec<(f64, f64)>> = elements(svg, "path", "class=\"curve\"")
            .into_iter()
            .map(|c| sample_pieces(&cubic_pieces(attr(c, "d").unwrap()), 16))
            .collect();
        for i in 0..5 {
            for j in i + 1..5 {
                let gap = one_sided(&sampled[i], &sampled[j]);
                assert!(gap > 5.0, "curves {i} and {j} are only {gap} apart");
            }
        }
        // The legend names α for each curve, and the two classic ends.
        for text in [
            "α = 0 (sextic Wang-Ball)",
            "α = 1/4",
            "α = 2/4",
            "α = 3/4",
            "α = 1 (sextic Said-Ball)",
        ] {
            assert!(svg.contains(text), "{text}");
        }
    }

    /// Every curve of Figures 2 and 5 is within 0.01 px of the exact curve, both ways: the
    /// path's points (256 per cubic piece) against a 20 001-point polyline of the curve in
    /// page coordinates (`eval`; its chords are within 1e-4 px of the curve), and back.
    #[test]
    fn curve_paths_are_within_a_hundredth_of_a_pixel() {
        let figs = all().unwrap();
        let p = polygon();
        let page = Svg::new(&p);
        type Case<'a> = (usize, fn(f64) -> Family, &'a [(f64, &'a str)]);
        let cases: [Case; 2] = [
            (1, Family::Alpha, &FIG2_ALPHAS),
            (4, Family::Beta, &FIG5_BETAS),
        ];
        for (fig, family, params) in cases {
            let paths = elements(&figs[fig].1, "path", "class=\"curve\"");
            assert_eq!(paths.len(), params.len());
            for ((param, _), path) in params.iter().zip(paths) {
                let c = Curve::new(family(*param), &p).unwrap();
                let exact: Vec<(f64, f64)> = (0..=20_000)
                    .map(|i| page.map(c.eval(i as f64 / 20_000.0)))
                    .collect();
                let drawn = sample_pieces(&cubic_pieces(attr(path, "d").unwrap()), 256);
                let there = one_sided(&drawn, &exact);
                let back = one_sided(&exact, &drawn);
                assert!(
                    there <= 0.01 && back <= 0.01,
                    "fig{} {param}: {there} px path → curve, {back} px curve → path",
                    fig + 1
                );
            }
        }
    }

    #[test]
    fn committed_docs_copies_are_current() {
        let docs = crate::repo_root().join("docs");
        for (name, svg) in all().unwrap() {
            if name == "fig2.svg" || name == "fig5.svg" {
                let committed = std::fs::read_to_string(docs.join(name)).unwrap();
                assert!(
                    committed == svg,
                    "docs/{name} is stale: run `cargo xtask figures` and commit it"
                );
            }
        }
    }

    #[test]
    fn drawing_methods_show_every_de_casteljau_level() {
        let figs = written("levels");
        for (i, letter) in [(2, "P"), (5, "Q")] {
            let svg = &figs[i].1;
            for k in 1..=5 {
                let level = elements(svg, "path", &format!("data-level=\"{k}\""));
                assert_eq!(level.len(), 1, "fig{} level {k}", i + 1);
                assert_eq!(path_points(attr(level[0], "d").unwrap()).len(), 7 - k);
            }
            assert!(svg.contains(&format!("control polygon {letter}₀…{letter}₆")));
            assert_eq!(elements(svg, "path", "bezier-polygon").len(), 1);
        }
    }
}
