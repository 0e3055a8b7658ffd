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

/// What the x axis is: the offered rate of open-loop runs, or the requests in flight of
/// closed-loop ones.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Load {
    Rate,
    Concurrency,
}

impl Load {
    fn of(self, r: &Report) -> Option<f64> {
        match (self, r.config.mode) {
            (Self::Rate, Mode::Open { rate }) => Some(rate),
            (Self::Concurrency, Mode::Closed { concurrency }) => Some(concurrency as f64),
            _ => None,
        }
    }

    fn label(self) -> &'static str {
        match self {
            Self::Rate => "offered rate (requests/s)",
            Self::Concurrency => "requests in flight",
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
    let latency_max = all().map(|p| p.2).fold(0.0, f64::max) * 1.1;
    let throughput_max = all().map(|p| p.3).fold(0.0, f64::max) * 1.1;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(draw)?;
        let root = root.titled(title, ("sans-serif", 20)).map_err(draw)?;
        let (left, right) = root.split_horizontally(500);
        let panels: [(&DrawingArea<_, _>, &str, &str, f64); 2] = [
            (&left, "latency (p50 dashed, p99 solid)", "ms", latency_max),
            (&right, "throughput", "vehicles/s", throughput_max),
        ];
        for (i, (area, caption, unit, y_max)) in panels.into_iter().enumerate() {
            let mut chart = ChartBuilder::on(area)
                .caption(caption, ("sans-serif", 16))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(56)
                .build_cartesian_2d(0.0..x_max, 0.0..y_max.max(1e-9))
                .map_err(draw)?;
            chart
                .configure_mesh()
                .x_desc(load.label())
                .y_desc(unit)
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(draw)?;
            for (k, (label, p)) in points.iter().enumerate() {
                let c = COLOURS[k % COLOURS.len()];
                let style = c.stroke_width(2);
                let marks = |y: fn(&(f64, f64, f64, f64)) -> f64| {
                    p.iter()
                        .map(move |q| Circle::new((q.0, y(q)), 3, c.filled()))
                };
                if i == 0 {
                    chart
                        .draw_series(DashedLineSeries::new(
                            p.iter().map(|q| (q.0, q.1)),
                            6,
                            4,
                            style,
                        ))
                        .map_err(draw)?;
                    chart.draw_series(marks(|q| q.1)).map_err(draw)?;
                    chart
                        .draw_series(LineSeries::new(p.iter().map(|q| (q.0, q.2)), style))
                        .map_err(draw)?
                        .label(label.to_string())
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                        });
                    chart.draw_series(marks(|q| q.2)).map_err(draw)?;
                } else {
                    chart
                        .draw_series(LineSeries::new(p.iter().map(|q| (q.0, q.3)), style))
                        .map_err(draw)?
                        .label(label.to_string())
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                        });
                    chart.draw_series(marks(|q| q.3)).map_err(draw)?;
                }
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.3))
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(draw)?;
        }
        root.present().map_err(draw)?;
    }
    Ok(svg)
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
            latency_svg(&[grpc], Load::Concurrency, "x"),
            Err(ChartError::Empty(..))
        ));
    }
}
