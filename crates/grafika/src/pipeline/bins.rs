//! Binning: the framebuffer's rows cut into bands, one per task of the rasterizer, and for each
//! chunk of prepared items the list of items that reach each band, in order. Each band then
//! runs its items in primitive order, so every pixel sees the same fragments in the same order
//! whatever the number of threads (the output is byte-identical for any thread count).

use super::setup::Item;
use super::State;

/// A run of prepared items and, per band of rows, which of them reach it (in order).
pub(super) struct Chunk<const N: usize> {
    pub(super) items: Vec<Item<N>>,
    pub(super) bins: Vec<Vec<u32>>,
}

/// How the framebuffer's rows are cut into bands.
pub(super) struct Banding {
    pub(super) rows: usize,
    pub(super) count: usize,
    pub(super) y0: i32,
    pub(super) y1: i32,
    pub(super) h: i32,
}

impl<const N: usize> Default for Chunk<N> {
    fn default() -> Self {
        Chunk {
            items: Vec::new(),
            bins: Vec::new(),
        }
    }
}

impl<const N: usize> Chunk<N> {
    /// Bins the items by the bands their rows reach (one band holds them all).
    pub(super) fn bin(&mut self, state: &State, b: &Banding) {
        self.bins.resize_with(b.count, Vec::new);
        self.bins.truncate(b.count);
        for bin in self.bins.iter_mut() {
            bin.clear();
        }
        if b.count == 1 {
            self.bins[0].extend(0..self.items.len() as u32);
            return;
        }
        for (k, item) in self.items.iter().enumerate() {
            let (lo, hi) = item.rows(state);
            if hi < f64::from(b.y0) || lo >= f64::from(b.y1) {
                continue;
            }
            let first = (lo.max(0.0) as usize / b.rows).min(b.count - 1);
            let last = (hi.clamp(0.0, f64::from(b.h - 1)) as usize / b.rows).min(b.count - 1);
            for bin in &mut self.bins[first..=last] {
                bin.push(k as u32);
            }
        }
    }
}
