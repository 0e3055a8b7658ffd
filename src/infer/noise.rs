//! Where the latent z comes from.

use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

/// Where the latent z comes from. `draw(rows, latent)` gives `rows × latent` standard normal
/// values, row-major, the rows ordered (vehicle, sample) as the batch's vehicles are; the
/// recursive variant draws once per predicted frame. A server that batches several requests
/// draws each request's rows from its own generator ([`PerPart`]), so a seeded request gets
/// the same futures alone or batched with others.
pub trait Noise {
    fn draw(&mut self, rows: usize, latent: usize) -> Vec<f32>;
}

/// Noise from one random generator.
pub struct FromRng<'a, R: Rng + ?Sized>(pub &'a mut R);

impl<R: Rng + ?Sized> Noise for FromRng<'_, R> {
    fn draw(&mut self, rows: usize, latent: usize) -> Vec<f32> {
        (0..rows * latent)
            .map(|_| self.0.sample(StandardNormal))
            .collect()
    }
}

/// Noise for a batch of several parts (requests) laid end to end: each part's rows come from
/// its own generator, `(generator, vehicles)` in batch order.
pub struct PerPart<'a, R: Rng> {
    pub parts: Vec<(&'a mut R, usize)>,
}

impl<R: Rng> Noise for PerPart<'_, R> {
    fn draw(&mut self, rows: usize, latent: usize) -> Vec<f32> {
        let vehicles: usize = self.parts.iter().map(|(_, b)| b).sum();
        let per_vehicle = rows / vehicles.max(1);
        let mut out = Vec::with_capacity(rows * latent);
        for (rng, b) in &mut self.parts {
            out.extend(FromRng(&mut **rng).draw(*b * per_vehicle, latent));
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
        .draw(9, 4);
        let alone_a = FromRng(&mut StdRng::seed_from_u64(1)).draw(6, 4);
        let alone_b = FromRng(&mut StdRng::seed_from_u64(2)).draw(3, 4);
        assert_eq!(joint[..24], alone_a[..]);
        assert_eq!(joint[24..], alone_b[..]);
    }
}
