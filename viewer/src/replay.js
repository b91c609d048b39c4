// The cograsp replay page: reads the scene JSON inlined in the page
// (<script id="cograsp-scene">, schema "cograsp-replay/1", common/replay/README.md)
// and draws it with three.js. Poses are [x, y, z, qw, qx, qy, qz] in the object
// frame O (z up). After the first frame, <body> carries the test contract:
// data-cograsp-ready, data-cograsp-agents, data-cograsp-hypotheses.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { buildPanels } from './panels.js';
import { agentColor, qualityColor, GO_COLOR, SELECTED_COLOR } from './colors.js';

function poseMatrix(X) {
  const m = new THREE.Matrix4();
  m.compose(new THREE.Vector3(X[0], X[1], X[2]),
    new THREE.Quaternion(X[4], X[5], X[6], X[3]), new THREE.Vector3(1, 1, 1));
  return m;
}

function meshGeometry(mesh) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(mesh.vertices, 3));
  g.setIndex(mesh.triangles);
  const flat = g.toNonIndexed();  // flat shading: one normal per face
  flat.computeVertexNormals();
  g.dispose();
  return flat;
}

class ReplayView {
  constructor(scene) {
    this.data = scene;
    this.agents = scene.agents || [];
    this.radius = (scene.object && scene.object.max_radius) || 0.1;
    this.handGeometry = (scene.hands || []).map((h) => h.links.map(meshGeometry));
    this.groups = {};  // name -> THREE.Group, toggled by the panels
    this.glyphCount = 0;
    this.selected = null;
    this.initThree();
    this.addObject();
    this.addAgents();
    this.addGo();
    this.frame();
  }

  // Points the camera at the object and the executed hands (their bounding
  // sphere fills the view), from the front-right and above.
  frame() {
    this.scene.updateMatrixWorld(true);
    const box = new THREE.Box3();
    for (const [name, g] of Object.entries(this.groups)) {
      if (name === 'object' || name.startsWith('executed:')) box.expandByObject(g);
    }
    if (box.isEmpty()) return;
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const vertical = THREE.MathUtils.degToRad(this.camera.fov);
    const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * this.camera.aspect);
    const distance = 1.1 * sphere.radius / Math.sin(Math.min(vertical, horizontal) / 2);
    const direction = new THREE.Vector3(0.55, -0.7, 0.45).normalize();
    this.controls.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).addScaledVector(direction, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  initThree() {
    const host = document.getElementById('cg-view');
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0xf4f5f7, 1);
    host.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, this.radius / 100, this.radius * 100);
    this.camera.up.set(0, 0, 1);
    const c = this.center();
    this.camera.position.set(c.x + 2.6 * this.radius, c.y - 3.2 * this.radius, c.z + 2.0 * this.radius);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(c);
    this.controls.addEventListener('change', () => this.render());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -1.5, 2);
    this.scene.add(sun);
    const axes = new THREE.AxesHelper(this.radius * 0.5);
    axes.position.copy(c);
    this.scene.add(axes);
    new ResizeObserver(() => this.resize()).observe(host);
    this.resize();
  }

  center() {
    const o = this.data.object;
    return o && o.center ? new THREE.Vector3(...o.center) : new THREE.Vector3();
  }

  resize() {
    const host = this.renderer.domElement.parentElement;
    const w = Math.max(host.clientWidth, 100);
    const h = Math.max(host.clientHeight, 100);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }

  group(name, visible = true) {
    if (!this.groups[name]) {
      const g = new THREE.Group();
      g.name = name;
      g.visible = visible;
      this.scene.add(g);
      this.groups[name] = g;
    }
    return this.groups[name];
  }

  setVisible(name, visible) {
    if (this.groups[name]) this.groups[name].visible = visible;
    this.render();
  }

  addObject() {
    if (!this.data.object) return;
    const geometry = meshGeometry(this.data.object);
    const material = new THREE.MeshStandardMaterial({ color: 0xb8b8b8, roughness: 0.8, metalness: 0.05 });
    const g = this.group('object');
    g.add(new THREE.Mesh(geometry, material));
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30),
      new THREE.LineBasicMaterial({ color: 0x555555 }));
    g.add(edges);
  }

  // A hand at one grasp: every link with geometry at its pose X_OL.
  handAt(handIndex, X_OL, color, style) {
    const group = new THREE.Group();
    const geometries = this.handGeometry[handIndex] || [];
    const material = new THREE.MeshStandardMaterial({
      color, roughness: 0.5, metalness: 0.1,
      transparent: style !== 'solid', opacity: style === 'ghost' ? 0.28 : style === 'go' ? 0.45 : 1,
      depthWrite: style === 'solid', wireframe: style === 'ghost',
    });
    X_OL.forEach((X, i) => {
      if (!geometries[i]) return;
      const mesh = new THREE.Mesh(geometries[i], material);
      mesh.matrixAutoUpdate = false;
      mesh.matrix.copy(poseMatrix(X));
      group.add(mesh);
    });
    return group;
  }

  // Contacts as points with their friction cones: apex at the contact, opening
  // outward (against the inward normal n), half-angle atan(mu).
  contactsOf(hypothesis, color) {
    const group = new THREE.Group();
    const h = this.radius * 0.18;
    const dot = new THREE.SphereGeometry(this.radius * 0.015, 12, 8);
    const dotMaterial = new THREE.MeshBasicMaterial({ color: 0xd01010 });
    const coneMaterial = new THREE.MeshStandardMaterial({ color, transparent: true, opacity: 0.35,
      side: THREE.DoubleSide, depthWrite: false });
    for (const c of hypothesis.contacts || []) {
      const p = new THREE.Vector3(...c.p);
      const n = new THREE.Vector3(...c.n).normalize();
      const s = new THREE.Mesh(dot, dotMaterial);
      s.position.copy(p);
      group.add(s);
      const cone = new THREE.ConeGeometry(h * c.mu, h, 20, 1, true);
      cone.translate(0, -h / 2, 0);  // apex at the origin, body along -y
      const m = new THREE.Mesh(cone, coneMaterial);
      m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), n);  // body along -n
      m.position.copy(p);
      group.add(m);
    }
    return group;
  }

  // A palm glyph: a plate in the palm's xy plane, coloured by single-hand
  // quality, and a stick along the palm's z (the approach) in the agent's colour.
  glyph(X_OP, fill, stroke) {
    const s = this.radius * 0.09;
    const g = new THREE.Group();
    const plate = new THREE.Mesh(new THREE.BoxGeometry(s, s, s * 0.18),
      new THREE.MeshStandardMaterial({ color: fill, roughness: 0.6 }));
    g.add(plate);
    const stick = new THREE.Mesh(new THREE.CylinderGeometry(s * 0.06, s * 0.06, s * 1.2, 6),
      new THREE.MeshBasicMaterial({ color: stroke }));
    stick.rotation.x = Math.PI / 2;
    stick.position.z = s * 0.6;
    g.add(stick);
    g.matrixAutoUpdate = false;
    g.matrix.copy(poseMatrix(X_OP));
    return g;
  }

  // The glyphs' colour key: 'rho' (single-hand quality, grey unless force
  // closure), 'signed' (rho - d_Q+, defined for every grasp) or 'epsilon'. The
  // default is rho unless it is the same for every hypothesis (a single hand
  // rarely resists a task alone), then signed.
  defaultKey() {
    const values = new Set();
    for (const a of this.agents) for (const h of a.hypotheses) if (h.status === 'ok') values.add(h.rho);
    return values.size > 1 ? 'rho' : 'signed';
  }

  qualityRange(key) {
    let lo = Infinity, hi = -Infinity;
    for (const a of this.agents) {
      for (const h of a.hypotheses) {
        const v = this.glyphValue(h, key);
        if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      }
    }
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi <= lo) hi = lo + 1e-9;
    return [lo, hi];
  }

  glyphValue(h, key) {
    if (key === 'rho') return h.status === 'ok' ? h.rho : null;
    return h[key] === undefined ? null : h[key];
  }

  colorGlyphs(key) {
    this.colorKey = key;
    this.range = this.qualityRange(key);
    const [lo, hi] = this.range;
    for (const { plate, h } of this.plates) {
      const v = this.glyphValue(h, key);
      plate.material.color.setHex(v === null ? 0x9a9a9a : qualityColor((v - lo) / (hi - lo)));
    }
    this.render();
  }

  addAgents() {
    this.plates = [];
    this.agents.forEach((a, k) => {
      const color = agentColor(k);
      const glyphs = this.group(`hypotheses:${k}`);
      for (const h of a.hypotheses) {
        const g = this.glyph(h.X_OP, 0x9a9a9a, color);
        this.plates.push({ plate: g.children[0], h });
        glyphs.add(g);
        this.glyphCount += 1;
      }
      if (a.choice >= 0 && a.hypotheses[a.choice]) {
        const h = a.hypotheses[a.choice];
        this.group(`executed:${k}`).add(this.handAt(a.hand, h.X_OL, color, 'solid'));
        this.group(`contacts:${k}`).add(this.contactsOf(h, color));
      }
      const ghosts = this.group(`observed:${k}`);
      for (const o of a.observations || []) {
        if (o.X_OL) ghosts.add(this.handAt(this.agents[o.of].hand, o.X_OL, agentColor(k), 'ghost'));
      }
    });
    this.colorGlyphs(this.defaultKey());
  }

  addGo() {
    const go = this.data.go;
    if (!go) return;
    const g = this.group('go');
    go.tuple.forEach((index, k) => {
      const a = this.agents[k];
      if (a && a.hypotheses[index]) g.add(this.handAt(a.hand, a.hypotheses[index].X_OL, GO_COLOR, 'go'));
    });
  }

  // Shows hypothesis @p i of the matrix's row agent and @p j of its column agent.
  selectPair(i, j) {
    const m = this.data.matrix;
    const g = this.group('selected');
    while (g.children.length) g.remove(g.children[0]);
    this.selected = [i, j];
    [[m.row_agent, i], [m.col_agent, j]].forEach(([k, index]) => {
      const h = this.agents[k].hypotheses[index];
      g.add(this.handAt(this.agents[k].hand, h.X_OL, SELECTED_COLOR, 'go'));
      g.add(this.contactsOf(h, SELECTED_COLOR));
    });
    g.visible = true;
    document.body.dataset.cograspSelected = `${i},${j}`;
    this.render();
  }

  screenshot() {
    this.render();
    return this.renderer.domElement.toDataURL('image/png');
  }
}

function main() {
  const element = document.getElementById('cograsp-scene');
  const scene = JSON.parse(element ? element.textContent : '{}');
  const layout = document.createElement('div');
  layout.id = 'cg-layout';
  layout.innerHTML = '<aside id="cg-side"></aside><main id="cg-view"></main><section id="cg-bottom"></section>';
  document.body.appendChild(layout);
  const view = new ReplayView(scene);
  buildPanels(view, scene);
  window.cograspReplay = view;
  requestAnimationFrame(() => {
    view.render();
    const b = document.body.dataset;
    b.cograspAgents = String(view.agents.length);
    b.cograspHypotheses = String(view.glyphCount);
    b.cograspReady = 'true';
  });
}

main();
