// The 3D view: a three.js renderer with orbit controls (rotate, zoom, pan)
// and picking (click an object to see what it is). z is up.

import {
  AmbientLight,
  Box3,
  Color,
  DirectionalLight,
  Group,
  PerspectiveCamera,
  Raycaster,
  Scene,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export const BACKGROUND = 0xf4f6f8;

export class View3D {
  constructor(container, onPick) {
    this.container = container;
    this.onPick = onPick;
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(new Color(BACKGROUND));
    container.appendChild(this.renderer.domElement);
    this.renderer.domElement.id = 'canvas3d';
    this.scene = new Scene();
    this.camera = new PerspectiveCamera(40, 1, 0.01, 1e5);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2.0);
    sun.position.set(-3, -5, 8);
    this.scene.add(sun);
    const fill = new DirectionalLight(0xffffff, 0.8);
    fill.position.set(4, 3, -2);
    this.scene.add(fill);
    this.content = new Group();
    this.scene.add(this.content);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.raycaster = new Raycaster();
    this.highlighted = null;
    let down = null;
    const el = this.renderer.domElement;
    el.addEventListener('pointerdown', (e) => (down = [e.clientX, e.clientY]));
    el.addEventListener('pointerup', (e) => {
      if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 4) this.pick(e);
      down = null;
    });
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(this.container.clientWidth, 10);
    const h = Math.max(this.container.clientHeight, 10);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = w + 'px';
    this.renderer.domElement.style.height = h + 'px';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  /** Replace the shown objects; `fit` re-aims the camera at them. */
  show(group, fit) {
    // Free the GPU buffers of what was shown (plans rebuild every frame).
    this.content.traverse((o) => {
      o.geometry?.dispose();
      const mats = Array.isArray(o.material) ? o.material : o.material ? [o.material] : [];
      for (const m of mats) m.dispose();
    });
    this.content.clear();
    this.content.add(group);
    this.highlighted = null;
    if (fit) this.fit();
    this.render();
  }

  fit() {
    const box = new Box3().setFromObject(this.content);
    if (box.isEmpty()) return;
    const c = box.getCenter(new Vector3());
    const size = box.getSize(new Vector3()).length();
    const dir = new Vector3(-0.9, -1.5, 0.9).normalize();
    this.camera.position.copy(c).addScaledVector(dir, size * 1.6);
    this.camera.near = size / 100;
    this.camera.far = size * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(c);
    this.controls.update();
  }

  pick(e) {
    const r = this.renderer.domElement.getBoundingClientRect();
    const p = new Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(p, this.camera);
    const hits = this.raycaster.intersectObjects(this.content.children, true).filter((h) => h.object.userData.pick);
    if (this.highlighted) {
      this.highlighted.material.emissive?.setHex(0x000000);
      this.highlighted = null;
    }
    if (hits.length > 0) {
      const obj = hits[0].object;
      if (obj.material.emissive) {
        obj.material.emissive.setHex(0x553300);
        this.highlighted = obj;
      }
      this.onPick(obj.userData.pick, hits[0].point);
    } else {
      this.onPick(null, null);
    }
    this.render();
  }

  /** Canvas pixel coordinates (CSS pixels) of a world point. */
  screenOf(p) {
    const v = new Vector3(p[0], p[1], p[2]).project(this.camera);
    const el = this.renderer.domElement;
    return [((v.x + 1) / 2) * el.clientWidth, ((1 - v.y) / 2) * el.clientHeight];
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
