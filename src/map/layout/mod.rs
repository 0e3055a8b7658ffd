//! A map as the features see it: the junction's lanes, paths, crosswalks, stop lines and signal
//! heads drawn on the grid, the static raster X1, and what each movement must attend to.
//!
//! Built once per map from the SUMO net ([`Layout::new`]; the server caches it per map id), then
//! read by index: a matched [`Position`] carries its lane's index, and every lane holds its
//! role, stop line, heads, links and crosswalks ([`Lane`]); signal groups are [`GroupId`]s and
//! a frame's colours are resolved to them once ([`Layout::colours`]).

mod build;
#[cfg(test)]
pub(crate) mod tests;

use std::collections::{BTreeMap, HashMap};

use super::attention::LaneAttention;
use super::grid::Grid;
pub use super::lanes::{Colours, Crosswalk, GroupId, Lane, Link, Role, SignalHead, Strip};
use super::matching::Matcher;
use crate::scene::SignalColour;

/// Codes of the static map X1 (paper §III-C1: one channel, a distinct value per class). The
/// raster holds `code / MAX_CODE`. The dedicated turn lanes' codes (12, 13) came after the
/// shipped single-map model, and lie above 1 so that the classes it was trained on keep their
/// values (its maps rasterise as before).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u8)]
pub enum StaticClass {
    Background = 0,
    Sidewalk = 1,
    WalkingArea = 2,
    Crosswalk = 3,
    Junction = 4,
    /// Incoming lane allowing straight only (the paper's L1).
    LaneL1 = 5,
    /// Straight and left (L2).
    LaneL2 = 6,
    /// Straight and right (L3).
    LaneL3 = 7,
    /// Incoming lane with another set of movements.
    LaneOther = 8,
    Outgoing = 9,
    StopLine = 10,
    SignalHead = 11,
    /// Incoming lane allowing left turns only (a dedicated left lane).
    LaneLeft = 12,
    /// Right turns only.
    LaneRight = 13,
}

pub const MAX_CODE: f32 = 11.0;

#[derive(Debug, thiserror::Error)]
pub enum LayoutError {
    #[error("map {id}: {what}")]
    Invalid { id: String, what: String },
}

/// Where a vehicle is on the map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position<'a> {
    /// SUMO's id of the lane.
    pub lane: &'a str,
    /// The lane's index in [`Layout::lanes`].
    pub index: usize,
    /// Arc length of its centre along the lane, m.
    pub s: f64,
}

/// A left-hand map as the models read it: mirrored about the line x = `axis` (the junction's
/// x, so the grid stays the same square) into right-hand traffic
/// ([`Net::mirrored`](crate::map::Net::mirrored)) — the models were trained on right-hand
/// traffic only. Lanes and links keep their ids and indices; scenes are mirrored about the
/// same line before they are read ([`crate::scene::Frame::mirrored`]), and predicted headings
/// mirrored back.
#[derive(Debug, Clone)]
pub struct Mirrored {
    pub axis: f64,
    pub layout: Box<Layout>,
}

#[derive(Debug, Clone)]
pub struct Layout {
    pub id: String,
    pub grid: Grid,
    /// Vehicle lanes (incoming, internal, outgoing, other), sorted by SUMO lane id.
    pub lanes: Vec<Lane>,
    /// Links sorted by SUMO link index.
    pub links: Vec<Link>,
    /// Signal heads, lane after lane (in `lanes`' order), left to right.
    pub heads: Vec<SignalHead>,
    /// Crosswalks sorted by crossing edge id.
    pub crosswalks: Vec<Crosswalk>,
    /// The signal groups' ids, sorted: [`GroupId`] `g` is `groups[g]`.
    pub groups: Vec<String>,
    /// Sidewalk strips, walking-area polygons and the junction outline (for X1 and pictures).
    pub sidewalks: Vec<Strip>,
    pub walking_areas: Vec<Vec<[f64; 2]>>,
    pub junction_shape: Vec<[f64; 2]>,
    /// Outlines of the other junctions in the area (drawn as junction in X1).
    pub other_junctions: Vec<Vec<[f64; 2]>>,
    /// X1: `[H, W]`, `code / MAX_CODE`.
    pub x1: Vec<f32>,
    /// Left-hand traffic only (the net's `lefthand`): this map mirrored into right-hand
    /// traffic, which is what the models read ([`Self::for_model`]).
    pub mirrored: Option<Mirrored>,
    /// Lane indices by SUMO id.
    by_id: HashMap<String, usize>,
    pub(crate) matcher: Matcher,
    /// Per lane of `lanes` (in its order), the cell sets its vehicles' masks are made of.
    attention: Vec<LaneAttention>,
}

impl Layout {
    /// Vehicles drive on the left here.
    pub fn left_hand(&self) -> bool {
        self.mirrored.is_some()
    }

    /// The layout the models read: this one, or for left-hand traffic its mirror image.
    pub fn for_model(&self) -> &Layout {
        self.mirrored.as_ref().map_or(self, |m| &m.layout)
    }

    /// For left-hand traffic, the line x = axis the model's layout mirrors scenes about.
    pub fn mirror_axis(&self) -> Option<f64> {
        self.mirrored.as_ref().map(|m| m.axis)
    }

    /// Map matching: the vehicle lane whose strip holds `(x, y)` and whose direction there is
    /// within 45° of `yaw`; the closest such lane (lateral offset plus 2 m per radian of
    /// heading error). Uses only what a sensor sees — position and heading.
    pub fn locate(&self, x: f64, y: f64, yaw: f64) -> Option<Position<'_>> {
        let (index, s) = self.matcher.locate(&self.grid, x, y, yaw)?;
        Some(Position {
            lane: &self.lanes[index].id,
            index,
            s,
        })
    }

    /// The cell sets of the masks of vehicles on the lane at `p`.
    pub fn attention(&self, p: &Position<'_>) -> &LaneAttention {
        &self.attention[p.index]
    }

    /// The same layout with every lane's links joined at mask time (for tests of that path,
    /// which the shipped map's lanes, with few links, do not take).
    #[cfg(test)]
    pub(crate) fn joining_links_at_mask_time(mut self) -> Self {
        self.attention = super::attention::lane_attention(
            &self.lanes,
            &self.links,
            &self.heads,
            &self.crosswalks,
            self.grid.len(),
            0,
        );
        self
    }

    /// The lane with SUMO id `id`.
    pub fn lane(&self, id: &str) -> Option<&Lane> {
        self.by_id.get(id).map(|&i| &self.lanes[i])
    }

    /// The lane at `p`.
    pub fn lane_at(&self, p: &Position<'_>) -> &Lane {
        &self.lanes[p.index]
    }

    /// The signal heads at the end of lane `lane` (an index; one per group of its links).
    pub fn heads_of(&self, lane: usize) -> impl Iterator<Item = &SignalHead> + '_ {
        self.lanes[lane].heads.iter().map(|&h| &self.heads[h])
    }

    /// The links starting from lane `lane` (an index), by link index.
    pub fn links_from(&self, lane: usize) -> impl Iterator<Item = &Link> + '_ {
        self.lanes[lane].links.iter().map(|&l| &self.links[l])
    }

    /// The crosswalks over lane `lane`'s edge (an index).
    pub fn crosswalks_of(&self, lane: usize) -> impl Iterator<Item = &Crosswalk> + '_ {
        self.lanes[lane]
            .crosswalks
            .iter()
            .map(|&c| &self.crosswalks[c])
    }

    /// The group with id `id`.
    pub fn group(&self, id: &str) -> Option<GroupId> {
        self.groups
            .binary_search_by(|g| g.as_str().cmp(id))
            .ok()
            .map(|g| GroupId(g as u16))
    }

    /// The id of group `g`.
    pub fn group_name(&self, g: GroupId) -> &str {
        &self.groups[usize::from(g.0)]
    }

    /// A frame's colours by group, resolved once for every vehicle of the frame.
    pub fn colours(&self, signals: &BTreeMap<String, SignalColour>) -> Colours {
        Colours::resolve(&self.groups, signals)
    }

    /// The centre of the grid (the junction's position), m: X4's positions are relative to
    /// it, so a map and its scenes moved together give the same features.
    pub fn centre(&self) -> [f64; 2] {
        let half = 0.5 * self.grid.cells as f64 * self.grid.resolution;
        [self.grid.x0 + half, self.grid.y0 + half]
    }
}
