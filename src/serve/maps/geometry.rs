//! A served map's geometry on the wire (`GetMapGeometry`, `GET /v1/maps/{id}/geometry`): what
//! its rasters are drawn from, read off the [`Layout`] the features use, so that a viewer draws
//! the lanes, stop lines and heads exactly where X1 and X2 have them.

use maip_api::v1 as pb;

use crate::map::layout::{Layout, Role, Strip};
use crate::scene::Movement;

fn point([x, y]: [f64; 2]) -> pb::Point {
    pb::Point { x, y }
}

fn points(line: &[[f64; 2]]) -> Vec<pb::Point> {
    line.iter().copied().map(point).collect()
}

fn strip(s: &Strip) -> pb::Strip {
    pb::Strip {
        centre: points(&s.line),
        width: s.width,
    }
}

fn polygon(p: &[[f64; 2]]) -> pb::Polygon {
    pb::Polygon { points: points(p) }
}

fn movement(m: Movement) -> i32 {
    match m {
        Movement::Straight => pb::Movement::Straight,
        Movement::Left => pb::Movement::Left,
        Movement::Right => pb::Movement::Right,
    }
    .into()
}

/// The geometry of `layout`, served as `info`.
pub fn of(layout: &Layout, info: pb::MapInfo) -> pb::MapGeometry {
    let lanes = layout
        .lanes
        .iter()
        .map(|lane| {
            let (role, movements) = match &lane.role {
                Role::Incoming { movements, .. } => (pb::LaneRole::Incoming, Some(movements)),
                Role::Internal { .. } => (pb::LaneRole::Internal, None),
                Role::Outgoing => (pb::LaneRole::Outgoing, None),
                Role::Other { movements } => (pb::LaneRole::Other, Some(movements)),
            };
            pb::LaneGeometry {
                id: lane.id.clone(),
                strip: Some(strip(&lane.strip)),
                role: role.into(),
                movements: movements
                    .into_iter()
                    .flatten()
                    .map(|&m| movement(m))
                    .collect(),
                stop_line: lane.stop_bar.iter().flat_map(|b| b.map(point)).collect(),
            }
        })
        .collect();
    pb::MapGeometry {
        map: Some(info),
        lanes,
        crosswalks: layout
            .crosswalks
            .iter()
            .map(|c| pb::Crosswalk {
                id: c.id.clone(),
                strip: Some(strip(&c.strip)),
            })
            .collect(),
        signal_heads: layout
            .heads
            .iter()
            .map(|h| pb::SignalHead {
                lane_id: layout.lanes[h.lane].id.clone(),
                group: layout.group_name(h.group).to_owned(),
                position: Some(point(h.at)),
            })
            .collect(),
        sidewalks: layout.sidewalks.iter().map(strip).collect(),
        walking_areas: layout.walking_areas.iter().map(|w| polygon(w)).collect(),
        junction: Some(polygon(&layout.junction_shape)),
        other_junctions: layout.other_junctions.iter().map(|j| polygon(j)).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped() -> Layout {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/intersection");
        let scenario = crate::scenario::Scenario::load(&dir).expect("the shipped scenario loads");
        crate::map::load(&scenario, crate::map::DEFAULT_RESOLUTION)
            .expect("the shipped map builds")
            .2
    }

    #[test]
    fn every_incoming_lane_has_a_stop_line_across_its_end_and_every_head_a_group() {
        let layout = shipped();
        let g = of(&layout, pb::MapInfo::default());
        let incoming: Vec<_> = g
            .lanes
            .iter()
            .filter(|l| l.role() == pb::LaneRole::Incoming)
            .collect();
        assert!(!incoming.is_empty());
        for lane in &incoming {
            let s = lane.strip.as_ref().expect("a strip");
            let end = s.centre.last().expect("two points");
            assert_eq!(lane.stop_line.len(), 2, "{}", lane.id);
            let (a, b) = (&lane.stop_line[0], &lane.stop_line[1]);
            // As long as the lane is wide, centred 0.5 m before its end.
            let length = ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)).sqrt();
            assert!((length - s.width).abs() < 1e-9, "{} {length}", lane.id);
            let mid = ((a.x + b.x) / 2.0 - end.x).hypot((a.y + b.y) / 2.0 - end.y);
            assert!((mid - 0.5).abs() < 1e-9, "{} {mid}", lane.id);
            assert!(!lane.movements.is_empty(), "{}", lane.id);
        }
        for lane in g
            .lanes
            .iter()
            .filter(|l| l.role() != pb::LaneRole::Incoming)
        {
            assert!(lane.stop_line.is_empty(), "{}", lane.id);
        }
        assert_eq!(g.signal_heads.len(), layout.heads.len());
        for h in &g.signal_heads {
            assert!(layout.groups.contains(&h.group), "{}", h.group);
            assert!(incoming.iter().any(|l| l.id == h.lane_id));
        }
        assert_eq!(g.crosswalks.len(), layout.crosswalks.len());
        assert!(g.junction.as_ref().is_some_and(|j| j.points.len() >= 3));
    }

    #[test]
    fn a_head_stands_where_its_cells_are() {
        let layout = shipped();
        for h in &layout.heads {
            let (cx, cy) = h.cells.iter().fold((0.0, 0.0), |(x, y), &c| {
                let g = &layout.grid;
                let [px, py] = g.centre(c / g.cells, c % g.cells);
                (x + px, y + py)
            });
            let n = h.cells.len() as f64;
            let d = (cx / n - h.at[0]).hypot(cy / n - h.at[1]);
            assert!(d < 1.0, "head at {:?}, its cells around {d} m off", h.at);
        }
    }
}
