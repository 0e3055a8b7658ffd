//! Map registrations as a client builds them: from a scenario directory (its net,
//! junction, area and group names, as the server would load it at start-up), or from a net
//! file and its junction, its signal groups named by compass as `maip scenario init` names
//! them (`N.slr+S.slr`) or left to the server, which names them by their links.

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
    #[error(transparent)]
    NetText(#[from] maip::scenario::init::InitError),
}

/// How a registration from a net names the junction's signal groups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum GroupNames {
    /// By the compass points their approaches come from (`E.slr+W.slr`), as `maip scenario
    /// init` writes them; the server's own names where the net's cannot be worked out here.
    #[default]
    Compass,
    /// As the server derives them, by the net's edge ids (`-11.slr+10#1.slr` for an
    /// OpenStreetMap net's way ids).
    Links,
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
    names: GroupNames,
) -> Result<api::RegisterMapRequest, RegistrationError> {
    let bytes = read(net)?;
    let signal_groups = match names {
        GroupNames::Links => Vec::new(),
        // A net that does not parse here is sent as it is: the server says what is wrong.
        GroupNames::Compass => {
            let text = maip::scenario::init::net_text(bytes.clone(), net)?;
            maip::map::Net::from_xml(&text)
                .map(|parsed| maip::map::signal_names::by_compass_derived(&parsed, junction))
                .unwrap_or_default()
                .into_iter()
                .map(|(id, links)| api::SignalGroupName { id, links })
                .collect()
        }
    };
    Ok(api::RegisterMapRequest {
        map_id: id.to_owned(),
        net: bytes,
        junction: junction.to_owned(),
        area_half_size_m,
        signal_groups,
    })
}
