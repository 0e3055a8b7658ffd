//! What the demand and SUMO's route output say about each vehicle: its type's footprint and the
//! edges of its route.

use std::collections::BTreeMap;
use std::io::BufRead;

use super::SimError;
use super::xml::{Attrs, Node, walk};

/// Footprint of a vehicle type, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    pub length: f64,
    pub width: f64,
    /// A cyclist (`vClass="bicycle"`): recorded among the pedestrians, as a road user that
    /// vehicles yield to and that is never predicted.
    pub bicycle: bool,
}

/// Every `<vType>` of a route file (also inside `<vTypeDistribution>`), by id. Types of vehicles
/// must give `length` and `width`: SUMO's class defaults differ between versions.
pub fn read_vtypes<R: BufRead>(
    source: &str,
    input: R,
) -> Result<BTreeMap<String, Option<Footprint>>, SimError> {
    let mut out = BTreeMap::new();
    walk(source, input, |node| {
        if let Node::Open(e) = node
            && e.name().as_ref() == "vType"
        {
            let a = Attrs::new(source, e)?;
            let footprint = match (a.opt_f64("length")?, a.opt_f64("width")?) {
                (Some(length), Some(width)) => Some(Footprint {
                    length,
                    width,
                    bicycle: a.opt("vClass") == Some("bicycle"),
                }),
                _ => None,
            };
            out.insert(a.str("id")?.to_owned(), footprint);
        }
        Ok(())
    })?;
    Ok(out)
}

/// Route edges per vehicle from `--vehroute-output` (persons are skipped).
pub fn read_vehroutes<R: BufRead>(
    source: &str,
    input: R,
) -> Result<BTreeMap<String, Vec<String>>, SimError> {
    let mut out = BTreeMap::new();
    let mut vehicle: Option<String> = None;
    walk(source, input, |node| {
        match node {
            Node::Open(e) => match e.name().as_ref() {
                "vehicle" => vehicle = Some(Attrs::new(source, e)?.str("id")?.to_owned()),
                "route" => {
                    if let Some(id) = &vehicle {
                        let a = Attrs::new(source, e)?;
                        let edges = a.str("edges")?.split_whitespace().map(str::to_owned);
                        out.insert(id.clone(), edges.collect());
                    }
                }
                _ => {}
            },
            Node::Close("vehicle") => vehicle = None,
            Node::Close(_) => {}
        }
        Ok(())
    })?;
    Ok(out)
}

/// The `route-files` of a `.sumocfg` (comma-separated, relative to the config).
pub fn sumocfg_route_files<R: BufRead>(source: &str, input: R) -> Result<Vec<String>, SimError> {
    let mut out = Vec::new();
    walk(source, input, |node| {
        if let Node::Open(e) = node
            && e.name().as_ref() == "route-files"
        {
            let a = Attrs::new(source, e)?;
            out.extend(a.str("value")?.split(',').map(|s| s.trim().to_owned()));
        }
        Ok(())
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vtypes_inside_distributions() {
        let xml = r#"<routes>
            <vTypeDistribution id="cars">
                <vType id="compact" probability="0.3" length="3.8" width="1.7"/>
                <vType id="van" probability="0.7" length="6.5" width="2.1"/>
            </vTypeDistribution>
            <vType id="ped" vClass="pedestrian"/>
            <vType id="bike" vClass="bicycle" length="1.7" width="0.65"/>
        </routes>"#;
        let t = read_vtypes("fixture", xml.as_bytes()).unwrap();
        assert_eq!(
            t["van"],
            Some(Footprint {
                length: 6.5,
                width: 2.1,
                bicycle: false,
            })
        );
        assert_eq!(t["ped"], None);
        assert!(t["bike"].unwrap().bicycle);
    }

    #[test]
    fn vehroutes_skip_persons() {
        let xml = r#"<routes>
            <person id="walk_Eb.0" type="ped_slow" depart="15.262">
                <walk edges="E2C C2E" arrivalPos="12.000"/>
            </person>
            <vehicle id="S_left.0" type="compact" depart="0.200" arrival="18.800">
                <route edges="S2C C2W"/>
            </vehicle>
        </routes>"#;
        let r = read_vehroutes("fixture", xml.as_bytes()).unwrap();
        assert_eq!(r.len(), 1);
        assert_eq!(r["S_left.0"], ["S2C", "C2W"]);
    }

    #[test]
    fn route_files_of_a_config() {
        let xml = r#"<configuration><input>
            <net-file value="a.net.xml"/><route-files value="a.rou.xml, b.rou.xml"/>
        </input></configuration>"#;
        assert_eq!(
            sumocfg_route_files("fixture", xml.as_bytes()).unwrap(),
            ["a.rou.xml", "b.rou.xml"]
        );
    }
}
