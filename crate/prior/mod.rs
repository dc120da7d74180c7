//! The prior over the 1764 grasps: four oriented 3 x 3 filters correlated with the height model.
//!
//! For each orientation `o` (fingers closing along `o * 45` degrees from +x, [`crate::grasp`]) the filter
//! is the second difference `[-1, 2, -1]` across the cell along the closing direction, the diagonal ones
//! scaled by 0.6, all divided by 6: a cell that stands higher than its neighbours on both sides along the
//! closing direction responds strongly, a good place to close the fingers. Cells within 2 of the border
//! (indices 0..=2 and 18..=20, i.e. all but the inner cells 3..=17 that the paper's robot searched, see
//! [`GraspCell::is_inner`]) get the worst response. The prior is the response scaled linearly to [0, 1]
//! over all four orientations together: best 1, worst 0.
//!
//! [`crate::perception`] runs the whole pipeline that ends here (scan, Parzen map, model, prior).

use crate::depth::{HeightModel, ModelMatrix};
use crate::grasp::{closing_direction, GraspCell, GraspError, ARM_COUNT, GRID_CELLS, ORIENTATIONS};
use nalgebra::Matrix3;

/// Weight of the diagonal filters relative to the axis-aligned ones (their neighbours are sqrt(2) cm away).
pub const DIAGONAL_SCALE: f32 = 0.6;
/// Every filter is divided by this.
pub const FILTER_DIVISOR: f32 = 6.0;

/// Why a prior could not be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PriorError {
    #[error("model cell ({ix}, {iy}) has a non-finite height {height_m}")]
    NonFiniteHeight { ix: usize, iy: usize, height_m: f32 },
}

/// The filter of orientation `o` (< 4), indexed `(dx + 1, dy + 1)` for the neighbour at offset (dx, dy).
pub fn oriented_filter(orientation: usize) -> Matrix3<f32> {
    let (cx, cy) = closing_direction(orientation);
    // The closing direction's neighbour cell: (1, 0), (1, 1), (0, 1) or (-1, 1).
    let (dx, dy) = (cx.round() as i32, cy.round() as i32);
    let scale = if dx != 0 && dy != 0 { DIAGONAL_SCALE } else { 1.0 };
    let mut k = Matrix3::zeros();
    k[(1, 1)] = 2.0;
    k[((1 + dx) as usize, (1 + dy) as usize)] = -1.0;
    k[((1 - dx) as usize, (1 - dy) as usize)] = -1.0;
    k * (scale / FILTER_DIVISOR)
}

/// Correlation of the filter of orientation `o` with the model at every inner cell; border cells hold
/// `None` (they get the worst response when the prior is scaled).
fn responses(model: &HeightModel, orientation: usize) -> [[Option<f32>; GRID_CELLS]; GRID_CELLS] {
    let k = oriented_filter(orientation);
    let mut out = [[None; GRID_CELLS]; GRID_CELLS];
    for (iy, row) in out.iter_mut().enumerate() {
        for (ix, cell) in row.iter_mut().enumerate() {
            if !(GraspCell { ix, iy, orientation }).is_inner() {
                continue;
            }
            let mut r = 0.0f32;
            for ky in 0..3 {
                for kx in 0..3 {
                    r += k[(kx, ky)] * model.heights_m[(ix + kx - 1, iy + ky - 1)];
                }
            }
            *cell = Some(r);
        }
    }
    out
}

/// The prior pi over the 1764 arms, each in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct GraspPrior {
    /// pi per arm id (`(iy * 21 + ix) * 4 + o`).
    by_arm: Vec<f32>,
    /// pi per orientation, indexed `(ix, iy)` so that `as_slice()` is row-major `[iy][ix]`.
    maps: [ModelMatrix; ORIENTATIONS],
    /// The raw filter responses (height units, metres), worst response at the border.
    responses: [ModelMatrix; ORIENTATIONS],
}

impl GraspPrior {
    /// The prior of a height model. If all responses are equal (a model with no relief at all) every arm
    /// gets 0.5: the scan says nothing about where to grasp.
    pub fn from_model(model: &HeightModel) -> Result<Self, PriorError> {
        for iy in 0..GRID_CELLS {
            for ix in 0..GRID_CELLS {
                let height_m = model.heights_m[(ix, iy)];
                if !height_m.is_finite() {
                    return Err(PriorError::NonFiniteHeight { ix, iy, height_m });
                }
            }
        }
        let raw: Vec<_> = (0..ORIENTATIONS).map(|o| responses(model, o)).collect();
        let inner = raw.iter().flatten().flatten().flatten();
        let worst = inner.clone().copied().fold(f32::INFINITY, f32::min);
        let best = inner.copied().fold(f32::NEG_INFINITY, f32::max);
        let range = best - worst;
        let mut maps = [ModelMatrix::zeros(); ORIENTATIONS];
        let mut resp = [ModelMatrix::zeros(); ORIENTATIONS];
        for o in 0..ORIENTATIONS {
            for iy in 0..GRID_CELLS {
                for ix in 0..GRID_CELLS {
                    let r = raw[o][iy][ix].unwrap_or(worst);
                    resp[o][(ix, iy)] = r;
                    maps[o][(ix, iy)] = if range > 0.0 { ((r - worst) / range).clamp(0.0, 1.0) } else { 0.5 };
                }
            }
        }
        let by_arm = (0..ARM_COUNT)
            .map(|arm| {
                let c = GraspCell::from_arm(arm).expect("arm < ARM_COUNT");
                maps[c.orientation][(c.ix, c.iy)]
            })
            .collect();
        Ok(Self { by_arm, maps, responses: resp })
    }

    /// pi of one arm.
    pub fn value(&self, arm: usize) -> Result<f32, GraspError> {
        self.by_arm.get(arm).copied().ok_or(GraspError::ArmOutOfRange(arm))
    }

    /// pi indexed by arm id: 1764 values.
    pub fn as_arm_slice(&self) -> &[f32] {
        &self.by_arm
    }

    /// pi of orientation `o` (< 4) as a matrix indexed `(ix, iy)`; its `as_slice()` is row-major `[iy][ix]`.
    pub fn orientation_map(&self, orientation: usize) -> Result<&ModelMatrix, GraspError> {
        self.maps.get(orientation).ok_or(GraspError::OrientationOutOfRange(orientation))
    }

    /// The raw (unscaled) filter response of orientation `o`, metres; border cells hold the worst response.
    pub fn response_map(&self, orientation: usize) -> Result<&ModelMatrix, GraspError> {
        self.responses.get(orientation).ok_or(GraspError::OrientationOutOfRange(orientation))
    }

    /// The 4 x 21 x 21 view as one flat `[o][iy][ix]` vector of 1764 values (for a JS `Float32Array`).
    pub fn to_orientation_major(&self) -> Vec<f32> {
        self.maps.iter().flat_map(|m| m.as_slice().iter().copied()).collect()
    }

    /// The 4 x 21 x 21 view as nested `prior[o][iy][ix]`, the JSON shape of docs/cli.md.
    pub fn to_nested(&self) -> Vec<Vec<Vec<f32>>> {
        self.maps.iter().map(|m| m.as_slice().chunks(GRID_CELLS).map(<[f32]>::to_vec).collect()).collect()
    }

    /// The arm the prior likes best (the lowest arm id among ties).
    pub fn best_arm(&self) -> usize {
        let mut best = 0;
        for (arm, v) in self.by_arm.iter().enumerate() {
            if *v > self.by_arm[best] {
                best = arm;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filters_are_second_differences_along_the_closing_direction() {
        let k0 = oriented_filter(0);
        assert_eq!(k0[(1, 1)], 2.0 / 6.0);
        assert_eq!((k0[(0, 1)], k0[(2, 1)]), (-1.0 / 6.0, -1.0 / 6.0));
        assert_eq!(k0.sum(), 0.0);
        let k90 = oriented_filter(2);
        assert_eq!((k90[(1, 0)], k90[(1, 2)]), (-1.0 / 6.0, -1.0 / 6.0));
        let k45 = oriented_filter(1);
        assert_eq!(k45[(1, 1)], 2.0 * 0.6 / 6.0);
        assert_eq!((k45[(0, 0)], k45[(2, 2)]), (-0.6 / 6.0, -0.6 / 6.0));
        let k135 = oriented_filter(3);
        assert_eq!((k135[(0, 2)], k135[(2, 0)]), (-0.6 / 6.0, -0.6 / 6.0));
        for k in [k0, k45, k90, k135] {
            assert_eq!(k.iter().filter(|v| **v != 0.0).count(), 3);
        }
    }

    #[test]
    fn a_lone_peak_is_best_and_the_border_worst() {
        let mut model = HeightModel { heights_m: ModelMatrix::zeros() };
        model.heights_m[(10, 10)] = 0.05;
        let prior = GraspPrior::from_model(&model).unwrap();
        // Axis-aligned filters respond 2/6 * h, diagonal ones only 0.6 of that.
        assert_eq!(prior.value(GraspCell::new(10, 10, 0).unwrap().arm()), Ok(1.0));
        assert_eq!(prior.value(GraspCell::new(10, 10, 2).unwrap().arm()), Ok(1.0));
        // Responses span -h/6 (beside the peak) to h/3 (on it, axis-aligned); the diagonal one on it is 0.2 h.
        let diagonal = (0.2 + 1.0 / 6.0) / 0.5;
        assert!((prior.value(GraspCell::new(10, 10, 1).unwrap().arm()).unwrap() - diagonal).abs() < 1e-6);
        assert_eq!(prior.value(GraspCell::new(0, 0, 0).unwrap().arm()), Ok(0.0));
        assert_eq!(prior.value(GraspCell::new(2, 10, 0).unwrap().arm()), Ok(0.0));
        assert!(prior.as_arm_slice().iter().all(|v| (0.0..=1.0).contains(v)));
        assert_eq!(prior.best_arm(), GraspCell::new(10, 10, 0).unwrap().arm());
        assert!(prior.value(ARM_COUNT).is_err());
    }

    #[test]
    fn flat_model_gives_an_uninformative_prior() {
        let model = HeightModel { heights_m: ModelMatrix::zeros() };
        let prior = GraspPrior::from_model(&model).unwrap();
        assert!(prior.as_arm_slice().iter().all(|v| *v == 0.5));
    }

    #[test]
    fn nan_height_is_an_error() {
        let mut model = HeightModel { heights_m: ModelMatrix::zeros() };
        model.heights_m[(3, 4)] = f32::NAN;
        assert!(matches!(GraspPrior::from_model(&model), Err(PriorError::NonFiniteHeight { ix: 3, iy: 4, .. })));
    }
}
