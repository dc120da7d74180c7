// The three.js view: table, the object built from the catalog's parts, and the gripper, animated from the
// poses the rapier trial recorded. The core is z-up (x right, y away from the robot); three.js is y-up,
// so everything core-side lives in one group turned -90 degrees about x: core (x, y, z) -> three (x, z, -y).

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { ConvexGeometry } from 'three/addons/geometries/ConvexGeometry.js';

/**
 * Gripper geometry for drawing, metres: the simulated Baxter electric gripper's defaults
 * (crate/scene/gripper.rs: GripperSpec::default, PALM_HALF_EXTENTS_M). The gripper's origin is the point
 * between the fingertips' lower ends, and the fingers close along its local x (the palm pose of the core).
 */
const FINGER = { len: 0.1, w: 0.02, t: 0.01 };
const PALM = { x: 0.15, y: 0.05, z: 0.04 };
const MAX_OPENING_M = 0.09;

export class SceneView {
  constructor(container) {
    this.container = container;
    this.loop = this.loop.bind(this);
    this.frames = null;
    this.clock = 0;
    this.speed = 1;
    this.onFrame = null;
    this.onDone = null;
    this.animating = false;
    this.waiting = null;
    this.fps = { frames: 0, since: performance.now() };
    // A software rasteriser (SwiftShader: headless or GPU-less browsers) pays dearly for MSAA and shadow
    // maps; drop them there so the animation keeps its frame rate.
    this.software = /swiftshader|llvmpipe|software/i.test(rendererName());
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: !this.software });
    } catch (e) {
      container.classList.add('no-webgl');
      container.textContent = `3D view unavailable (WebGL: ${e.message}). Everything else works.`;
      this.renderer = null;
      return;
    }
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.shadowMap.enabled = !this.software;
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xeef1f4);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 10);
    // Front right, high enough to keep the 0.2 m lift and shake in view.
    this.camera.position.set(0.46, 0.47, 0.72);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0.17, 0);
    this.controls.addEventListener('change', () => this.requestRender());

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(0.4, 0.8, 0.3);
    sun.castShadow = true;
    sun.shadow.mapSize.set(512, 512);
    Object.assign(sun.shadow.camera, { left: -0.3, right: 0.3, top: 0.3, bottom: -0.3, near: 0.1, far: 2 });
    this.scene.add(sun);

    // Everything in core coordinates goes in `core`.
    this.core = new THREE.Group();
    this.core.rotation.x = -Math.PI / 2;
    this.scene.add(this.core);

    const table = new THREE.Mesh(
      new THREE.BoxGeometry(0.6, 0.45, 0.02),
      new THREE.MeshStandardMaterial({ color: 0xc9b48f, roughness: 0.9 }),
    );
    table.position.set(0, 0.05, -0.01);
    table.receiveShadow = true;
    this.core.add(table);
    this.workspace = null;

    this.objectGroup = new THREE.Group();
    this.core.add(this.objectGroup);
    this.gripper = makeGripper();
    this.core.add(this.gripper.root);
    this.gripper.root.visible = false;
    this.target = makeTargetMarker();
    this.core.add(this.target);
    this.target.visible = false;

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.requestRender();
  }

  /** Draws the workspace on the table: the core's grid (`grid.cells` cells of `grid.cellSize_m` a side). */
  setWorkspace(grid) {
    if (!this.renderer) return;
    if (this.workspace) disposeChildren(this.workspace);
    this.workspace = new THREE.Group();
    const lines = new THREE.GridHelper(grid.cells * grid.cellSize_m, grid.cells, 0x776655, 0xa89878);
    lines.rotation.x = Math.PI / 2;
    lines.position.z = 0.0005;
    this.workspace.add(lines);
    this.core.add(this.workspace);
    this.requestRender();
  }

  resize() {
    if (!this.renderer) return;
    const w = this.container.clientWidth || 300, h = this.container.clientHeight || 240;
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /**
   * Replaces the object with the catalog entry `spec`: one mesh per part of `spec.shapes` (the core's
   * `objectSpec(id).parts`, in the object frame, z up; transparent parts see-through). The container's
   * `data-parts` / `data-transparent-parts` count the meshes drawn (read by the e2e test).
   */
  setObject(spec) {
    if (!this.renderer) return;
    disposeChildren(this.objectGroup);
    this.objectBase = new THREE.Group();
    for (const part of spec.shapes) this.objectBase.add(partMesh(part, spec.material));
    this.objectGroup.add(this.objectBase);
    const meshes = this.objectBase.children;
    this.container.dataset.parts = String(meshes.length);
    this.container.dataset.transparentParts = String(meshes.filter((m) => m.material.transparent).length);
    this.objectGroup.position.set(0, 0, 0);
    this.objectGroup.quaternion.identity();
    this.frames = null;
    this.animating = false;
    this.waiting = null;
    this.gripper.root.visible = false;
    this.requestRender();
  }

  /** Forgets the picks shown: no target marker, no pick waiting to be animated. */
  clearPicks() {
    this.waiting = null;
    this.showTarget(null);
  }

  /** Shows one pick now: its animation (interrupting any), or only its target when animation is off. */
  show(trial, grasp) {
    this.waiting = null;
    if (this.speed > 0) this.play(trial, grasp);
    else this.showTarget(grasp);
  }

  /**
   * Shows a pick of a run. The picks arrive faster than they can be animated (the run does not wait): a
   * pick that arrives during an animation waits, replaced by any later one, and plays when the current
   * animation ends, so the view always moves on to the latest pick and ends on the decisive one.
   */
  follow(trial, grasp) {
    if (this.speed > 0 && this.animating) this.waiting = { trial, grasp };
    else this.show(trial, grasp);
  }

  /** Shows where arm `grasp` ({x_m, y_m, closing_rad}) closes: a marker on the table. */
  showTarget(grasp) {
    if (!this.renderer) return;
    if (!grasp) { this.target.visible = false; this.requestRender(); return; }
    this.target.visible = true;
    this.target.position.set(grasp.x_m, grasp.y_m, 0.001);
    this.target.rotation.set(0, 0, grasp.closing_rad);
    this.requestRender();
  }

  /**
   * Plays a trial's recorded frames. Without frames (the core recorded no poses) the gripper is drawn
   * at the grasp, above the object, so the view still shows where it picked.
   */
  play(trial, grasp) {
    if (!this.renderer) return;
    this.showTarget(grasp);
    const frames = trial && trial.frames && trial.frames.length ? trial.frames : null;
    this.frames = frames;
    this.trial = trial;
    this.grasp = grasp;
    this.clock = 0;
    this.gripper.root.visible = true;
    if (!frames) {
      this.objectGroup.position.set(0, 0, 0);
      this.objectGroup.quaternion.identity();
      placeGripper(this.gripper, [grasp.x_m, grasp.y_m, 0.25], null, grasp.closing_rad, MAX_OPENING_M, null);
      this.requestRender();
      this.finished();
      return;
    }
    this.duration = frames[frames.length - 1].t_s - frames[0].t_s;
    this.t0 = frames[0].t_s;
    this.startAnimation();
  }

  startAnimation() {
    this.animating = true;
    this.last = performance.now();
    this.fps = { frames: 0, since: performance.now() };
    if (!this.rafPending) { this.rafPending = true; requestAnimationFrame(this.loop); }
  }

  requestRender() {
    if (!this.renderer || this.rafPending) return;
    this.rafPending = true;
    requestAnimationFrame(this.loop);
  }

  loop(now) {
    this.rafPending = false;
    if (this.animating && this.frames) {
      this.fps.frames += 1;
      const dt = Math.min(0.1, (now - this.last) / 1000);
      this.last = now;
      this.clock += dt * this.speed;
      const t = this.t0 + Math.min(this.clock, this.duration);
      this.applyFrame(t);
      if (this.clock >= this.duration) {
        this.animating = false;
        this.fps.until = now;
        this.finished();
      }
    }
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
    if (this.animating) { this.rafPending = true; requestAnimationFrame(this.loop); }
  }

  /** An animation ended: tell the page, then play the pick that waited, if any, after a short pause. */
  finished() {
    if (this.onDone) this.onDone(this.trial);
    if (!this.waiting) return;
    setTimeout(() => {
      const next = this.waiting;
      if (next && !this.animating) this.show(next.trial, next.grasp);
    }, 250);
  }

  applyFrame(t) {
    const f = this.frames;
    let i = 0;
    while (i < f.length - 2 && f[i + 1].t_s < t) i++;
    const a = f[i], b = f[Math.min(i + 1, f.length - 1)];
    const u = b.t_s > a.t_s ? Math.min(1, Math.max(0, (t - a.t_s) / (b.t_s - a.t_s))) : 0;
    if (a.object) {
      this.objectGroup.position.fromArray(lerp3(a.object, b.object || a.object, u));
      this.objectGroup.quaternion.copy(slerp(a.objectQuat, b.objectQuat, u));
    }
    const palm = a.palm ? lerp3(a.palm, b.palm || a.palm, u) : [this.grasp.x_m, this.grasp.y_m, 0.2];
    const q = a.palm ? slerp(a.palmQuat, b.palmQuat, u) : null;
    const fingers = a.fingers && b.fingers ? [lerp3(a.fingers[0], b.fingers[0], u), lerp3(a.fingers[1], b.fingers[1], u)] : null;
    const gap = a.gap_m != null ? a.gap_m + ((b.gap_m ?? a.gap_m) - a.gap_m) * u : MAX_OPENING_M;
    placeGripper(this.gripper, palm, q, this.grasp.closing_rad, gap, fingers);
    if (this.onFrame) this.onFrame(a.phase, t - this.t0);
  }

  /** Frames per second measured over the current (or last) animation. */
  measuredFps() {
    const s = ((this.fps.until ?? performance.now()) - this.fps.since) / 1000;
    return s > 0 ? this.fps.frames / s : 0;
  }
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

function lerp3(a, b, u) {
  return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
}

function slerp(qa, qb, u) {
  const a = new THREE.Quaternion(...qa), b = new THREE.Quaternion(...(qb || qa));
  return a.slerp(b, u);
}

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

function makeGripper() {
  const metal = new THREE.MeshStandardMaterial({ color: 0x50555c, roughness: 0.4, metalness: 0.6 });
  const pad = new THREE.MeshStandardMaterial({ color: 0x222222, roughness: 0.9 });
  const root = new THREE.Group();
  const palm = new THREE.Mesh(new THREE.BoxGeometry(PALM.x, PALM.y, PALM.z), metal);
  palm.position.z = FINGER.len + PALM.z / 2;
  palm.castShadow = true;
  const wrist = new THREE.Mesh(new THREE.CylinderGeometry(0.03, 0.03, 0.12, 24).rotateX(Math.PI / 2), metal);
  wrist.position.z = FINGER.len + PALM.z + 0.06;
  root.add(palm, wrist);
  const fingers = [0, 1].map(() => {
    const f = new THREE.Mesh(new THREE.BoxGeometry(FINGER.t, FINGER.w, FINGER.len), pad);
    f.position.z = FINGER.len / 2;
    f.castShadow = true;
    root.add(f);
    return f;
  });
  return { root, fingers };
}

/**
 * Places the gripper: `tip` is the point between the finger tips (core frame). The fingers close along the
 * root's local x, turned by `closing_rad` (or by the recorded palm rotation when there is one).
 */
function placeGripper(g, tip, q, closing_rad, gap, fingers) {
  g.root.position.fromArray(tip);
  if (q) g.root.quaternion.copy(q);
  else g.root.quaternion.setFromAxisAngle(new THREE.Vector3(0, 0, 1), closing_rad);
  if (fingers) {
    // Recorded finger centres are in the core frame; move them into the gripper's frame.
    const inv = g.root.matrixWorld.clone();
    g.root.updateMatrix();
    inv.copy(g.root.matrix).invert();
    fingers.forEach((p, i) => {
      g.fingers[i].position.copy(new THREE.Vector3(...p).applyMatrix4(inv));
    });
  } else {
    const half = Math.max(0.004, gap / 2) + FINGER.t / 2;
    g.fingers[0].position.set(-half, 0, FINGER.len / 2);
    g.fingers[1].position.set(half, 0, FINGER.len / 2);
  }
}

function makeTargetMarker() {
  const m = new THREE.Group();
  const mat = new THREE.MeshBasicMaterial({ color: 0xe05020 });
  const bar = new THREE.Mesh(new THREE.BoxGeometry(0.03, 0.002, 0.001), mat);
  const dotm = new THREE.Mesh(new THREE.CircleGeometry(0.003, 16), mat);
  m.add(bar, dotm);
  return m;
}

function disposeChildren(group) {
  for (const c of [...group.children]) {
    c.traverse((o) => { if (o.geometry) o.geometry.dispose(); if (o.material) o.material.dispose(); });
    group.remove(c);
  }
}
