//! Running SUMO on a scenario and turning its outputs into episodes of 5 Hz frames.

pub mod fcd;
pub mod incidents;
pub mod record;
pub mod routes;
pub mod sumo;
pub mod tls;
mod xml;

pub use record::{RecordSettings, record};
pub use sumo::Sumo;

#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("SUMO not found: {0}")]
    SumoNotFound(String),
    #[error("running {program} failed: {detail}")]
    Run { program: String, detail: String },
    #[error("cannot parse SUMO output {file}: {detail}")]
    Parse { file: String, detail: String },
    #[error("{0}")]
    Inconsistent(String),
    #[error("I/O on {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error(transparent)]
    Net(#[from] crate::map::net::NetError),
    #[error(transparent)]
    Signals(#[from] crate::map::signals::SignalError),
}

impl SimError {
    pub(crate) fn io(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> Self + '_ {
        move |source| SimError::Io {
            path: path.display().to_string(),
            source,
        }
    }
}
