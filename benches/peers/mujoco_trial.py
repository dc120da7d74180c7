#!/usr/bin/env python3
"""grasp-bandit's pick trial rebuilt in MuJoCo: a yardstick for what a trial costs per simulated second.

The scene and the schedule are the project's, taken from its code (every figure names the file it comes
from); the physics engine is MuJoCo's. It is not a second implementation of the project's physics: MuJoCo's
contacts are soft and its noise draws differ (benches/peers/README.md, "What differs"). What it is for is the
cost of the same simulated work in the engine most robotics work reaches for, so that
`benches/peers/compare.py` can time both as whole processes.

Scene (crate/scene/, crate/objects/):
  table   a fixed 1.2 x 1.2 x 0.1 m box, top face z = 0 (scene/table.rs)
  object  --object box: a 32 x 22 x 60 mm plastic box of 35 g standing on the table (the whiteout's bottle
          with the cap's mass); --object whiteout: that body at 30 g and its 24 mm x 25 mm cylinder cap of
          5 g (objects/household.rs); --object triangle-block: the wooden unit-block triangle of 58 g lying
          on its 98.8 x 34.9 mm face, a prism along y with 45-degree roof faces, 49.4 mm tall, as a convex
          mesh of its six corners (objects/toys.rs); --object garlic-press: the zinc press of 365 g lying on
          its back along x, hinge, chamber, plunger and head as boxes and the two closed rubber-covered
          handles as hulls of their elliptical end sections (objects/kitchen.rs)
  palm    the electric gripper base, a 100 x 58 x 58 mm box whose underside is 69.5 mm above the
          fingertips (scene/gripper.rs); kinematic: each step its pose and velocity are set to the planned move's
  fingers Rethink's standard narrow fingers in slot 1 with the basic soft tip: a 7 x 16 x 37 mm rubber pad
          (30 g, finger and tip) and an aluminium plate above it recessed 1.25 mm behind the pad's face;
          each slides along the closing axis, the pad faces 0 to 38.2 mm apart (scene/gripper.rs)
  drive   per finger 0.1 m/s free and the trial's squeeze, 9 N (30 % of 30 N: trial/settings.rs), when
          stalled; the two fingers geared to one another (the URDF's mimic joint) as a joint equality
  friction pad-object drawn per pick, uniform in [0.6, 0.85] (trial/settings.rs PAD_FRICTION_RANGE; the pads'
          contact hook sets it for every material: scene/contact.rs); plate or palm-object the part's own
          coefficient (the plates' and palm's 1.0 under the Min rule: scene/gripper.rs), object-table the
          mean of the part's and the table's 0.45 (rapier's Average rule: scene/table.rs); the parts'
          coefficients plastic 0.3, wood 0.45, metal 0.5, rubber 0.8 (objects/material.rs)
  step    1/240 s (scene/world.rs)

Schedule (crate/trial/pick.rs `pick`, `Pick::new` and `Pick::run`; defaults of trial/settings.rs):
  draws   uniform in [-1, 1], in this order: the servo error in x, y (+-3 mm) and the closing angle (+-3
          degrees; the poor-view gain leaves it so for an opaque object); where the object is put down, x, y
          (+-5 mm) and yaw (+-5 degrees) about its reference pose; the pads' friction, mapped onto its range
  settle  the object is let go with its lowest point 2 mm above its mark (HAND_RELEASE_HEIGHT_M) and
          stepped, with no gripper near it, until it has been still (under 5 mm/s and 0.05 rad/s) for 5 steps
          in a row, at most 0.3 s (SETTLE_S). As in the project, these steps count neither in the trial's
          simulated seconds nor its steps (they are reported apart: settle_s)
  servo   the gripper appears open above where the object came to rest: the grasp's pose plus the servo
          error, in the object's frame (its x, y and the heading of its x axis), the fingertips 3 cm above
          the object's reference top
  then    settle 0.05 s; the guarded descent to 4 cm below the model height (never below 1 mm), stopping
          when the gripper is pushed up by more than 5 N and backing off 3 mm; close 0.35 s (missed if the
          pads end under 3.5 % of the opening apart); lift 0.10 m; shake 0.20 m up and down twice; hold
          0.15 s (held: not closed, object 1 cm off the table); lower to the grip height + 2 mm until the
          object touches the table; open 0.25 s; retreat to 5 cm above the hover height; settle 0.05 s
          (stuck if the object is still 1 cm up)
  moves   straight, speed-capped and acceleration-limited (trial/trajectory.rs `Move`): accelerate at
          4 m/s^2 (ASSUMED_ARM_ACCEL_M_S2), cruise at the cap, decelerate to rest; triangular when too short
          to reach the cap. The cap is the speed ratio 0.3 (arm.rs SDK_DEFAULT_SPEED_RATIO) times the hand's
          1.2407 m/s at full ratio (arm.rs HAND_SPEED_AT_FULL_RATIO_M_S: 0.2 m x 2.5 rad/s / 0.403 rad):
          0.372 m/s; the descent's cap 0.2 m/s (pick.rs DESCENT_SPEED_M_S). So a shake half-stroke lasts
          0.630 s and the lift 0.362 s. A move of duration T takes round(T / dt) steps (at least one), each
          ending on the pose of the profile at its end time
  early exit (the project's trial since issue 30): a trial stops as soon as its outcome is certain. In
          the close, after every step, a finger gap below the closed gap ends it as missed; in the lift, in
          each shake stroke and in the hold after the shake, after every step, the same gap ends it as
          slipped on lift, dropped in the shake; the checks at the end of each stage are as before; a
          failed trial ends at the failure. A success runs every stage. --run-to-end: the trial before the
          early exit (no check within a stage, and a failed trial rests 0.3 s before it ends)

The model height (what the grasp height is measured from) is --model-height-m: the project's comes from the
1 cm model of its IR scan of the object in its reference pose, and compare.py passes the one `grasp-bandit
scan` gives the arm's cell (the whiteout's centre cell: 81.6 mm, where the cap's top is at 85 mm). Without
it, the object's true top under the cell's centre in its reference pose (a ray).

Usage: mujoco_trial.py [--trials N] [--arm A] [--seed S] [--object box|whiteout|triangle-block|garlic-press]
                       [--solver default|grasp] [--model-height-m H] [--run-to-end] [--records] [--step-share]
--trials 0 compiles the model and exits (the start-up to subtract). Prints one JSON line.
"""

import argparse
import json
import math
import time

import mujoco
import numpy as np

DT_S = 1.0 / 240.0  # scene/world.rs, SceneSettings::timestep_s

# --- the gripper (crate/scene/gripper.rs) ---
FINGER_TRAVEL_M = 0.020833
PAD_T_M, PAD_W_M, PAD_H_M = 0.007, 0.016, 0.037  # SOFT_TIP_SIZE_M: thickness (closing axis), width, height
# Slot 1: gap = 2 (travel - 0.011 + 0.01725 - 0.0045 - 0.0035) = 0 .. 38.2 mm (GripperSpec::soft_tip_gap_m).
MAX_OPENING_M = 2 * (FINGER_TRAVEL_M - 0.011 + 0.01725 - 0.0045 - PAD_T_M / 2)
FINGER_LENGTH_M = 0.0695  # palm underside above the fingertips
PLATE_T_M, PLATE_W_M, PLATE_RECESS_M = 0.0135, 0.01, 0.00125
FINGER_MASS_KG = 0.03
FINGER_SPEED_M_S = 0.1
PALM_HALF_M = (0.05, 0.029, 0.029)  # PALM_HALF_EXTENTS_M
CLOSED_GAP_M = 0.035 * MAX_OPENING_M  # Gripper::closed_gap_m (Ein's gripperThresh)
HARD_SURFACE_FRICTION = 1.0  # the plates' and the palm's, combined with the part's by the Min rule
# The finger drive. The project's is a velocity motor saturated at the squeeze (scene/gripper.rs,
# MOTOR_FACTOR): it moves a free finger at the finger speed and pushes a stalled one with the squeeze.
# Here it is a motor's force-speed line with the same two ends: a constant force (the squeeze) against
# joint damping of squeeze / speed, so a free finger runs at the speed within a fraction of a millisecond
# and a stalled one pushes with the squeeze. MuJoCo integrates joint damping implicitly; a stiff velocity
# servo with a force limit is integrated explicitly once it saturates and chattered (+-9 N a step).

# --- the trial (crate/trial/settings.rs, arm.rs and pick.rs) ---
GRIP_FORCE_N = 0.30 * 30.0  # HOLDING_FORCE_FRACTION x FULL_FORCE_N
DRIVE_DAMPING_N_S_M = GRIP_FORCE_N / FINGER_SPEED_M_S
SERVO_NOISE_M = 0.003
SERVO_NOISE_RAD = math.radians(3.0)
PLACEMENT_NOISE_M = 0.005  # settings.rs PLACEMENT_NOISE_M
PLACEMENT_NOISE_RAD = math.radians(5.0)  # PLACEMENT_NOISE_RAD
PAD_FRICTION_RANGE = (0.6, 0.85)  # PAD_FRICTION_RANGE
SETTLE_MAX_S = 0.3  # settings.rs SETTLE_S: the longest settle of the object put down
HAND_RELEASE_HEIGHT_M = 0.002  # pick.rs: the object's lowest point above the table when let go
REST_SPEED_M_S, REST_ANGULAR_SPEED_RAD_S, REST_STEPS = 0.005, 0.05, 5  # pick.rs: at rest for 5 steps in a row
GRASP_BELOW_MODEL_M = 0.04
MIN_FINGERTIP_HEIGHT_M = 0.001
HOVER_CLEARANCE_M = 0.03
DESCENT_STOP_FORCE_N = 5.0
DESCENT_BACK_OFF_M = 0.003
LIFT_M = 0.10
SHAKE_STROKE_M = 0.20  # EIN_SHAKE_STROKE_M
# The hand's speed cap: the speed ratio (arm.rs SDK_DEFAULT_SPEED_RATIO) times its speed at full ratio,
# arm.rs HAND_SPEED_AT_FULL_RATIO_M_S = SHAKE_STROKE_M x S1's 2.5 rad/s / SHAKE_S1_TURN_RAD.
ARM_SPEED_M_S = 0.3 * (0.2 * 2.5 / 0.403)
ARM_ACCEL_M_S2 = 4.0  # ASSUMED_ARM_ACCEL_M_S2
DESCENT_SPEED_M_S = min(0.2, ARM_SPEED_M_S)  # pick.rs DESCENT_SPEED_M_S, never above the arm's cap
CLOSE_S, OPEN_S, SETTLE_S, HOLD_AFTER_SHAKE_S = 0.35, 0.25, 0.05, 0.15
FAILED_REST_S = 0.3  # before the early exit, a failed trial rested this long (--run-to-end)
RETREAT_CLEARANCE_M = 0.05
LIFTED_CLEARANCE_M = 0.01
PARK_HEIGHT_M = 1.0  # where the palm waits while the object settles (the project inserts the gripper after)

# --- materials (crate/objects/material.rs `Material::friction`, crate/scene/table.rs) ---
PLASTIC_FRICTION = 0.3
WOOD_FRICTION = 0.45
METAL_FRICTION = 0.5
RUBBER_FRICTION = 0.8
TABLE_FRICTION = 0.45

# --- the grasp grid (crate/grasp/workspace.rs, grid.rs): arm = (iy * 21 + ix) * 4 + o, cells 1 cm, orientation 45 degrees
GRID_CELLS, ORIENTATIONS, CELL_M = 21, 4, 0.01


def triangle_block_vertices():
    """objects/toys.rs `triangle_block`: the half unit block's 2.75 inch legs and 1.375 inch thickness, lying
    on its hypotenuse face, the prism along y."""
    inch_m = 0.0254
    half_base_m, half_thickness_m = 2.75 * inch_m / math.sqrt(2.0), 1.375 * inch_m / 2
    return [(x, y, z) for y in (-half_thickness_m, half_thickness_m)
            for x, z in ((-half_base_m, 0.0), (half_base_m, 0.0), (0.0, half_base_m))]


def yz_ellipse(x_m, centre_yz_m, semi_yz_m, n):
    """objects/build.rs `yz_ellipse_points`: n points of an ellipse in the plane x = x_m."""
    (cy, cz), (ay, az) = centre_yz_m, semi_yz_m
    return [(x_m, cy + ay * math.sin(a), cz + az * math.cos(a)) for a in (2 * math.pi * i / n for i in range(n))]


def garlic_press_parts():
    """objects/kitchen.rs `garlic_press`: lying on its back along x, 190 mm; the hinge, the chamber, the
    plunger inside it and the upper handle's head over it, zinc; the two closed handles, each the hull of its
    24 x 14 mm elliptical end sections at x = -43 and +95 mm under a soft (rubber) cover, the lower one
    0..14 mm high, the upper 18..32 mm."""
    chamber_x, chamber_len = (-0.083 + -0.043) / 2, -0.043 - -0.083
    handle = lambda name, z_m: (name, "mesh", yz_ellipse(-0.043, (0.0, z_m), (0.012, 0.007), 16)
                                + yz_ellipse(0.095, (0.0, z_m), (0.012, 0.007), 16), (0.0, 0.0, 0.0), 0.074,
                                RUBBER_FRICTION)
    return [
        ("hinge", "box", (0.006, 0.015, 0.020), (-0.089, 0.0, 0.020), 0.051, METAL_FRICTION),
        ("chamber", "box", (chamber_len / 2, 0.017, 0.014), (chamber_x, 0.0, 0.014), 0.087, METAL_FRICTION),
        ("plunger", "box", (0.015, 0.012, 0.003), (chamber_x, 0.0, 0.025), 0.031, METAL_FRICTION),
        ("head", "box", (chamber_len / 2, 0.017, 0.005), (chamber_x, 0.0, 0.033), 0.048, METAL_FRICTION),
        handle("lower_handle", 0.007),
        handle("upper_handle", 0.025),
    ]


# Objects as parts (name, MJCF geom type, MJCF size (half sizes) or mesh vertices in the object's frame, the
# centre in that frame, mass, friction), from objects/household.rs `whiteout()`, objects/toys.rs
# `triangle_block()` and objects/kitchen.rs `garlic_press()`.
BOTTLE = ("box", (0.016, 0.011, 0.030), (0.0, 0.0, 0.030))
CAP = ("cylinder", (0.012, 0.0125), (0.0, 0.0, 0.0725))
OBJECTS = {
    "box": [("bottle", *BOTTLE, 0.035, PLASTIC_FRICTION)],
    "whiteout": [("bottle", *BOTTLE, 0.030, PLASTIC_FRICTION), ("cap", *CAP, 0.005, PLASTIC_FRICTION)],
    "triangle-block": [("block", "mesh", triangle_block_vertices(), (0.0, 0.0, 0.0), 0.058, WOOD_FRICTION)],
    "garlic-press": garlic_press_parts(),
}


def part_top_m(kind, size, centre):
    """Highest point of a part in the reference pose (ObjectShapes::reference_top_m)."""
    return max(v[2] for v in size) if kind == "mesh" else centre[2] + size[-1]  # box, cylinder: the last size is half the height


# Solver options. "default": MuJoCo's own (Newton, pyramidal cones, impratio 1). "grasp": what MuJoCo's
# documentation advises against slip in grasping, elliptic friction cones with impratio 10.
SOLVERS = {"default": "", "grasp": 'cone="elliptic" impratio="10"'}

# Contact softness. The project makes its contacts stiff (300 Hz, critically damped: scene/world.rs) so the
# fingers do not sink into the object; MuJoCo's stiffest time constant is two steps (it raises any smaller
# one to that), and an impedance of 0.99 keeps the 9 N squeeze's penetration well under a millimetre.
SOLREF = f"{2 * DT_S!r} 1"
SOLIMP = "0.99 0.99 0.001 0.5 2"


def fmt(*values):
    return " ".join(repr(float(v)) for v in values)


def scene_xml(object_name, solver):
    """The MJCF of the scene, and which of its contact pairs are a pad's. Contacts are listed as explicit
    pairs, each with the project's friction, so no geom collides with anything else (the fingers never meet
    the table in the project either)."""
    open_offset = MAX_OPENING_M / 2 + PAD_T_M / 2  # finger body centre from the palm axis, open
    travel = open_offset - PAD_T_M / 2  # to the pads meeting
    plate_h = FINGER_LENGTH_M - PAD_H_M
    fingers = []
    for name, side in (("left", -1), ("right", 1)):
        plate_x = side * (-PAD_T_M / 2 + PLATE_RECESS_M + PLATE_T_M / 2)  # recessed behind the pad face
        fingers.append(
            f'<body name="{name}" pos="{fmt(side * open_offset, 0, PAD_H_M / 2)}">'
            f'<joint name="{name}" type="slide" axis="{side} 0 0" range="{fmt(-travel, 0)}" '
            f'damping="{DRIVE_DAMPING_N_S_M!r}" solreflimit="{SOLREF}" solimplimit="{SOLIMP}"/>'
            f'<geom name="{name}_pad" type="box" size="{fmt(PAD_T_M / 2, PAD_W_M / 2, PAD_H_M / 2)}" '
            f'mass="{FINGER_MASS_KG!r}"/>'
            f'<geom name="{name}_plate" type="box" pos="{fmt(plate_x, 0, PAD_H_M / 2 + plate_h / 2)}" '
            f'size="{fmt(PLATE_T_M / 2, PLATE_W_M / 2, plate_h / 2)}" mass="0"/>'
            "</body>"
        )
    servos = "".join(f'<motor name="{n}" joint="{n}"/>' for n in ("left", "right"))
    meshes, parts = [], []
    for n, kind, size, centre, mass, _ in OBJECTS[object_name]:
        if kind == "mesh":
            meshes.append(f'<mesh name="{n}" vertex="{fmt(*(c for v in size for c in v))}"/>')
            shape = f'mesh="{n}"'
        else:
            shape = f'size="{fmt(*size)}"'
        parts.append(f'<geom name="{n}" type="{kind}" {shape} pos="{fmt(*centre)}" mass="{mass!r}" group="1"/>')
    pairs, pad_pairs = [], []
    for n, *_, mu in OBJECTS[object_name]:
        pairs.append((n, "table", (mu + TABLE_FRICTION) / 2))  # rapier's default Average rule
        pairs.append((n, "palm", min(HARD_SURFACE_FRICTION, mu)))  # the Min rule
        for side in ("left", "right"):
            pad_pairs.append(len(pairs))
            pairs.append((n, f"{side}_pad", sum(PAD_FRICTION_RANGE) / 2))  # drawn per pick (Trial.run)
            pairs.append((n, f"{side}_plate", min(HARD_SURFACE_FRICTION, mu)))
    pair_xml = "".join(
        f'<pair geom1="{a}" geom2="{b}" condim="3" friction="{fmt(mu, mu, 0.005, 0.0001, 0.0001)}" '
        f'solref="{SOLREF}" solimp="{SOLIMP}"/>'
        for a, b, mu in pairs
    )
    px, py, pz = PALM_HALF_M
    xml = f"""<mujoco model="grasp-bandit pick trial">
  <option timestep="{DT_S!r}" integrator="implicitfast" {SOLVERS[solver]}/>
  <asset>{"".join(meshes)}</asset>
  <default><geom contype="0" conaffinity="0"/></default>
  <worldbody>
    <geom name="table" type="box" size="0.6 0.6 0.05" pos="0 0 -0.05"/>
    <body name="object"><freejoint/>{"".join(parts)}</body>
    <body name="palm" gravcomp="1">
      <joint name="palm_x" type="slide" axis="1 0 0" armature="1e4"/>
      <joint name="palm_y" type="slide" axis="0 1 0" armature="1e4"/>
      <joint name="palm_z" type="slide" axis="0 0 1" armature="1e4"/>
      <joint name="palm_yaw" type="hinge" axis="0 0 1" armature="1e4"/>
      <geom name="palm" type="box" size="{fmt(px, py, pz)}" pos="{fmt(0, 0, FINGER_LENGTH_M + pz)}" mass="1"/>
      {"".join(fingers)}
    </body>
  </worldbody>
  <contact>{pair_xml}</contact>
  <equality><joint joint1="left" joint2="right" solref="{SOLREF}"/></equality>
  <actuator>{servos}</actuator>
</mujoco>"""
    return xml, pad_pairs


def arm_pose(arm):
    """(x, y, closing angle) of an arm: the cell's centre and the orientation (crate/grasp/cell.rs)."""
    cell, o = divmod(arm, ORIENTATIONS)
    iy, ix = divmod(cell, GRID_CELLS)
    centre = GRID_CELLS // 2
    return (ix - centre) * CELL_M, (iy - centre) * CELL_M, o * math.pi / ORIENTATIONS


def round_half_away(x):
    """Rust's f32::round for x >= 0 (Python's round goes to even at .5)."""
    return math.floor(x + 0.5)


class Move:
    """One straight move of the palm (x, y, z, yaw) with trial/trajectory.rs's profile: accelerate at the
    limit, cruise at the cap, decelerate at the limit to rest; triangular (peak sqrt(a d)) when the move is
    too short to reach the cap; it lasts d / v + v / a. The yaw follows the same fraction of the way."""

    def __init__(self, start, end, speed_m_s=ARM_SPEED_M_S, accel_m_s2=ARM_ACCEL_M_S2, duration_s=None):
        self.start, self.end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
        self.length_m = float(np.linalg.norm(self.end[:3] - self.start[:3]))
        self.accel = accel_m_s2
        if duration_s is not None:  # a hold: stays at `start`
            self.length_m, self.peak, self.duration_s = 0.0, 0.0, duration_s
            return
        self.peak = min(speed_m_s, math.sqrt(accel_m_s2 * self.length_m))
        self.duration_s = self.length_m / self.peak + self.peak / accel_m_s2 if self.length_m > 0 else 0.0

    @classmethod
    def hold(cls, pose, duration_s):
        return cls(pose, pose, duration_s=duration_s)

    @classmethod
    def vertical(cls, start, dz_m):
        return cls(start, np.asarray(start, dtype=float) + (0, 0, dz_m, 0))

    def steps(self):
        """Move::steps: at least one, none for a move of no duration."""
        return 0 if self.duration_s <= 0 else max(1, round_half_away(self.duration_s / DT_S))

    def poses(self, n):
        """The palm poses at the ends of the move's n equal steps, with the start first (n + 1 rows)."""
        if self.length_m <= 0:
            return np.repeat(self.end[None, :], n + 1, axis=0)
        a, v, total = self.accel, self.peak, self.duration_s
        t = np.arange(n + 1) * (total / n)
        ramp = v / a
        d = np.where(t < ramp, 0.5 * a * t * t,
                     np.where(t > total - ramp, self.length_m - 0.5 * a * (total - t) ** 2,
                              0.5 * v * ramp + v * (t - ramp)))
        s = np.clip(d, 0.0, self.length_m) / self.length_m
        poses = self.start + np.outer(s, self.end - self.start)
        poses[n] = self.end  # exactly on the end (Move::at)
        return poses


class Trial:
    """One compiled scene; `run` resets it and runs a whole pick."""

    def __init__(self, object_name, solver):
        self.object_name = object_name
        xml, pad_pairs = scene_xml(object_name, solver)
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        self.pad_pairs = pad_pairs
        m = self.model
        name = lambda kind, n: mujoco.mj_name2id(m, kind, n)
        joint = lambda n: name(mujoco.mjtObj.mjOBJ_JOINT, n)
        # The palm's four joints are consecutive in qpos and qvel: slices, the cheapest way to set them.
        q0, v0 = m.jnt_qposadr[joint("palm_x")], m.jnt_dofadr[joint("palm_x")]
        assert m.jnt_qposadr[joint("palm_yaw")] == q0 + 3 and m.jnt_dofadr[joint("palm_yaw")] == v0 + 3
        self.palm_q, self.palm_v = slice(q0, q0 + 4), slice(v0, v0 + 4)
        self.finger_q = [m.jnt_qposadr[joint(n)] for n in ("left", "right")]
        self.servos = [name(mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in ("left", "right")]
        geom = lambda n: name(mujoco.mjtObj.mjOBJ_GEOM, n)
        self.table = geom("table")
        self.parts = [geom(p[0]) for p in OBJECTS[object_name]]
        self.gripper = {geom(n) for n in ("palm", "left_pad", "right_pad", "left_plate", "right_plate")}
        self.object_body = name(mujoco.mjtObj.mjOBJ_BODY, "object")
        self.object_qpos = m.jnt_qposadr[m.body_jntadr[self.object_body]]
        self.object_qvel = m.jnt_dofadr[m.body_jntadr[self.object_body]]
        self.open_offset = MAX_OPENING_M / 2 + PAD_T_M / 2
        # The pads are closed when q_left + q_right < this (gap_m below CLOSED_GAP_M).
        self.closed_q_sum = CLOSED_GAP_M - 2 * self.open_offset + PAD_T_M
        self.reference_top_m = max(part_top_m(kind, size, centre) for _, kind, size, centre, *_ in OBJECTS[object_name])
        self.force = np.zeros(6)
        self.steps = 0
        self.settle_steps = 0

    # --- what the trial reads from the scene (crate/scene/pick_scene.rs, gripper.rs) ---
    def gap_m(self):
        q = self.data.qpos
        return 2 * self.open_offset + q[self.finger_q[0]] + q[self.finger_q[1]] - PAD_T_M

    def closed(self):
        """The pads are closer than the closed gap (Gripper::closed_gap_m): nothing between them."""
        q = self.data.qpos
        return q[self.finger_q[0]] + q[self.finger_q[1]] < self.closed_q_sum

    def object_bottom_m(self):
        """Lowest point of the object's parts, from their poses."""
        m, d = self.model, self.data
        low = math.inf
        for g in self.parts:
            r = d.geom_xmat[g].reshape(3, 3)
            size = m.geom_size[g]
            kind = m.geom_type[g]
            if kind == mujoco.mjtGeom.mjGEOM_BOX:
                reach = np.abs(r[2]) @ size
            elif kind == mujoco.mjtGeom.mjGEOM_MESH:  # the lowest of its vertices
                mesh = m.geom_dataid[g]
                start = m.mesh_vertadr[mesh]
                reach = -float(np.min(m.mesh_vert[start : start + m.mesh_vertnum[mesh]] @ r[2]))
            else:  # a cylinder along its local z: radius r, half-length h
                axis_z = r[2, 2]
                reach = abs(axis_z) * size[1] + size[0] * math.sqrt(max(0.0, 1.0 - axis_z * axis_z))
            low = min(low, d.geom_xpos[g][2] - reach)
        return low

    def held(self):
        return not self.closed() and self.object_bottom_m() > LIFTED_CLEARANCE_M

    def object_touches_table(self):
        c = self.data.contact  # the last step's contacts, as arrays
        for a, b in zip(c.geom1.tolist(), c.geom2.tolist()):
            if (a == self.table and b in self.parts) or (b == self.table and a in self.parts):
                return True
        return False

    def gripper_vertical_force_n(self):
        """Sum of |vertical contact force| on the palm, pads and plates over the last step's contacts."""
        m, d = self.model, self.data
        total = 0.0
        for i in range(d.ncon):
            c = d.contact[i]
            if c.geom1 in self.gripper or c.geom2 in self.gripper:
                mujoco.mj_contactForce(m, d, i, self.force)
                f = c.frame  # rows: normal, tangent 1, tangent 2 (world)
                total += abs(self.force[0] * f[2] + self.force[1] * f[5] + self.force[2] * f[8])
        return total

    def model_height_m(self, x, y):
        """The object's top under (x, y): a ray down onto the object's parts (geom group 1), 0 if it misses."""
        mujoco.mj_forward(self.model, self.data)
        geomid = np.zeros(1, dtype=np.int32)
        parts_only = np.array([0, 1, 0, 0, 0, 0], dtype=np.uint8)
        dist = mujoco.mj_ray(
            self.model, self.data, np.array([x, y, 1.0]), np.array([0.0, 0.0, -1.0]), parts_only, 0, -1, geomid
        )
        return 1.0 - dist if dist >= 0 else 0.0

    # --- putting the object down (pick.rs `Pick::new`, `settle`) ---
    def put_down(self, x_m, y_m, yaw_rad):
        """Lets the object go on its mark (its lowest point HAND_RELEASE_HEIGHT_M up: in the reference pose
        the lowest point is at the frame's z = 0), with the palm parked out of reach, and steps until it has
        been at rest for REST_STEPS steps, at most SETTLE_MAX_S. Returns where it rests: (x, y, heading of
        its x axis)."""
        m, d = self.model, self.data
        q = self.object_qpos
        d.qpos[q : q + 7] = (x_m, y_m, HAND_RELEASE_HEIGHT_M, math.cos(yaw_rad / 2), 0, 0, math.sin(yaw_rad / 2))
        d.qpos[self.palm_q] = (0.0, 0.0, PARK_HEIGHT_M, 0.0)
        self.command(closing=False)
        still = 0
        for _ in range(round_half_away(SETTLE_MAX_S / DT_S)):
            mujoco.mj_step(m, d)
            self.settle_steps += 1
            # The free joint's velocity is its frame origin's (world) and the angular velocity (body frame);
            # rapier's linvel is the centre of mass's: v + w x (com - origin), in the world frame.
            v = d.qvel[self.object_qvel : self.object_qvel + 6]
            r = d.xmat[self.object_body].reshape(3, 3)
            com_velocity = v[:3] + np.cross(r @ v[3:], r @ m.body_ipos[self.object_body])
            at_rest = (np.linalg.norm(com_velocity) < REST_SPEED_M_S
                       and np.linalg.norm(v[3:]) < REST_ANGULAR_SPEED_RAD_S)
            still = still + 1 if at_rest else 0
            if still >= REST_STEPS:
                break
        r = d.xmat[self.object_body].reshape(3, 3)
        return d.qpos[q], d.qpos[q + 1], math.atan2(r[1, 0], r[0, 0])

    # --- moving ---
    def command(self, closing):
        self.data.ctrl[self.servos] = -GRIP_FORCE_N if closing else GRIP_FORCE_N

    def follow(self, move, stop=None, until=None, track=None):
        """Moves the palm along `move`, step by step; with `stop`, checks it before each step and stays put
        once it holds (a guarded move); with `until`, checks it after each step and ends the move there (the
        early exit); with `track` (a list), appends the height of the object's frame after each step (its
        bottom while it stands upright). Returns (where the palm is, whether it ended early)."""
        m, d = self.model, self.data
        n = move.steps()
        if n == 0:
            return move.end, False
        poses = move.poses(n)
        velocities = np.diff(poses, axis=0) / DT_S
        qpos, qvel, palm_q, palm_v, z = d.qpos, d.qvel, self.palm_q, self.palm_v, self.object_qpos + 2
        for i in range(n):
            if stop is not None and stop():
                self.steps += i
                return poses[i], True
            # Kinematic: the palm starts the step on the planned pose with the velocity that reaches the
            # next one (its joints' armature makes contacts move it by nothing measurable).
            qpos[palm_q] = poses[i]
            qvel[palm_v] = velocities[i]
            mujoco.mj_step(m, d)
            if track is not None:
                track.append(qpos[z])
            if until is not None and until():
                self.steps += i + 1
                return poses[i + 1], True
        self.steps += n
        return poses[n], False

    def hold(self, palm, duration_s, until=None, track=None):
        return self.follow(Move.hold(palm, duration_s), until=until, track=track)

    def run(self, arm, seed, model_height_m=None, run_to_end=False):
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        # The draws, in pick.rs's order (numpy's generator standing in for the project's PCG).
        u = np.random.default_rng(seed).uniform(-1.0, 1.0, 7)
        dx, dy, da = u[:3] * (SERVO_NOISE_M, SERVO_NOISE_M, SERVO_NOISE_RAD)
        mark = u[3:6] * (PLACEMENT_NOISE_M, PLACEMENT_NOISE_M, PLACEMENT_NOISE_RAD)
        lo, hi = PAD_FRICTION_RANGE
        pad_friction = lo + (hi - lo) * (u[6] + 1.0) / 2.0
        m.pair_friction[self.pad_pairs, :2] = pad_friction
        x, y, closing = arm_pose(arm)
        # The scan's model is of the reference pose; the ray is cast before the object is put down.
        model_height = self.model_height_m(x, y) if model_height_m is None else model_height_m
        settle0 = self.settle_steps
        rest_x, rest_y, rest_yaw = self.put_down(*mark)
        # The servo aims at the grasp plus its error in the frame of the object where it rests.
        ex, ey = x + dx, y + dy
        cos, sin = math.cos(rest_yaw), math.sin(rest_yaw)
        hover = np.array([rest_x + cos * ex - sin * ey, rest_y + sin * ex + cos * ey,
                          self.reference_top_m + HOVER_CLEARANCE_M, closing + da + rest_yaw])
        d.qpos[self.palm_q] = hover
        d.qvel[self.palm_v] = 0.0
        steps0 = self.steps
        marks = {"descend": steps0}  # the step each stage began at (as pick_observed counts them)
        in_air = []  # the object frame's height over the shake and the hold after it
        grip_gap = float("nan")
        # The early exit: the fingers closing on nothing end the stage as soon as they do.
        closed = None if run_to_end else self.closed

        self.command(closing=False)
        palm, _ = self.hold(hover, SETTLE_S)
        grip_z = max(model_height - GRASP_BELOW_MODEL_M, MIN_FINGERTIP_HEIGHT_M)
        while True:
            descent = Move(palm, (*palm[:2], grip_z, palm[3]), speed_m_s=DESCENT_SPEED_M_S)
            palm, landed = self.follow(descent, stop=lambda: self.gripper_vertical_force_n() > DESCENT_STOP_FORCE_N)
            if landed:
                palm, _ = self.follow(Move.vertical(palm, DESCENT_BACK_OFF_M))
            marks["close"] = self.steps
            self.command(closing=True)
            palm, _ = self.hold(palm, CLOSE_S, until=closed)
            grip_gap = self.gap_m()
            if self.closed():
                stage, reason = "close", "missed"
                break
            grip = palm.copy()
            marks["lift"] = self.steps
            lifted, _ = self.follow(Move.vertical(grip, LIFT_M), until=closed)
            if not self.held():
                stage, reason = "lift", "slipped_on_lift"
                break
            marks["shake"] = self.steps
            up = lifted + (0, 0, SHAKE_STROKE_M, 0)
            dropped = False
            for _ in range(2):
                for stroke in (Move(lifted, up), Move(up, lifted)):
                    palm, dropped = self.follow(stroke, until=closed, track=in_air)
                    if dropped:
                        break
                if dropped:
                    break
            if not dropped:
                palm, _ = self.hold(lifted, HOLD_AFTER_SHAKE_S, until=closed, track=in_air)
            if not self.held():
                stage, reason = "shake", "dropped_in_shake"
                break
            marks["release"] = self.steps
            low = grip + (0, 0, 0.002, 0)
            palm, _ = self.follow(Move(palm, low), stop=self.object_touches_table)
            self.command(closing=False)
            palm, _ = self.hold(palm, OPEN_S)
            away = np.array([*palm[:2], hover[2] + RETREAT_CLEARANCE_M, palm[3]])
            palm, _ = self.follow(Move(palm, away))
            palm, _ = self.hold(palm, SETTLE_S)
            if self.object_bottom_m() > LIFTED_CLEARANCE_M:
                stage, reason = "release", "stuck"
                break
            stage, reason = "done", None
            break
        if reason is not None and run_to_end:
            self.hold(palm, FAILED_REST_S)  # counts to the failed stage
        bounds = [*marks.values(), self.steps]
        stage_s = {k: (b - a) * DT_S for k, a, b in zip(marks, bounds, bounds[1:])}
        # How far the object's frame ended from its mark (on the table top: z = 0).
        position = d.qpos[self.object_qpos : self.object_qpos + 3] - (*mark[:2], 0.0)
        return {
            "success": reason is None,
            "stage": stage,
            "reason": reason,
            "pad_friction": float(pad_friction),
            "grip_gap_m": float(grip_gap),
            "grip_z_m": float(grip_z),
            # held through the shake: the shake was done and the object never came within 1 cm of the table
            "shake_done": stage in ("release", "done"),
            "lowest_in_shake_m": float(min(in_air)) if in_air else None,
            "displacement_m": float(np.linalg.norm(position)),
            "settle_s": (self.settle_steps - settle0) * DT_S,
            "simulated_s": (self.steps - steps0) * DT_S,
            "stage_s": stage_s,
        }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=30)
    ap.add_argument("--arm", type=int, default=882, help="arm id; 882: the centre cell, closing along y")
    ap.add_argument("--seed", type=int, default=1, help="trial i draws its servo error, mark and pad friction from seed + i")
    ap.add_argument("--object", default="box", choices=sorted(OBJECTS))
    ap.add_argument("--solver", default="default", choices=sorted(SOLVERS))
    ap.add_argument("--model-height-m", type=float, help="the model height at the cell (default: the true top)")
    ap.add_argument("--run-to-end", action="store_true",
                    help="the trial before the early exit: no check within a stage, a failed trial rests 0.3 s")
    ap.add_argument("--records", action="store_true", help="include every trial's record")
    ap.add_argument("--step-share", action="store_true",
                    help="also report the share of the trials' CPU time spent inside mujoco.mj_step")
    args = ap.parse_args()

    trial = Trial(args.object, args.solver)
    step_cpu_s = [0.0]
    if args.step_share:
        # mj_step timed by itself (the rest of a trial is this script's Python loop around it).
        mj_step = mujoco.mj_step

        def timed_step(m, d):
            t = time.process_time()
            mj_step(m, d)
            step_cpu_s[0] += time.process_time() - t

        mujoco.mj_step = timed_step
    records = []
    wall_s = 0.0
    cpu0_s = time.process_time()
    for i in range(args.trials):
        t0 = time.perf_counter()
        records.append(trial.run(args.arm, args.seed + i, args.model_height_m, args.run_to_end))
        wall_s += time.perf_counter() - t0
    trials_cpu_s = time.process_time() - cpu0_s
    simulated_s = sum(r["simulated_s"] for r in records)
    ends = {}
    for r in records:
        if not r["success"]:
            end = f'{r["stage"]}/{r["reason"]}'
            ends[end] = ends.get(end, 0) + 1
    out = {
        "engine": f"mujoco {mujoco.__version__}",
        "object": args.object,
        "solver": args.solver,
        "arm": args.arm,
        "trials": args.trials,
        "run_to_end": args.run_to_end,
        "successes": sum(r["success"] for r in records),
        "held_through_shake": sum(
            r["shake_done"] and r["lowest_in_shake_m"] > LIFTED_CLEARANCE_M for r in records
        ),
        "failures": dict(sorted(ends.items())),
        "simulated_s": simulated_s,
        # each stage's simulated seconds a trial, as examples/trial_cost.rs --stages gives ours
        "stage_s": {k: sum(r["stage_s"].get(k, 0.0) for r in records) / len(records)
                    for k in ("descend", "close", "lift", "shake", "release")} if records else {},
        "steps": trial.steps,
        "settle_s": trial.settle_steps * DT_S,
        "in_process_s": wall_s,
        "ms_per_simulated_s": 1e3 * wall_s / simulated_s if simulated_s else None,
    }
    if args.step_share:
        out["trials_cpu_s"] = trials_cpu_s
        out["mj_step_share"] = step_cpu_s[0] / trials_cpu_s if trials_cpu_s else None
    if args.records:
        out["records"] = records
    print(json.dumps(out))


if __name__ == "__main__":
    main()
