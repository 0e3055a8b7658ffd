//! A dense scratch map of the values written per cell with a bitmap of the cells written,
//! kept per thread between frames: how the rasters are drawn without a dense plane per frame
//! and read back as their non-zero cells in ascending order without sorting (sorting the
//! writes instead, stably by cell, was ~5 % of the rasterising threads' time).

use std::cell::RefCell;

/// The scratch map ([`with`] lends this thread's).
pub(crate) struct CellWrites {
    /// Read only where `written` has the cell's bit.
    values: Vec<f32>,
    written: Vec<u64>,
}

thread_local! {
    /// Kept between frames (the dense map is 40 kB on the shipped grid). One per thread:
    /// X2's drawing and the egocentric windows' carrying never nest.
    static WRITES: RefCell<CellWrites> = const {
        RefCell::new(CellWrites { values: Vec::new(), written: Vec::new() })
    };
}

/// `f` with this thread's scratch map, sized for `cells` and empty.
pub(crate) fn with<R>(cells: usize, f: impl FnOnce(&mut CellWrites) -> R) -> R {
    WRITES.with_borrow_mut(|w| {
        w.fit(cells);
        f(w)
    })
}

impl CellWrites {
    /// Sized for `cells`, nothing written. [`Self::take`] leaves it clean; clearing here
    /// too keeps a panic in between harmless.
    fn fit(&mut self, cells: usize) {
        if self.values.len() != cells {
            self.values = vec![0.0; cells];
            self.written = vec![0; cells.div_ceil(64)];
        }
        if self.written.iter().any(|&w| w != 0) {
            self.written.fill(0);
        }
    }

    /// The cell's value is `v` (the last write wins).
    #[inline]
    pub(crate) fn set(&mut self, cell: usize, v: f32) {
        self.values[cell] = v;
        self.written[cell / 64] |= 1 << (cell % 64);
    }

    /// The cell's value is the largest written.
    #[inline]
    #[cfg_attr(not(feature = "engine"), allow(dead_code))] // the egocentric windows' only
    pub(crate) fn put_max(&mut self, cell: usize, v: f32) {
        let (w, bit) = (cell / 64, 1u64 << (cell % 64));
        if self.written[w] & bit == 0 {
            self.written[w] |= bit;
            self.values[cell] = v;
        } else if v > self.values[cell] {
            self.values[cell] = v;
        }
    }

    /// The written cells with a non-zero value, ascending; the map is left empty.
    pub(crate) fn take(&mut self) -> Vec<(usize, f32)> {
        let mut out = Vec::new();
        for (w, word) in self.written.iter_mut().enumerate() {
            let mut bits = std::mem::take(word);
            while bits != 0 {
                let c = w * 64 + bits.trailing_zeros() as usize;
                bits &= bits - 1;
                if self.values[c] != 0.0 {
                    out.push((c, self.values[c]));
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_read_back_ascending_nonzero_and_leave_the_map_empty() {
        let got = with(200, |w| {
            w.set(150, 1.0);
            w.set(3, 2.0);
            w.set(3, 0.5); // the last write wins
            w.set(70, 0.0); // written, but zero: not read back
            w.put_max(64, 0.25);
            w.put_max(64, 0.75);
            w.put_max(64, 0.5); // the largest stays
            w.take()
        });
        assert_eq!(got, vec![(3, 0.5), (64, 0.75), (150, 1.0)]);
        assert!(with(200, |w| w.take()).is_empty(), "nothing left over");
        // Resized, and a map left written (a panic between) is cleared.
        with(10, |w| w.set(9, 1.0));
        assert!(with(10, |w| w.take()).is_empty());
    }
}
