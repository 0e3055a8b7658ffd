//! Map geometry from SUMO networks: the net as read, signal groups, the raster grid and the
//! junction's layout on it (static map X1, movements, what each must attend to).

pub mod grid;
pub mod layout;
pub mod net;
pub mod signals;

pub use grid::Grid;
pub use layout::Layout;
pub use net::Net;
pub use signals::SignalGroups;
