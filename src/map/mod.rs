//! Map geometry from SUMO networks: the net as read, signal groups, the raster grid and the
//! junction's layout on it (static map X1, movements, what each must attend to).

pub mod attention;
pub mod grid;
pub mod layout;
pub mod net;
pub mod signals;

pub use grid::Grid;
pub use layout::Layout;
pub use net::Net;
pub use signals::SignalGroups;

/// Anything that can go wrong loading a scenario's map.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    #[error(transparent)]
    Net(#[from] net::NetError),
    #[error(transparent)]
    Signals(#[from] signals::SignalError),
    #[error(transparent)]
    Layout(#[from] layout::LayoutError),
}

/// The scenario's net, signal groups and layout at `resolution` m per cell over its area of
/// interest. The map id is the scenario id.
pub fn load(
    scenario: &crate::scenario::Scenario,
    resolution: f64,
) -> Result<(Net, SignalGroups, Layout), MapError> {
    let net = Net::from_file(&scenario.net)?;
    let groups = SignalGroups::new(&net, &scenario.junction, &scenario.signal_groups)?;
    let layout = Layout::new(
        &scenario.id,
        &net,
        &scenario.junction,
        &groups,
        2.0 * scenario.aoi_half_size_m,
        resolution,
    )?;
    Ok((net, groups, layout))
}

/// The default grid resolution, m per cell (see [`grid`]).
pub const DEFAULT_RESOLUTION: f64 = 1.0;
