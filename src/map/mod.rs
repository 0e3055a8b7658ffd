//! Map geometry from SUMO networks.

pub mod net;
pub mod signals;

pub use net::Net;
pub use signals::SignalGroups;
