//! Map registrations as a client builds them: from a scenario directory (its net,
//! junction, area and group names, as the server would load it at start-up), or from a net
//! file and its junction.

use std::path::Path;

use crate::api;

#[derive(Debug, thiserror::Error)]
pub enum RegistrationError {
    #[error(transparent)]
    Scenario(#[from] maip::scenario::ScenarioError),
    #[error("reading the net {path}: {source}")]
    Net {
        path: String,
        source: std::io::Error,
    },
}

fn read(path: &Path) -> Result<Vec<u8>, RegistrationError> {
    std::fs::read(path).map_err(|source| RegistrationError::Net {
        path: path.display().to_string(),
        source,
    })
}

/// Scenario directory `dir`'s map under `id` (its own id if `None`).
pub fn from_scenario(
    dir: &Path,
    id: Option<&str>,
) -> Result<api::RegisterMapRequest, RegistrationError> {
    Ok(maip::scenario::Scenario::load(dir)?.registration(id)?)
}

/// The net at `net` (`.net.xml`, or gzipped) around `junction`; an area of 0 is the model's.
pub fn from_net(
    net: &Path,
    id: &str,
    junction: &str,
    area_half_size_m: f64,
) -> Result<api::RegisterMapRequest, RegistrationError> {
    Ok(api::RegisterMapRequest {
        map_id: id.to_owned(),
        net: read(net)?,
        junction: junction.to_owned(),
        area_half_size_m,
        signal_groups: Vec::new(),
    })
}
