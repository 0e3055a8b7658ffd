//! A map registered at run time: the request checked, its net read within bounds, and the map
//! built on the model's grid — or the reason it cannot be, naming what is wrong. Nothing here
//! touches the served maps: the admin path swaps the entry in only once it is whole.
//!
//! A net is untrusted input. Before the XML deserialiser sees it, a streaming scan refuses a
//! DTD (so no entity can expand: the billion-laughs bomb), nesting deeper than a SUMO net has,
//! and more elements than [`MAX_ELEMENTS`] (each costs memory once deserialised); gzip is
//! inflated only up to the byte limit (a gzip bomb stops there).

use std::collections::BTreeMap;
use std::io::Read;
use std::time::SystemTime;

use maip_api::v1 as pb;
use quick_xml::events::Event;

use super::{MapEntry, Source};
use crate::map::{Net, net::NetError};
use crate::model::ArtifactMeta;

/// A net's size, uncompressed, by default (`--max-net-bytes`): the shipped nets are 10–35 KB;
/// a district's around a junction is a few MB.
pub const DEFAULT_MAX_NET_BYTES: usize = 16 << 20;
/// XML elements in a net: a district's net has tens of thousands.
pub const MAX_ELEMENTS: usize = 500_000;
/// Element nesting: a SUMO net is 4 deep (net, edge, lane, param).
pub const MAX_DEPTH: usize = 64;
/// Group names, and the links a group may name.
const MAX_GROUPS: usize = 256;
const MAX_GROUP_LINKS: usize = 1024;
/// A junction further than this from the net's origin is a unit error or an attack, m.
const MAX_COORDINATE_M: f64 = 1.0e7;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct Refusal {
    /// The request's field (`net`, `junction`, `signalGroups[2].id`).
    pub field: String,
    pub message: String,
}

fn refuse(field: impl Into<String>, message: impl Into<String>) -> Refusal {
    Refusal {
        field: field.into(),
        message: message.into(),
    }
}

/// Checks a map id ([`crate::map::check_id`]'s rule).
pub fn map_id(field: &str, id: &str) -> Result<(), Refusal> {
    crate::map::check_id(id).map_err(|message| refuse(field, message))
}

/// The net's bytes as text: inflated if gzip (by its magic number), at most `max` bytes, UTF-8.
pub fn net_text(bytes: &[u8], max: usize) -> Result<String, Refusal> {
    if bytes.is_empty() {
        return Err(refuse(
            "net",
            "is empty: give a SUMO .net.xml, or it gzipped",
        ));
    }
    let raw = if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut out = Vec::new();
        flate2::read::GzDecoder::new(bytes)
            .take(max as u64 + 1)
            .read_to_end(&mut out)
            .map_err(|e| refuse("net", format!("is not valid gzip: {e}")))?;
        if out.len() > max {
            return Err(refuse(
                "net",
                format!("inflates to more than the limit of {max} bytes"),
            ));
        }
        out
    } else {
        if bytes.len() > max {
            return Err(refuse(
                "net",
                format!("{} bytes; at most {max}", bytes.len()),
            ));
        }
        bytes.to_vec()
    };
    String::from_utf8(raw).map_err(|e| {
        refuse(
            "net",
            format!("is not UTF-8 (at byte {})", e.utf8_error().valid_up_to()),
        )
    })
}

/// The streaming scan: well-formed, no DTD, bounded depth and element count, rooted at `<net>`.
pub fn scan_xml(text: &str) -> Result<(), Refusal> {
    let mut reader = quick_xml::Reader::from_str(text);
    let (mut depth, mut elements, mut root) = (0usize, 0usize, false);
    let at = |r: &quick_xml::Reader<&[u8]>| r.buffer_position();
    loop {
        let event = reader.read_event().map_err(|e| {
            refuse(
                "net",
                format!("is not well-formed XML (at byte {}): {e}", at(&reader)),
            )
        })?;
        match event {
            Event::DocType(_) => {
                return Err(refuse(
                    "net",
                    "has a DTD (<!DOCTYPE>); a SUMO net has none, and entities are not expanded",
                ));
            }
            Event::Start(ref e) | Event::Empty(ref e) => {
                if depth == 0 {
                    if root {
                        return Err(refuse("net", "has more than one root element"));
                    }
                    if e.name().0 != "net" {
                        return Err(refuse(
                            "net",
                            format!(
                                "its root element is <{}>, not a SUMO <net>",
                                e.name().0.chars().take(64).collect::<String>()
                            ),
                        ));
                    }
                    root = true;
                }
                elements += 1;
                if elements > MAX_ELEMENTS {
                    return Err(refuse(
                        "net",
                        format!("has more than {MAX_ELEMENTS} elements"),
                    ));
                }
                if matches!(event, Event::Start(_)) {
                    depth += 1;
                    if depth > MAX_DEPTH {
                        return Err(refuse(
                            "net",
                            format!("nests elements more than {MAX_DEPTH} deep"),
                        ));
                    }
                }
            }
            Event::End(_) => depth = depth.saturating_sub(1),
            Event::Eof => break,
            _ => {}
        }
    }
    if !root {
        return Err(refuse("net", "has no <net> element"));
    }
    if depth != 0 {
        return Err(refuse("net", "ends before its elements are closed"));
    }
    Ok(())
}

/// Values a built net must have for the grid arithmetic to mean anything.
fn plausible(net: &Net, junction: &str) -> Result<(), Refusal> {
    let Some(j) = net.junctions.get(junction) else {
        let hint = match net.junction_named(junction) {
            Some(cluster) => format!(
                "OpenStreetMap node {} was joined into junction {}: register that",
                super::quote(junction),
                super::quote(cluster)
            ),
            None => net.crossroads(),
        };
        return Err(refuse(
            "junction",
            format!("the net has no junction {}; {hint}", super::quote(junction)),
        ));
    };
    if !(j.x.abs() <= MAX_COORDINATE_M && j.y.abs() <= MAX_COORDINATE_M) {
        return Err(refuse(
            "net",
            format!(
                "junction {} is at ({}, {}) m; positions must be finite and within {MAX_COORDINATE_M} m",
                super::quote(junction),
                j.x,
                j.y
            ),
        ));
    }
    for lane in net.lanes.values() {
        let bad_point = lane
            .shape
            .iter()
            .any(|p| !(p[0].abs() <= MAX_COORDINATE_M && p[1].abs() <= MAX_COORDINATE_M));
        if bad_point || !(lane.width > 0.0 && lane.width <= 50.0) || !lane.length.is_finite() {
            return Err(refuse(
                "net",
                format!(
                    "lane {} has a shape, width or length no road has",
                    super::quote(&lane.id)
                ),
            ));
        }
    }
    Ok(())
}

/// The names a request gives signal groups, as `scenario.toml` gives them.
fn group_names(groups: &[pb::SignalGroupName]) -> Result<BTreeMap<String, Vec<String>>, Refusal> {
    if groups.len() > MAX_GROUPS {
        return Err(refuse(
            "signalGroups",
            format!("{} groups; at most {MAX_GROUPS}", groups.len()),
        ));
    }
    let mut names = BTreeMap::new();
    for (i, g) in groups.iter().enumerate() {
        crate::map::signals::check_group_name(&g.id)
            .map_err(|message| refuse(format!("signalGroups[{i}].id"), message))?;
        if g.links.is_empty() || g.links.len() > MAX_GROUP_LINKS {
            return Err(refuse(
                format!("signalGroups[{i}].links"),
                format!("must name 1..{MAX_GROUP_LINKS} links"),
            ));
        }
        if names.insert(g.id.clone(), g.links.clone()).is_some() {
            return Err(refuse(
                format!("signalGroups[{i}].id"),
                format!("{} is named twice", super::quote(&g.id)),
            ));
        }
    }
    Ok(names)
}

/// Builds the map a registration describes, on the model's grid. `at`: its registration time
/// (kept in the store, so a restart reports the same).
pub fn build(
    req: &pb::RegisterMapRequest,
    meta: &ArtifactMeta,
    max_net_bytes: usize,
    at: SystemTime,
) -> Result<MapEntry, Refusal> {
    map_id("mapId", &req.map_id)?;
    if req.junction.is_empty() {
        return Err(refuse(
            "junction",
            "must name the junction the map is centred on",
        ));
    }
    let (resolution, cells) = (meta.model.resolution_m, meta.model.grid_cells);
    let want = 0.5 * resolution * cells as f64;
    // 0 (unset): the model's.
    let half = if req.area_half_size_m == 0.0 {
        want
    } else {
        req.area_half_size_m
    };
    if !(half.is_finite() && ((2.0 * half / resolution) - cells as f64).abs() < 1e-6) {
        return Err(refuse(
            "areaHalfSizeM",
            format!(
                "{half} m does not give the model's grid ({cells} cells of {resolution} m): it must be {want} m"
            ),
        ));
    }
    let names = group_names(&req.signal_groups)?;
    let text = net_text(&req.net, max_net_bytes)?;
    scan_xml(&text)?;
    let net = Net::from_xml(&text).map_err(|e| match e {
        NetError::Xml { source, .. } => refuse("net", format!("is not a SUMO network: {source}")),
        other => refuse("net", other.to_string()),
    })?;
    plausible(&net, &req.junction)?;
    let source = crate::map::Source {
        junction: &req.junction,
        names: &names,
        area_half_size_m: half,
    };
    let (groups, layout) =
        crate::map::build(&req.map_id, &net, &source, resolution).map_err(|e| match e {
            crate::map::MapError::Signals(e) => refuse("signalGroups", e.to_string()),
            other => refuse("net", other.to_string()),
        })?;
    if layout.lanes.is_empty() {
        return Err(refuse(
            "net",
            format!(
                "has no vehicle lanes within {half} m of junction {}",
                super::quote(&req.junction)
            ),
        ));
    }
    let groups = groups.ids().map(str::to_owned).collect();
    Ok(MapEntry::new(
        &req.map_id,
        layout,
        groups,
        meta,
        Source::Registered(at),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_ids_are_file_and_url_safe() {
        for ok in ["a", "five-arm", "district_7.v2", &"x".repeat(64)] {
            assert_eq!(map_id("mapId", ok), Ok(()), "{ok}");
        }
        for bad in [
            "",
            ".hidden",
            "a/b",
            "..",
            "a b",
            "é",
            "a\0",
            &"x".repeat(65),
        ] {
            assert!(map_id("mapId", bad).is_err(), "{bad:?}");
        }
    }

    /// Names as maip derives them (an OSM net's way ids) and as `scenario init` writes them
    /// can be declared; what would break a JSON consumer or the viewer cannot.
    #[test]
    fn group_names_take_the_derived_and_compass_names() {
        let group = |id: &str| pb::SignalGroupName {
            id: id.into(),
            links: vec!["E2J".into()],
        };
        for ok in [
            "ns",
            "N.slr+S.slr",
            "E.l+W.l",
            "-11.slr+10#1.slr",
            "NNE.s",
            "E2J:l",
        ] {
            assert!(group_names(&[group(ok)]).is_ok(), "{ok}");
        }
        for bad in ["", "n s", "a\"b", "<b>", "é", &"x".repeat(129)] {
            let refused = group_names(&[group(bad)]).unwrap_err();
            assert_eq!(refused.field, "signalGroups[0].id", "{bad:?}");
        }
    }

    #[test]
    fn the_scan_refuses_dtds_depth_and_other_roots() {
        assert_eq!(scan_xml("<net><edge id=\"a\"/></net>"), Ok(()));
        let laughs = "<?xml version=\"1.0\"?><!DOCTYPE net [<!ENTITY a \"aaaa\"><!ENTITY b \"&a;&a;\">]><net>&b;</net>";
        assert!(scan_xml(laughs).unwrap_err().message.contains("DTD"));
        let deep = format!("<net>{}{}</net>", "<a>".repeat(100), "</a>".repeat(100));
        assert!(scan_xml(&deep).unwrap_err().message.contains("deep"));
        assert!(scan_xml("<html/>").unwrap_err().message.contains("<html>"));
        assert!(scan_xml("<net><edge>").is_err());
        assert!(scan_xml("").is_err());
        assert!(scan_xml("<net/><net/>").is_err());
    }

    #[test]
    fn an_unknown_junction_is_answered_with_what_to_register() {
        let net = Net::from_file(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("docs/examples/osm-divided/divided.net.xml"),
        )
        .unwrap();
        assert_eq!(plausible(&net, "cluster_1_2"), Ok(()));
        // An OSM node joined into a cluster: the cluster's id.
        let e = plausible(&net, "2").unwrap_err();
        assert_eq!(e.field, "junction");
        assert!(
            e.message
                .contains("node \"2\" was joined into junction \"cluster_1_2\""),
            "{e}"
        );
        // Else the junctions a map could be centred on, not the first ids by name (here dead
        // ends "3", "4", …).
        let e = plausible(&net, "nowhere").unwrap_err();
        assert!(
            e.message.ends_with(
                "junctions of three or more approaches: cluster_1_2 (4 approaches, signalised)"
            ),
            "{e}"
        );
    }

    #[test]
    fn gzip_is_inflated_only_up_to_the_limit() {
        use std::io::Write;
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        gz.write_all(&vec![b' '; 1 << 20]).unwrap();
        let bomb = gz.finish().unwrap();
        assert!(bomb.len() < 4096, "{} bytes", bomb.len());
        let e = net_text(&bomb, 1000).unwrap_err();
        assert!(e.message.contains("inflates to more than"), "{e}");
        assert_eq!(net_text(&bomb, 2 << 20).unwrap().len(), 1 << 20);
        assert!(net_text(&[0x1f, 0x8b, 1, 2, 3], 1000).is_err());
        assert!(
            net_text(&[0xff, 0xfe], 1000)
                .unwrap_err()
                .message
                .contains("UTF-8")
        );
    }
}
