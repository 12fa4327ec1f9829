//! The paper's figures 6-10 (x, V, M, α, β over time, the three thrusts on each),
//! and those of the curved example (α, β, γ over time, the path in the
//! vertical plane), as PNG and SVG. Angles are drawn in degrees (display
//! units only).

use super::error::CliError;
use plotters::coord::Shift;
use plotters::prelude::*;
use rocket_guidance::guidance::{Sample, Trajectory};
use std::path::{Path, PathBuf};
use std::sync::Once;

const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
const SIZE: (u32, u32) = (960, 600);
const COLORS: [RGBColor; 3] = [
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(0, 140, 70),
];

/// One figure: file stem, title, axis labels, and the quantities drawn.
struct Figure {
    stem: &'static str,
    title: &'static str,
    x_label: &'static str,
    x: fn(&Sample) -> f64,
    label: &'static str,
    value: fn(&Sample) -> f64,
}

const T: (&str, fn(&Sample) -> f64) = ("t [s]", |s| s.t);

const FIGURES: [Figure; 5] = [
    Figure {
        stem: "fig6_x",
        title: "Fig. 6: distance along the line",
        x_label: T.0,
        x: T.1,
        label: "x [m]",
        value: |s| s.x,
    },
    Figure {
        stem: "fig7_V",
        title: "Fig. 7: speed",
        x_label: T.0,
        x: T.1,
        label: "V [m/s]",
        value: |s| s.v,
    },
    Figure {
        stem: "fig8_mach",
        title: "Fig. 8: Mach number",
        x_label: T.0,
        x: T.1,
        label: "M [-]",
        value: |s| s.mach,
    },
    Figure {
        stem: "fig9_alpha",
        title: "Fig. 9: incidence",
        x_label: T.0,
        x: T.1,
        label: "alpha [deg]",
        value: |s| s.alpha.to_degrees(),
    },
    Figure {
        stem: "fig10_beta",
        title: "Fig. 10: canard deflection, the command law",
        x_label: T.0,
        x: T.1,
        label: "beta [deg]",
        value: |s| s.beta.to_degrees(),
    },
];

/// Registers the bundled font for plotters (once).
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bundled DejaVu Sans is a valid font; failure would be a build defect.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Draws figures 6-10 into `dir` for the cases `(T0, trajectory)`; returns the
/// files written.
pub fn paper_figures(dir: &Path, cases: &[(f64, &Trajectory)]) -> Result<Vec<PathBuf>, CliError> {
    figures(dir, &FIGURES, cases)
}

/// The curved example's figures: α, β, γ over time and the path in the
/// vertical plane.
pub fn path_figures(dir: &Path, cases: &[(f64, &Trajectory)]) -> Result<Vec<PathBuf>, CliError> {
    figures(dir, &PATH_FIGURES, cases)
}

const PATH_FIGURES: [Figure; 4] = [
    Figure {
        stem: "path_alpha",
        title: "Curved path: incidence",
        x_label: T.0,
        x: T.1,
        label: "alpha [deg]",
        value: |s| s.alpha.to_degrees(),
    },
    Figure {
        stem: "path_beta",
        title: "Curved path: canard deflection, the command law",
        x_label: T.0,
        x: T.1,
        label: "beta [deg]",
        value: |s| s.beta.to_degrees(),
    },
    Figure {
        stem: "path_gamma",
        title: "Curved path: flight-path angle gamma = theta(s)",
        x_label: T.0,
        x: T.1,
        label: "gamma [deg]",
        value: |s| s.gamma.to_degrees(),
    },
    Figure {
        stem: "path_plane",
        title: "Curved path in the vertical plane (pitch-over 25 -> 15 deg over 8 km)",
        x_label: "downrange [m]",
        x: |s| s.downrange,
        label: "h [m]",
        value: |s| s.h,
    },
];

fn figures(
    dir: &Path,
    list: &[Figure],
    cases: &[(f64, &Trajectory)],
) -> Result<Vec<PathBuf>, CliError> {
    register_font();
    let mut written = Vec::new();
    for fig in list {
        let png = dir.join(format!("{}.png", fig.stem));
        let svg = dir.join(format!("{}.svg", fig.stem));
        {
            let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
            draw(&root, fig, cases).map_err(|e| CliError::figure(&png)(e.to_string()))?;
            root.present()
                .map_err(|e| CliError::figure(&png)(e.to_string()))?;
        }
        {
            let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
            draw(&root, fig, cases).map_err(|e| CliError::figure(&svg)(e.to_string()))?;
            root.present()
                .map_err(|e| CliError::figure(&svg)(e.to_string()))?;
        }
        written.push(png);
        written.push(svg);
    }
    Ok(written)
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    cases: &[(f64, &Trajectory)],
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (x_lo, x_hi) = cases
        .iter()
        .flat_map(|(_, tr)| tr.samples.iter().map(fig.x))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    let (lo, hi) = cases
        .iter()
        .flat_map(|(_, tr)| tr.samples.iter().map(fig.value))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    let pad = ((hi - lo) * 0.06).max(1e-9);
    let mut chart = ChartBuilder::on(root)
        .caption(fig.title, ("sans-serif", 26))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(x_lo.min(0.0)..x_hi, (lo - pad)..(hi + pad))?;
    chart
        .configure_mesh()
        .x_desc(fig.x_label)
        .y_desc(fig.label)
        .label_style(("sans-serif", 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for (i, (thrust, tr)) in cases.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        // Every point up to 5000 per curve: the pitch oscillation (up to about
        // 12 Hz) keeps at least 15 points per period over 25 s.
        let stride = (tr.samples.len() / 5000).max(1);
        let points = tr
            .samples
            .iter()
            .step_by(stride)
            .chain(tr.samples.last())
            .map(|s| ((fig.x)(s), (fig.value)(s)));
        chart
            .draw_series(LineSeries::new(points, color.stroke_width(2)))?
            .label(format!("T0 = {:.0} N", thrust))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .draw()?;
    Ok(())
}
