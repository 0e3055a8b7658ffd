//! Teleports and collisions: the vehicles whose recorded motion is not real driving.
//!
//! SUMO teleports a vehicle that has waited too long (a jam or a deadlock) and, with
//! `collision.action=warn`, lets colliding vehicles drive on. Both are flagged in the episode.

use std::collections::BTreeSet;
use std::io::BufRead;

use super::SimError;
use super::xml::{Attrs, Node, walk};

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Incidents {
    /// Vehicles SUMO teleported.
    pub teleported: BTreeSet<String>,
    /// Vehicles in a collision (as collider or victim; persons are not listed).
    pub collided: BTreeSet<String>,
    /// Collision records, including those with pedestrians.
    pub collisions: usize,
}

impl Incidents {
    pub fn flagged(&self) -> BTreeSet<String> {
        self.teleported.union(&self.collided).cloned().collect()
    }

    /// Teleport warnings of SUMO's log: `Warning: Teleporting vehicle 'X'; waited too long ...`.
    pub fn read_log(&mut self, log: &str) {
        const MARK: &str = "Teleporting vehicle '";
        for line in log.lines() {
            if let Some(rest) = line.split_once(MARK).map(|(_, r)| r)
                && let Some((id, _)) = rest.split_once('\'')
            {
                self.teleported.insert(id.to_owned());
            }
        }
    }

    /// `--collision-output`: `<collision collider=".." victim=".." .../>`. Colliders and victims
    /// can be persons; only ids for which `is_vehicle` holds (vehicles of the route output) are
    /// flagged.
    pub fn read_collisions<R: BufRead>(
        &mut self,
        source: &str,
        input: R,
        is_vehicle: impl Fn(&str) -> bool,
    ) -> Result<(), SimError> {
        walk(source, input, |node| {
            if let Node::Open(e) = node
                && e.name().as_ref() == "collision"
            {
                let a = Attrs::new(source, e)?;
                self.collisions += 1;
                for key in ["collider", "victim"] {
                    if let Some(id) = a.opt(key)
                        && is_vehicle(id)
                    {
                        self.collided.insert(id.to_owned());
                    }
                }
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn teleports_from_the_log() {
        let mut i = Incidents::default();
        i.read_log(
            "Loading done.\nWarning: Teleporting vehicle 'N_left.7'; waited too long (wrong lane), lane='N2C_2', time=812.40.\n\
             Warning: Vehicle 'N_left.7' ends teleporting on edge 'C2E', time=813.00.\n",
        );
        assert_eq!(i.teleported, BTreeSet::from(["N_left.7".to_owned()]));
    }

    #[test]
    fn collisions_flag_vehicles_only() {
        let xml = r#"<collisions>
            <collision time="369.40" type="collision" lane=":C_24_0" pos="3.1" collider="S_right.2" victim="walk_Sb.6" colliderType="compact" victimType="ped_fast"/>
            <collision time="400.00" type="collision" lane="N2C_1" pos="50" collider="N_straight.4" victim="N_straight.3"/>
        </collisions>"#;
        let mut i = Incidents::default();
        i.read_collisions("fixture", xml.as_bytes(), |id| !id.starts_with("walk"))
            .unwrap();
        assert_eq!(i.collisions, 2);
        assert_eq!(i.collided.len(), 3);
        assert!(!i.collided.contains("walk_Sb.6"));
        assert_eq!(i.flagged().len(), 3);
    }
}
