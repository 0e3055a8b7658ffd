//! The answer's shape as the command lines ask for it: `--layout` and `--omit`, onto
//! `PredictOptions`.

use crate::api;

/// How each vehicle's futures come back.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Layout {
    /// A message per point and per step (the server's default).
    Points,
    /// Flat float arrays per vehicle: a third of the bytes, no message per point.
    Packed,
}

/// What an answer may leave out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Omit {
    /// The K samples: the per-step statistics alone.
    Samples,
    /// The per-step statistics.
    Stats,
    /// Positions: speed and yaw alone (packed only).
    Positions,
}

/// `--layout` and `--omit`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct AnswerArgs {
    /// The layout (default: the request's, else points).
    #[arg(long, value_enum)]
    pub layout: Option<Layout>,
    /// Parts of the answer to leave out (comma-separated).
    #[arg(long, value_enum, value_delimiter = ',')]
    pub omit: Vec<Omit>,
}

impl AnswerArgs {
    /// Sets `options`' layout and omissions (the server checks the combination).
    pub fn apply(&self, options: &mut api::PredictOptions) {
        if let Some(layout) = self.layout {
            options.layout = match layout {
                Layout::Points => api::AnswerLayout::Points,
                Layout::Packed => api::AnswerLayout::Packed,
            } as i32;
        }
        for o in &self.omit {
            match o {
                Omit::Samples => options.omit_samples = true,
                Omit::Stats => options.omit_stats = true,
                Omit::Positions => options.omit_positions = true,
            }
        }
    }
}
