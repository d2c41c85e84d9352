//! Choosing a light in proportion to a weight, in constant time: Walker's
//! alias method, with Vose's construction.
//!
//! Each of the `n` slots holds a light, a threshold and an alias; a sample
//! picks slot `⌊u·n⌋` and uses the fraction of `u·n` against the
//! threshold to choose between the slot's light and its alias. Building
//! pairs slots below the mean weight with slots above it, so every slot
//! is filled exactly once: `O(n)`.

use std::{vec, vec::Vec};

/// The table for one set of weights.
#[derive(Clone, Debug, Default)]
pub(crate) struct Alias {
    /// Per slot: the probability of keeping the slot's own light.
    keep: Vec<f64>,
    /// Per slot: the light taken otherwise.
    alias: Vec<u32>,
    /// Per light: its probability, `weight / Σ weights`.
    pmf: Vec<f64>,
}

impl Alias {
    /// The table for `weights` (finite, not negative, their sum finite).
    /// A light whose probability `representable` rejects (one that
    /// rounds to 0 in the caller's float type) gets none, as if its weight
    /// were 0. If they are all 0, every light gets the same probability.
    pub(crate) fn new(weights: &[f64], representable: impl Fn(f64) -> bool) -> Self {
        let n = weights.len();
        let share = |weights: &[f64]| -> Vec<f64> {
            let total: f64 = weights.iter().sum();
            weights
                .iter()
                .map(|w| if total > 0.0 { w / total } else { 0.0 })
                .collect()
        };
        let mut pmf = share(weights);
        if pmf.iter().any(|&p| p > 0.0 && !representable(p)) {
            // Dropping them only raises the others' shares.
            let kept: Vec<f64> = weights
                .iter()
                .zip(&pmf)
                .map(|(&w, &p)| if representable(p) { w } else { 0.0 })
                .collect();
            pmf = share(&kept);
        }
        if !pmf.iter().any(|&p| p > 0.0) {
            pmf = vec![1.0 / n as f64; n];
        }
        // Scaled so that the mean is 1.
        let mut scaled: Vec<f64> = pmf.iter().map(|p| p * n as f64).collect();
        let mut keep = vec![1.0; n];
        let mut alias: Vec<u32> = (0..n as u32).collect();
        let (mut small, mut large): (Vec<u32>, Vec<u32>) =
            (0..n as u32).partition(|&i| scaled[i as usize] < 1.0);
        while let (Some(&s), Some(&l)) = (small.last(), large.last()) {
            small.pop();
            keep[s as usize] = scaled[s as usize];
            alias[s as usize] = l;
            // The large slot gives away what the small one lacked.
            scaled[l as usize] = (scaled[l as usize] + scaled[s as usize]) - 1.0;
            if scaled[l as usize] < 1.0 {
                large.pop();
                small.push(l);
            }
        }
        // Whatever is left is 1 up to rounding: keep those slots whole, but
        // never a light of probability 0 (send its slot to the likeliest).
        let likeliest = (0..n)
            .max_by(|&a, &b| pmf[a].total_cmp(&pmf[b]))
            .unwrap_or(0);
        for i in small.into_iter().chain(large) {
            let i = i as usize;
            if pmf[i] > 0.0 {
                keep[i] = 1.0;
            } else {
                keep[i] = 0.0;
                alias[i] = likeliest as u32;
            }
        }
        Alias { keep, alias, pmf }
    }

    /// The light for `u` in `[0, 1]` (outside counts as the nearer end,
    /// NaN as 0), and its probability; `None` for an empty table.
    pub(crate) fn sample(&self, u: f64) -> Option<(usize, f64)> {
        let n = self.keep.len();
        if n == 0 {
            return None;
        }
        let u = crate::emission::unit(u);
        let scaled = u * n as f64;
        let slot = (scaled as usize).min(n - 1);
        let fraction = scaled - slot as f64;
        let i = if fraction < self.keep[slot] {
            slot
        } else {
            self.alias[slot] as usize
        };
        Some((i, self.pmf[i]))
    }

    /// The probability of light `i` (0 past the end).
    pub(crate) fn pmf(&self, i: usize) -> f64 {
        self.pmf.get(i).copied().unwrap_or(0.0)
    }

    pub(crate) fn memory(&self) -> usize {
        self.keep.capacity() * 8 + self.alias.capacity() * 4 + self.pmf.capacity() * 8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The probability each light gets from the table itself: slot `s`
    /// hands out `keep[s] / n` to its own light, the rest to its alias.
    fn table_mass(a: &Alias) -> Vec<f64> {
        let n = a.keep.len();
        let mut mass = vec![0.0; n];
        for s in 0..n {
            mass[s] += a.keep[s] / n as f64;
            mass[a.alias[s] as usize] += (1.0 - a.keep[s]) / n as f64;
        }
        mass
    }

    #[test]
    fn the_table_hands_out_each_weight_share() {
        let weights = [3.0, 0.0, 1.0, 0.5, 10.0, 0.25, 2.0];
        let a = Alias::new(&weights, |_| true);
        let total: f64 = weights.iter().sum();
        for (i, m) in table_mass(&a).iter().enumerate() {
            assert!((m - weights[i] / total).abs() < 1e-15, "light {i}: {m}");
            assert_eq!(a.pmf(i), weights[i] / total);
        }
        // A light of weight 0 is never drawn.
        for k in 0..=1000 {
            let (i, p) = a.sample(k as f64 / 1000.0).unwrap();
            assert_ne!(i, 1);
            assert_eq!(p, a.pmf(i));
        }
    }

    #[test]
    fn all_zero_weights_are_uniform_and_empty_is_none() {
        let a = Alias::new(&[0.0; 4], |_| true);
        assert_eq!(a.pmf(2), 0.25);
        assert!(Alias::new(&[], |_| true).sample(0.5).is_none());
    }
}
