//! Rasters as the batch builder makes them: the non-zero cells of each plane.
//!
//! X̂2 and X3 are `[B, T, H, W]` with H = W = 100: 200 000 cells per vehicle, of which a few
//! hundred are non-zero (entity footprints and light heads inside the attended cells). The
//! builder records only those; training densifies them into burn tensors
//! ([`SparseRasters::densify`]) and the service's sparse convolutions read them as they are,
//! so both see the same values from the same code, and a 29-vehicle request moves kilobytes
//! instead of 23 MB.

/// `planes` planes of `plane_len` cells each, stored as their non-zero cells in ascending
/// order. Plane `p` is vehicle `p / T`, frame `p % T` in a batch.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseRasters {
    plane_len: usize,
    /// Plane p's cells are `cells[starts[p]..starts[p + 1]]`; `starts.len()` = planes + 1.
    starts: Vec<usize>,
    cells: Vec<u32>,
    values: Vec<f32>,
}

impl Default for SparseRasters {
    fn default() -> Self {
        Self::new(0)
    }
}

impl SparseRasters {
    /// No planes yet, each of `plane_len` cells.
    pub fn new(plane_len: usize) -> Self {
        assert!(u32::try_from(plane_len).is_ok(), "cell indices fit u32");
        Self {
            plane_len,
            starts: vec![0],
            cells: Vec::new(),
            values: Vec::new(),
        }
    }

    /// Appends a plane from its non-zero cells, given in ascending cell order (zeros are
    /// dropped, so callers may pass a cell whose value turned out zero).
    pub fn push_plane(&mut self, entries: impl IntoIterator<Item = (usize, f32)>) {
        let start = self.cells.len();
        for (c, v) in entries {
            debug_assert!(c < self.plane_len, "cell {c} outside the plane");
            debug_assert!(
                self.cells.len() == start || self.cells[self.cells.len() - 1] < c as u32,
                "cells ascending"
            );
            if v != 0.0 {
                self.cells.push(c as u32);
                self.values.push(v);
            }
        }
        self.starts.push(self.cells.len());
    }

    /// Appends `other`'s planes (of the same size) after these.
    pub fn extend(&mut self, other: &SparseRasters) {
        assert_eq!(self.plane_len, other.plane_len, "planes of one size");
        let base = self.cells.len();
        self.starts
            .extend(other.starts[1..].iter().map(|s| s + base));
        self.cells.extend_from_slice(&other.cells);
        self.values.extend_from_slice(&other.values);
    }

    pub fn planes(&self) -> usize {
        self.starts.len() - 1
    }

    pub fn plane_len(&self) -> usize {
        self.plane_len
    }

    /// Non-zero cells over all planes.
    pub fn nonzeros(&self) -> usize {
        self.cells.len()
    }

    /// Plane `p`'s non-zero cells and their values, ascending.
    pub fn plane(&self, p: usize) -> (&[u32], &[f32]) {
        let r = self.starts[p]..self.starts[p + 1];
        (&self.cells[r.clone()], &self.values[r])
    }

    /// Plane `p` as a dense `[H · W]` row-major array.
    pub fn dense_plane(&self, p: usize) -> Vec<f32> {
        let mut out = vec![0.0; self.plane_len];
        let (cells, values) = self.plane(p);
        for (&c, &v) in cells.iter().zip(values) {
            out[c as usize] = v;
        }
        out
    }

    /// Every plane, dense, on `device` as `shape` (`[B, T, H, W]`: B·T planes of H·W cells).
    pub fn to_tensor(
        &self,
        shape: [usize; 4],
        device: &burn::tensor::Device,
    ) -> burn::tensor::Tensor<4> {
        burn::tensor::Tensor::from_data(
            burn::tensor::TensorData::new(self.densify(), shape),
            device,
        )
    }

    /// Every plane, dense and in order: `[planes · H · W]`.
    pub fn densify(&self) -> Vec<f32> {
        let mut out = vec![0.0; self.planes() * self.plane_len];
        for p in 0..self.planes() {
            let (cells, values) = self.plane(p);
            let base = p * self.plane_len;
            for (&c, &v) in cells.iter().zip(values) {
                out[base + c as usize] = v;
            }
        }
        out
    }

    /// From dense planes `[planes · plane_len]` (for tests and for callers holding dense
    /// rasters).
    pub fn from_dense(dense: &[f32], plane_len: usize) -> Self {
        assert_eq!(dense.len() % plane_len.max(1), 0, "whole planes");
        let mut r = Self::new(plane_len);
        for plane in dense.chunks(plane_len.max(1)) {
            r.push_plane(plane.iter().copied().enumerate());
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_round_trip_through_dense() {
        let dense = vec![
            0.0, 1.0, 0.0, 0.5, // plane 0
            0.0, 0.0, 0.0, 0.0, // plane 1: empty
            0.25, 0.0, 0.0, 1.0, // plane 2
        ];
        let r = SparseRasters::from_dense(&dense, 4);
        assert_eq!(r.planes(), 3);
        assert_eq!(r.nonzeros(), 4);
        assert_eq!(r.plane(0), (&[1u32, 3][..], &[1.0f32, 0.5][..]));
        assert_eq!(r.plane(1), (&[][..], &[][..]));
        assert_eq!(r.densify(), dense);
        assert_eq!(r.dense_plane(2), &dense[8..]);
    }

    #[test]
    fn extend_appends_planes_and_push_drops_zeros() {
        let mut a = SparseRasters::new(4);
        a.push_plane([(0, 1.0), (2, 0.0)]);
        let mut b = SparseRasters::new(4);
        b.push_plane([]);
        b.push_plane([(3, 0.75)]);
        a.extend(&b);
        assert_eq!(a.planes(), 3);
        assert_eq!(
            a.densify(),
            vec![1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.75]
        );
    }
}
