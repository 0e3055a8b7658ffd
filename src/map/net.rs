//! Reading a SUMO network (`.net.xml`, as netconvert writes it) into plain Rust values.
//!
//! Only what maip uses is kept: edges and their lanes (centre lines, widths, lengths), junction
//! positions, connections (movement direction, traffic-light link index) and the static
//! traffic-light programs.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;

use crate::scene::Movement;

#[derive(Debug, thiserror::Error)]
pub enum NetError {
    #[error("cannot read SUMO network {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("SUMO network {path} is not valid: {source}")]
    Xml {
        path: String,
        source: quick_xml::DeError,
    },
    #[error("SUMO network: lane {lane} has a malformed shape {shape:?}")]
    Shape { lane: String, shape: String },
}

/// What an edge is for, from its `function` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeFunction {
    Normal,
    /// A path through a junction (`:C_1`).
    Internal,
    /// A pedestrian crossing (`:C_c0`).
    Crossing,
    /// A pedestrian walking area at a junction corner (`:C_w0`).
    WalkingArea,
}

#[derive(Debug, Clone)]
pub struct Edge {
    pub id: String,
    pub function: EdgeFunction,
    /// Junction ids; `None` for internal edges.
    pub from: Option<String>,
    pub to: Option<String>,
    /// For a crossing: the road edges it crosses.
    pub crossing_edges: Vec<String>,
    /// Lane ids, by lane index (0 = rightmost).
    pub lanes: Vec<String>,
}

#[derive(Debug, Clone)]
pub struct Lane {
    pub id: String,
    pub edge: String,
    pub index: usize,
    /// m.
    pub length: f64,
    /// m.
    pub width: f64,
    /// Centre line, m.
    pub shape: Vec<[f64; 2]>,
    /// Only pedestrians may use it (a sidewalk).
    pub pedestrian_only: bool,
    /// Only bicycles may use it (a bicycle lane or a cycleway).
    pub bicycle_only: bool,
    /// Bicycles may use it: a bicycle lane, or a road lane that does not disallow them (a
    /// city street's, where no bicycle lane runs beside it: netconvert disallows bicycles on
    /// the car lanes of an edge that has one).
    pub bicycle: bool,
    /// Cars may use it (SUMO's `passenger` class is allowed): a road lane, not a sidewalk,
    /// bicycle, bus, tram or rail lane.
    pub vehicle: bool,
}

#[derive(Debug, Clone)]
pub struct Junction {
    pub id: String,
    pub kind: String,
    pub x: f64,
    pub y: f64,
    /// Outline polygon, m (empty for dead ends without a shape).
    pub shape: Vec<[f64; 2]>,
    /// Per link index: the link indices it conflicts with (SUMO's `foes` bits).
    pub foes: Vec<Vec<usize>>,
}

/// A connection between two lanes, possibly through an internal lane (`via`).
#[derive(Debug, Clone)]
pub struct Connection {
    pub from: String,
    pub to: String,
    pub from_lane: usize,
    pub to_lane: usize,
    pub via: Option<String>,
    /// Traffic light and link index controlling it.
    pub tl: Option<String>,
    pub link_index: Option<usize>,
    /// SUMO's direction code: s, l, r, t, L, R, invalid.
    pub dir: String,
}

#[derive(Debug, Clone)]
pub struct Phase {
    /// s.
    pub duration: f64,
    /// One character per link index.
    pub state: String,
    pub name: Option<String>,
}

#[derive(Debug, Clone)]
pub struct TlLogic {
    pub id: String,
    pub program_id: String,
    pub phases: Vec<Phase>,
}

#[derive(Debug, Clone)]
pub struct Net {
    pub edges: BTreeMap<String, Edge>,
    pub lanes: BTreeMap<String, Lane>,
    pub junctions: BTreeMap<String, Junction>,
    pub connections: Vec<Connection>,
    pub tl_logics: Vec<TlLogic>,
    /// Vehicles drive on the left (SUMO's `lefthand`, netconvert's `--lefthand`).
    pub left_hand: bool,
}

impl Net {
    pub fn from_file(path: &Path) -> Result<Self, NetError> {
        let text = std::fs::read_to_string(path).map_err(|source| NetError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::from_xml(&text).map_err(|e| match e {
            NetError::Xml { source, .. } => NetError::Xml {
                path: path.display().to_string(),
                source,
            },
            other => other,
        })
    }

    pub fn from_xml(text: &str) -> Result<Self, NetError> {
        let raw: raw::Net = quick_xml::de::from_str(text).map_err(|source| NetError::Xml {
            path: "<string>".into(),
            source,
        })?;
        let mut edges = BTreeMap::new();
        let mut lanes = BTreeMap::new();
        for e in raw.edges {
            let function = match e.function.as_deref() {
                Some("internal") => EdgeFunction::Internal,
                Some("crossing") => EdgeFunction::Crossing,
                Some("walkingarea") => EdgeFunction::WalkingArea,
                _ => EdgeFunction::Normal,
            };
            let mut lane_ids = Vec::with_capacity(e.lanes.len());
            for l in e.lanes {
                let shape = parse_shape(&l.shape).ok_or_else(|| NetError::Shape {
                    lane: l.id.clone(),
                    shape: l.shape.clone(),
                })?;
                let pedestrian_only = l.allow.as_deref() == Some("pedestrian");
                let bicycle_only = l.allow.as_deref() == Some("bicycle");
                let vehicle = allows_cars(l.allow.as_deref(), l.disallow.as_deref());
                let bicycle = allows(&BICYCLE, l.allow.as_deref(), l.disallow.as_deref());
                lane_ids.push(l.id.clone());
                lanes.insert(
                    l.id.clone(),
                    Lane {
                        id: l.id,
                        edge: e.id.clone(),
                        index: l.index,
                        length: l.length,
                        width: l.width.unwrap_or(3.2),
                        shape,
                        pedestrian_only,
                        bicycle_only,
                        bicycle,
                        vehicle,
                    },
                );
            }
            edges.insert(
                e.id.clone(),
                Edge {
                    id: e.id,
                    function,
                    from: e.from,
                    to: e.to,
                    crossing_edges: e
                        .crossing_edges
                        .map(|s| s.split_whitespace().map(str::to_owned).collect())
                        .unwrap_or_default(),
                    lanes: lane_ids,
                },
            );
        }
        let junctions = raw
            .junctions
            .into_iter()
            .map(|j| {
                (
                    j.id.clone(),
                    Junction {
                        shape: j.shape.as_deref().and_then(parse_shape).unwrap_or_default(),
                        foes: j.requests.iter().map(|r| parse_foes(&r.foes)).collect(),
                        id: j.id,
                        kind: j.kind,
                        x: j.x,
                        y: j.y,
                    },
                )
            })
            .collect();
        let connections = raw
            .connections
            .into_iter()
            .map(|c| Connection {
                from: c.from,
                to: c.to,
                from_lane: c.from_lane,
                to_lane: c.to_lane,
                via: c.via,
                tl: c.tl,
                link_index: c.link_index,
                dir: c.dir,
            })
            .collect();
        let tl_logics = raw
            .tl_logics
            .into_iter()
            .map(|t| TlLogic {
                id: t.id,
                program_id: t.program_id,
                phases: t
                    .phases
                    .into_iter()
                    .map(|p| Phase {
                        duration: p.duration,
                        state: p.state,
                        name: p.name,
                    })
                    .collect(),
            })
            .collect();
        Ok(Self {
            edges,
            lanes,
            junctions,
            connections,
            tl_logics,
            left_hand: raw.lefthand.as_deref() == Some("true"),
        })
    }

    /// The movement from one road edge into the next, from their connections' direction.
    /// The same net moved by `(dx, dy)` m: a city's map frame puts the same junction
    /// elsewhere (used to check that predictions do not depend on the frame).
    pub fn translate(&mut self, dx: f64, dy: f64) {
        self.transform(|x, y| (x + dx, y + dy));
    }

    /// The net mirrored about the line x = `axis`: left-hand traffic as a right-hand driver
    /// would find it, and the other way round. Its turns swap direction (SUMO's `l` and `r`);
    /// lanes keep their indices, so lane 0 stays the kerb's (the rightmost in right-hand
    /// traffic, the leftmost in left-hand); link indices and programs are unchanged.
    pub fn mirrored(&self, axis: f64) -> Net {
        let mut m = self.clone();
        m.transform(|x, y| (2.0 * axis - x, y));
        for c in &mut m.connections {
            let swapped = match c.dir.as_str() {
                "l" => "r",
                "r" => "l",
                "L" => "R",
                "R" => "L",
                _ => continue,
            };
            c.dir = swapped.to_owned();
        }
        m.left_hand = !self.left_hand;
        m
    }

    /// Every point of the net through `f` (a rigid motion keeps lengths and widths valid).
    pub fn transform(&mut self, f: impl Fn(f64, f64) -> (f64, f64)) {
        let shift = |pts: &mut Vec<[f64; 2]>| {
            for p in pts {
                (p[0], p[1]) = f(p[0], p[1]);
            }
        };
        for l in self.lanes.values_mut() {
            shift(&mut l.shape);
        }
        for j in self.junctions.values_mut() {
            (j.x, j.y) = f(j.x, j.y);
            shift(&mut j.shape);
        }
    }

    pub fn movement(&self, from_edge: &str, to_edge: &str) -> Option<Movement> {
        self.connections
            .iter()
            .filter(|c| c.from == from_edge && c.to == to_edge)
            .find_map(|c| Movement::from_sumo_dir(&c.dir))
    }

    /// The road edges that end at `junction` (its approaches), in id order.
    pub fn incoming_edges(&self, junction: &str) -> impl Iterator<Item = &Edge> {
        self.edges.values().filter(move |e| {
            e.function == EdgeFunction::Normal && e.to.as_deref() == Some(junction)
        })
    }

    /// The junction `name` names: a junction of that id (not an internal one), else the
    /// `cluster_<a>_<b>…` that netconvert's `junctions.join` merged OpenStreetMap node `name`
    /// into.
    pub fn junction_named(&self, name: &str) -> Option<&str> {
        if self
            .junctions
            .get(name)
            .is_some_and(|j| j.kind != "internal")
        {
            return self.junctions.get_key_value(name).map(|(k, _)| k.as_str());
        }
        self.junctions
            .keys()
            .find(|id| {
                id.strip_prefix("cluster_")
                    .is_some_and(|nodes| nodes.split('_').any(|n| n == name))
            })
            .map(String::as_str)
    }

    /// The junctions (not internal ones) of three or more approaches, with their number of
    /// approaches, in id order.
    pub fn crossroads_ids(&self) -> impl Iterator<Item = (&Junction, usize)> {
        self.junctions
            .values()
            .filter(|j| j.kind != "internal")
            .map(|j| (j, self.incoming_edges(&j.id).count()))
            .filter(|(_, n)| *n >= 3)
    }

    /// The junctions of three or more approaches, signalised first, then by approaches (at most
    /// ten named), for a message that asks for one.
    pub fn crossroads(&self) -> String {
        use std::cmp::Reverse;
        let mut all: Vec<(bool, Reverse<usize>, &str)> = self
            .crossroads_ids()
            .map(|(j, n)| (j.kind != "traffic_light", Reverse(n), j.id.as_str()))
            .collect();
        all.sort();
        if all.is_empty() {
            return "it has no junction of three or more approaches".into();
        }
        let shown: Vec<String> = all
            .iter()
            .take(10)
            .map(|(unsignalised, Reverse(n), id)| {
                let kind = if *unsignalised { "" } else { ", signalised" };
                format!("{id} ({n} approaches{kind})")
            })
            .collect();
        let more = match all.len() - shown.len() {
            0 => String::new(),
            n => format!(" and {n} more"),
        };
        format!(
            "junctions of three or more approaches: {}{more}",
            shown.join(", ")
        )
    }

    /// Crossings at `junction`.
    pub fn crossings(&self) -> impl Iterator<Item = &Edge> {
        self.edges
            .values()
            .filter(|e| e.function == EdgeFunction::Crossing)
    }

    pub fn tl_logic(&self, id: &str) -> Option<&TlLogic> {
        self.tl_logics.iter().find(|t| t.id == id)
    }

    /// Direction of travel at the end of an edge's first vehicle lane, radians from +x.
    pub fn heading_at_end(&self, edge: &str) -> Option<f64> {
        let e = self.edges.get(edge)?;
        let lane = e
            .lanes
            .iter()
            .filter_map(|l| self.lanes.get(l))
            .find(|l| l.vehicle)?;
        let n = lane.shape.len();
        let [x0, y0] = lane.shape[n - 2];
        let [x1, y1] = lane.shape[n - 1];
        Some((y1 - y0).atan2(x1 - x0))
    }
}

/// `"x1,y1 x2,y2 ..."` → points; at least two.
/// Whether a lane with these `allow` / `disallow` lists (SUMO's vehicle classes, space
/// separated; neither means every class) takes passenger cars.
fn allows_cars(allow: Option<&str>, disallow: Option<&str>) -> bool {
    allows(&["passenger", "all", "private"], allow, disallow)
}

/// The names that admit a bicycle in an `allow` / `disallow` list.
const BICYCLE: [&str; 2] = ["bicycle", "all"];

/// Whether a lane with these lists takes a class any of `names` stands for.
fn allows(names: &[&str], allow: Option<&str>, disallow: Option<&str>) -> bool {
    match (allow, disallow) {
        (Some(a), _) => a.split_whitespace().any(|c| names.contains(&c)),
        (None, Some(d)) => !d.split_whitespace().any(|c| names.contains(&c)),
        (None, None) => true,
    }
}

fn parse_shape(s: &str) -> Option<Vec<[f64; 2]>> {
    let pts = s
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',')?;
            // A shape point may carry a third (z) coordinate: "x,y,z".
            let y = y.split(',').next()?;
            Some([x.parse().ok()?, y.parse().ok()?])
        })
        .collect::<Option<Vec<_>>>()?;
    (pts.len() >= 2).then_some(pts)
}

/// SUMO writes a request's foes as bits, link 0 last: `"0101"` → links 0 and 2.
fn parse_foes(bits: &str) -> Vec<usize> {
    bits.bytes()
        .rev()
        .enumerate()
        .filter(|(_, b)| *b == b'1')
        .map(|(i, _)| i)
        .collect()
}

/// The XML as serde sees it.
mod raw {
    use super::Deserialize;

    #[derive(Deserialize)]
    pub struct Net {
        #[serde(rename = "@lefthand")]
        pub lefthand: Option<String>,
        #[serde(rename = "edge", default)]
        pub edges: Vec<Edge>,
        #[serde(rename = "tlLogic", default)]
        pub tl_logics: Vec<TlLogic>,
        #[serde(rename = "junction", default)]
        pub junctions: Vec<Junction>,
        #[serde(rename = "connection", default)]
        pub connections: Vec<Connection>,
    }

    #[derive(Deserialize)]
    pub struct Edge {
        #[serde(rename = "@id")]
        pub id: String,
        #[serde(rename = "@function")]
        pub function: Option<String>,
        #[serde(rename = "@from")]
        pub from: Option<String>,
        #[serde(rename = "@to")]
        pub to: Option<String>,
        #[serde(rename = "@crossingEdges")]
        pub crossing_edges: Option<String>,
        #[serde(rename = "lane", default)]
        pub lanes: Vec<Lane>,
    }

    #[derive(Deserialize)]
    pub struct Lane {
        #[serde(rename = "@id")]
        pub id: String,
        #[serde(rename = "@index")]
        pub index: usize,
        #[serde(rename = "@length")]
        pub length: f64,
        #[serde(rename = "@width")]
        pub width: Option<f64>,
        #[serde(rename = "@shape")]
        pub shape: String,
        #[serde(rename = "@allow")]
        pub allow: Option<String>,
        #[serde(rename = "@disallow")]
        pub disallow: Option<String>,
    }

    #[derive(Deserialize)]
    pub struct Junction {
        #[serde(rename = "@id")]
        pub id: String,
        #[serde(rename = "@type")]
        pub kind: String,
        #[serde(rename = "@x")]
        pub x: f64,
        #[serde(rename = "@y")]
        pub y: f64,
        #[serde(rename = "@shape")]
        pub shape: Option<String>,
        #[serde(rename = "request", default)]
        pub requests: Vec<Request>,
    }

    #[derive(Deserialize)]
    pub struct Request {
        #[serde(rename = "@foes")]
        pub foes: String,
    }

    #[derive(Deserialize)]
    pub struct Connection {
        #[serde(rename = "@from")]
        pub from: String,
        #[serde(rename = "@to")]
        pub to: String,
        #[serde(rename = "@fromLane")]
        pub from_lane: usize,
        #[serde(rename = "@toLane")]
        pub to_lane: usize,
        #[serde(rename = "@via")]
        pub via: Option<String>,
        #[serde(rename = "@tl")]
        pub tl: Option<String>,
        #[serde(rename = "@linkIndex")]
        pub link_index: Option<usize>,
        #[serde(rename = "@dir")]
        pub dir: String,
    }

    #[derive(Deserialize)]
    pub struct TlLogic {
        #[serde(rename = "@id")]
        pub id: String,
        #[serde(rename = "@programID")]
        pub program_id: String,
        #[serde(rename = "phase", default)]
        pub phases: Vec<Phase>,
    }

    #[derive(Deserialize)]
    pub struct Phase {
        #[serde(rename = "@duration")]
        pub duration: f64,
        #[serde(rename = "@state")]
        pub state: String,
        #[serde(rename = "@name")]
        pub name: Option<String>,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_for_cars_by_their_classes() {
        assert!(allows_cars(None, None));
        assert!(allows_cars(None, Some("pedestrian bicycle")));
        assert!(allows_cars(Some("passenger delivery"), None));
        assert!(!allows_cars(Some("bicycle"), None));
        assert!(!allows_cars(Some("pedestrian"), None));
        assert!(!allows_cars(Some("bus tram"), None));
        assert!(!allows_cars(None, Some("passenger private")));
    }

    #[test]
    fn lanes_for_bicycles_by_their_classes() {
        let bike = |a, d| allows(&BICYCLE, a, d);
        assert!(bike(None, None));
        assert!(bike(Some("bicycle"), None));
        assert!(bike(None, Some("pedestrian tram rail")));
        assert!(!bike(None, Some("pedestrian bicycle")));
        assert!(!bike(Some("pedestrian"), None));
        assert!(!bike(Some("bus"), None));
    }

    /// A cut-down net in netconvert's layout: one approach, one crossing, one signal.
    pub(crate) const TINY_NET: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20" junctionCornerDetail="5" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <location netOffset="0.00,0.00" convBoundary="-120.00,-120.00,120.00,120.00" origBoundary="-120.00,-120.00,120.00,120.00" projParameter="!"/>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.51" length="9.03" shape="-8.00,13.60 -13.60,8.00"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="C2N N2C">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="2.78" length="23.20" width="4.00" shape="-11.60,11.60 11.60,11.60"/>
    </edge>
    <edge id="N2C" from="N" to="C" priority="2" type="urban3">
        <lane id="N2C_0" index="0" allow="pedestrian" speed="13.89" length="106.40" width="2.00" shape="-10.60,120.00 -10.60,13.60"/>
        <lane id="N2C_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-8.00,120.00 -8.00,13.60"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="2" type="urban3">
        <lane id="C2W_1" index="1" disallow="pedestrian" speed="13.89" length="106.40" width="3.20" shape="-13.60,8.00 -120.00,8.00"/>
    </edge>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="31" state="gG" name="NS green"/>
        <phase duration="3"  state="gy"/>
    </tlLogic>
    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="N2C_0 N2C_1" intLanes=":C_0_0" shape="-13.6,13.6 13.6,13.6">
        <request index="0" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="0.00" y="120.00" incLanes="" intLanes="" shape="0,120"/>
    <connection from="N2C" to="C2W" fromLane="1" toLane="1" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from=":C_0" to="C2W" fromLane="0" toLane="1" dir="r" state="M"/>
</net>"#;

    #[test]
    fn a_left_hand_net_says_so() {
        assert!(!Net::from_xml(TINY_NET).unwrap().left_hand);
        let left = TINY_NET.replacen("<net ", "<net lefthand=\"true\" ", 1);
        assert_ne!(left, TINY_NET);
        assert!(Net::from_xml(&left).unwrap().left_hand);
    }

    #[test]
    fn parses_edges_lanes_connections_and_programs() {
        let net = Net::from_xml(TINY_NET).unwrap();
        assert_eq!(net.edges.len(), 4);
        assert_eq!(net.edges[":C_0"].function, EdgeFunction::Internal);
        let crossing = &net.edges[":C_c0"];
        assert_eq!(crossing.function, EdgeFunction::Crossing);
        assert_eq!(crossing.crossing_edges, ["C2N", "N2C"]);
        let sidewalk = &net.lanes["N2C_0"];
        assert!(sidewalk.pedestrian_only);
        assert_eq!(sidewalk.width, 2.0);
        let lane = &net.lanes["N2C_1"];
        assert_eq!(lane.shape, vec![[-8.0, 120.0], [-8.0, 13.6]]);
        assert!((lane.length - 106.4).abs() < 1e-9);
        assert_eq!(net.junctions["C"].kind, "traffic_light");
        assert_eq!(net.junctions["C"].shape.len(), 2);
        assert_eq!(net.junctions["C"].foes, vec![Vec::<usize>::new()]);
        assert_eq!(parse_foes("0101"), [0, 2]);
        assert_eq!(net.connections.len(), 2);
        assert_eq!(net.connections[0].link_index, Some(0));
        assert_eq!(net.connections[1].tl, None);
        let tl = net.tl_logic("C").unwrap();
        assert_eq!(tl.phases.len(), 2);
        assert_eq!(tl.phases[1].state, "gy");
        assert_eq!(tl.phases[0].name.as_deref(), Some("NS green"));
    }

    #[test]
    fn movement_and_heading() {
        let net = Net::from_xml(TINY_NET).unwrap();
        assert_eq!(net.movement("N2C", "C2W"), Some(Movement::Right));
        assert_eq!(net.movement("N2C", "C2N"), None);
        let heading = net.heading_at_end("N2C").unwrap();
        assert!(
            (heading + std::f64::consts::FRAC_PI_2).abs() < 1e-9,
            "southbound"
        );
        assert_eq!(
            net.incoming_edges("C")
                .map(|e| e.id.as_str())
                .collect::<Vec<_>>(),
            ["N2C"]
        );
    }

    #[test]
    fn rejects_malformed_shapes_and_xml() {
        let bad = TINY_NET.replace("-8.00,120.00 -8.00,13.60", "-8.00;120.00");
        assert!(matches!(
            Net::from_xml(&bad),
            Err(NetError::Shape { lane, .. }) if lane == "N2C_1"
        ));
        assert!(matches!(
            Net::from_xml("<net><edge id=\"x\">"),
            Err(NetError::Xml { .. })
        ));
    }

    #[test]
    fn an_osm_node_names_the_cluster_it_was_joined_into() {
        let net = Net::from_file(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("docs/examples/osm-divided/divided.net.xml"),
        )
        .unwrap();
        assert_eq!(net.junction_named("2"), Some("cluster_1_2"));
        assert_eq!(net.junction_named("1"), Some("cluster_1_2"));
        assert_eq!(net.junction_named("cluster_1_2"), Some("cluster_1_2"));
        assert_eq!(
            net.junction_named("3"),
            Some("3"),
            "a dead end is a junction"
        );
        assert_eq!(
            net.junction_named("12"),
            None,
            "not one of the cluster's nodes"
        );
        assert_eq!(net.junction_named(":cluster_1_2_18_0"), None, "internal");
        assert_eq!(
            net.crossroads(),
            "junctions of three or more approaches: cluster_1_2 (4 approaches, signalised)"
        );
    }
}
