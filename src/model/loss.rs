//! Eq. 5: ‖Y − Ŷ‖² + β · KL[Q(z | X_out, Y) ‖ N(0, I)], with the reparameterisation trick.

use burn::tensor::{Device, Tensor, TensorData};
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

use super::network::{Maip, Posterior};

/// Standard normal noise `[n, l]` from `rng` (so a seed makes training reproducible): the ε of
/// the reparameterisation trick.
pub fn normal(rng: &mut (impl Rng + ?Sized), n: usize, l: usize, device: &Device) -> Tensor<2> {
    Tensor::from_data(TensorData::new(draw_normal(rng, n * l), [n, l]), device)
}

/// `n` standard normal draws from `rng`, as [`normal`] draws them.
pub fn draw_normal(rng: &mut (impl Rng + ?Sized), n: usize) -> Vec<f32> {
    (0..n).map(|_| rng.sample(StandardNormal)).collect()
}

/// The loss of a batch and its two terms (each a mean over the batch, `[1]`).
#[derive(Debug, Clone)]
pub struct Loss {
    pub total: Tensor<1>,
    /// ‖Y − Ŷ‖², summed over the S·2 outputs.
    pub recon: Tensor<1>,
    /// KL[Q ‖ N(0, I)], summed over the latent dimensions (zero for the deterministic variant).
    pub kl: Tensor<1>,
}

/// Closed-form KL of N(μ, σ²) from N(0, I): −½ Σ_j (1 + log σ²_j − μ²_j − σ²_j), batch mean.
pub fn kl_divergence(p: &Posterior) -> Tensor<1> {
    let terms = p.log_var.clone() + 1.0 - p.mean.clone().powi_scalar(2) - p.log_var.clone().exp();
    terms.sum_dim(1).mean().mul_scalar(-0.5)
}

/// The training loss of one batch. `x_out [B, fused]`, `y [B, S·2]` (target units), `eps
/// [B, L]` standard normal noise for z = μ + σ ⊙ ε (drawn by the caller, so training is
/// reproducible from its seed; ignored by the deterministic variant).
///
/// `floors [B, S·2]` ([`crate::features::target::floors`]), when given, censors the outputs
/// at the speed clamp: the error is that of `max(Ŷ, floor)`, so an output below the clamp of a
/// vehicle that stood still costs nothing (it decodes to exactly what was recorded) and has no
/// gradient; elsewhere the floors are below any output and change nothing.
pub fn loss(
    model: &Maip,
    x_out: Tensor<2>,
    y: Tensor<2>,
    floors: Option<Tensor<2>>,
    eps: Tensor<2>,
    beta: f64,
) -> Loss {
    let (pred, kl) = match model.posterior(x_out.clone(), y.clone()) {
        Some(post) => {
            let z = post.mean.clone() + post.log_var.clone().mul_scalar(0.5).exp() * eps;
            let kl = kl_divergence(&post);
            (model.decode(x_out, Some(z)), kl)
        }
        None => {
            let device = x_out.device();
            (model.decode(x_out, None), Tensor::<1>::zeros([1], &device))
        }
    };
    // max(Ŷ, floor) as Ŷ + relu(floor − Ŷ): the gradient is 1 above the floor, 0 below.
    let pred = match floors {
        Some(f) => pred.clone() + (f - pred).clamp_min(0.0),
        None => pred,
    };
    let recon = (pred - y).powi_scalar(2).sum_dim(1).mean();
    let total = recon.clone() + kl.clone().mul_scalar(beta);
    Loss { total, recon, kl }
}
