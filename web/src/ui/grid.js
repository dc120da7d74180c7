// The arm grid as the core defines it: sizes from `gridInfo()`, each arm's cell and orientation from the
// core's `armToGrasp` (read once at load by worker/engine.js). The page never computes an arm id or a cell by
// itself, so the core's arm layout and its sizes are written down in one place: crate/grasp.

/** Degrees of an angle in radians, rounded to a whole degree (for labels). */
export const degrees = (rad) => Math.round((rad * 180) / Math.PI);

export class Grid {
  /** `doc`: worker/engine.js's grid document ({grid_cells, orientations, arm_count, cell_size_m, ix, iy, orientation, closing_rad}). */
  constructor(doc) {
    /** Cells per side of the model grid (and of each prior map). */
    this.cells = doc.grid_cells;
    this.orientations = doc.orientations;
    this.armCount = doc.arm_count;
    this.cellSize_m = doc.cell_size_m;
    /** Half the side of the workspace the grid covers, metres. */
    this.halfWidth_m = (doc.grid_cells * doc.cell_size_m) / 2;
    this.closing_rad = doc.closing_rad;
    this.byArm = { ix: doc.ix, iy: doc.iy, orientation: doc.orientation };
    // The inverse of the core's mapping, for hit tests: slot (orientation, iy, ix) -> arm.
    this.armAt = new Int32Array(this.armCount);
    for (let arm = 0; arm < this.armCount; arm++) this.armAt[this.slot(this.cell(arm))] = arm;
  }

  /** Cell and orientation of `arm`: {ix, iy, orientation}. */
  cell(arm) {
    return { ix: this.byArm.ix[arm], iy: this.byArm.iy[arm], orientation: this.byArm.orientation[arm] };
  }

  /** The arm at cell (`ix`, `iy`) with `orientation`. */
  arm(ix, iy, orientation) {
    return this.armAt[this.slot({ ix, iy, orientation })];
  }

  /** Closing direction of `orientation`, whole degrees from +x. */
  degrees(orientation) {
    return degrees(this.closing_rad[orientation]);
  }

  slot({ ix, iy, orientation }) {
    return (orientation * this.cells + iy) * this.cells + ix;
  }
}
