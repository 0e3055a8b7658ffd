//! Where the latent z comes from.
//!
//! The decoder turns each z ~ N(0, I) into one future. Drawn independently, K = 20 samples
//! leave their mean (what a planner reads as "the" prediction) with a Monte Carlo error of
//! σ/√K on top of the model's own; the default draws them as a randomised quasi-Monte Carlo
//! set instead ([`Draws::Quasi`]): each sample is still N(0, I) on its own, but a vehicle's K
//! samples cover the latent space evenly, so their mean and spread estimate the model's
//! with less noise (scipy's `MultivariateNormalQMC` does the same with Sobol points).

use rand::seq::SliceRandom;
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

/// Where the latent z comes from. `draw(vehicles, samples, latent)` gives `vehicles × samples
/// × latent` standard normal values, row-major, the rows ordered (vehicle, sample) as the
/// batch's vehicles are; the recursive variant draws once per predicted frame. A server that
/// batches several requests draws each request's rows from its own generator ([`PerPart`]),
/// so a seeded request gets the same futures alone or batched with others.
pub trait Noise {
    fn draw(&mut self, vehicles: usize, samples: usize, latent: usize) -> Vec<f32>;
}

/// How a vehicle's K latent draws relate to one another.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Draws {
    /// Randomised quasi-Monte Carlo, in pairs of latent dimensions (Owen's Latin supercube):
    /// each pair takes the first K points of the 2-d R₂ sequence (the Kronecker sequence of
    /// the plastic number, low-discrepancy for any K), shifted by one uniform draw per vehicle
    /// modulo 1 (a Cranley–Patterson rotation, which makes each point uniform on its own), in
    /// an order of its own drawn at random, and through Box–Muller to two normals.
    #[default]
    Quasi,
    /// Every value drawn independently.
    Independent,
}

impl Draws {
    /// How reports name them.
    pub fn label(self) -> &'static str {
        match self {
            Self::Quasi => "quasi-random",
            Self::Independent => "independent",
        }
    }
}

/// Noise from one random generator.
pub struct FromRng<'a, R: Rng + ?Sized> {
    pub rng: &'a mut R,
    pub draws: Draws,
}

impl<'a, R: Rng + ?Sized> FromRng<'a, R> {
    /// The default draws ([`Draws::Quasi`]).
    pub fn new(rng: &'a mut R) -> Self {
        Self::with(rng, Draws::default())
    }

    pub fn with(rng: &'a mut R, draws: Draws) -> Self {
        Self { rng, draws }
    }
}

impl<R: Rng + ?Sized> Noise for FromRng<'_, R> {
    fn draw(&mut self, vehicles: usize, samples: usize, latent: usize) -> Vec<f32> {
        match self.draws {
            Draws::Independent => (0..vehicles * samples * latent)
                .map(|_| self.rng.sample(StandardNormal))
                .collect(),
            Draws::Quasi => {
                let pairs = latent.div_ceil(2);
                let mut out = vec![0f32; vehicles * samples * latent];
                let mut order: Vec<usize> = (0..samples).collect();
                for v in 0..vehicles {
                    for p in 0..pairs {
                        let shift: [f64; 2] = [self.rng.random(), self.rng.random()];
                        // The first pair in sequence order; every other in its own, so that
                        // pairs are not locked to one another (Latin supercube sampling).
                        match p {
                            0 => order.iter_mut().enumerate().for_each(|(i, o)| *o = i),
                            _ => order.shuffle(self.rng),
                        }
                        for (j, &i) in order.iter().enumerate() {
                            let z = r2_normal(i, shift);
                            let row = (v * samples + j) * latent;
                            for (d, z) in (2 * p..latent.min(2 * p + 2)).zip(z) {
                                out[row + d] = z;
                            }
                        }
                    }
                }
                out
            }
        }
    }
}

/// The plastic number ρ, the real root of x³ = x + 1: R₂'s steps are 1/ρ and 1/ρ² (Roberts,
/// "The unreasonable effectiveness of quasirandom sequences", 2018).
const PLASTIC: f64 = 1.324_717_957_244_746;

/// Point `i` of R₂, frac(shift + (i + 1)·(1/ρ, 1/ρ²)), as two standard normals (Box–Muller:
/// the first coordinate gives the radius, the second the angle).
fn r2_normal(i: usize, shift: [f64; 2]) -> [f32; 2] {
    let n = i as f64 + 1.0;
    let u = (shift[0] + n / PLASTIC).fract();
    let w = (shift[1] + n / (PLASTIC * PLASTIC)).fract();
    // 1 − u ∈ (0, 1]: the logarithm stays finite.
    let r = (-2.0 * (1.0 - u).ln()).sqrt();
    let (s, c) = (std::f64::consts::TAU * w).sin_cos();
    [(r * c) as f32, (r * s) as f32]
}

/// Noise for a batch of several parts (requests) laid end to end: each part's rows come from
/// its own generator, `(generator, vehicles)` in batch order, with the default draws.
pub struct PerPart<'a, R: Rng> {
    pub parts: Vec<(&'a mut R, usize)>,
}

impl<R: Rng> Noise for PerPart<'_, R> {
    fn draw(&mut self, vehicles: usize, samples: usize, latent: usize) -> Vec<f32> {
        debug_assert_eq!(vehicles, self.parts.iter().map(|(_, b)| b).sum::<usize>());
        let mut out = Vec::with_capacity(vehicles * samples * latent);
        for (rng, b) in &mut self.parts {
            out.extend(FromRng::new(&mut **rng).draw(*b, samples, latent));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand::rngs::StdRng;

    #[test]
    fn each_part_draws_from_its_own_generator() {
        let (mut a, mut b) = (StdRng::seed_from_u64(1), StdRng::seed_from_u64(2));
        // Two vehicles then one, three samples each.
        let joint = PerPart {
            parts: vec![(&mut a, 2), (&mut b, 1)],
        }
        .draw(3, 3, 4);
        let alone_a = FromRng::new(&mut StdRng::seed_from_u64(1)).draw(2, 3, 4);
        let alone_b = FromRng::new(&mut StdRng::seed_from_u64(2)).draw(1, 3, 4);
        assert_eq!(joint[..24], alone_a[..]);
        assert_eq!(joint[24..], alone_b[..]);
    }

    /// Per latent dimension, the mean and variance over vehicles of each sample index's value
    /// (the marginals), and the variance over vehicles of the K samples' mean.
    fn moments(draws: Draws, latent: usize) -> (Vec<(f64, f64)>, Vec<f64>) {
        let (vehicles, k) = (20_000, 20);
        let z = FromRng::with(&mut StdRng::seed_from_u64(7), draws).draw(vehicles, k, latent);
        let at = |v: usize, j: usize, d: usize| f64::from(z[(v * k + j) * latent + d]);
        let var = |xs: &[f64]| {
            let m = xs.iter().sum::<f64>() / xs.len() as f64;
            (
                m,
                xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / xs.len() as f64,
            )
        };
        let mut marginals = Vec::new();
        let mut of_the_mean = Vec::new();
        for d in 0..latent {
            for j in 0..k {
                let xs: Vec<f64> = (0..vehicles).map(|v| at(v, j, d)).collect();
                marginals.push(var(&xs));
            }
            let means: Vec<f64> = (0..vehicles)
                .map(|v| (0..k).map(|j| at(v, j, d)).sum::<f64>() / k as f64)
                .collect();
            of_the_mean.push(var(&means).1);
        }
        (marginals, of_the_mean)
    }

    #[test]
    fn quasi_draws_are_standard_normal_each_and_their_mean_far_less_noisy() {
        for latent in [1, 2, 3, 8, 16] {
            let (marginals, quasi) = moments(Draws::Quasi, latent);
            let (_, independent) = moments(Draws::Independent, latent);
            // 20 000 vehicles: a mean's standard error is 0.007, a variance's 0.01.
            for (m, v) in marginals {
                assert!(
                    m.abs() < 0.03 && (v - 1.0).abs() < 0.05,
                    "{latent}: {m} {v}"
                );
            }
            for (q, i) in quasi.iter().zip(&independent) {
                // Independent: 1/K = 0.05.
                assert!((i - 0.05).abs() < 0.005, "{latent}: {i}");
                assert!(*q < 0.2 * i, "{latent}: quasi {q} against {i}");
            }
        }
    }

    #[test]
    fn the_plastic_number_is_the_root_of_its_cubic() {
        assert!((PLASTIC.powi(3) - PLASTIC - 1.0).abs() < 1e-12);
    }

    #[test]
    fn pairs_of_dimensions_are_not_locked_together() {
        // The K-sample mean of z₀·z₂ (two pairs' values, independent in N(0, I)): no noisier
        // than from independent draws (a shared sample order would make it far noisier).
        let (vehicles, k, latent) = (20_000, 20, 4);
        let spread = |draws| {
            let z = FromRng::with(&mut StdRng::seed_from_u64(3), draws).draw(vehicles, k, latent);
            let means: Vec<f64> = z
                .chunks(k * latent)
                .map(|v| {
                    v.chunks(latent)
                        .map(|s| f64::from(s[0] * s[2]))
                        .sum::<f64>()
                        / k as f64
                })
                .collect();
            means.iter().map(|m| m * m).sum::<f64>() / vehicles as f64
        };
        let (quasi, independent) = (spread(Draws::Quasi), spread(Draws::Independent));
        assert!(quasi < 1.1 * independent, "{quasi} against {independent}");
    }
}
