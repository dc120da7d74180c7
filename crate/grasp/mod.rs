//! Grasp arms: the one mapping between an arm id, a model cell with an orientation, and a gripper pose.
//!
//! The workspace is 21 x 21 cells of 1 cm centred on the object's reference centre, which is the world
//! origin on the table top (z = 0, z up). Cell `ix` grows along +x, `iy` along +y (away from the robot);
//! cell (10, 10) is centred on the origin. Orientation `o` in 0..4 closes the fingers along the direction
//! `o * 45` degrees from +x. Arm id = `(iy * 21 + ix) * 4 + o` (docs/pipeline.md).

use serde::{Deserialize, Serialize};

/// Cells per side of the model grid.
pub const GRID_CELLS: usize = 21;
/// Gripper orientations per cell.
pub const ORIENTATIONS: usize = 4;
/// Number of arms: 21 x 21 cells x 4 orientations.
pub const ARM_COUNT: usize = GRID_CELLS * GRID_CELLS * ORIENTATIONS;
/// Side of one model cell, metres.
pub const CELL_SIZE_M: f32 = 0.01;
/// Index of the centre cell along each axis.
pub const CENTRE_CELL: usize = GRID_CELLS / 2;
/// Angle between consecutive orientations, radians (45 degrees).
pub const ORIENTATION_STEP_RAD: f32 = std::f32::consts::FRAC_PI_4;

/// A grasp in model coordinates. Invariant: `ix, iy < 21`, `orientation < 4`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(target_arch = "wasm32", derive(tsify::Tsify))]
pub struct GraspCell {
    pub ix: usize,
    pub iy: usize,
    pub orientation: usize,
}

/// Where the gripper closes, in the world frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GripperPose {
    /// Centre of the grasp (between the fingers), metres.
    pub x_m: f32,
    pub y_m: f32,
    /// Direction in which the fingers close, radians from +x, in [0, pi).
    pub closing_rad: f32,
}

/// An arm id or cell that is out of range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GraspError {
    #[error("arm id {0} is out of range (0..{ARM_COUNT})")]
    ArmOutOfRange(usize),
    #[error("cell ({ix}, {iy}) is outside the 21 x 21 grid")]
    CellOutOfRange { ix: usize, iy: usize },
    #[error("orientation {0} is out of range (0..4)")]
    OrientationOutOfRange(usize),
}

impl GraspCell {
    /// A checked grasp cell.
    pub fn new(ix: usize, iy: usize, orientation: usize) -> Result<Self, GraspError> {
        if ix >= GRID_CELLS || iy >= GRID_CELLS {
            return Err(GraspError::CellOutOfRange { ix, iy });
        }
        if orientation >= ORIENTATIONS {
            return Err(GraspError::OrientationOutOfRange(orientation));
        }
        Ok(Self { ix, iy, orientation })
    }

    /// The cell and orientation of an arm id.
    pub fn from_arm(arm: usize) -> Result<Self, GraspError> {
        if arm >= ARM_COUNT {
            return Err(GraspError::ArmOutOfRange(arm));
        }
        let cell = arm / ORIENTATIONS;
        Ok(Self { ix: cell % GRID_CELLS, iy: cell / GRID_CELLS, orientation: arm % ORIENTATIONS })
    }

    /// The arm id: `(iy * 21 + ix) * 4 + o`.
    pub fn arm(&self) -> usize {
        (self.iy * GRID_CELLS + self.ix) * ORIENTATIONS + self.orientation
    }

    /// Centre of the cell in the world, metres.
    pub fn centre_m(&self) -> (f32, f32) {
        (cell_centre_m(self.ix), cell_centre_m(self.iy))
    }

    /// The gripper pose that executes this grasp (before servo noise).
    pub fn gripper_pose(&self) -> GripperPose {
        let (x_m, y_m) = self.centre_m();
        GripperPose { x_m, y_m, closing_rad: self.orientation as f32 * ORIENTATION_STEP_RAD }
    }

    /// True for the inner cells 3..=17 that the paper's robot searched.
    pub fn is_inner(&self) -> bool {
        let inner = 3..=GRID_CELLS - 4;
        inner.contains(&self.ix) && inner.contains(&self.iy)
    }
}

/// World coordinate (metres) of the centre of cell index `i` along one axis.
pub fn cell_centre_m(i: usize) -> f32 {
    (i as f32 - CENTRE_CELL as f32) * CELL_SIZE_M
}

/// The closing direction of orientation `o` as a unit vector in the table plane.
pub fn closing_direction(orientation: usize) -> (f32, f32) {
    let a = orientation as f32 * ORIENTATION_STEP_RAD;
    (libm::cosf(a), libm::sinf(a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arm_round_trips_through_cell() {
        for arm in 0..ARM_COUNT {
            let cell = GraspCell::from_arm(arm).unwrap();
            assert_eq!(GraspCell::new(cell.ix, cell.iy, cell.orientation).unwrap().arm(), arm);
        }
        assert_eq!(GraspCell::from_arm(ARM_COUNT), Err(GraspError::ArmOutOfRange(ARM_COUNT)));
    }

    #[test]
    fn centre_cell_is_the_origin() {
        let g = GraspCell::new(10, 10, 2).unwrap();
        assert_eq!(g.arm(), (10 * 21 + 10) * 4 + 2);
        let p = g.gripper_pose();
        assert_eq!((p.x_m, p.y_m), (0.0, 0.0));
        assert!((p.closing_rad - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert_eq!(GraspCell::new(11, 9, 0).unwrap().centre_m(), (0.01, -0.01));
    }
}
