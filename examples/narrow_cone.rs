//! A narrow cone's profile three ways: the crate's `f32` path, the naive
//! cosine-space formula in `f32`, and the exact formula in `f64`.
//!
//! ```text
//! cargo run --release --example narrow_cone [-- OUT_DIR]
//! ```
//!
//! Writes `narrow_cone.svg` into `OUT_DIR` (default `figures/`, created if
//! needed), prints its path and the worst absolute error of each `f32`
//! curve against the `f64` reference.
//!
//! The spotlight has radius 0.001° and falloff 0.002° (tightness 0). In
//! `f32`, `cos 0.001°` and `cos 0.002°` both round to 1, and so does the
//! cosine of every angle below about 0.02°: the naive formula (normalise,
//! dot, smoothstep between the cosines) sees a light whose radius and
//! falloff are both 0°, and whose points are all on the axis until the
//! cosine finally drops below 1. It draws full light out to 0.02°, ten times
//! the falloff, and then nothing. The crate works in the versine
//! `1 − cos θ`, taken from `|d × a|²` without cancellation, and follows the
//! exact curve.
//!
//! Left panel: the cone itself, linear in the angle. Right panel: the same
//! curves on a logarithmic angle axis out to 0.05°, where the naive curve
//! finally cuts off (flickering once more where the rounded normalisation
//! brings the cosine back to 1).

#[path = "common/output.rs"]
mod output;

use std::error::Error;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;
use spotlight::glam::Vec3;
use spotlight::SpotLight;

/// The cone, in degrees.
const RADIUS: f32 = 0.001;
const FALLOFF: f32 = 0.002;

/// The left panel's angle range (degrees): the cone and as much again.
const LINEAR_MAX: f64 = 0.004;
/// The right panel's angle range (degrees), logarithmic: from a tenth of
/// the radius to past the angle where `f32` cosines leave 1.
const LOG_RANGE: (f64, f64) = (1e-4, 0.05);

/// Samples per panel: far more than the panel's 560-pixel width, so the
/// naive curve's jump shows where it is.
const SAMPLES: usize = 2000;
/// Every this many samples, a reference marker.
const MARKER_EVERY: usize = 50;

/// Plot size in pixels (two panels side by side).
const PLOT_SIZE: (u32, u32) = (1200, 520);

/// The colours of the crate's and the naive curve (Tableau 10) and of the
/// reference markers.
const CRATE_COLOUR: RGBColor = RGBColor(31, 119, 180);
const NAIVE_COLOUR: RGBColor = RGBColor(255, 127, 14);
const REFERENCE_COLOUR: RGBColor = BLACK;

/// The point at `degrees` from +z in the xz plane, at distance 1, as `f32`
/// (where its z, `cos θ`, is 1 for every angle here), and the exact angle
/// of that `f32` point in degrees, which every curve is plotted against.
fn point_at(degrees: f64) -> (Vec3, f64) {
    let (sin, cos) = degrees.to_radians().sin_cos();
    let p = Vec3::new(sin as f32, 0.0, cos as f32);
    let exact = f64::from(p.x).atan2(f64::from(p.z)).to_degrees();
    (p, exact)
}

/// POV-Ray's formula as a renderer would write it, in `f32`: normalise the
/// offset, dot it with the axis, smoothstep between the cosines of the
/// falloff and the radius.
fn naive_f32(p: Vec3) -> f32 {
    let cos_radius = RADIUS.to_radians().cos();
    let cos_falloff = FALLOFF.to_radians().cos();
    let c = p.normalize().dot(Vec3::Z);
    if c <= 0.0 {
        return 0.0;
    }
    if cos_radius > 0.0 && c < cos_radius {
        if c < cos_falloff {
            return 0.0;
        }
        let s = (c - cos_falloff) / (cos_radius - cos_falloff);
        return s * s * (3.0 - 2.0 * s);
    }
    1.0
}

/// The exact attenuation at `degrees` (tightness 0), in `f64`, in versine
/// form: `v = 2 sin²(θ/2)` keeps its precision however small θ is.
fn reference_f64(degrees: f64) -> f64 {
    let versine = |deg: f64| 2.0 * (deg.to_radians() * 0.5).sin().powi(2);
    let (v, v_radius, v_falloff) = (
        versine(degrees),
        versine(f64::from(RADIUS)),
        versine(f64::from(FALLOFF)),
    );
    if v <= v_radius {
        1.0
    } else if v >= v_falloff {
        0.0
    } else {
        let s = (v_falloff - v) / (v_falloff - v_radius);
        s * s * (3.0 - 2.0 * s)
    }
}

/// One sample: the exact angle (degrees) and the three values.
struct Sample {
    degrees: f64,
    ours: f64,
    naive: f64,
    reference: f64,
}

fn samples(angles: impl Iterator<Item = f64>, light: &SpotLight) -> Vec<Sample> {
    angles
        .map(|deg| {
            let (p, degrees) = point_at(deg);
            Sample {
                degrees,
                ours: f64::from(light.intensity(p)),
                naive: f64::from(naive_f32(p)),
                reference: reference_f64(degrees),
            }
        })
        .collect()
}

/// Draws the three curves of `samples` into `area`, with the legend's top
/// left corner at `legend` if given (plot coordinates: a place the curves
/// leave empty).
fn panel<X>(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    caption: &str,
    x_range: X,
    legend: Option<(f64, f64)>,
    samples: &[Sample],
) -> Result<(), Box<dyn Error>>
where
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 22))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(64)
        .build_cartesian_2d(x_range, -0.02..1.08)?;
    chart
        .configure_mesh()
        .x_desc("angle from the axis (degrees)")
        .y_desc("intensity multiplier")
        .axis_desc_style(("sans-serif", 18))
        .label_style(("sans-serif", 14))
        .light_line_style(TRANSPARENT)
        .draw()?;

    let naive = NAIVE_COLOUR.stroke_width(2);
    chart
        .draw_series(LineSeries::new(
            samples.iter().map(|s| (s.degrees, s.naive)),
            naive,
        ))?
        .label("naive f32 (cosine space)")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], naive));
    let ours = CRATE_COLOUR.stroke_width(3);
    chart
        .draw_series(LineSeries::new(
            samples.iter().map(|s| (s.degrees, s.ours)),
            ours,
        ))?
        .label("spotlight f32 (SpotLight::intensity)")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], ours));
    chart
        .draw_series(
            samples
                .iter()
                .step_by(MARKER_EVERY)
                .map(|s| Circle::new((s.degrees, s.reference), 3, REFERENCE_COLOUR.filled())),
        )?
        .label("f64 reference (exact formula)")
        .legend(|(x, y)| Circle::new((x + 12, y), 3, REFERENCE_COLOUR.filled()));
    let Some(legend) = legend else {
        return Ok(());
    };
    // The legend's position is in pixels from the plotting area's corner.
    let plot = chart.plotting_area();
    let (corner, base) = (plot.map_coordinate(&legend), plot.get_base_pixel());
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::Coordinate(
            corner.0 - base.0,
            corner.1 - base.1,
        ))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn Error>> {
    let out_dir = output::out_dir()?;
    let path = out_dir.join("narrow_cone.svg");

    let light = SpotLight::new(Vec3::ZERO, Vec3::Z, RADIUS, FALLOFF, 0.0)?;
    let linear = samples(
        (0..=SAMPLES).map(|i| LINEAR_MAX * i as f64 / SAMPLES as f64),
        &light,
    );
    let (lo, hi) = LOG_RANGE;
    let log = samples(
        (0..=SAMPLES).map(|i| lo * (hi / lo).powf(i as f64 / SAMPLES as f64)),
        &light,
    );

    let root = SVGBackend::new(&path, PLOT_SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(PLOT_SIZE.0 / 2);
    panel(
        &left,
        "Radius 0.001°, falloff 0.002°: the cone",
        0.0..LINEAR_MAX,
        Some((0.0021, 0.75)),
        &linear,
    )?;
    panel(
        &right,
        "The same, log angle axis to 0.05°",
        (lo..hi).log_scale(),
        None,
        &log,
    )?;
    root.present()?;

    let worst = |f: fn(&Sample) -> f64| {
        linear
            .iter()
            .chain(&log)
            .map(|s| (f(s) - s.reference).abs())
            .fold(0.0, f64::max)
    };
    println!("{}", path.display());
    println!(
        "worst |error| against the f64 reference over {} samples: spotlight f32 {:.3e}, naive f32 {:.3e}",
        linear.len() + log.len(),
        worst(|s| s.ours),
        worst(|s| s.naive),
    );
    Ok(())
}
