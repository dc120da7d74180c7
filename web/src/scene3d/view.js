// The 3D view: on the stage of stage.js (table, camera, lights), the object built from the catalog's parts
// (parts.js) and the gripper (gripper.js), both as the core simulates them, animated from the poses the
// rapier trial recorded (core frame, z up).

import * as THREE from 'three';
import { partMesh } from './parts.js';
import { makeGripper, placeGripper, drawnSizes } from './gripper.js';
import { createStage, workspaceGrid, makeTargetMarker, disposeChildren, poseAt } from './stage.js';

export class SceneView {
  /** `gripper`: the core's `gripperGeometry()` (the simulated gripper and table, metres). */
  constructor(container, gripper) {
    this.container = container;
    this.loop = this.loop.bind(this);
    this.frames = null;
    this.clock = 0;
    this.speed = 1;
    this.onDone = null;
    this.animating = false;
    this.waiting = null;
    this.fps = { frames: 0, since: performance.now() };
    const stage = createStage(container, gripper.table, () => this.requestRender());
    this.renderer = stage?.renderer ?? null;
    if (!stage) return;
    Object.assign(this, { scene: stage.scene, camera: stage.camera, controls: stage.controls, core: stage.core, software: stage.software });
    this.workspace = null;

    this.objectGroup = new THREE.Group();
    this.core.add(this.objectGroup);
    this.gripper = makeGripper(gripper);
    this.core.add(this.gripper.root);
    /** The gap between the pad faces drawn now, metres (`drawn()`, for the e2e test). */
    this.gap_m = gripper.max_opening_m;
    this.target = makeTargetMarker();
    this.core.add(this.target);
    this.target.visible = false;

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.requestRender();
  }

  /** Draws the workspace on the table: the core's grid. */
  setWorkspace(grid) {
    if (!this.renderer) return;
    if (this.workspace) { disposeChildren(this.workspace); this.core.remove(this.workspace); }
    this.workspace = workspaceGrid(grid);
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
    this.hover();
    this.requestRender();
  }

  /**
   * The open gripper where a trial starts it: over the workspace's centre, its fingertips the core's hover
   * clearance above the object's top (its highest drawn point), closing along x.
   */
  hover() {
    const top = new THREE.Box3().setFromObject(this.objectBase).max;
    // Box3 is in three's y-up world: its y is the core's height.
    const z = Math.max(0, top.y) + this.gripper.geometry.hover_clearance_m;
    this.setGap(placeGripper(this.gripper, [0, 0, z], null, 0, null));
  }

  setGap(gap_m) {
    this.gap_m = gap_m;
  }

  /**
   * What is drawn of the gripper now (gripper.js `drawnSizes`), the gap between its pads, and whether the
   * whole gripper lies inside the camera's view (every corner of its bounding box).
   */
  drawn() {
    this.scene.updateMatrixWorld();
    const box = new THREE.Box3().setFromObject(this.gripper.root);
    const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((i) => new THREE.Vector3(
      i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z).project(this.camera));
    const inView = corners.every((c) => Math.abs(c.x) <= 1 && Math.abs(c.y) <= 1 && c.z < 1);
    return { ...drawnSizes(this.gripper), gap_m: this.gap_m, in_view: inView, visible: this.gripper.root.visible };
  }

  /**
   * The gap drawn at each recorded frame of `trial` (its finger poses, as `applyFrame` draws them), metres:
   * what the e2e test compares with the trial's own grip gap.
   */
  frameGaps(trial) {
    return trial.frames.map((f) => placeGripper(this.gripper, f.palm, new THREE.Quaternion(...f.palmQuat), 0, f.fingers));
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
    if (!frames) {
      this.objectGroup.position.set(0, 0, 0);
      this.objectGroup.quaternion.identity();
      this.hover();
      const z = this.gripper.root.position.z;
      this.setGap(placeGripper(this.gripper, [grasp.x_m, grasp.y_m, z], null, grasp.closing_rad, null));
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
    const p = poseAt(this.frames, t);
    this.objectGroup.position.fromArray(p.object);
    this.objectGroup.quaternion.copy(p.objectQuat);
    this.setGap(placeGripper(this.gripper, p.palm, p.palmQuat, 0, p.fingers));
  }

  /** Frames per second measured over the current (or last) animation. */
  measuredFps() {
    const s = ((this.fps.until ?? performance.now()) - this.fps.since) / 1000;
    return s > 0 ? this.fps.frames / s : 0;
  }
}
