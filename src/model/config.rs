//! Every size of the network in one `Config`, with the paper's values as defaults (§IV-B) where
//! the paper gives them and ours (documented) where it does not.

use burn::config::Config;
use serde::{Deserialize, Serialize};

use crate::features::InputFrame;

/// The paper's method and its comparison variants (§IV-C1), all built from the same blocks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// CNN1–3 + LSTM → X_out → CVAE (decoder sampled with z ~ N(0, I) at inference).
    Maip,
    /// The same network without the CVAE: X_out → two FC-16 layers → T_p × (speed, yaw),
    /// deterministic (the paper's ± std comes from an ensemble).
    CnnLstm,
    /// MAIP with X4 through fully connected layers instead of the LSTM.
    CnnCvae,
    /// MAIP trained for T_p = 1 and applied recursively, each prediction fed back into X4.
    MaipRecursive,
}

impl ModelKind {
    pub const ALL: [Self; 4] = [
        Self::Maip,
        Self::CnnLstm,
        Self::CnnCvae,
        Self::MaipRecursive,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Self::Maip => "maip",
            Self::CnnLstm => "cnn-lstm",
            Self::CnnCvae => "cnn-cvae",
            Self::MaipRecursive => "maip-recursive",
        }
    }

    /// The paper's name for it, as Table I prints it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Maip => "MAIP",
            Self::CnnLstm => "CNN-LSTM",
            Self::CnnCvae => "CNN-CVAE",
            Self::MaipRecursive => "MAIP-Recursive",
        }
    }

    /// Whether a CVAE head (latent z) is trained and sampled.
    pub fn generative(self) -> bool {
        !matches!(self, Self::CnnLstm)
    }

    /// Whether X4 goes through the LSTM (else through fully connected layers).
    pub fn uses_lstm(self) -> bool {
        !matches!(self, Self::CnnCvae)
    }

    pub fn recursive(self) -> bool {
        matches!(self, Self::MaipRecursive)
    }
}

impl std::fmt::Display for ModelKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ModelKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                let names: Vec<_> = Self::ALL.iter().map(|k| k.name()).collect();
                format!("unknown model {s:?}; one of {}", names.join(", "))
            })
    }
}

/// The network's sizes. `T_h`, `T_p` are in frames at 5 Hz.
#[derive(Config, Debug, PartialEq)]
pub struct ModelConfig {
    #[config(default = "ModelKind::Maip")]
    pub kind: ModelKind,
    /// T_h: frames of history in X2, X3, X4 (the paper's 2 s).
    #[config(default = 10)]
    pub history: usize,
    /// T_p: frames predicted (the paper's 1 s). The recursive variant's network predicts one
    /// frame and is rolled out T_p times.
    #[config(default = 5)]
    pub horizon: usize,
    /// Cells per side of the grids X1..X3 (H = W).
    #[config(default = 100)]
    pub grid_cells: usize,
    /// Metres per grid cell (100 cells of 1 m cover the paper's 100 m × 100 m area).
    #[config(default = 1.0)]
    pub resolution_m: f64,
    /// Columns of X4 (`features::STATE_FEATURES`).
    #[config(default = 8)]
    pub state_features: usize,
    /// Output channels of each 3×3 convolution of CNN1..3 (stride 2, padding 1, ReLU). The
    /// paper gives the kernel, not the depth: four stride-2 layers take 100 cells to 7.
    #[config(default = "vec![8, 16, 16, 16]")]
    pub conv_channels: Vec<usize>,
    #[config(default = 3)]
    pub kernel_size: usize,
    /// Units of FC1..FC4.
    #[config(default = 8)]
    pub branch_units: usize,
    /// Units of FC5 (the size of X_out).
    #[config(default = 16)]
    pub fused_units: usize,
    /// Hidden units of the LSTM over X4.
    #[config(default = 16)]
    pub lstm_hidden: usize,
    /// Units of each of the two fully connected layers of the CVAE's encoder and decoder (and
    /// of CNN-CVAE's state layers, and CNN-LSTM's regression head).
    #[config(default = 16)]
    pub cvae_hidden: usize,
    /// Size of the latent z.
    #[config(default = 2)]
    pub latent: usize,
    /// β of eq. 5, the weight of the KL term.
    #[config(default = 1.0)]
    pub beta: f64,
    /// The frame of the inputs: the map's (the paper's; also what models saved before the
    /// field have, so `None` means it) or the predicted vehicle's ([`crate::features::ego`]).
    /// Read it with [`Self::frame`].
    pub input_frame: Option<InputFrame>,
}

impl ModelConfig {
    /// The configuration of `kind` with every other size at its default.
    pub fn of(kind: ModelKind) -> Self {
        Self::new().with_kind(kind)
    }

    /// The frame of the inputs.
    pub fn frame(&self) -> InputFrame {
        self.input_frame.unwrap_or_default()
    }

    /// Frames the network itself outputs per pass.
    pub fn net_steps(&self) -> usize {
        if self.kind.recursive() {
            1
        } else {
            self.horizon
        }
    }

    /// Cells per side after the stride-2 convolutions.
    pub fn conv_out_cells(&self) -> usize {
        self.conv_channels
            .iter()
            .fold(self.grid_cells, |n, _| n.div_ceil(2))
    }

    /// Rejects sizes the network cannot be built with.
    pub fn check(&self) -> Result<(), String> {
        let positive = [
            ("history", self.history),
            ("horizon", self.horizon),
            ("grid_cells", self.grid_cells),
            ("state_features", self.state_features),
            ("branch_units", self.branch_units),
            ("fused_units", self.fused_units),
            ("lstm_hidden", self.lstm_hidden),
            ("cvae_hidden", self.cvae_hidden),
        ];
        if let Some((name, _)) = positive.iter().find(|(_, v)| *v == 0) {
            return Err(format!("model size {name} must be positive"));
        }
        if self.conv_channels.is_empty() || self.conv_channels.contains(&0) {
            return Err("conv_channels needs at least one layer, none of zero channels".into());
        }
        if self.kernel_size.is_multiple_of(2) {
            return Err(format!("kernel_size must be odd, got {}", self.kernel_size));
        }
        if self.kind.generative() && self.latent == 0 {
            return Err(format!(
                "{} needs a latent of at least one dimension",
                self.kind
            ));
        }
        if !(self.beta.is_finite() && self.beta >= 0.0) {
            return Err(format!(
                "beta must be finite and non-negative, got {}",
                self.beta
            ));
        }
        if self.kind.recursive() && self.frame() == InputFrame::Egocentric {
            // Its rollout feeds predictions back into X4 in the map's frame.
            return Err(format!("{} takes allocentric input only", self.kind));
        }
        if !(self.resolution_m.is_finite() && self.resolution_m > 0.0) {
            return Err(format!(
                "resolution_m must be positive, got {}",
                self.resolution_m
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers() {
        let c = ModelConfig::new();
        assert_eq!(c.kind, ModelKind::Maip);
        assert_eq!((c.history, c.horizon), (10, 5));
        assert_eq!((c.branch_units, c.fused_units, c.lstm_hidden), (8, 16, 16));
        assert_eq!((c.cvae_hidden, c.latent, c.kernel_size), (16, 2, 3));
        assert_eq!(c.conv_out_cells(), 7);
        c.check().unwrap();
    }

    #[test]
    fn variants_differ_only_where_the_paper_says() {
        assert_eq!(ModelConfig::of(ModelKind::MaipRecursive).net_steps(), 1);
        assert_eq!(ModelConfig::of(ModelKind::Maip).net_steps(), 5);
        assert!(!ModelKind::CnnLstm.generative());
        assert!(!ModelKind::CnnCvae.uses_lstm());
        for k in ModelKind::ALL {
            assert_eq!(k.name().parse::<ModelKind>().unwrap(), k);
        }
        assert!("maip2".parse::<ModelKind>().is_err());
    }

    #[test]
    fn config_round_trips_through_json() {
        let c = ModelConfig::of(ModelKind::CnnCvae).with_beta(0.25);
        let back: ModelConfig = serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
        assert_eq!(back, c);
        // Artifacts written before `input_frame` existed are allocentric.
        let mut old = serde_json::to_value(ModelConfig::new()).unwrap();
        old.as_object_mut().unwrap().remove("input_frame").unwrap();
        let old: ModelConfig = serde_json::from_value(old).unwrap();
        assert_eq!(old.frame(), InputFrame::Allocentric);
    }

    #[test]
    fn bad_sizes_are_refused() {
        assert!(ModelConfig::new().with_latent(0).check().is_err());
        assert!(
            ModelConfig::of(ModelKind::CnnLstm)
                .with_latent(0)
                .check()
                .is_ok()
        );
        assert!(ModelConfig::new().with_kernel_size(4).check().is_err());
        assert!(
            ModelConfig::new()
                .with_conv_channels(vec![])
                .check()
                .is_err()
        );
        assert!(ModelConfig::new().with_beta(f64::NAN).check().is_err());
        let ego = Some(InputFrame::Egocentric);
        assert!(
            ModelConfig::of(ModelKind::MaipRecursive)
                .with_input_frame(ego)
                .check()
                .is_err(),
            "the recursive rollout feeds X4 back in the map's frame"
        );
        ModelConfig::new().with_input_frame(ego).check().unwrap();
    }
}
