//! Map geometry from SUMO networks: the net as read, signal groups, the raster grid and the
//! junction's layout on it (static map X1, movements, what each must attend to).

pub mod attention;
pub mod grid;
pub mod lanes;
pub mod layout;
pub mod matching;
pub mod net;
pub mod signal_names;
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
    load_moved(scenario, resolution, None)
}

/// A rigid motion of the plane: rotate by `angle` rad about `centre`, then translate by
/// `shift` (m). Moving a map and its scenes by one shows what the predictions owe to the frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    pub angle: f64,
    pub centre: [f64; 2],
    pub shift: [f64; 2],
}

impl Motion {
    /// A rotation by `angle` rad about the junction `id` of `net`; none if it has no such one.
    pub fn about_junction(net: &Net, id: &str, angle: f64) -> Option<Motion> {
        let j = net.junctions.get(id)?;
        Some(Motion {
            angle,
            centre: [j.x, j.y],
            shift: [0.0, 0.0],
        })
    }

    pub fn point(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.angle.sin_cos();
        let (dx, dy) = (x - self.centre[0], y - self.centre[1]);
        (
            self.centre[0] + c * dx - s * dy + self.shift[0],
            self.centre[1] + s * dx + c * dy + self.shift[1],
        )
    }

    /// A heading after the motion, in (−π, π].
    pub fn heading(&self, yaw: f64) -> f64 {
        crate::scene::wrap_angle(yaw + self.angle)
    }

    /// Every position and heading of `frames` moved.
    pub fn frames(&self, frames: &mut [crate::scene::Frame]) {
        for f in frames {
            for v in &mut f.vehicles {
                (v.x, v.y) = self.point(v.x, v.y);
                v.yaw = self.heading(v.yaw);
            }
            for p in &mut f.pedestrians {
                (p.x, p.y) = self.point(p.x, p.y);
            }
        }
    }
}

/// [`load`] with the net moved by `motion` first.
pub fn load_moved(
    scenario: &crate::scenario::Scenario,
    resolution: f64,
    motion: Option<Motion>,
) -> Result<(Net, SignalGroups, Layout), MapError> {
    let mut net = Net::from_file(&scenario.net)?;
    if let Some(m) = motion {
        net.transform(|x, y| m.point(x, y));
    }
    let (groups, layout) = build(
        &scenario.id,
        &net,
        &Source {
            junction: &scenario.junction,
            names: &scenario.signal_groups,
            area_half_size_m: scenario.aoi_half_size_m,
        },
        resolution,
    )?;
    Ok((net, groups, layout))
}

/// What a map adds to its net: a scenario's `scenario.toml`, or a registration.
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The junction the area is centred on.
    pub junction: &'a str,
    /// Names for the program's signal groups (group → incoming edges or `edge:movement`).
    pub names: &'a std::collections::BTreeMap<String, Vec<String>>,
    /// Half the side of the square area of interest, m.
    pub area_half_size_m: f64,
}

/// The signal groups and layout of map `id`: `net` around `source.junction` at `resolution`
/// m per cell. What scenario loading and run-time registration share.
pub fn build(
    id: &str,
    net: &Net,
    source: &Source<'_>,
    resolution: f64,
) -> Result<(SignalGroups, Layout), MapError> {
    let groups = SignalGroups::new(net, source.junction, source.names)?;
    let size = 2.0 * source.area_half_size_m;
    let mut layout = Layout::new(id, net, source.junction, &groups, size, resolution)?;
    if net.left_hand {
        // The models saw right-hand traffic only: they read the map mirrored about the
        // junction's x (the grid's centre, so the grid is the same), with the groups — named
        // by the net as it is — of the same link indices.
        let axis = net.junctions[source.junction].x;
        let twin = Layout::new(
            id,
            &net.mirrored(axis),
            source.junction,
            &groups,
            size,
            resolution,
        )?;
        layout.mirrored = Some(layout::Mirrored {
            axis,
            layout: Box::new(twin),
        });
    }
    Ok((groups, layout))
}

/// The longest map id.
pub const MAX_MAP_ID_CHARS: usize = 64;

/// Checks a map id: 1..64 of `[A-Za-z0-9._-]`, not starting with a dot — it names a scenario
/// directory's files, a map store's file (hidden files being the store's temporaries), a URL
/// segment and a metric label. The message says what is wrong.
pub fn check_id(id: &str) -> Result<(), String> {
    check_name(id, MAX_MAP_ID_CHARS, &['.', '_', '-'])?;
    if id.starts_with('.') {
        return Err("must not start with \".\"".into());
    }
    Ok(())
}

/// Checks a name of 1..`max` ASCII letters, digits and the `extra` characters; the message
/// says what is wrong and lists what is allowed.
pub(crate) fn check_name(name: &str, max: usize, extra: &[char]) -> Result<(), String> {
    if name.is_empty() {
        return Err("must not be empty".into());
    }
    if name.chars().count() > max {
        return Err(format!("longer than {max} characters"));
    }
    if let Some(c) = name
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || extra.contains(c)))
    {
        let allowed: Vec<String> = extra
            .iter()
            .map(|e| format!("{:?}", e.to_string()))
            .collect();
        let (last, rest) = allowed.split_last().expect("extra characters");
        return Err(format!(
            "{c:?} is not allowed: use letters, digits, {} and {last}",
            rest.join(", ")
        ));
    }
    Ok(())
}

/// The default grid resolution, m per cell (see [`grid`]).
pub const DEFAULT_RESOLUTION: f64 = 1.0;

/// Shared by tests of left-hand traffic.
#[cfg(test)]
pub(crate) mod mirror_tests {
    use super::*;

    /// A shipped map moved by `shift` (`right`) and the same mirrored about its junction's x
    /// into left-hand traffic (`left`), each with its groups, and the axis.
    pub(crate) struct Pair {
        pub axis: f64,
        pub right: (SignalGroups, Layout),
        pub left: (SignalGroups, Layout),
    }

    pub(crate) fn pair(name: &str, shift: [f64; 2]) -> Pair {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name);
        let s = crate::scenario::Scenario::load(&dir).unwrap();
        let mut right = Net::from_file(&s.net).unwrap();
        right.translate(shift[0], shift[1]);
        let axis = right.junctions[&s.junction].x;
        let left = right.mirrored(axis);
        assert!(left.left_hand && !right.left_hand);
        let source = Source {
            junction: &s.junction,
            names: &s.signal_groups,
            area_half_size_m: s.aoi_half_size_m,
        };
        Pair {
            axis,
            right: build(&s.id, &right, &source, 1.0).unwrap(),
            left: build(&s.id, &left, &source, 1.0).unwrap(),
        }
    }
}
