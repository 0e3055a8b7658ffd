//! Signal groups: which traffic-light links a group is, and its colour in a SUMO state string.
//!
//! SUMO controls a junction link by link (one state character per link index). The paper speaks
//! of signal groups (north–south, east–west); a group here is named in the scenario by the
//! incoming edges whose **straight** movements it controls. Its colour is the colour of those
//! links, which must agree in every phase of the program (checked when the groups are built).

use std::collections::BTreeMap;

use crate::map::net::Net;
use crate::scene::SignalColour;

#[derive(Debug, thiserror::Error)]
pub enum SignalError {
    #[error("the network has no traffic light {0:?}")]
    NoTrafficLight(String),
    #[error("signal group {group:?}: edge {edge:?} has no straight movement controlled by {tl:?}")]
    NoLinks {
        group: String,
        edge: String,
        tl: String,
    },
    #[error("signal group {group:?}: its links disagree in phase {phase} ({state:?})")]
    Inconsistent {
        group: String,
        phase: usize,
        state: String,
    },
    #[error(
        "traffic-light state {state:?} is too short for link {index} or has an unknown character"
    )]
    BadState { state: String, index: usize },
}

/// The signal groups of one traffic light.
#[derive(Debug, Clone)]
pub struct SignalGroups {
    /// Group id → link indices of its straight movements (non-empty, sorted).
    links: BTreeMap<String, Vec<usize>>,
    /// Incoming edge → its group.
    edge_group: BTreeMap<String, String>,
}

impl SignalGroups {
    /// `groups`: group id → incoming edges. Checks the groups against every phase of the
    /// traffic light's program.
    pub fn new(
        net: &Net,
        tl: &str,
        groups: &BTreeMap<String, Vec<String>>,
    ) -> Result<Self, SignalError> {
        let logic = net
            .tl_logic(tl)
            .ok_or_else(|| SignalError::NoTrafficLight(tl.to_owned()))?;
        let mut links = BTreeMap::new();
        let mut edge_group = BTreeMap::new();
        for (group, edges) in groups {
            let mut idx = Vec::new();
            for edge in edges {
                let before = idx.len();
                idx.extend(
                    net.connections
                        .iter()
                        .filter(|c| &c.from == edge && c.dir == "s" && c.tl.as_deref() == Some(tl))
                        .filter_map(|c| c.link_index),
                );
                if idx.len() == before {
                    return Err(SignalError::NoLinks {
                        group: group.clone(),
                        edge: edge.clone(),
                        tl: tl.to_owned(),
                    });
                }
                edge_group.insert(edge.clone(), group.clone());
            }
            idx.sort_unstable();
            links.insert(group.clone(), idx);
        }
        let this = Self { links, edge_group };
        for (phase, p) in logic.phases.iter().enumerate() {
            for (group, idx) in &this.links {
                let colours = idx
                    .iter()
                    .map(|&i| this.link_colour(&p.state, i))
                    .collect::<Result<Vec<_>, _>>()?;
                if colours.windows(2).any(|w| w[0] != w[1]) {
                    return Err(SignalError::Inconsistent {
                        group: group.clone(),
                        phase,
                        state: p.state.clone(),
                    });
                }
            }
        }
        Ok(this)
    }

    /// The group controlling vehicles that arrive on `edge`, if any.
    pub fn group_of_edge(&self, edge: &str) -> Option<&str> {
        self.edge_group.get(edge).map(String::as_str)
    }

    /// Every group's colour in a state string of this traffic light.
    pub fn colours(&self, state: &str) -> Result<BTreeMap<String, SignalColour>, SignalError> {
        self.links
            .iter()
            .map(|(g, idx)| Ok((g.clone(), self.link_colour(state, idx[0])?)))
            .collect()
    }

    fn link_colour(&self, state: &str, index: usize) -> Result<SignalColour, SignalError> {
        state
            .chars()
            .nth(index)
            .and_then(SignalColour::from_sumo_char)
            .ok_or_else(|| SignalError::BadState {
                state: state.to_owned(),
                index,
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn net(states: &[&str]) -> Net {
        let phases: String = states
            .iter()
            .map(|s| format!(r#"<phase duration="10" state="{s}"/>"#))
            .collect();
        let xml = format!(
            r#"<net>
            <tlLogic id="C" type="static" programID="0" offset="0">{phases}</tlLogic>
            <connection from="N2C" to="C2S" fromLane="1" toLane="1" tl="C" linkIndex="0" dir="s"/>
            <connection from="N2C" to="C2S" fromLane="2" toLane="2" tl="C" linkIndex="1" dir="s"/>
            <connection from="N2C" to="C2W" fromLane="1" toLane="1" tl="C" linkIndex="2" dir="r"/>
            <connection from="E2C" to="C2W" fromLane="1" toLane="1" tl="C" linkIndex="3" dir="s"/>
            </net>"#
        );
        Net::from_xml(&xml).unwrap()
    }

    fn groups() -> BTreeMap<String, Vec<String>> {
        BTreeMap::from([
            ("ns".to_owned(), vec!["N2C".to_owned()]),
            ("ew".to_owned(), vec!["E2C".to_owned()]),
        ])
    }

    #[test]
    fn colours_follow_the_straight_links() {
        let g = SignalGroups::new(&net(&["GGgr", "yygr", "rrgG"]), "C", &groups()).unwrap();
        let c = g.colours("rrgG").unwrap();
        assert_eq!(c["ns"], SignalColour::Red);
        assert_eq!(c["ew"], SignalColour::Green);
        assert_eq!(g.colours("yygr").unwrap()["ns"], SignalColour::Yellow);
        assert_eq!(g.group_of_edge("E2C"), Some("ew"));
        assert_eq!(g.group_of_edge("C2S"), None);
        assert!(matches!(
            g.colours("G"),
            Err(SignalError::BadState { index: 3, .. })
        ));
    }

    #[test]
    fn rejects_groups_that_disagree_or_do_not_exist() {
        assert!(matches!(
            SignalGroups::new(&net(&["GGgr", "Gygr"]), "C", &groups()),
            Err(SignalError::Inconsistent { phase: 1, .. })
        ));
        let mut bad = groups();
        bad.insert("x".into(), vec!["S2C".into()]);
        assert!(matches!(
            SignalGroups::new(&net(&["GGgr"]), "C", &bad),
            Err(SignalError::NoLinks { .. })
        ));
        assert!(matches!(
            SignalGroups::new(&net(&["GGgr"]), "Z", &groups()),
            Err(SignalError::NoTrafficLight(_))
        ));
    }
}
