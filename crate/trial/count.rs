//! Successes out of picks: the tally of a round of pick trials (a Table 1 column, a check round).

use serde::{Deserialize, Serialize};

/// The standard normal distribution's 97.5 % quantile: the half-width, in standard errors, of a two-sided
/// 95 % interval.
pub const Z_975: f64 = 1.959_963_984_540_054;

/// Successes out of picks; JSON `[successes, picks]` as in docs/cli.md.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
#[cfg_attr(target_arch = "wasm32", tsify(type = "[number, number]"))]
#[serde(from = "[u32; 2]", into = "[u32; 2]")]
pub struct Count {
    /// Picks that succeeded; at most `picks`.
    pub successes: u32,
    /// Picks made.
    pub picks: u32,
}

impl Count {
    /// Success rate; 0 for no picks.
    pub fn rate(&self) -> f64 {
        if self.picks == 0 {
            0.0
        } else {
            self.successes as f64 / self.picks as f64
        }
    }

    /// The Wilson score interval of the success rate at 95 % confidence, `(low, high)`; `(0, 1)` for no
    /// picks. Wilson's rather than the normal approximation's: it stays inside [0, 1] and is not a point at
    /// 0 or 20 of 20, the counts a short batch of picks often gives.
    pub fn wilson_95(&self) -> (f64, f64) {
        if self.picks == 0 {
            return (0.0, 1.0);
        }
        let n = f64::from(self.picks);
        let p = self.rate();
        let z2 = Z_975 * Z_975;
        let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
        let half = Z_975 * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / (1.0 + z2 / n);
        ((centre - half).max(0.0), (centre + half).min(1.0))
    }

    /// Adds one pick.
    pub fn record(&mut self, success: bool) {
        self.picks += 1;
        self.successes += success as u32;
    }
}

impl From<[u32; 2]> for Count {
    fn from([successes, picks]: [u32; 2]) -> Self {
        Count { successes, picks }
    }
}

impl From<Count> for [u32; 2] {
    fn from(c: Count) -> Self {
        [c.successes, c.picks]
    }
}

impl std::ops::Add for Count {
    type Output = Count;
    fn add(self, o: Count) -> Count {
        Count { successes: self.successes + o.successes, picks: self.picks + o.picks }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Wilson's interval at 95 %, against values computed by hand from its formula.
    #[test]
    fn wilson_interval() {
        let close = |(a, b): (f64, f64), (c, d): (f64, f64)| (a - c).abs() < 1e-4 && (b - d).abs() < 1e-4;
        assert!(close(Count { successes: 10, picks: 20 }.wilson_95(), (0.2993, 0.7007)));
        assert!(close(Count { successes: 0, picks: 20 }.wilson_95(), (0.0, 0.1611)));
        assert!(close(Count { successes: 20, picks: 20 }.wilson_95(), (0.8389, 1.0)));
        assert_eq!(Count::default().wilson_95(), (0.0, 1.0));
    }
}
