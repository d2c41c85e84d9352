//! The pictures of the README: POV-Ray's four spotlight intensity figures
//! redrawn from the crate, plus an oblique spot rendered on a plane.
//!
//! ```text
//! cargo run --release -p spotlight-figures [-- OUT_DIR]
//! cargo run --release --example figures [-- OUT_DIR]
//! ```
//!
//! The first builds this file as the binary of the workspace member
//! `readme-figures/`, which needs neither criterion nor proptest (the main
//! crate's dev-dependencies, which every example builds): the README's
//! first command.
//!
//! Writes into `OUT_DIR` (default `figures/`, created if needed) and prints
//! each file's path:
//!
//! - `fig1_fixed_falloff.svg` … `fig4_radius_past_90.svg`: the intensity
//!   multiplier against the angle from the axis, as in the figures of the
//!   POV-Ray 3.6 reference, section 2.4.7.2 "Spotlights", evaluated with
//!   [`DSpotLight::intensity`] at points at known angles.
//! - `fig5_radius0_falloff90.svg`: the documentation's advice "use radius 0
//!   falloff 90" for a tightness-only spot, as POV-Ray actually renders it
//!   (the smooth band still multiplies `cos^t`).
//! - `fig6_cylinder_profiles.svg`: cylinder lights' intensity against the
//!   distance from the axis, for a few radii and tightness values (falloff
//!   1), evaluated with [`DCylinderLight::intensity`].
//! - `fig7_fade.svg`: the distance fade factor against the distance from
//!   a [`DPointLight`]: the classic `2 / (1 + (D/D0)^n)` with `D0 = 1` (the
//!   same under POV-Ray 3.7 and 3.8), and `fade_distance 0` under each
//!   rule (3.8: `D^(−n)`; 3.7: no fade). Sampled from `D > 0`: at the light
//!   itself the crate returns 0.
//! - `oblique_spot.png`: a spotlight (radius 20°, falloff 30°, tightness 0)
//!   6 units over the plane `z = 0`, its axis tilted 35° from the vertical,
//!   so the lit area is an ellipse with a soft rim. Each pixel is the
//!   attenuation times N·L (what POV-Ray draws on a white `diffuse 1`
//!   plane) through a warm colour map, evaluated with
//!   `SpotLight::intensity_points` (the scene is `examples/common/floor.rs`,
//!   which `gpu_floor.rs` renders on the GPU).
//!
//! The plots are SVG (`plotters`' SVG backend needs no fonts); the picture
//! is PNG (`png` crate).

#[path = "common/floor.rs"]
mod floor;
use floor::output;

use std::error::Error;
use std::path::Path;

use plotters::prelude::*;
use spotlight::glam::DVec3;
use spotlight::{DCylinderLight, DPointLight, DSpotLight, FadeRule};

/// Samples per degree along each curve: about 2 pixels apart, so the hard
/// edges (radius == falloff, the 90° cut) look vertical, and the polyline's
/// whole-pixel coordinates don't show as steps.
const SAMPLES_PER_DEGREE: u32 = 4;

/// Plot size in pixels.
const PLOT_SIZE: (u32, u32) = (800, 520);

/// The top of the plots' intensity axis: a little headroom above 1.
const Y_MAX: f64 = 1.05;

/// One colour per series, in order (Tableau 10's first five: distinct in
/// colour and lightness).
const SERIES_COLOURS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

/// One plot: a title and a family of spotlights, each with its legend label.
struct Figure {
    file: &'static str,
    title: &'static str,
    /// The legend box's top left corner, in plot coordinates (degrees,
    /// intensity): a place the curves leave empty.
    legend: (f64, f64),
    series: Vec<(String, DSpotLight)>,
}

/// A light at the origin shining along +z; [`point_at_angle`] gives the
/// points it is evaluated at.
fn light(radius: f64, falloff: f64, tightness: f64) -> Result<DSpotLight, spotlight::Error> {
    DSpotLight::new(DVec3::ZERO, DVec3::Z, radius, falloff, tightness)
}

/// The unit point at `degrees` from +z in the xz plane. Written with the
/// complement so that 90° gives `cos θ = 0` exactly (and the 90° cut
/// shows), which `cos(90°.to_radians())` would miss by 6e-17.
fn point_at_angle(degrees: f64) -> DVec3 {
    let (cos, sin) = (90.0 - degrees).to_radians().sin_cos();
    DVec3::new(sin, 0.0, cos)
}

/// The four figures of the documentation, then the "radius 0 falloff 90"
/// one.
fn figures() -> Result<Vec<Figure>, spotlight::Error> {
    let tightnesses = [0.0, 1.0, 5.0, 10.0, 50.0];
    let by_tightness = |radius: f64, falloff: f64| {
        tightnesses
            .iter()
            .map(|&t| Ok((format!("tightness {t}"), light(radius, falloff, t)?)))
            .collect::<Result<Vec<_>, spotlight::Error>>()
    };
    Ok(vec![
        Figure {
            file: "fig1_fixed_falloff.svg",
            title: "Fixed falloff 45°, several radii (tightness 0)",
            legend: (62.0, 0.95),
            series: [0.0, 15.0, 30.0, 40.0, 45.0]
                .iter()
                .map(|&r| Ok((format!("radius {r}°"), light(r, 45.0, 0.0)?)))
                .collect::<Result<_, spotlight::Error>>()?,
        },
        Figure {
            file: "fig2_fixed_radius.svg",
            title: "Fixed radius 45°, several falloffs (tightness 0)",
            legend: (6.0, 0.85),
            series: [45.0, 50.0, 60.0, 75.0, 90.0]
                .iter()
                .map(|&f| Ok((format!("falloff {f}°"), light(45.0, f, 0.0)?)))
                .collect::<Result<_, spotlight::Error>>()?,
        },
        Figure {
            file: "fig3_tightness.svg",
            title: "Radius 30°, falloff 60°, several tightness values",
            legend: (64.0, 0.95),
            series: by_tightness(30.0, 60.0)?,
        },
        Figure {
            // The documentation draws this with a "negative radius"; POV-Ray
            // renders a negative radius like its absolute value, and skips
            // the band only once the radius reaches 90°.
            file: "fig4_radius_past_90.svg",
            title: "Radius 95° (past 90°: only tightness matters)",
            legend: (60.0, 0.92),
            series: by_tightness(95.0, 90.0)?,
        },
        Figure {
            file: "fig5_radius0_falloff90.svg",
            title: "Radius 0°, falloff 90°: the band still applies",
            legend: (64.0, 0.95),
            series: by_tightness(0.0, 90.0)?,
        },
    ])
}

/// A family of curves on one plot: the spot figures, and the cylinder and
/// fade figures, whose horizontal axis is a distance.
struct Curves<'a> {
    title: &'a str,
    x_desc: &'a str,
    /// The horizontal axis runs from 0 to `x_max`, with `x_labels` labels
    /// showing `x_decimals` decimals.
    x_max: f64,
    x_labels: usize,
    x_decimals: usize,
    /// The vertical axis runs from 0 to `y_max`.
    y_max: f64,
    /// The legend box's top left corner, in plot coordinates.
    legend: (f64, f64),
    series: Vec<(String, Vec<(f64, f64)>)>,
}

/// Draws one spot figure as an SVG at `path`.
fn plot(figure: &Figure, path: &Path) -> Result<(), Box<dyn Error>> {
    let samples = 90 * SAMPLES_PER_DEGREE;
    let series = figure
        .series
        .iter()
        .map(|(label, light)| {
            let curve = (0..=samples)
                .map(|i| {
                    let degrees = f64::from(i) / f64::from(SAMPLES_PER_DEGREE);
                    (degrees, light.intensity(point_at_angle(degrees)))
                })
                .collect();
            (label.clone(), curve)
        })
        .collect();
    plot_curves(
        &Curves {
            title: figure.title,
            x_desc: "angle from the axis (degrees)",
            x_max: 90.0,
            x_labels: 10,
            x_decimals: 0,
            y_max: Y_MAX,
            legend: figure.legend,
            series,
        },
        path,
    )
}

/// Draws `curves` as an SVG at `path`.
fn plot_curves(curves: &Curves, path: &Path) -> Result<(), Box<dyn Error>> {
    let root = SVGBackend::new(path, PLOT_SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(curves.title, ("sans-serif", 26))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(72)
        .build_cartesian_2d(0.0..curves.x_max, 0.0..curves.y_max)?;
    chart
        .configure_mesh()
        .x_desc(curves.x_desc)
        .y_desc("intensity multiplier")
        .axis_desc_style(("sans-serif", 20))
        .label_style(("sans-serif", 16))
        .x_labels(curves.x_labels)
        .y_labels(11)
        .x_label_formatter(&|x| format!("{x:.*}", curves.x_decimals))
        .y_label_formatter(&|a| format!("{a:.1}"))
        .light_line_style(TRANSPARENT)
        .draw()?;

    for ((label, curve), &colour) in curves.series.iter().zip(SERIES_COLOURS.iter().cycle()) {
        let style = colour.stroke_width(2);
        chart
            .draw_series(LineSeries::new(curve.iter().copied(), style))?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], style));
    }
    // The legend's position is in pixels from the plotting area's corner.
    let area = chart.plotting_area();
    let (corner, base) = (area.map_coordinate(&curves.legend), area.get_base_pixel());
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::Coordinate(
            corner.0 - base.0,
            corner.1 - base.1,
        ))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(("sans-serif", 18))
        .draw()?;
    root.present()?;
    Ok(())
}

/// Samples along the distance axes of the cylinder and fade figures.
const DISTANCE_SAMPLES: u32 = 720;

/// `f` at `DISTANCE_SAMPLES` points spread over `(0, x_max]`, keeping the
/// ones at most `y_max` (the inverse-power fade runs off the top).
fn sample(x_max: f64, y_max: f64, f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    (1..=DISTANCE_SAMPLES)
        .map(|i| {
            let x = x_max * f64::from(i) / f64::from(DISTANCE_SAMPLES);
            (x, f(x))
        })
        .filter(|&(_, y)| y <= y_max)
        .collect()
}

/// Cylinder lights along +z from the origin, falloff 1, evaluated at
/// distance `ρ` from the axis, 1 unit in front of the light.
fn cylinder_profiles() -> Result<Curves<'static>, spotlight::Error> {
    // Everything is 0 from the falloff on: the room beyond holds the legend.
    const X_MAX: f64 = 1.6;
    let shapes = [
        (0.75, 0.0, "R 0.75, t 0 (the defaults)"),
        (0.25, 0.0, "R 0.25, t 0"),
        (0.5, 2.0, "R 0.5, t 2"),
        (0.0, 1.0, "R 0 (no band), t 1"),
        (1.0, 0.5, "R 1 = F (hard edge), t 0.5"),
    ];
    let series = shapes
        .iter()
        .map(|&(radius, tightness, label)| {
            let light = DCylinderLight::new(DVec3::ZERO, DVec3::Z, radius, 1.0, tightness)?;
            let curve = sample(X_MAX, Y_MAX, |rho| {
                light.intensity(DVec3::new(rho, 0.0, 1.0))
            });
            Ok((label.to_string(), curve))
        })
        .collect::<Result<_, spotlight::Error>>()?;
    Ok(Curves {
        title: "Cylinder lights, falloff F = 1: radius R, tightness t",
        x_desc: "distance from the axis (scene units)",
        x_max: X_MAX,
        x_labels: 9,
        x_decimals: 1,
        y_max: Y_MAX,
        legend: (1.04, 0.8),
        series,
    })
}

/// The fade factor of point lights at the origin, at distance `D`.
fn fade_curves() -> Result<Curves<'static>, spotlight::Error> {
    const X_MAX: f64 = 4.0;
    const FADE_Y_MAX: f64 = 2.1;
    let fades = [
        (
            1.0,
            1.0,
            FadeRule::PovRay38,
            "fade_distance 1, power 1 (3.7 and 3.8)",
        ),
        (
            1.0,
            2.0,
            FadeRule::PovRay38,
            "fade_distance 1, power 2 (3.7 and 3.8)",
        ),
        (
            1.0,
            4.0,
            FadeRule::PovRay38,
            "fade_distance 1, power 4 (3.7 and 3.8)",
        ),
        (
            0.0,
            2.0,
            FadeRule::PovRay38,
            "fade_distance 0, power 2, 3.8: D^(−2)",
        ),
        (
            0.0,
            2.0,
            FadeRule::PovRay37,
            "fade_distance 0, power 2, 3.7: no fade",
        ),
    ];
    let series = fades
        .iter()
        .map(|&(distance, power, rule, label)| {
            let light = DPointLight::builder(DVec3::ZERO)
                .fade(distance, power)
                .fade_rule(rule)
                .build()?;
            let curve = sample(X_MAX, FADE_Y_MAX, |d| {
                light.intensity(DVec3::new(d, 0.0, 0.0))
            });
            Ok((label.to_string(), curve))
        })
        .collect::<Result<_, spotlight::Error>>()?;
    Ok(Curves {
        title: "Distance fade: 2 at the light, 1 at fade_distance",
        x_desc: "distance from the light (scene units)",
        x_max: X_MAX,
        x_labels: 9,
        x_decimals: 1,
        y_max: FADE_Y_MAX,
        legend: (1.75, 2.0),
        series,
    })
}

/// Renders the oblique spot on the floor (`examples/common/floor.rs`) and
/// writes it as an 8-bit RGB PNG at `path`.
fn render(path: &Path) -> Result<(), Box<dyn Error>> {
    let floor = floor::Floor::new()?;
    floor::write_png(path, &floor.cpu_values()?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let out_dir = output::out_dir()?;
    for figure in figures()? {
        let path = out_dir.join(figure.file);
        plot(&figure, &path)?;
        println!("{}", path.display());
    }
    for (file, curves) in [
        ("fig6_cylinder_profiles.svg", cylinder_profiles()?),
        ("fig7_fade.svg", fade_curves()?),
    ] {
        let path = out_dir.join(file);
        plot_curves(&curves, &path)?;
        println!("{}", path.display());
    }
    let path = out_dir.join("oblique_spot.png");
    render(&path)?;
    println!("{}", path.display());
    Ok(())
}
