//! What the fuzz targets share: the shipped map and model's limits, loaded once, and the path
//! a decoded request takes through the server — validation, then the features pipeline.
//! Anything that passes validation must rasterise, and its X4 must be finite.

use std::path::Path;
use std::sync::{Arc, OnceLock};

use maip::features::{FeatureBuilder, Normalizer};
use maip::model::Artifact;
use maip::scene::Frame;
use maip::serve::maps::{MapEntry, MapRegistry};
use maip::serve::validate::{self, Limits, MapRules};
use maip_api::v1 as pb;

pub struct Fixture {
    pub map: Arc<MapEntry>,
    pub limits: Limits,
    pub normalizer: Normalizer,
}

/// The shipped model's limits and the shipped intersection, as `maip serve` loads them.
pub fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let meta = Artifact::read_meta(&root.join("models/maip-family")).expect("the model");
        let maps = MapRegistry::load(&[root.join("scenarios/intersection")], &meta)
            .expect("the shipped map");
        let limits = Limits {
            history: meta.model.history,
            max_entities: 256,
            default_samples: 20,
            max_samples: 100,
        };
        maip_api::prescan::set_limits(limits.history, limits.max_entities);
        Fixture {
            map: maps.get("intersection").expect("served"),
            limits,
            normalizer: meta.normalizer,
        }
    })
}

/// A decoded request through validation and, if valid, the features.
pub fn request(req: &pb::PredictRequest) {
    let f = fixture();
    let Ok(scene) = validate::scene(req, &MapRules::of(&f.map), &f.limits) else {
        return;
    };
    if scene.targets.is_empty() {
        return; // every vehicle off the map: nothing is rasterised
    }
    rasterise(&scene.frames, &scene.targets);
}

/// The features of `targets` (in the last frame) over `frames`: built, and X4 finite.
pub fn rasterise(frames: &[Frame], targets: &[String]) {
    let f = fixture();
    let fb = FeatureBuilder::new(&f.map.layout, f.limits.history, f.normalizer.clone())
        .expect("the model's normaliser");
    let ids: Vec<&str> = targets.iter().map(String::as_str).collect();
    let batch = fb
        .build(frames, &ids)
        .expect("a validated scene rasterises");
    assert!(batch.x4.iter().all(|v| v.is_finite()), "X4 is finite");
}
