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

/// The series' key, in the one style of every chart here, at `position`.
fn series_key<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), ChartError> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(draw)
}

/// The colour of a method, the same in every chart: baselines in muted tones, learned
/// methods in strong ones.
fn colour(i: usize, learned: bool) -> RGBColor {
    const BASE: [RGBColor; 3] = [
        RGBColor(120, 120, 120),
        RGBColor(31, 119, 180),
        RGBColor(44, 160, 44),
    ];
    // Distinct for up to seven learned methods (Table I has five).
    const LEARNED: [RGBColor; 7] = [
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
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
fn lines(results: &[MethodScores], group: Group, k: usize) -> ([Vec<Line>; 3], Vec<Key>) {
    let (mut disp, mut yaw, mut speed) = (Vec::new(), Vec::new(), Vec::new());
    let mut keys = Vec::new();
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
        keys.push((r.method.clone(), c));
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
            yaw.push(Line {
                label: format!("{}: K-sample mean", r.method),
                colour: c,
                dashed: false,
                points: at(&s.mean_yaw_rmse_deg),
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
            let v: Vec<f64> = s.yaw_rmse_deg.iter().map(|m| m.mean).collect();
            yaw.push(Line {
                label: r.method.clone(),
                colour: c,
                dashed: false,
                points: at(&v),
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
    ([disp, yaw, speed], keys)
}

/// A method's name and colour in a chart's shared legend.
type Key = (String, RGBColor);

/// The shared legend under a chart's panels: a key per method, flowed into rows of `width`
/// pixels, then `note` (what solid and dashed mean). Returns the height it needs when `area`
/// is `None`, so the caller can size the picture first.
fn legend<DB: DrawingBackend>(
    area: Option<&DrawingArea<DB, plotters::coord::Shift>>,
    width: i32,
    keys: &[Key],
    note: &str,
) -> Result<i32, ChartError>
where
    DB::ErrorType: 'static,
{
    const ROW: i32 = 22;
    let font = ("sans-serif", 14);
    let (mut x, mut y) = (20, 14);
    for (name, c) in keys {
        // DejaVu Sans at 14 px is ~7.5 px per character on average.
        let w = 34 + (7.5 * name.chars().count() as f64) as i32 + 18;
        if x + w > width - 20 && x > 20 {
            (x, y) = (20, y + ROW);
        }
        if let Some(area) = area {
            area.draw(&PathElement::new(
                vec![(x, y), (x + 24, y)],
                c.stroke_width(3),
            ))
            .map_err(draw)?;
            area.draw(&Text::new(
                name.as_str(),
                (x + 32, y - 8),
                font.into_font().color(&BLACK),
            ))
            .map_err(draw)?;
        }
        x += w;
    }
    y += ROW;
    if let Some(area) = area {
        area.draw(&Text::new(
            note,
            (20, y - 8),
            ("sans-serif", 13).into_font().color(&BLACK.mix(0.75)),
        ))
        .map_err(draw)?;
    }
    Ok(y + 14)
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
        if l.dashed {
            chart
                .draw_series(DashedLineSeries::new(pts, 6, 4, style))
                .map_err(draw)?;
        } else {
            chart
                .draw_series(LineSeries::new(pts, style))
                .map_err(draw)?;
        }
    }
    Ok(())
}

/// An SVG of `results`' error in `group` against the horizon: displacement, yaw RMSE and speed
/// RMSE side by side; `k` is the samples a sampler drew. Lines start at (0, 0): the current
/// frame is known.
pub fn horizon_svg(
    results: &[MethodScores],
    group: Group,
    k: usize,
    title: &str,
) -> Result<String, ChartError> {
    let ([disp, yaw, speed], keys) = lines(results, group, k);
    if disp.is_empty() {
        return Err(ChartError::Empty);
    }
    // One legend under the three panels: seven methods' keys inside each panel would cover
    // their lines.
    let note = format!(
        "displacement: solid = minFDE over K = {k} samples (a one-sample method's FDE), \
         dashed = FDE of the K-sample mean; yaw and speed: RMSE of the K-sample mean"
    );
    let (width, plots) = (1500, 440);
    let below = legend::<SVGBackend>(None, width, &keys, &note)?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width as u32, (plots + below) as u32))
            .into_drawing_area();
        root.fill(&WHITE).map_err(draw)?;
        let (top, bottom) = root.split_vertically(plots);
        legend(Some(&bottom), width, &keys, &note)?;
        let root = top.titled(title, ("sans-serif", 20)).map_err(draw)?;
        let areas = root.split_evenly((1, 3));
        panel(&areas[0], "displacement", "m", &disp)?;
        panel(&areas[1], "yaw RMSE", "degrees", &yaw)?;
        panel(&areas[2], "speed RMSE", "m/s", &speed)?;
        root.present().map_err(draw)?;
    }
    Ok(svg)
}

/// An SVG of each map's displacement at the horizon, one row per map (the group after its
/// name) and a marker per method: a sampler's minFDE_K, a deterministic method's FDE.
pub fn per_map_svg(
    maps: &[(String, &str, &[MethodScores])],
    k: usize,
    title: &str,
) -> Result<String, ChartError> {
    // Per method, in the order of the first map: its label, colour and (row, value) points.
    type Markers = (String, RGBColor, Vec<(usize, f64)>);
    let mut methods: Vec<Markers> = Vec::new();
    for (row, (_, _, results)) in maps.iter().enumerate() {
        let (mut base, mut learned) = (0, 0);
        for r in results.iter() {
            let Some(s) = r.groups.get(&Group::All) else {
                continue;
            };
            let c = if r.kind.is_some() {
                learned += 1;
                colour(learned - 1, true)
            } else {
                base += 1;
                colour(base - 1, false)
            };
            let (label, v) = if s.samples > 1 {
                (format!("{}: minFDE, K = {k}", r.method), s.min_fde)
            } else {
                (format!("{}: FDE", r.method), s.mean_fde)
            };
            match methods.iter_mut().find(|m| m.0 == label) {
                Some(m) => m.2.push((row, v)),
                None => methods.push((label, c, vec![(row, v)])),
            }
        }
    }
    if methods.is_empty() {
        return Err(ChartError::Empty);
    }
    let x_max = methods
        .iter()
        .flat_map(|m| m.2.iter().map(|p| p.1))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let names: Vec<String> = maps.iter().map(|(m, g, _)| format!("{m} ({g})")).collect();
    let mut svg = String::new();
    {
        let height = 120 + 34 * maps.len() as u32;
        let root = SVGBackend::with_string(&mut svg, (900, height)).into_drawing_area();
        root.fill(&WHITE).map_err(draw)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(190)
            .build_cartesian_2d(0.0..x_max * 1.08, (0..maps.len()).into_segmented())
            .map_err(draw)?;
        chart
            .configure_mesh()
            .x_desc("displacement at the horizon (m)")
            .y_labels(maps.len())
            .y_label_formatter(&|v| match v {
                SegmentValue::CenterOf(i) => names.get(*i).cloned().unwrap_or_default(),
                _ => String::new(),
            })
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(draw)?;
        for (label, c, points) in &methods {
            let c = *c;
            chart
                .draw_series(
                    points.iter().map(|&(row, v)| {
                        Circle::new((v, SegmentValue::CenterOf(row)), 5, c.filled())
                    }),
                )
                .map_err(draw)?
                .label(label.as_str())
                .legend(move |(x, y)| Circle::new((x + 10, y), 5, c.filled()));
        }
        series_key(&mut chart, SeriesLabelPosition::LowerRight)?;
        root.present().map_err(draw)?;
    }
    Ok(svg)
}

/// An SVG of training runs: each run's mean training loss (solid) and validation loss
/// (dashed) per epoch, the epoch it kept marked.
pub fn training_svg(
    runs: &[(String, &crate::model::TrainingSummary)],
    title: &str,
) -> Result<String, ChartError> {
    let mut lines = Vec::new();
    let mut best = Vec::new();
    for (i, (label, t)) in runs.iter().enumerate() {
        let c = colour(i, true);
        let at = |f: fn(&crate::model::artifact::EpochSummary) -> f64| {
            t.history.iter().map(|e| (e.epoch as f64, f(e))).collect()
        };
        lines.push(Line {
            label: format!("{label}: training"),
            colour: c,
            dashed: false,
            points: at(|e| e.train_loss),
        });
        lines.push(Line {
            label: format!("{label}: validation (dashed)"),
            colour: c,
            dashed: true,
            points: at(|e| e.val_loss),
        });
        if let Some(e) = t.history.iter().find(|e| e.epoch == t.best_epoch) {
            best.push((e.epoch as f64, e.val_loss, c));
        }
    }
    if lines.iter().all(|l| l.points.is_empty()) {
        return Err(ChartError::Empty);
    }
    let x_max = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.0))
        .fold(1.0, f64::max);
    let y_max = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.1))
        .filter(|y| y.is_finite())
        .fold(0.0, f64::max);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 440)).into_drawing_area();
        root.fill(&WHITE).map_err(draw)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.5..x_max + 0.5, 0.0..y_max * 1.08)
            .map_err(draw)?;
        chart
            .configure_mesh()
            .x_desc("epoch")
            .x_labels(x_max as usize)
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("loss (eq. 5: reconstruction + KL)")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(draw)?;
        for l in &lines {
            let style = l.colour.stroke_width(2);
            let c = l.colour;
            let pts = l.points.iter().copied();
            let anno = if l.dashed {
                chart
                    .draw_series(DashedLineSeries::new(pts, 6, 4, style))
                    .map_err(draw)?
            } else {
                chart
                    .draw_series(LineSeries::new(pts, style))
                    .map_err(draw)?
            };
            anno.label(l.label.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
            });
            chart
                .draw_series(l.points.iter().map(|&p| Circle::new(p, 3, c.filled())))
                .map_err(draw)?;
        }
        chart
            .draw_series(
                best.iter()
                    .map(|&(x, y, c)| Circle::new((x, y), 7, c.stroke_width(2))),
            )
            .map_err(draw)?
            .label("the epoch kept (lowest validation loss)")
            .legend(|(x, y)| Circle::new((x + 10, y), 6, BLACK.stroke_width(2)));
        series_key(&mut chart, SeriesLabelPosition::UpperRight)?;
        root.present().map_err(draw)?;
    }
    Ok(svg)
}

/// Training lines drawn at most: longer logs are averaged in runs of consecutive lines.
const RUN_LOG_POINTS: usize = 200;

/// An SVG of one run's log (`training.jsonl`): the training loss as it was logged (averaged
/// down to at most 200 points) and each epoch's validation loss, against the
/// windows trained (the axis stops at 2.5 times the last loss: the first batches' run off the
/// top); the caption gives the run's wall-clock time, all its sittings.
pub fn run_log_svg(
    entries: &[crate::model::runlog::Entry],
    title: &str,
) -> Result<String, ChartError> {
    use crate::model::runlog::Entry;
    let train: Vec<(f64, f64)> = entries
        .iter()
        .filter_map(|e| match e {
            Entry::Train { windows, loss, .. } => Some((*windows as f64, *loss)),
            Entry::Validation { .. } => None,
        })
        .filter(|p| p.1.is_finite())
        .collect();
    let per = train.len().div_ceil(RUN_LOG_POINTS).max(1);
    let train: Vec<(f64, f64)> = train
        .chunks(per)
        .map(|c| {
            let n = c.len() as f64;
            (c[c.len() - 1].0, c.iter().map(|p| p.1).sum::<f64>() / n)
        })
        .collect();
    let val: Vec<(f64, f64)> = entries
        .iter()
        .filter_map(|e| match e {
            Entry::Validation {
                windows, val_loss, ..
            } => Some((*windows as f64, *val_loss)),
            Entry::Train { .. } => None,
        })
        .filter(|p| p.1.is_finite())
        .collect();
    if train.is_empty() && val.is_empty() {
        return Err(ChartError::Empty);
    }
    let seconds = entries
        .iter()
        .map(|e| match e {
            Entry::Train { elapsed_s, .. } | Entry::Validation { elapsed_s, .. } => *elapsed_s,
        })
        .fold(0.0, f64::max);
    let took = match seconds < 3600.0 {
        true => format!("{:.0} min", seconds / 60.0),
        false => format!("{:.1} h", seconds / 3600.0),
    };
    let all = || train.iter().chain(&val);
    let x_max = all().map(|p| p.0).fold(1.0, f64::max);
    // The first batches' loss is ten times the later epochs': the axis stops at 2.5 times the
    // run's last loss (validation, or training without one), and what is above runs off it.
    let last = val.last().or(train.last()).map_or(1.0, |p| p.1);
    let y_max = all()
        .map(|p| p.1)
        .fold(f64::MIN_POSITIVE, f64::max)
        .min(2.5 * last);
    // Millions of windows where a run gets there, thousands below.
    let (unit, scale) = match x_max >= 2e6 {
        true => ("millions", 1e-6),
        false => ("thousands", 1e-3),
    };
    let caption = format!("{title} ({took} of training)");
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 440)).into_drawing_area();
        root.fill(&WHITE).map_err(draw)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 18))
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..x_max * scale * 1.02, 0.0..y_max * 1.05)
            .map_err(draw)?;
        chart
            .configure_mesh()
            .x_desc(format!("windows trained ({unit})"))
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("loss (eq. 5: reconstruction + KL)")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(draw)?;
        let (tc, vc) = (colour(0, true), colour(1, false));
        let at = move |p: &(f64, f64)| (p.0 * scale, p.1);
        chart
            .draw_series(LineSeries::new(train.iter().map(at), tc.stroke_width(2)))
            .map_err(draw)?
            .label("training (as logged)")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], tc.stroke_width(2)));
        chart
            .draw_series(DashedLineSeries::new(
                val.iter().map(at),
                6,
                4,
                vc.stroke_width(2),
            ))
            .map_err(draw)?
            .label("validation (at the end of each epoch)")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], vc.stroke_width(2)));
        chart
            .draw_series(val.iter().map(|p| Circle::new(at(p), 3, vc.filled())))
            .map_err(draw)?;
        series_key(&mut chart, SeriesLabelPosition::UpperRight)?;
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
            ..Scores::default()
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
        // Each text element's content is a line of its own.
        let texts: Vec<&str> = svg.lines().map(str::trim).collect();
        for label in ["held-out maps", "CTRA", "MAIP", "horizon (s)"] {
            assert!(texts.contains(&label), "{label} missing");
        }
        assert!(svg.contains("solid = minFDE over K = 20 samples"));
        // A solid series is one polyline: CTRA (the first baseline's grey) has three, its FDE,
        // yaw and speed, and one key in the shared legend; MAIP's dashed FDE of the mean is
        // drawn as segments, so its red has more than its three solid lines and one key.
        let stroke = |c: &str| svg.matches(&format!("stroke=\"{c}\"")).count();
        assert_eq!(stroke("#787878"), 4);
        assert!(stroke("#D62728") > 4 + 3, "{}", stroke("#D62728"));
        // A group no method was scored in draws nothing.
        assert!(matches!(
            horizon_svg(&results, Group::Stopped, 20, "x"),
            Err(ChartError::Empty)
        ));
    }

    #[test]
    fn a_training_chart_has_both_losses_per_run_and_marks_the_kept_epoch() {
        use crate::model::artifact::{EpochSummary, TrainingSummary};
        let epoch = |epoch, train_loss, val_loss| EpochSummary {
            epoch,
            train_loss,
            val_loss,
            val_recon: val_loss / 2.0,
            val_kl: val_loss / 2.0,
            wall_s: 1.0,
        };
        let t = TrainingSummary {
            command: String::new(),
            preset: "full".into(),
            seed: 1,
            dataset: String::new(),
            train_windows: 1,
            validation_windows: 1,
            batch_size: 1,
            learning_rate: 1e-3,
            epochs_run: 3,
            best_epoch: 2,
            history: vec![epoch(1, 4.0, 3.0), epoch(2, 2.5, 2.7), epoch(3, 2.2, 2.9)],
            wall_s: 3.0,
            samples_per_s: 1.0,
            backend: String::new(),
            convolutions: None,
            stages: None,
            stopped: String::new(),
            init: None,
        };
        let svg = training_svg(&[("maip-family".into(), &t)], "training").unwrap();
        for label in [
            "maip-family: training",
            "maip-family: validation (dashed)",
            "the epoch kept",
            "epoch",
        ] {
            assert!(svg.contains(label), "{label} missing");
        }
        // Three epochs' dots per line, and the ring around the kept epoch (r = 7).
        assert_eq!(svg.matches("r=\"7\"").count(), 1);
        let empty = TrainingSummary {
            history: Vec::new(),
            ..t
        };
        assert!(matches!(
            training_svg(&[("x".into(), &empty)], "x"),
            Err(ChartError::Empty)
        ));
    }

    #[test]
    fn a_per_map_chart_has_a_row_per_map_and_a_marker_per_method() {
        let a = [
            method("CTRA", None, 1, [0.2, 0.9, 2.6]),
            method("MAIP", Some(ModelKind::Maip), 20, [0.1, 0.3, 0.7]),
        ];
        let b = [
            method("CTRA", None, 1, [0.3, 1.0, 3.1]),
            method("MAIP", Some(ModelKind::Maip), 20, [0.2, 0.5, 1.1]),
        ];
        let maps = [
            ("y-junction".to_owned(), "test", &a[..]),
            ("intersection".to_owned(), "train", &b[..]),
        ];
        let svg = per_map_svg(&maps, 20, "per map").unwrap();
        for label in [
            "y-junction (test)",
            "intersection (train)",
            "CTRA: FDE",
            "MAIP: minFDE, K = 20",
        ] {
            assert!(svg.contains(label), "{label} missing");
        }
        // Two maps' markers and one legend key per method.
        assert_eq!(svg.matches("fill=\"#787878\"").count(), 3);
        assert_eq!(svg.matches("fill=\"#D62728\"").count(), 3);
    }

    #[test]
    fn a_run_log_chart_has_both_losses_and_the_runs_hours() {
        use crate::model::runlog::Entry;
        let mut log: Vec<Entry> = (1..=1000)
            .map(|step| Entry::Train {
                epoch: 1 + step / 500,
                step,
                windows: step * 64,
                loss: 10.0 / step as f64,
                windows_per_s: 3000.0,
                elapsed_s: step as f64 * 7.2,
            })
            .collect();
        for epoch in [1, 2] {
            log.push(Entry::Validation {
                epoch,
                step: epoch * 500,
                windows: epoch * 500 * 64,
                train_loss: 1.0,
                val_loss: 1.5 / epoch as f64,
                val_recon: 1.0,
                val_kl: 0.1,
                elapsed_s: epoch as f64 * 3600.0,
            });
        }
        let svg = run_log_svg(&log, "a run").unwrap();
        let texts: Vec<&str> = svg.lines().map(str::trim).collect();
        for label in [
            "a run (2.0 h of training)",
            "training (as logged)",
            "validation (at the end of each epoch)",
            "windows trained (thousands)",
        ] {
            assert!(texts.contains(&label), "{label} missing");
        }
        // 1000 lines averaged down to 200 points: one polyline of 200 points.
        let line = svg
            .lines()
            .find(|l| l.contains("<polyline") && l.contains("#D62728"))
            .unwrap();
        let points = line.split("points=\"").nth(1).unwrap();
        let points = points.split('"').next().unwrap();
        assert_eq!(points.split_whitespace().count(), 200, "{points}");
        assert!(matches!(run_log_svg(&[], "x"), Err(ChartError::Empty)));
    }
}
