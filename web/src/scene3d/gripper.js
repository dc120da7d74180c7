// The simulated Baxter gripper in three.js, built from the core's geometry (`gripperGeometry()`: palm, pads,
// finger plates, opening; crate/scene/gripper.rs), so the robot drawn is the robot simulated. Frames are the
// core's (z up): the gripper's root is the palm frame (origin midway between the pad faces at their lower
// ends, +x the closing direction), each finger group the finger body's frame (its pad's centre).

import * as THREE from 'three';

const box = ({ half_extents_m: [x, y, z] }) => new THREE.BoxGeometry(2 * x, 2 * y, 2 * z);

/** The gripper of geometry `g`: {root, fingers: [left, right] groups, geometry}. */
export function makeGripper(g) {
  const metal = new THREE.MeshStandardMaterial({ color: 0x50555c, roughness: 0.4, metalness: 0.6 });
  const rubber = new THREE.MeshStandardMaterial({ color: 0x222222, roughness: 0.9 });
  const root = new THREE.Group();
  const palm = new THREE.Mesh(box(g.palm), metal);
  palm.position.fromArray(g.palm.centre_m);
  palm.castShadow = true;
  palm.name = 'palm';
  root.add(palm);
  const fingers = [-1, 1].map((side, i) => {
    const finger = new THREE.Group();
    const [rx, , rz] = g.pad_shape.half_extents_m;
    // The hard round fingertip is a vertical cylinder; the rubber tip a box.
    const padGeometry = g.pad === 'hard_round'
      ? new THREE.CylinderGeometry(rx, rx, 2 * rz, 24).rotateX(Math.PI / 2)
      : box(g.pad_shape);
    const pad = new THREE.Mesh(padGeometry, rubber);
    pad.name = 'pad';
    pad.castShadow = true;
    finger.add(pad);
    if (g.plate) {
      // The plate's centre is given with +x away from the other finger: mirrored for the left one.
      const plate = new THREE.Mesh(box(g.plate), metal);
      const [x, y, z] = g.plate.centre_m;
      plate.position.set(side * x, y, z);
      plate.name = 'plate';
      plate.castShadow = true;
      finger.add(plate);
    }
    finger.position.fromArray(g.open_fingers_m[i]);
    root.add(finger);
    return finger;
  });
  return { root, fingers, geometry: g };
}

/**
 * Places the gripper: `tip` the palm frame's origin in the core frame, `q` its rotation (or, without one,
 * a turn of `closing_rad` about z), `fingers` the two finger centres in the core frame (null: fully open).
 * Returns the gap drawn between the pad faces: the finger centres' distance along the closing direction
 * less a pad's thickness, as the core measures it (`Gripper::gap_m`).
 */
export function placeGripper(gripper, tip, q, closing_rad, fingers) {
  const { root, geometry } = gripper;
  root.position.fromArray(tip);
  if (q) root.quaternion.copy(q);
  else root.quaternion.setFromAxisAngle(new THREE.Vector3(0, 0, 1), closing_rad);
  root.updateMatrix();
  const inverse = root.matrix.clone().invert();
  gripper.fingers.forEach((f, i) => {
    if (fingers) f.position.copy(new THREE.Vector3(...fingers[i]).applyMatrix4(inverse));
    else f.position.fromArray(geometry.open_fingers_m[i]);
  });
  return gripper.fingers[1].position.x - gripper.fingers[0].position.x - geometry.pad_thickness_m;
}

/** The sizes of what is drawn, metres (for the e2e test to compare with the core's geometry). */
export function drawnSizes(gripper) {
  const size = (mesh) => {
    const p = mesh.geometry.parameters;
    return p.radiusTop !== undefined ? [p.radiusTop, p.radiusTop, p.height / 2] : [p.width / 2, p.height / 2, p.depth / 2];
  };
  const palm = gripper.root.getObjectByName('palm');
  const [left, right] = gripper.fingers;
  const plate = right.getObjectByName('plate');
  return {
    palm_half_extents_m: size(palm),
    palm_centre_m: palm.position.toArray(),
    pad_half_extents_m: size(right.getObjectByName('pad')),
    plate_half_extents_m: plate ? size(plate) : null,
    plate_centre_m: plate ? plate.position.toArray() : null,
    fingers_m: [left.position.toArray(), right.position.toArray()],
  };
}
