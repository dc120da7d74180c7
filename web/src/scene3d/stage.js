// The three.js stage of the 3D view: renderer, camera, lights, the table from the core's geometry, the
// workspace grid and the target marker. The core is z-up (x right, y away from the robot); three.js is y-up,
// so everything core-side lives in one group (`core`) turned -90 degrees about x: core (x, y, z) -> three
// (x, z, -y).

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/**
 * The stage in `container` with the table of `geometry` (the core's `gripperGeometry().table`):
 * {renderer, scene, camera, controls, core, software}; null where WebGL is unavailable (the container then
 * says so). `onChange` is called when the reader turns the camera.
 */
export function createStage(container, geometry, onChange) {
  // A software rasteriser (SwiftShader: headless or GPU-less browsers) pays dearly for MSAA and shadow
  // maps; drop them there so the animation keeps its frame rate.
  const software = /swiftshader|llvmpipe|software/i.test(rendererName());
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: !software });
  } catch (e) {
    container.classList.add('no-webgl');
    container.textContent = `3D view unavailable (WebGL: ${e.message}). Everything else works.`;
    return null;
  }
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.shadowMap.enabled = !software;
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xeef1f4);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 10);
  // Front right, high enough to keep the lift and the shake in view.
  camera.position.set(0.46, 0.47, 0.72);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0.17, 0);
  controls.addEventListener('change', onChange);

  scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(0.4, 0.8, 0.3);
  sun.castShadow = true;
  sun.shadow.mapSize.set(512, 512);
  Object.assign(sun.shadow.camera, { left: -0.3, right: 0.3, top: 0.3, bottom: -0.3, near: 0.1, far: 2 });
  scene.add(sun);

  const core = new THREE.Group();
  core.rotation.x = -Math.PI / 2;
  scene.add(core);
  const [tx, ty, tz] = geometry.half_extents_m;
  const table = new THREE.Mesh(new THREE.BoxGeometry(2 * tx, 2 * ty, 2 * tz), new THREE.MeshStandardMaterial({ color: 0xc9b48f, roughness: 0.9 }));
  table.position.fromArray(geometry.centre_m);
  table.receiveShadow = true;
  core.add(table);
  return { renderer, scene, camera, controls, core, software };
}

/** The workspace on the table: the core's grid (`grid.cells` cells of `grid.cellSize_m` a side). */
export function workspaceGrid(grid) {
  const group = new THREE.Group();
  const lines = new THREE.GridHelper(grid.cells * grid.cellSize_m, grid.cells, 0x776655, 0xa89878);
  lines.rotation.x = Math.PI / 2;
  lines.position.z = 0.0005;
  group.add(lines);
  return group;
}

/** Where a grasp closes: a bar along the closing direction and a dot, laid on the table. */
export function makeTargetMarker() {
  const m = new THREE.Group();
  const mat = new THREE.MeshBasicMaterial({ color: 0xe05020 });
  m.add(new THREE.Mesh(new THREE.BoxGeometry(0.03, 0.002, 0.001), mat), new THREE.Mesh(new THREE.CircleGeometry(0.003, 16), mat));
  return m;
}

export function disposeChildren(group) {
  for (const c of [...group.children]) {
    c.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
    group.remove(c);
  }
}

/**
 * The poses of recorded frames `frames` (engine's trial frames) at time `t`, interpolated between the two
 * frames around it: {object, objectQuat (THREE.Quaternion), palm, palmQuat, fingers}. Every frame carries the
 * palm's, both fingers' and the object's poses (the core's PoseFrame).
 */
export function poseAt(frames, t) {
  let i = 0;
  while (i < frames.length - 2 && frames[i + 1].t_s < t) i++;
  const a = frames[i], b = frames[Math.min(i + 1, frames.length - 1)];
  const u = b.t_s > a.t_s ? Math.min(1, Math.max(0, (t - a.t_s) / (b.t_s - a.t_s))) : 0;
  return {
    object: lerp3(a.object, b.object, u),
    objectQuat: slerp(a.objectQuat, b.objectQuat, u),
    palm: lerp3(a.palm, b.palm, u),
    palmQuat: slerp(a.palmQuat, b.palmQuat, u),
    fingers: [lerp3(a.fingers[0], b.fingers[0], u), lerp3(a.fingers[1], b.fingers[1], u)],
  };
}

function lerp3(a, b, u) {
  return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
}

function slerp(qa, qb, u) {
  return new THREE.Quaternion(...qa).slerp(new THREE.Quaternion(...qb), u);
}

/** The WebGL renderer's name, '' if unknown. */
function rendererName() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    const ext = gl && gl.getExtension('WEBGL_debug_renderer_info');
    const name = ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : '';
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
    return String(name);
  } catch {
    return '';
  }
}
