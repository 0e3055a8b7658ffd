//! Charts of load runs (plotters, SVG): the client-side latency (p50 dashed, p99 solid) and
//! the vehicles predicted per second against the offered load, one line per series — a
//! transport, or a server configuration such as batching on and off. `maip-load chart` draws
//! them from the runs' JSON reports; `scripts/performance.sh` calls it.

use plotters::prelude::*;

use super::{Mode, Report};

#[derive(Debug, thiserror::Error)]
pub enum ChartError {
    #[error("drawing the chart: {0}")]
    Draw(String),
    #[error("series {0:?} has no run of the chart's kind of load ({1})")]
    Empty(String, &'static str),
}

fn draw<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> ChartError {
    ChartError::Draw(e.to_string())
}

/// What the x axis is: the offered rate of open-loop runs, the requests in flight of
/// closed-loop ones, or the vehicles of a run's scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Load {
    Rate,
    Concurrency,
    /// The vehicles of a scene: each run's mean over the scenes it sent, whatever its loop
    /// (a sweep of `--vehicles` at one request in flight draws latency against scene size).
    Vehicles,
}

impl Load {
    fn of(self, r: &Report) -> Option<f64> {
        match (self, r.config.mode) {
            (Self::Rate, Mode::Open { rate }) => Some(rate),
            (Self::Concurrency, Mode::Closed { concurrency }) => Some(concurrency as f64),
            (Self::Vehicles, _) => Some(r.config.vehicles_per_scene),
            _ => None,
        }
    }

    fn label(self) -> &'static str {
        match self {
            Self::Rate => "offered rate (requests/s)",
            Self::Concurrency => "requests in flight",
            Self::Vehicles => "vehicles per scene",
        }
    }
}

/// One line of each panel: a label and its runs (any order; sorted by load when drawn).
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub runs: Vec<Report>,
}

const COLOURS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// The two panels (latency, throughput) of `series` against `load`, as an SVG document.
pub fn latency_svg(series: &[Series], load: Load, title: &str) -> Result<String, ChartError> {
    // Per series: (load, p50, p99, vehicles/s), by load.
    type Points<'a> = (&'a str, Vec<(f64, f64, f64, f64)>);
    let mut points: Vec<Points<'_>> = Vec::new();
    for s in series {
        let mut p: Vec<_> = s
            .runs
            .iter()
            .filter_map(|r| {
                load.of(r)
                    .map(|x| (x, r.latency_ms.p50, r.latency_ms.p99, r.vehicles_per_s))
            })
            .collect();
        if p.is_empty() {
            return Err(ChartError::Empty(s.label.clone(), load.label()));
        }
        p.sort_by(|a, b| a.0.total_cmp(&b.0));
        points.push((&s.label, p));
    }
    let all = || points.iter().flat_map(|(_, p)| p.iter());
    let x_max = all().map(|p| p.0).fold(0.0, f64::max) * 1.05;
    // Latency on a log axis: a saturated transport's seconds would flatten the others'
    // milliseconds on a linear one.
    let latency_min = all().map(|p| p.1).fold(f64::INFINITY, f64::min).max(1e-3) * 0.8;
    let latency_max = (all().map(|p| p.2).fold(0.0, f64::max) * 1.25).max(latency_min * 10.0);
    let throughput_max = all().map(|p| p.3).fold(0.0, f64::max) * 1.1;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(draw)?;
        let root = root.titled(title, ("sans-serif", 20)).map_err(draw)?;
        let (left, right) = root.split_horizontally(500);

        let mut chart = ChartBuilder::on(&left)
            .caption(
                "latency (p50 dashed, p99 solid; log axis)",
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..x_max, (latency_min..latency_max).log_scale())
            .map_err(draw)?;
        chart
            .configure_mesh()
            .x_desc(load.label())
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("ms")
            .y_label_formatter(&|y| format!("{y}"))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(draw)?;
        for (k, (label, p)) in points.iter().enumerate() {
            let c = COLOURS[k % COLOURS.len()];
            let p50 = p.iter().map(|q| (q.0, q.1));
            chart
                .draw_series(DashedLineSeries::new(p50.clone(), 6, 4, c.stroke_width(2)))
                .map_err(draw)?;
            chart.draw_series(marks(p50, c)).map_err(draw)?;
            let p99 = p.iter().map(|q| (q.0, q.2));
            line(
                chart.draw_series(LineSeries::new(p99.clone(), c.stroke_width(2))),
                label,
                c,
            )?;
            chart.draw_series(marks(p99, c)).map_err(draw)?;
        }
        legend(&mut chart)?;

        let mut chart = ChartBuilder::on(&right)
            .caption("throughput", ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..x_max, 0.0..throughput_max.max(1e-9))
            .map_err(draw)?;
        chart
            .configure_mesh()
            .x_desc(load.label())
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("vehicles/s")
            .y_label_formatter(&|y| format!("{y:.0}"))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(draw)?;
        for (k, (label, p)) in points.iter().enumerate() {
            let c = COLOURS[k % COLOURS.len()];
            let vehicles = p.iter().map(|q| (q.0, q.3));
            line(
                chart.draw_series(LineSeries::new(vehicles.clone(), c.stroke_width(2))),
                label,
                c,
            )?;
            chart.draw_series(marks(vehicles, c)).map_err(draw)?;
        }
        legend(&mut chart)?;
        root.present().map_err(draw)?;
    }
    Ok(svg)
}

/// A dot at each measured point.
fn marks<I: Iterator<Item = (f64, f64)>>(
    points: I,
    c: RGBColor,
) -> impl Iterator<Item = Circle<(f64, f64), i32>> {
    points.map(move |q| Circle::new(q, 3, c.filled()))
}

/// Names a series drawn as a line, with a key of its colour.
fn line<'a, DB: DrawingBackend + 'a, E: std::error::Error + Send + Sync>(
    drawn: Result<&mut plotters::chart::SeriesAnno<'a, DB>, DrawingAreaErrorKind<E>>,
    label: &str,
    c: RGBColor,
) -> Result<(), ChartError> {
    drawn
        .map_err(draw)?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    Ok(())
}

/// The series' names in the upper left of a panel.
fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), ChartError> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 13))
        .draw()
        .map_err(draw)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::{Percentiles, RunConfig, Transport};

    fn run(mode: Mode, p50: f64, p99: f64, vehicles_per_s: f64) -> Report {
        Report {
            config: RunConfig {
                addr: "x".into(),
                transport: Transport::Grpc,
                mode,
                duration_s: 1.0,
                warmup_s: 0.0,
                max_requests: None,
                timeout_ms: 1,
                connections: 1,
                retry_hints: true,
                vehicles_per_scene: 6.0,
                samples: 20,
                scenes: 1,
            },
            measured_s: 1.0,
            ok: 1,
            errors: Default::default(),
            error_messages: Default::default(),
            throughput_rps: 1.0,
            vehicles_per_s,
            latency_ms: Percentiles {
                p50,
                p99,
                ..Default::default()
            },
            server_ms: Percentiles::default(),
            error_latency_ms: Percentiles::default(),
        }
    }

    #[test]
    fn a_chart_has_a_line_per_series_and_refuses_runs_of_the_other_kind() {
        let grpc = Series {
            label: "grpc".into(),
            runs: [(40.0, 3.0, 5.0), (10.0, 2.0, 3.0), (80.0, 4.0, 30.0)]
                .map(|(r, a, b)| run(Mode::Open { rate: r }, a, b, r * 6.0))
                .to_vec(),
        };
        let http = Series {
            label: "http".into(),
            runs: vec![run(Mode::Open { rate: 20.0 }, 2.5, 4.0, 120.0)],
        };
        let svg = latency_svg(&[grpc.clone(), http], Load::Rate, "against rate").unwrap();
        for text in [
            "against rate",
            "grpc",
            "http",
            "offered rate (requests/s)",
            "vehicles/s",
        ] {
            assert!(svg.contains(text), "{text}");
        }
        // Each series' colour strokes its p99 line in the latency panel, its throughput line
        // and two legend keys; the dashed p50 adds segments.
        let strokes = |c: &str| svg.matches(&format!("stroke=\"{c}\"")).count();
        assert!(strokes("#1F77B4") > 4, "{}", strokes("#1F77B4"));
        assert!(strokes("#D62728") >= 4, "{}", strokes("#D62728"));
        // The JSON a run writes reads back as the report it was.
        let json = serde_json::to_string(&grpc.runs[0]).unwrap();
        let back: Report = serde_json::from_str(&json).unwrap();
        assert_eq!(back, grpc.runs[0]);
        // Closed-loop axes need closed-loop runs.
        assert!(matches!(
            latency_svg(std::slice::from_ref(&grpc), Load::Concurrency, "x"),
            Err(ChartError::Empty(..))
        ));
        // Any run has its scenes' vehicles: 6 a request in these.
        let svg = latency_svg(&[grpc], Load::Vehicles, "x").unwrap();
        assert!(svg.contains("vehicles per scene"));
    }
}
