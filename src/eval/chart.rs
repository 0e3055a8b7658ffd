//! Charts of the scores (plotters, SVG): a method's error against the horizon.
//!
//! SVG keeps the text as text (the viewer renders it), so no font is bundled or rasterised,
//! and the charts diff as text when the figures move.

use plotters::prelude::*;

use super::{Group, MethodScores};
use crate::scene::DT;

#[derive(Debug, thiserror::Error)]
pub enum ChartError {
    #[error("drawing the chart: {0}")]
    Draw(String),
    #[error("no scores to chart")]
    Empty,
}

fn draw<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> ChartError {
    ChartError::Draw(e.to_string())
}

/// The colour of a method, the same in every chart: baselines in muted tones, learned
/// methods in strong ones.
fn colour(i: usize, learned: bool) -> RGBColor {
    const BASE: [RGBColor; 3] = [
        RGBColor(120, 120, 120),
        RGBColor(31, 119, 180),
        RGBColor(44, 160, 44),
    ];
    const LEARNED: [RGBColor; 3] = [
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
    ];
    if learned {
        LEARNED[i % LEARNED.len()]
    } else {
        BASE[i % BASE.len()]
    }
}

/// One line of a panel: its label, its colour, dashed or not, (seconds, value) points.
struct Line {
    label: String,
    colour: RGBColor,
    dashed: bool,
    points: Vec<(f64, f64)>,
}

fn seconds(step: usize) -> f64 {
    (step + 1) as f64 * DT
}

/// The lines of both panels for `results` in `group`: displacement (a sampler's minFDE_K and
/// the FDE of its K-sample mean; a deterministic method's FDE) and speed RMSE (a sampler's
/// K-sample mean; a deterministic method's only sample), each at every horizon step.
fn lines(results: &[MethodScores], group: Group, k: usize) -> (Vec<Line>, Vec<Line>) {
    let (mut disp, mut speed) = (Vec::new(), Vec::new());
    let (mut base, mut learned) = (0, 0);
    for r in results {
        let Some(s) = r.groups.get(&group) else {
            continue;
        };
        let sampler = s.samples > 1;
        let c = if r.kind.is_some() {
            learned += 1;
            colour(learned - 1, true)
        } else {
            base += 1;
            colour(base - 1, false)
        };
        let at = |v: &[f64]| -> Vec<(f64, f64)> {
            v.iter()
                .enumerate()
                .map(|(i, &y)| (seconds(i), y))
                .collect()
        };
        if sampler {
            disp.push(Line {
                label: format!("{}: minFDE, K = {k}", r.method),
                colour: c,
                dashed: false,
                points: at(&s.min_fde_at),
            });
            disp.push(Line {
                label: format!("{}: FDE of the K-sample mean (dashed)", r.method),
                colour: c,
                dashed: true,
                points: at(&s.mean_fde_at),
            });
            speed.push(Line {
                label: format!("{}: K-sample mean", r.method),
                colour: c,
                dashed: false,
                points: at(&s.mean_speed_rmse),
            });
        } else {
            disp.push(Line {
                label: format!("{}: FDE", r.method),
                colour: c,
                dashed: false,
                points: at(&s.mean_fde_at),
            });
            let v: Vec<f64> = s.speed_rmse.iter().map(|m| m.mean).collect();
            speed.push(Line {
                label: r.method.clone(),
                colour: c,
                dashed: false,
                points: at(&v),
            });
        }
    }
    (disp, speed)
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    y_desc: &str,
    lines: &[Line],
) -> Result<(), ChartError>
where
    DB::ErrorType: 'static,
{
    let x_max = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.0))
        .fold(0.0, f64::max);
    let y_max = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.1))
        .filter(|y| y.is_finite())
        .fold(0.0, f64::max);
    if x_max <= 0.0 {
        return Err(ChartError::Empty);
    }
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max * 1.05)
        .map_err(draw)?;
    chart
        .configure_mesh()
        .x_desc("horizon (s)")
        .y_desc(y_desc)
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(draw)?;
    for l in lines {
        let style = l.colour.stroke_width(2);
        let pts = std::iter::once((0.0, 0.0)).chain(l.points.iter().copied());
        let c = l.colour;
        let anno = if l.dashed {
            chart
                .draw_series(DashedLineSeries::new(pts, 6, 4, style))
                .map_err(draw)?
        } else {
            chart
                .draw_series(LineSeries::new(pts, style))
                .map_err(draw)?
        };
        anno.label(l.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(draw)?;
    Ok(())
}

/// An SVG of `results`' error in `group` against the horizon: displacement on the left, speed
/// RMSE on the right; `k` is the samples a sampler drew. Lines start at (0, 0): the current
/// frame is known.
pub fn horizon_svg(
    results: &[MethodScores],
    group: Group,
    k: usize,
    title: &str,
) -> Result<String, ChartError> {
    let (disp, speed) = lines(results, group, k);
    if disp.is_empty() {
        return Err(ChartError::Empty);
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(draw)?;
        let root = root.titled(title, ("sans-serif", 20)).map_err(draw)?;
        let (left, right) = root.split_horizontally(500);
        panel(&left, "displacement", "m", &disp)?;
        panel(&right, "speed RMSE", "m/s", &speed)?;
        root.present().map_err(draw)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::metrics::{MeanStd, Scores};
    use crate::model::ModelKind;

    fn method(name: &str, kind: Option<ModelKind>, samples: usize, fde: [f64; 3]) -> MethodScores {
        let s = Scores {
            windows: 10,
            samples,
            yaw_rmse_deg: vec![
                MeanStd {
                    mean: 1.0,
                    std: None
                };
                3
            ],
            speed_rmse: fde
                .map(|v| MeanStd {
                    mean: v / 2.0,
                    std: None,
                })
                .to_vec(),
            min_ade: fde[2] / 2.0,
            min_fde: fde[2],
            miss_rate: 0.0,
            mean_ade: fde[2] / 2.0,
            mean_fde: fde[2],
            mean_yaw_rmse_deg: vec![1.0; 3],
            mean_speed_rmse: fde.map(|v| v / 3.0).to_vec(),
            spread_yaw_deg: vec![0.0; 3],
            spread_speed: vec![0.0; 3],
            kde_nll: None,
            min_fde_at: fde.to_vec(),
            mean_fde_at: fde.map(|v| v * 2.0).to_vec(),
        };
        MethodScores {
            method: name.into(),
            kind,
            groups: [(Group::All, s)].into(),
            multimodality: Default::default(),
        }
    }

    #[test]
    fn a_chart_has_a_line_per_method_and_metric_labelled() {
        let results = [
            method("CTRA", None, 1, [0.2, 0.9, 2.6]),
            method("MAIP", Some(ModelKind::Maip), 20, [0.1, 0.3, 0.7]),
        ];
        let svg = horizon_svg(&results, Group::All, 20, "held-out maps").unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..60.min(svg.len())]);
        for label in [
            "held-out maps",
            "CTRA: FDE",
            "MAIP: minFDE, K = 20",
            "MAIP: FDE of the K-sample mean (dashed)",
            "MAIP: K-sample mean",
            "horizon (s)",
        ] {
            assert!(svg.contains(label), "{label} missing");
        }
        // A solid series is one polyline and its legend key another: CTRA (the first
        // baseline's grey) has two, its FDE and its speed; MAIP's dashed FDE of the mean is
        // drawn as segments, so its red has more than its two solid lines and three keys.
        let stroke = |c: &str| svg.matches(&format!("stroke=\"{c}\"")).count();
        assert_eq!(stroke("#787878"), 4);
        assert!(stroke("#D62728") > 5 + 5, "{}", stroke("#D62728"));
        // A group no method was scored in draws nothing.
        assert!(matches!(
            horizon_svg(&results, Group::Stopped, 20, "x"),
            Err(ChartError::Empty)
        ));
    }
}
