// The catalog's parts as three.js meshes (the core's `objectSpec(id).parts`, object frame, z up).

import * as THREE from 'three';
import { ConvexGeometry } from 'three/addons/geometries/ConvexGeometry.js';

/** Display colours per catalog material (appearance only: the physics uses each part's friction and mass). */
const MATERIAL_COLOURS = {
  wood: 0xc08a4a, plastic: 0x4f7fd0, rubber: 0x404040, metal: 0xb4b8bd, glass: 0x9fd3ff,
  ceramic: 0xe8e2d6, cardboard: 0xb89a6a, fabric: 0x8a5a8a,
};

function material(part, objectMaterial) {
  const c = MATERIAL_COLOURS[part.material || objectMaterial];
  return new THREE.MeshStandardMaterial({
    color: part.transparent ? 0x9fd3ff : c ?? partColour(part),
    metalness: (part.material || objectMaterial) === 'metal' ? 0.6 : 0.05,
    roughness: 0.55,
    transparent: !!part.transparent,
    opacity: part.transparent ? 0.35 : 1,
    depthWrite: !part.transparent,
  });
}

function partColour(part) {
  if (part.colour || part.color) return new THREE.Color(part.colour || part.color);
  // Heavier-for-size parts look darker; this is only shading, it carries no physics.
  return new THREE.Color().setHSL(0.08 + (part.friction || 0.5) * 0.3, 0.45, 0.55);
}

/** A catalog part as a three.js mesh in the object frame (axial shapes have their axis on local +z). */
export function partMesh(part, objectMaterial) {
  const s = part.shape;
  let g;
  switch (s.kind) {
    case 'cuboid': {
      const [x, y, z] = s.half_extents_m;
      g = new THREE.BoxGeometry(2 * x, 2 * y, 2 * z);
      break;
    }
    case 'cylinder':
      g = new THREE.CylinderGeometry(s.radius_m, s.radius_m, 2 * s.half_height_m, 32).rotateX(Math.PI / 2);
      break;
    case 'cone':
      g = new THREE.ConeGeometry(s.radius_m, 2 * s.half_height_m, 32).rotateX(Math.PI / 2);
      break;
    case 'capsule':
      g = new THREE.CapsuleGeometry(s.radius_m, 2 * s.half_height_m, 8, 24).rotateX(Math.PI / 2);
      break;
    case 'ball':
      g = new THREE.SphereGeometry(s.radius_m, 32, 16);
      break;
    case 'convex_hull':
      g = new ConvexGeometry(s.points_m.map((p) => new THREE.Vector3(...p)));
      break;
    default:
      g = new THREE.BoxGeometry(0.01, 0.01, 0.01);
  }
  const mesh = new THREE.Mesh(g, material(part, objectMaterial));
  mesh.castShadow = !part.transparent;
  mesh.receiveShadow = true;
  mesh.position.fromArray(part.translation_m || [0, 0, 0]);
  const r = new THREE.Vector3(...(part.rotation_rad || [0, 0, 0]));
  const angle = r.length();
  if (angle > 0) mesh.quaternion.setFromAxisAngle(r.clone().divideScalar(angle), angle);
  return mesh;
}

