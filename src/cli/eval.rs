// A subcommand whose report goes to stdout when no --out is given.
#![allow(clippy::print_stdout)]
use std::path::PathBuf;

use anyhow::Context;
use maip::baselines::idm::IdmParams;
use maip::dataset::Manifest;
use maip::dataset::situations::Classifier;
use maip::eval::{EvalSettings, Group, Method, MethodScores, evaluate, report};
use maip::infer::Draws;
use maip::model::Artifact;
use maip::scenario::Split;

/// `--noise`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Noise {
    None,
    Tracker,
}

impl Noise {
    fn tracker(self) -> Option<maip::dataset::tracker::TrackerNoise> {
        (self == Self::Tracker).then_some(maip::dataset::tracker::TrackerNoise::TRACKER)
    }
}

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Data set directory (IDM's desired speed is fitted on its training split).
    #[arg(long, default_value = "data/default")]
    data: PathBuf,
    /// The split evaluated: the held-out test split for the report, the validation split for
    /// choosing hyperparameters without looking at the test split.
    #[arg(long, value_enum, default_value = "test")]
    split: Split,
    /// The scenario directory of a one-map data set; by default the one it was built from
    /// (`scenarios/<its map>` where that is gone). Another map's is refused.
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Trained model directories, each evaluated with K samples.
    #[arg(long = "model")]
    models: Vec<PathBuf>,
    /// Deterministic model directories evaluated together as one ensemble (its members are
    /// the samples).
    #[arg(long = "ensemble-member")]
    ensemble: Vec<PathBuf>,
    /// K: samples per vehicle.
    #[arg(long, default_value_t = 20)]
    k: usize,
    /// Frames scored ahead, T_p (5 Hz; at most the models' horizon and the data set's windows).
    #[arg(long, default_value_t = maip::dataset::WindowSpec::DEFAULT.future)]
    horizon: usize,
    /// Rotate the map and its scenes (each map of a family with its own) by this many degrees
    /// about its junction before scoring (allocentric inputs are not rotation-invariant: this
    /// measures how much that costs).
    #[arg(long, default_value_t = 0.0)]
    rotate_deg: f64,
    /// Evaluate every n-th test frame.
    #[arg(long, default_value_t = 1)]
    frame_stride: usize,
    #[arg(long, default_value_t = 9001)]
    seed: u64,
    /// How each vehicle's K latent draws are made: a quasi-random set, as the service draws
    /// them, or independently.
    #[arg(long, value_enum, default_value_t = Draws::Quasi)]
    latent_draws: Draws,
    /// The input history every method sees: as recorded, or as a tracker reports it (σ 0.3 m
    /// position, 2° yaw, 0.3 m/s speed, 0.5 m/s² acceleration, 2 % of frames dropped, 5 % of
    /// tracks late; src/dataset/tracker.rs). The recorded future is scored either way.
    #[arg(long, value_enum, default_value_t = Noise::None)]
    noise: Noise,
    /// A family data set: score only the maps of these groups (comma-separated: train,
    /// validation, test); by default every group the split has.
    #[arg(long, value_enum, value_delimiter = ',')]
    groups: Vec<maip::dataset::MapGroup>,
    /// Also write the scores as JSON here (for a family: per map and per map group, and the
    /// bars' verdicts).
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write the whole report (how it was made, every table, the bar's verdict) as a Markdown
    /// document here, e.g. docs/results.md, instead of printing the tables.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Pictures the document links to (paths relative to it), e.g. `maip render --model` output.
    #[arg(long = "figure")]
    figures: Vec<PathBuf>,
    /// Also draw every method's error against the horizon as SVG here (`--out`'s document
    /// links it). With `--data` a family: one per map group, with the group's name before the
    /// extension (`docs/img/family-horizon.svg` → `family-horizon-test.svg`,
    /// `family-horizon-train.svg`), and the per-map chart as `family-horizon-maps.svg`.
    #[arg(long)]
    chart: Option<PathBuf>,
}

#[allow(deprecated)] // NdArray is the service's CPU backend
fn device() -> burn::tensor::Device {
    burn::tensor::Device::ndarray()
}

pub fn run(a: Args) -> anyhow::Result<()> {
    if maip::dataset::FamilyManifest::exists(&a.data) {
        return run_family(&a);
    }
    let manifest = Manifest::read(&a.data)?;
    let scenario = super::data_map::scenario_in(&manifest, &a.data, a.scenario.as_deref())?;
    let mut test = manifest.load_split(&a.data, a.split)?;
    let motion = (a.rotate_deg != 0.0)
        .then(|| -> anyhow::Result<maip::map::Motion> {
            let net = maip::map::Net::from_file(&scenario.net)?;
            maip::map::Motion::about_junction(&net, &scenario.junction, a.rotate_deg.to_radians())
                .with_context(|| format!("the net has no junction {}", scenario.junction))
        })
        .transpose()?;
    if let Some(m) = motion {
        for e in &mut test {
            m.frames(&mut e.frames);
        }
    }
    let train_frames: Vec<_> = manifest
        .load_split(&a.data, Split::Train)?
        .into_iter()
        .flat_map(|e| e.frames)
        .collect();
    let idm = IdmParams::default().fit_desired_speed(&train_frames);
    drop(train_frames);
    let load = |p: &PathBuf| {
        Artifact::load(p, &device()).with_context(|| format!("loading {}", p.display()))
    };
    // Each method with the artifact directories it came from.
    let mut methods = vec![
        Method::ConstantVelocity,
        Method::Ctra,
        Method::CtraFitted,
        Method::Idm(idm),
    ];
    let mut sources: Vec<Vec<PathBuf>> = vec![Vec::new(); methods.len()];
    for p in &a.models {
        methods.push(Method::Model(Box::new(load(p)?)));
        sources.push(vec![p.clone()]);
    }
    if !a.ensemble.is_empty() {
        methods.push(Method::Ensemble(
            a.ensemble.iter().map(load).collect::<Result<_, _>>()?,
        ));
        sources.push(a.ensemble.clone());
    }
    check_horizons(&methods, a.horizon)?;
    let mut layouts = std::collections::BTreeMap::new();
    let (net, groups, _) = maip::map::load_moved(&scenario, maip::map::DEFAULT_RESOLUTION, motion)?;
    let classifier = Classifier::new(&net, &scenario.junction, groups);
    let settings = EvalSettings {
        samples: a.k,
        horizon: a.horizon,
        frame_stride: a.frame_stride,
        seed: a.seed,
        draws: a.latent_draws,
        noise: a.noise.tracker(),
    };
    for m in &methods {
        let res = resolution(m);
        let key = format!("{res}");
        if let std::collections::btree_map::Entry::Vacant(e) = layouts.entry(key) {
            e.insert(maip::map::load_moved(&scenario, res, motion)?.2);
        }
    }
    // Methods are independent: `cores` workers take them in order, the costliest (the
    // ensemble, then the models) first, and each result goes back to its method's slot.
    let started = std::time::Instant::now();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut order: Vec<usize> = (0..methods.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(cost(&methods[i])));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let slots: Vec<std::sync::Mutex<Option<anyhow::Result<MethodScores>>>> = methods
        .iter()
        .map(|_| std::sync::Mutex::new(None))
        .collect();
    std::thread::scope(|scope| {
        for _ in 0..cores.min(methods.len()) {
            scope.spawn(|| {
                loop {
                    let n = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(&i) = order.get(n) else { break };
                    let m = &methods[i];
                    let layout = &layouts[&format!("{}", resolution(m))];
                    let t = std::time::Instant::now();
                    let r = evaluate(m, layout, &classifier, &test, &settings, &device())
                        .with_context(|| format!("evaluating {}", m.name()));
                    if let Ok(r) = &r {
                        tracing::info!(method = %r.method, secs = t.elapsed().as_secs_f64(), "evaluated");
                    }
                    *slots[i].lock().expect("no panic while held") = Some(r);
                }
            });
        }
    });
    let mut results = slots
        .into_iter()
        .map(|s| {
            s.into_inner()
                .expect("no panic while held")
                .unwrap_or_else(|| Err(anyhow::anyhow!("an evaluation thread panicked")))
        })
        .collect::<anyhow::Result<Vec<MethodScores>>>()?;
    let dirs: Vec<Option<&std::path::Path>> = sources
        .iter()
        .map(|s| (s.len() == 1).then(|| s[0].as_path()))
        .collect();
    maip::eval::distinguish(&mut results, &dirs);
    let windows = results
        .first()
        .and_then(|r| r.groups.get(&Group::All))
        .map_or(0, |s| s.windows);
    let h = a.horizon as f64 * maip::scene::DT;
    let chart = match &a.chart {
        None => String::new(),
        Some(path) => {
            let svg = maip::eval::chart::horizon_svg(
                &results,
                Group::All,
                a.k,
                &format!(
                    "{} ({} split): error against horizon",
                    scenario.id,
                    a.split.name()
                ),
            )?;
            std::fs::write(path, svg).with_context(|| format!("writing {}", path.display()))?;
            format!(
                "![error against horizon]({})\n\n",
                relative_to_out(path, &a)
            )
        }
    };
    let tables = format!(
        "## Table I: RMSE on the {} split\n\n{chart}{}\n## Displacement on integrated x/y (K = {})\n\n{}\n\
         ## What sampling adds (at {h:.1} s)\n\n{}\n\
         ## By situation (at {h:.1} s)\n\n{}\n## Multimodality at straight-or-turn lanes\n\n{}\n\
         ## The bar (issue 5)\n\n{}",
        a.split.name(),
        report::table_one(&results, Group::All),
        a.k,
        report::displacement(&results, Group::All),
        report::decomposition(&results),
        report::by_group(&results),
        report::multimodality(&results),
        report::bar_markdown(&report::bar(&results)),
    );
    match &a.out {
        None => println!("{tables}"),
        Some(path) => {
            let doc = document(
                &a,
                &methods,
                &sources,
                &test,
                windows,
                &tables,
                started.elapsed(),
            );
            std::fs::write(path, doc).with_context(|| format!("writing {}", path.display()))?;
            tracing::info!(out = %path.display(), "report written");
        }
    }
    if let Some(p) = a.json {
        std::fs::write(&p, serde_json::to_string_pretty(&results)?)?;
    }
    Ok(())
}

/// Every learned method must predict at least `horizon` frames.
fn check_horizons(methods: &[Method], horizon: usize) -> anyhow::Result<()> {
    for m in methods {
        let arts: Vec<&Artifact> = match m {
            Method::Model(art) => vec![art.as_ref()],
            Method::Ensemble(v) => v.iter().collect(),
            _ => Vec::new(),
        };
        if let Some(art) = arts.iter().find(|art| art.meta.model.horizon < horizon) {
            anyhow::bail!(
                "{} predicts {} frames; --horizon {horizon} asks for more",
                m.name(),
                art.meta.model.horizon
            );
        }
    }
    Ok(())
}

/// A family data set: every map's test seeds (or, with `--split validation`, the validation
/// maps' validation seeds), per map and per map group, and issue 18's bars.
fn run_family(a: &Args) -> anyhow::Result<()> {
    use maip::dataset::{FamilyManifest, MapGroup};
    use maip::eval::family::{FamilySplit, MOTION_GROUPS, bars, evaluate_family};
    let family = FamilyManifest::read(&a.data)?;
    // IDM's desired speed from every training map's training seeds.
    let mut train_frames = Vec::new();
    for m in family.in_group(MapGroup::Train) {
        train_frames.extend(
            family
                .load(&a.data, m, Split::Train)?
                .into_iter()
                .flat_map(|e| e.frames),
        );
    }
    let idm = IdmParams::default().fit_desired_speed(&train_frames);
    drop(train_frames);
    let load = |p: &PathBuf| {
        Artifact::load(p, &device()).with_context(|| format!("loading {}", p.display()))
    };
    let mut methods = vec![
        Method::ConstantVelocity,
        Method::Ctra,
        Method::CtraFitted,
        Method::Idm(idm),
    ];
    // Each method's model directory, for telling apart methods that share a label: none for
    // the baselines and the ensemble.
    let mut dirs: Vec<Option<&std::path::Path>> = vec![None; methods.len()];
    for p in &a.models {
        methods.push(Method::Model(Box::new(load(p)?)));
        dirs.push(Some(p.as_path()));
    }
    if !a.ensemble.is_empty() {
        methods.push(Method::Ensemble(
            a.ensemble.iter().map(load).collect::<Result<_, _>>()?,
        ));
        dirs.push(None);
    }
    check_horizons(&methods, a.horizon)?;
    let settings = EvalSettings {
        samples: a.k,
        horizon: a.horizon,
        frame_stride: a.frame_stride,
        seed: a.seed,
        draws: a.latent_draws,
        noise: a.noise.tracker(),
    };
    let started = std::time::Instant::now();
    let mut scores = evaluate_family(
        &methods,
        &FamilySplit {
            root: &a.data,
            family: &family,
            split: a.split,
            rotate: (a.rotate_deg != 0.0).then(|| a.rotate_deg.to_radians()),
            groups: &a.groups,
        },
        &settings,
        resolution,
        &device(),
    )?;
    for m in &mut scores.maps {
        maip::eval::distinguish(&mut m.results, &dirs);
    }
    for (_, results) in &mut scores.groups {
        maip::eval::distinguish(results, &dirs);
    }
    let mut doc = String::new();
    use std::fmt::Write;
    let horizon_s = a.horizon as f64 * maip::scene::DT;
    for (g, results) in &scores.groups {
        let what = match g {
            MapGroup::Train => "Training maps, their test seeds (new traffic, known geometry)",
            MapGroup::Validation => {
                "Validation maps, their validation seeds (never trained on; for choosing)"
            }
            MapGroup::Test => {
                "Held-out test maps (geometry never trained on, tuned on or picked with)"
            }
        };
        let maps: Vec<&str> = scores
            .maps
            .iter()
            .filter(|m| m.group == *g)
            .map(|m| m.map.as_str())
            .collect();
        let chart = match &a.chart {
            None => String::new(),
            Some(path) => {
                let path = group_path(path, g.name());
                let svg = maip::eval::chart::horizon_svg(
                    results,
                    Group::All,
                    a.k,
                    &format!("{}: error against horizon", maps.join(", ")),
                )?;
                std::fs::write(&path, svg)
                    .with_context(|| format!("writing {}", path.display()))?;
                format!(
                    "![error against horizon]({})\n\n",
                    relative_to_out(&path, a)
                )
            }
        };
        let _ = writeln!(
            doc,
            "## {what}: {}\n\n### RMSE per horizon\n\n{}\n### Displacement at {horizon_s:.1} s (K = {})\n\n{}\n\
             ### Displacement per horizon\n\n{chart}{}\n\
             ### What sampling adds (at {horizon_s:.1} s)\n\n{}\n### By motion (at {horizon_s:.1} s)\n\n{}",
            maps.join(", "),
            report::table_one(results, Group::All),
            a.k,
            report::displacement(results, Group::All),
            report::displacement_per_second(results, Group::All),
            report::decomposition(results),
            report::by_groups(results, &MOTION_GROUPS),
        );
    }
    let per_map = match &a.chart {
        None => String::new(),
        Some(path) => {
            let path = group_path(path, "maps");
            let rows: Vec<(String, &str, &[MethodScores])> = scores
                .maps
                .iter()
                .map(|m| (m.map.clone(), m.group.name(), m.results.as_slice()))
                .collect();
            let svg = maip::eval::chart::per_map_svg(
                &rows,
                a.k,
                &format!("displacement at {horizon_s:.1} s, per map"),
            )?;
            std::fs::write(&path, svg).with_context(|| format!("writing {}", path.display()))?;
            format!("![per map]({})\n\n", relative_to_out(&path, a))
        }
    };
    let _ = writeln!(
        doc,
        "## Per map (at {:.1} s)\n\n{per_map}| map | group | windows | method | minADE (m) | minFDE (m) | miss rate | FDE of the mean (m) |\n|---|---|---:|---|---:|---:|---:|---:|",
        a.horizon as f64 * maip::scene::DT
    );
    for m in &scores.maps {
        for r in &m.results {
            if let Some(s) = r.groups.get(&Group::All) {
                let _ = writeln!(
                    doc,
                    "| {} | {} | {} | {} | {:.3} | {:.3} | {:.3} | {:.3} |",
                    m.map,
                    m.group.name(),
                    s.windows,
                    r.method,
                    s.min_ade,
                    s.min_fde,
                    s.miss_rate,
                    s.mean_fde
                );
            }
        }
    }
    let checks = bars(&scores);
    let _ = writeln!(
        doc,
        "\n## The bars (issue 18)\n\n{}",
        report::bar_markdown(&checks)
    );
    if let Some(p) = &a.json {
        let json = serde_json::json!({"scores": &scores, "bars": &checks});
        std::fs::write(p, serde_json::to_string_pretty(&json)?)
            .with_context(|| format!("writing {}", p.display()))?;
    }
    tracing::info!(secs = started.elapsed().as_secs_f64(), "family evaluated");
    match &a.out {
        None => println!("{doc}"),
        Some(path) => {
            let quoted = |ps: &[PathBuf]| {
                ps.iter()
                    .map(|p| format!("`{}`", p.display()))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let mut models = quoted(&a.models);
            if !a.ensemble.is_empty() {
                models += &format!("; an ensemble of {}", quoted(&a.ensemble));
            }
            let turned = match a.rotate_deg {
                0.0 => String::new(),
                deg => format!(" Every map and its scenes turned {deg}° about its junction."),
            };
            let head = format!(
                "# Results across the family of intersections\n\nWritten by `{}` ({:.0} s on this \
                 machine). Every {}-th test frame of each map, K = {} ({} latent draws), seed {}. Models: \
                 {}.{}\n\n",
                std::env::args().collect::<Vec<_>>().join(" "),
                started.elapsed().as_secs_f64(),
                a.frame_stride,
                a.k,
                a.latent_draws.label(),
                a.seed,
                models,
                turned
            );
            std::fs::write(path, head + &doc)
                .with_context(|| format!("writing {}", path.display()))?;
        }
    }
    Ok(())
}

/// `dir/name.svg` → `dir/name-<group>.svg`.
fn group_path(path: &std::path::Path, group: &str) -> PathBuf {
    let stem = path
        .file_stem()
        .map_or("chart".into(), |s| s.to_string_lossy());
    let ext = path
        .extension()
        .map_or("svg".into(), |s| s.to_string_lossy());
    path.with_file_name(format!("{stem}-{group}.{ext}"))
}

/// `path` as the `--out` document links it: relative to the document's directory where it
/// lies below it, else as given.
fn relative_to_out(path: &std::path::Path, a: &Args) -> String {
    let dir = a
        .out
        .as_deref()
        .and_then(std::path::Path::parent)
        .unwrap_or(std::path::Path::new(""));
    path.strip_prefix(dir).unwrap_or(path).display().to_string()
}

/// Relative cost of evaluating a method: network passes per frame.
fn cost(m: &Method) -> usize {
    match m {
        Method::ConstantVelocity | Method::Ctra | Method::CtraFitted | Method::Idm(_) => 0,
        Method::Model(_) => 1,
        Method::Ensemble(v) => v.len(),
    }
}

fn resolution(m: &Method) -> f64 {
    match m {
        Method::Model(art) => art.meta.model.resolution_m,
        Method::Ensemble(v) => v[0].meta.model.resolution_m,
        _ => maip::map::DEFAULT_RESOLUTION,
    }
}

/// The one-map report (docs/results.md is one, written by `scripts/results.sh`): how the
/// numbers were made, then the tables.
fn document(
    a: &Args,
    methods: &[Method],
    sources: &[Vec<PathBuf>],
    test: &[maip::scene::Episode],
    windows: usize,
    tables: &str,
    took: std::time::Duration,
) -> String {
    use std::fmt::Write;
    let mut d = String::new();
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let _ = writeln!(
        d,
        "# Results: Table I on our SUMO data, and the standard metrics\n\n\
         Written by `maip eval` (do not edit by hand):\n\n\
         ```\n{command}\n```\n\n\
         The {} split of `{}`: {} episodes, {windows} windows (a vehicle at a frame with T_p = {}\n\
         recorded future frames), every {} frame(s); K = {} samples per vehicle ({} latent draws), seed {}.\n\
         RMSE is per sample index over all windows, then mean ± std over the K sample indices\n\
         (over the ensemble members for CNN-LSTM; none for the deterministic methods). Yaw\n\
         errors are wrapped into (−180°, 180°]. Positions are integrated from (speed, yaw) at\n\
         Δt = 0.2 s. IDM uses SUMO's car-following defaults with the desired speed fitted on\n\
         the training split (its 95th speed percentile), the leader on the same lane or\n\
         junction path, yaw from that lane's centre line. Evaluation took {:.0} s.\n",
        a.split.name(),
        a.data.display(),
        test.len(),
        a.horizon,
        a.frame_stride,
        a.k,
        a.latent_draws.label(),
        a.seed,
        took.as_secs_f64(),
    );
    let _ = writeln!(d, "## The models\n");
    let _ = writeln!(
        d,
        "| method | artifact | preset | epochs (best) | training windows | wall (min) | val loss |"
    );
    let _ = writeln!(d, "|---|---|---|---:|---:|---:|---:|");
    for (m, dirs) in methods.iter().zip(sources) {
        let arts: Vec<&Artifact> = match m {
            Method::Model(a) => vec![a.as_ref()],
            Method::Ensemble(v) => v.iter().collect(),
            _ => continue,
        };
        for (art, dir) in arts.iter().zip(dirs) {
            let Some(t) = &art.meta.training else {
                continue;
            };
            let best = t.history.iter().find(|e| e.epoch == t.best_epoch);
            let _ = writeln!(
                d,
                "| {} | `{}` | {} | {} ({}) | {} | {:.1} | {} |",
                m.name(),
                dir.display(),
                t.preset,
                t.epochs_run,
                t.best_epoch,
                t.train_windows,
                t.wall_s / 60.0,
                best.map_or("-".into(), |e| format!("{:.4}", e.val_loss)),
            );
        }
    }
    let _ = writeln!(d, "\n{tables}");
    if !a.figures.is_empty() {
        let _ = writeln!(
            d,
            "## Fig. 6: sampled futures\n\n\
             K = {} sampled trajectories per vehicle (red), the recorded future (white), at three\n\
             successive times of one test episode.\n",
            a.k
        );
        for f in &a.figures {
            let _ = writeln!(d, "![{}]({})\n", f.display(), f.display());
        }
    }
    d
}
