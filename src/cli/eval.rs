use std::path::PathBuf;

use anyhow::Context;
use maip::baselines::idm::IdmParams;
use maip::dataset::Manifest;
use maip::dataset::situations::Classifier;
use maip::eval::{EvalSettings, Group, Method, MethodScores, evaluate, report};
use maip::model::Artifact;
use maip::scenario::{Scenario, Split};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Data set directory (its test split is evaluated; IDM's desired speed is fitted on its
    /// training split).
    #[arg(long, default_value = "data/default")]
    data: PathBuf,
    #[arg(long, default_value = "scenarios/intersection")]
    scenario: PathBuf,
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
    /// Evaluate every n-th test frame.
    #[arg(long, default_value_t = 1)]
    frame_stride: usize,
    #[arg(long, default_value_t = 9001)]
    seed: u64,
    /// Also write the scores as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
}

#[allow(deprecated)] // NdArray is the service's CPU backend
fn device() -> burn::tensor::Device {
    burn::tensor::Device::ndarray()
}

pub fn run(a: Args) -> anyhow::Result<()> {
    let scenario = Scenario::load(&a.scenario)?;
    let manifest = Manifest::read(&a.data)?;
    let test = manifest.load_split(&a.data, Split::Test)?;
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
    let mut methods = vec![Method::ConstantVelocity, Method::Idm(idm)];
    for p in &a.models {
        methods.push(Method::Model(Box::new(load(p)?)));
    }
    if !a.ensemble.is_empty() {
        methods.push(Method::Ensemble(
            a.ensemble.iter().map(load).collect::<Result<_, _>>()?,
        ));
    }
    let mut layouts = std::collections::BTreeMap::new();
    let (net, groups, _) = maip::map::load(&scenario, maip::map::DEFAULT_RESOLUTION)?;
    let classifier = Classifier::new(&net, &scenario.junction, groups);
    let settings = EvalSettings {
        samples: a.k,
        horizon: maip::dataset::WindowSpec::DEFAULT.future,
        frame_stride: a.frame_stride,
        seed: a.seed,
    };
    let mut results: Vec<MethodScores> = Vec::new();
    for m in &methods {
        let res = match m {
            Method::Model(art) => art.meta.model.resolution_m,
            Method::Ensemble(v) => v[0].meta.model.resolution_m,
            _ => maip::map::DEFAULT_RESOLUTION,
        };
        let key = format!("{res}");
        if !layouts.contains_key(&key) {
            layouts.insert(key.clone(), maip::map::load(&scenario, res)?.2);
        }
        let layout = &layouts[&key];
        let started = std::time::Instant::now();
        let r = evaluate(m, layout, &classifier, &test, &settings, &device())
            .with_context(|| format!("evaluating {}", m.name()))?;
        tracing::info!(method = %r.method, secs = started.elapsed().as_secs_f64(), "evaluated");
        results.push(r);
    }
    println!("## Table I: RMSE on the test split\n");
    println!("{}", report::table_one(&results, Group::All));
    println!("## Displacement on integrated x/y\n");
    println!("{}", report::displacement(&results, Group::All));
    println!("## By situation\n");
    println!("{}", report::by_group(&results));
    println!("## Multimodality at straight-or-turn lanes\n");
    println!("{}", report::multimodality(&results));
    if let Some(p) = a.json {
        std::fs::write(&p, serde_json::to_string_pretty(&results)?)?;
    }
    Ok(())
}
