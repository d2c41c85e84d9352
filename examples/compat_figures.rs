//! The other renderers' cones next to POV-Ray's: every profile of
//! [`spotlight::compat`] fitted by `from_pov` to one POV-Ray spotlight, and
//! to two narrow ones.
//!
//! ```text
//! cargo run --release --example compat_figures [-- OUT_DIR]
//! ```
//!
//! Writes into `OUT_DIR` (default `figures/`, created if needed) and prints
//! each file's path:
//!
//! - `compat_cones.svg`: the cone factor against the angle from the axis of
//!   the POV-Ray light radius 30°, falloff 45° (tightness 0) and of each
//!   renderer's light fitted to it, each normalised to 1 on the axis (what
//!   the fits compare). The legend gives each fit's `max_error`.
//! - `compat_narrow.svg`: the same for a 1° cone (radius 0.5°, falloff 1°)
//!   and a 0.1° one (radius 0.05°, falloff 0.1°), out to twice the falloff
//!   and *not* normalised: the renderers whose cone has a floor (glTF's and
//!   Bevy's inner angle, which dims the peak) or a clamp (Filament's 0.5°
//!   outer angle) show where they can't follow.
//!
//! Every light is evaluated in `f64` ([`DSpotLight`] and the `D…` twins of
//! the compat types) with `intensity` at unit distance, where the inverse
//! square is 1, at points at exact angles in the xz plane.

#[macro_use]
#[path = "../tests/common/compat_types.rs"]
mod compat_types;
#[path = "common/output.rs"]
mod output;

use std::error::Error;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use spotlight::compat::*;
use spotlight::glam::DVec3;
use spotlight::{Attenuation, DSpotLight};

/// Samples along each curve.
const SAMPLES: u32 = 960;

/// One plot's size in pixels, and the legend column's width beside it.
const PLOT_SIZE: (u32, u32) = (900, 520);
const LEGEND_WIDTH: u32 = 300;

/// The POV-Ray curve's colour; the renderers take Tableau 10 and then navy.
const POV_COLOUR: RGBColor = BLACK;
const SERIES_COLOURS: [RGBColor; 11] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
];

/// A light evaluated in `f64`.
type Light = Box<dyn Attenuation<Real = f64, Point = DVec3>>;

/// One curve's source: a renderer's name, the light, and its fit's
/// `max_error` (`None` for the POV-Ray light itself).
struct Profile {
    name: &'static str,
    light: Light,
    max_error: Option<f64>,
}

/// Each listed `f64` type's `from_pov(pov)`, as [`Profile`]s named by
/// their renderers (`compat_types!`'s list).
macro_rules! fitted {
    ($pov:expr; $(($Spot32:ident, $Spot:ident, $name:literal)),*) => {
        vec![$({
            let fit = $Spot::from_pov($pov);
            Profile { name: $name, light: Box::new(fit.light), max_error: Some(fit.max_error) }
        }),*]
    };
}

/// The POV-Ray light, then every renderer's light fitted to it.
fn profiles(pov: &DSpotLight) -> Vec<Profile> {
    let mut profiles = vec![Profile {
        name: "POV-Ray",
        light: Box::new(*pov),
        max_error: None,
    }];
    profiles.extend(compat_types!(fitted!(pov;)));
    profiles
}

/// A POV-Ray spotlight at the origin shining along +z, tightness 0.
fn pov(radius: f64, falloff: f64) -> Result<DSpotLight, spotlight::Error> {
    DSpotLight::new(DVec3::ZERO, DVec3::Z, radius, falloff, 0.0)
}

/// The unit point at `degrees` from +z in the xz plane.
fn point_at_angle(degrees: f64) -> DVec3 {
    let (sin, cos) = degrees.to_radians().sin_cos();
    DVec3::new(sin, 0.0, cos)
}

/// One curve: its legend label, colour, line width and points.
struct Series {
    label: String,
    colour: RGBColor,
    width: u32,
    points: Vec<(f64, f64)>,
}

/// Each profile sampled from 0 to `x_max` degrees, divided by its value on
/// the axis if `normalise`. POV-Ray's curve is wider and drawn first, so
/// the fits that match it show on top of it.
fn series(profiles: &[Profile], x_max: f64, normalise: bool) -> Vec<Series> {
    let renderer_colours = SERIES_COLOURS.iter().copied();
    profiles
        .iter()
        .zip(std::iter::once(POV_COLOUR).chain(renderer_colours))
        .map(|(profile, colour)| {
            let on_axis = profile.light.intensity(DVec3::Z);
            let scale = if normalise { on_axis.recip() } else { 1.0 };
            let points = (0..=SAMPLES)
                .map(|i| {
                    let degrees = x_max * f64::from(i) / f64::from(SAMPLES);
                    (
                        degrees,
                        scale * profile.light.intensity(point_at_angle(degrees)),
                    )
                })
                .collect();
            let label = match profile.max_error {
                Some(error) => format!("{} (max error {error:.3})", profile.name),
                None => format!("{} (target)", profile.name),
            };
            let width = if profile.max_error.is_none() { 5 } else { 2 };
            Series {
                label,
                colour,
                width,
                points,
            }
        })
        .collect()
}

/// Draws `series` into `area`: the plot on the left, the legend in a column
/// on the right.
fn panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    caption: &str,
    y_desc: &str,
    x_max: f64,
    series: &[Series],
) -> Result<(), Box<dyn Error>> {
    let (plot_area, legend_area) = area.split_horizontally(PLOT_SIZE.0);
    let y_max = series
        .iter()
        .flat_map(|s| s.points.iter().map(|&(_, y)| y))
        .fold(1.0, f64::max)
        * 1.05;
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(caption, ("sans-serif", 24))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(72)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max)?;
    let x_decimals = if x_max >= 10.0 {
        0
    } else if x_max >= 1.0 {
        1
    } else {
        2
    };
    chart
        .configure_mesh()
        .x_desc("angle from the axis (degrees)")
        .y_desc(y_desc)
        .axis_desc_style(("sans-serif", 20))
        .label_style(("sans-serif", 16))
        .x_labels(13)
        .y_labels(11)
        .x_label_formatter(&|x| format!("{x:.*}", x_decimals))
        .y_label_formatter(&|a| format!("{a:.1}"))
        .light_line_style(TRANSPARENT)
        .draw()?;
    for s in series {
        chart.draw_series(LineSeries::new(
            s.points.iter().copied(),
            s.colour.stroke_width(s.width),
        ))?;
    }

    // The legend: one row per curve, in the column beside the plot.
    let font = ("sans-serif", 17).into_font();
    let (top, row) = (72, 28);
    for (i, s) in (0i32..).zip(series) {
        let y = top + i * row;
        legend_area.draw(&PathElement::new(
            [(4, y), (32, y)],
            s.colour.stroke_width(s.width.min(4)),
        ))?;
        legend_area.draw(&Text::new(s.label.as_str(), (40, y - 9), font.clone()))?;
    }
    Ok(())
}

/// A new SVG at `path` with `rows` panels stacked, each a plot and its
/// legend column.
fn canvas(path: &Path, rows: u32) -> DrawingArea<SVGBackend<'_>, Shift> {
    let size = (PLOT_SIZE.0 + LEGEND_WIDTH, PLOT_SIZE.1 * rows);
    SVGBackend::new(path, size).into_drawing_area()
}

/// The cone factors of the fits to radius 30°, falloff 45°, normalised.
fn cones(path: &Path) -> Result<(), Box<dyn Error>> {
    const X_MAX: f64 = 60.0;
    let profiles = profiles(&pov(30.0, 45.0)?);
    let root = canvas(path, 1);
    root.fill(&WHITE)?;
    panel(
        &root,
        "POV-Ray radius 30°, falloff 45°, and each renderer's fit",
        "cone factor (1 on the axis)",
        X_MAX,
        &series(&profiles, X_MAX, true),
    )?;
    root.present()?;
    Ok(())
}

/// The fits to two narrow cones, not normalised, one panel each.
fn narrow(path: &Path) -> Result<(), Box<dyn Error>> {
    let cones = [
        (
            0.5,
            1.0,
            "POV-Ray radius 0.5°, falloff 1°, and the fits (not normalised)",
        ),
        (
            0.05,
            0.1,
            "POV-Ray radius 0.05°, falloff 0.1°, and the fits (not normalised)",
        ),
    ];
    let root = canvas(path, 2);
    root.fill(&WHITE)?;
    for (area, (radius, falloff, caption)) in root.split_evenly((2, 1)).iter().zip(cones) {
        let profiles = profiles(&pov(radius, falloff)?);
        let x_max = 2.0 * falloff;
        panel(
            area,
            caption,
            "intensity at distance 1",
            x_max,
            &series(&profiles, x_max, false),
        )?;
    }
    root.present()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn Error>> {
    let out_dir = output::out_dir()?;
    for (file, draw) in [
        (
            "compat_cones.svg",
            cones as fn(&Path) -> Result<(), Box<dyn Error>>,
        ),
        ("compat_narrow.svg", narrow),
    ] {
        let path = out_dir.join(file);
        draw(&path)?;
        println!("{}", path.display());
    }
    Ok(())
}
