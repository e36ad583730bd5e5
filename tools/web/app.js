// The page of `surface_partitioning serve`: a view and controls over the server's JSON API.
// Every partition comes from the server (the library's Hybrid_partitioner); the page only
// draws, picks and sends markers.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const $ = (id) => document.getElementById(id);
const state = {
  labels: null, g1Labels: null, patches: [], selectedPatch: -1, type: 'mean',
  histogram: null, markers: [], activeMarker: -1, previewCount: null, previewSubPatch: null,
  facesOfPatch: new Map(), requestInFlight: false, pendingPreview: false, previewGeneration: 0,
};
window.spState = state; // read by the browser test

// ---- colours: the golden-ratio palette of IO::patch_color() --------------------------------
function patchColor(id) {
  const h = (((0.61803398875 * id + 0.1) % 1) + 1) % 1 * 6;
  const s = 0.65, v = (id % 2) ? 0.95 : 0.8;
  const i = Math.floor(h), f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const rgb = [[v, t, p], [q, v, p], [p, v, t], [p, q, v], [t, p, v], [v, p, q]][i % 6];
  return rgb;
}

async function api(path, body) {
  const r = await fetch('api/' + path, body === undefined ? {} :
    { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
  const j = await r.json();
  if (!r.ok) throw new Error(j.error || r.statusText);
  return j;
}

function setStatus(text, isError) {
  $('status').textContent = text;
  $('status').style.color = isError ? '#b00' : '';
}

// ---- the 3D view ----------------------------------------------------------------------------
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
$('view').appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f5f7);
const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
const controls = new OrbitControls(camera, renderer.domElement);
scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.2));
const light = new THREE.DirectionalLight(0xffffff, 1.2);
scene.add(light);
let surface = null, triangleFace = null, faceTriangleStart = null, colors = null;

function resize() {
  const w = $('view').clientWidth, h = $('view').clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  render();
}
function render() {
  light.position.copy(camera.position);
  renderer.render(scene, camera);
}
controls.addEventListener('change', render);
window.addEventListener('resize', resize);

function buildMesh(m) {
  const xyz = m.vertices, corners = m.face_corners, offsets = m.face_offsets;
  const nf = offsets.length - 1;
  let nt = 0;
  for (let f = 0; f < nf; ++f) nt += offsets[f + 1] - offsets[f] - 2;
  const positions = new Float32Array(9 * nt);
  triangleFace = new Uint32Array(nt);
  faceTriangleStart = new Uint32Array(nf + 1);
  let t = 0;
  for (let f = 0; f < nf; ++f) {
    faceTriangleStart[f] = t;
    const b = offsets[f], n = offsets[f + 1] - b;
    for (let j = 1; j + 1 < n; ++j, ++t) { // fans: faces are convex enough for display
      const tri = [corners[b], corners[b + j], corners[b + j + 1]];
      for (let k = 0; k < 3; ++k)
        for (let d = 0; d < 3; ++d) positions[9 * t + 3 * k + d] = xyz[3 * tri[k] + d];
      triangleFace[t] = f;
    }
  }
  faceTriangleStart[nf] = t;
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  colors = new Float32Array(9 * nt);
  g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  g.computeVertexNormals();
  g.computeBoundingSphere();
  surface = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide,
                                                               polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
  scene.add(surface);
  const e = m.g1_edges, lines = new Float32Array(3 * e.length);
  for (let i = 0; i < e.length; ++i)
    for (let d = 0; d < 3; ++d) lines[3 * i + d] = xyz[3 * e[i] + d];
  const lg = new THREE.BufferGeometry();
  lg.setAttribute('position', new THREE.BufferAttribute(lines, 3));
  scene.add(new THREE.LineSegments(lg, new THREE.LineBasicMaterial({ color: 0x202020 })));
  const s = g.boundingSphere;
  controls.target.copy(s.center);
  camera.position.copy(s.center).add(new THREE.Vector3(0.9, -1.6, 1.3).multiplyScalar(s.radius * 1.6));
  camera.near = s.radius / 100; camera.far = s.radius * 20;
  camera.up.set(0, 0, 1);
  camera.updateProjectionMatrix();
  controls.update();
}

function paintFace(f, r, g, b) {
  for (let i = 9 * faceTriangleStart[f], e = 9 * faceTriangleStart[f + 1]; i < e; i += 3) {
    colors[i] = r; colors[i + 1] = g; colors[i + 2] = b;
  }
}

// The colour of a face: its patch's, lighter when the patch is selected, or its previewed
// sub-patch's. Sub-patch 0 keeps the patch id; the others get the ids apply() would give.
function paintFaces(faces, patch) {
  const preview = patch === state.selectedPatch ? state.previewSubPatch : null;
  const base = patchColor(patch), light = base.map((c) => 0.55 * c + 0.45);
  const sub = preview ? Array.from({ length: state.previewCount || 1 }, (_, s) => (s === 0 ? base : patchColor(state.patches.length + s - 1))) : null;
  for (let i = 0; i < faces.length; ++i) {
    const c = sub ? sub[preview[i]] || base : (patch === state.selectedPatch ? light : base);
    paintFace(faces[i], c[0], c[1], c[2]);
  }
}

function paintPatch(patch) {
  if (patch >= 0 && patch < state.patches.length) paintFaces(facesOf(patch), patch);
}

// everything (after loading, apply, undo, redo); a preview or a selection repaints one patch
function paint() {
  for (const p of state.patches) paintFaces(facesOf(p.id), p.id);
  flush();
}

function flush() {
  surface.geometry.attributes.color.needsUpdate = true;
  render();
}

function facesOf(patch) {
  if (state.facesOfPatch.size === 0) { // one pass builds every patch's face list
    for (const p of state.patches) state.facesOfPatch.set(p.id, []);
    for (let f = 0; f < state.labels.length; ++f) state.facesOfPatch.get(state.labels[f]).push(f);
  }
  return state.facesOfPatch.get(patch) || [];
}

// picking: a click (not a drag) selects the patch under the cursor
const raycaster = new THREE.Raycaster();
let downAt = null;
renderer.domElement.addEventListener('pointerdown', (e) => { downAt = [e.clientX, e.clientY]; });
renderer.domElement.addEventListener('pointerup', (e) => {
  if (!downAt || Math.hypot(e.clientX - downAt[0], e.clientY - downAt[1]) > 4) return;
  const r = renderer.domElement.getBoundingClientRect();
  const ndc = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  const hit = raycaster.intersectObject(surface, false)[0];
  if (hit) selectPatch(state.labels[triangleFace[hit.faceIndex]]);
});

// ---- the histogram --------------------------------------------------------------------------
const canvas = $('histogram'), ctx = canvas.getContext('2d');
const margin = { left: 44, right: 10, top: 10, bottom: 28 };
function xRange() {
  const h = state.histogram;
  return [h.spline_x[0], h.spline_x[h.spline_x.length - 1]];
}
function toX(v) {
  const [a, b] = xRange();
  return margin.left + (v - a) / (b - a || 1) * (canvas.width - margin.left - margin.right);
}
function fromX(x) {
  const [a, b] = xRange();
  return a + (x - margin.left) / (canvas.width - margin.left - margin.right) * (b - a);
}
function drawHistogram() {
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const h = state.histogram;
  if (!h || !h.counts.length) {
    ctx.fillStyle = '#777';
    ctx.fillText(state.selectedPatch < 0 ? 'click a patch in the view' : 'no curvature values on this patch', 60, 100);
    return;
  }
  const top = Math.max(1, ...h.counts, ...h.spline_y);
  const toY = (c) => canvas.height - margin.bottom - c / top * (canvas.height - margin.top - margin.bottom);
  ctx.fillStyle = '#9db7d5';
  for (let i = 0; i < h.counts.length; ++i) {
    const x0 = toX(h.centers[i] - h.bin_width / 2), x1 = toX(h.centers[i] + h.bin_width / 2);
    ctx.fillRect(x0, toY(h.counts[i]), Math.max(1, x1 - x0 - 1), toY(0) - toY(h.counts[i]));
  }
  ctx.strokeStyle = '#1f4e8c'; ctx.lineWidth = 1.5; ctx.beginPath();
  h.spline_x.forEach((x, i) => (i ? ctx.lineTo(toX(x), toY(h.spline_y[i])) : ctx.moveTo(toX(x), toY(h.spline_y[i]))));
  ctx.stroke();
  ctx.strokeStyle = '#444'; ctx.lineWidth = 1; ctx.beginPath();
  ctx.moveTo(margin.left, toY(0)); ctx.lineTo(canvas.width - margin.right, toY(0)); ctx.stroke();
  ctx.fillStyle = '#444'; ctx.font = '11px sans-serif';
  const [a, b] = xRange();
  for (const v of [a, (a + b) / 2, b]) ctx.fillText(v.toPrecision(3), toX(v) - 14, canvas.height - 10);
  ctx.fillText(String(top.toFixed(0)), 4, margin.top + 8);
  state.markers.forEach((m, i) => {
    ctx.strokeStyle = i === state.activeMarker ? '#d00' : '#e07000'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(toX(m), margin.top); ctx.lineTo(toX(m), toY(0)); ctx.stroke();
  });
}
function markerAt(x) {
  let best = -1, dist = 7;
  state.markers.forEach((m, i) => { const d = Math.abs(toX(m) - x); if (d < dist) { dist = d; best = i; } });
  return best;
}
function canvasX(e) {
  const r = canvas.getBoundingClientRect();
  return (e.clientX - r.left) * canvas.width / r.width;
}
let dragging = -1;
canvas.addEventListener('pointerdown', (e) => {
  if (!state.histogram || e.button !== 0) return;
  dragging = markerAt(canvasX(e));
  if (dragging >= 0) { state.activeMarker = dragging; canvas.setPointerCapture(e.pointerId); drawHistogram(); }
});
canvas.addEventListener('pointermove', (e) => {
  if (dragging < 0) return;
  const [a, b] = xRange();
  state.markers[dragging] = Math.min(b, Math.max(a, fromX(canvasX(e))));
  drawHistogram();
  requestPreview(); // live, while dragging
});
canvas.addEventListener('pointerup', () => {
  if (dragging < 0) return;
  dragging = -1;
  sortMarkers();
  requestPreview();
});
canvas.addEventListener('dblclick', (e) => {
  if (!state.histogram) return;
  state.markers.push(fromX(canvasX(e)));
  sortMarkers();
  state.activeMarker = state.markers.indexOf(fromX(canvasX(e)));
  drawHistogram();
  requestPreview();
});
canvas.addEventListener('contextmenu', (e) => {
  e.preventDefault();
  const i = markerAt(canvasX(e));
  if (i >= 0) removeMarker(i);
});
function sortMarkers() {
  const active = state.markers[state.activeMarker];
  state.markers.sort((x, y) => x - y);
  state.markers = state.markers.filter((m, i) => i === 0 || m > state.markers[i - 1]); // strictly increasing
  state.activeMarker = state.markers.indexOf(active);
}
function removeMarker(i) {
  if (i < 0 || i >= state.markers.length) return;
  state.markers.splice(i, 1);
  state.activeMarker = -1;
  drawHistogram();
  requestPreview();
}

// ---- requests ---------------------------------------------------------------------------------
async function selectPatch(p) {
  const previous = state.selectedPatch;
  state.selectedPatch = p;
  state.previewSubPatch = null;
  paintPatch(previous);
  paintPatch(p);
  flush();
  state.previewCount = null;
  $('selected-patch').textContent = p;
  $('preview-count').textContent = '-';
  document.querySelectorAll('#patch-list tbody tr').forEach((tr) => tr.classList.toggle('selected', Number(tr.dataset.id) === p));
  await loadHistogram(true);
}

async function loadHistogram(useAutomaticMarkers) {
  if (state.selectedPatch < 0) return;
  try {
    state.histogram = await api(`histogram?patch=${state.selectedPatch}&type=${state.type}`);
    if (useAutomaticMarkers) state.markers = state.histogram.markers.slice();
    state.activeMarker = -1;
    drawHistogram();
    setStatus(`patch ${state.selectedPatch}: ${state.histogram.number_of_values} values, ${state.histogram.markers.length} automatic markers`);
    await requestPreview();
  } catch (err) { setStatus(err.message, true); }
}

// One request in flight; a drag that moves on meanwhile asks again when it returns.
async function requestPreview() {
  if (state.selectedPatch < 0) return;
  if (state.requestInFlight) { state.pendingPreview = true; return; }
  state.requestInFlight = true;
  const generation = ++state.previewGeneration;
  try {
    const t0 = performance.now();
    const p = await api('preview', { patch: state.selectedPatch, type: state.type, markers: state.markers.slice().sort((x, y) => x - y) });
    if (generation === state.previewGeneration && p.patch === state.selectedPatch) {
      state.previewSubPatch = p.sub_patch;
      state.previewCount = p.number_of_sub_patches;
      $('preview-count').textContent = p.number_of_sub_patches;
      paintPatch(state.selectedPatch);
      flush();
      state.lastPreviewRoundTripMs = performance.now() - t0;
      $('preview-ms').textContent = `(server ${p.elapsed_ms.toFixed(1)} ms, round trip ${state.lastPreviewRoundTripMs.toFixed(0)} ms)`;
    }
  } catch (err) { setStatus(err.message, true); }
  state.requestInFlight = false;
  if (state.pendingPreview) { state.pendingPreview = false; requestPreview(); }
}

function updatePatches(j) {
  state.labels = j.labels;
  state.patches = j.patches;
  state.facesOfPatch.clear();
  state.previewSubPatch = null;
  $('patch-count').textContent = j.number_of_patches;
  const body = $('patch-list').querySelector('tbody');
  body.innerHTML = '';
  for (const p of j.patches) {
    const tr = document.createElement('tr');
    tr.dataset.id = p.id;
    const c = patchColor(p.id).map((x) => Math.round(255 * x));
    tr.innerHTML = `<td><span class="swatch" style="background:rgb(${c})"></span></td><td>${p.id}</td><td>${p.faces}</td>` +
                   `<td>${p.surface}</td><td>${p.g1_patch}</td><td>${p.markers.length ? p.curvature + ' ' + p.markers.map((m) => m.toPrecision(3)).join(', ') : ''}</td>`;
    tr.addEventListener('click', () => selectPatch(p.id));
    if (p.id === state.selectedPatch) tr.classList.add('selected');
    body.appendChild(tr);
  }
}

async function change(endpoint, body) {
  try {
    const j = await api(endpoint, body);
    updatePatches(j);
    if (state.selectedPatch >= j.number_of_patches) state.selectedPatch = -1;
    state.previewCount = null;
    $('preview-count').textContent = '-';
    paint();
    if (state.selectedPatch >= 0) await loadHistogram(false);
    setStatus(`${endpoint}: ${j.number_of_patches} patches` + (j.changed === false ? ' (nothing to ' + endpoint + ')' : ''));
  } catch (err) { setStatus(err.message, true); }
}

$('curvature-type').addEventListener('change', (e) => { state.type = e.target.value; loadHistogram(true); });
$('auto-markers').addEventListener('click', () => {
  if (!state.histogram) return;
  state.markers = state.histogram.markers.slice();
  drawHistogram();
  requestPreview();
});
$('remove-marker').addEventListener('click', () => removeMarker(state.activeMarker >= 0 ? state.activeMarker : state.markers.length - 1));
$('clear-markers').addEventListener('click', () => { state.markers = []; drawHistogram(); requestPreview(); });
$('apply').addEventListener('click', () => {
  if (state.selectedPatch < 0) return;
  change('apply', { patch: state.selectedPatch, type: state.type, markers: state.markers.slice().sort((x, y) => x - y) });
});
$('undo').addEventListener('click', () => change('undo', {}));
$('redo').addEventListener('click', () => change('redo', {}));

// ---- hooks for the browser test: screen positions of faces and markers -------------------------
window.spDebug = {
  faceScreenPosition(f) {
    const pos = surface.geometry.attributes.position.array, t = faceTriangleStart[f];
    const c = new THREE.Vector3();
    for (let k = 0; k < 3; ++k) c.add(new THREE.Vector3(pos[9 * t + 3 * k], pos[9 * t + 3 * k + 1], pos[9 * t + 3 * k + 2]));
    c.divideScalar(3).project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return { x: r.left + (c.x + 1) / 2 * r.width, y: r.top + (1 - c.y) / 2 * r.height };
  },
  // a face of the patch that is visible at its screen position
  visibleFaceOf(patch) {
    for (const f of facesOf(patch)) {
      const s = this.faceScreenPosition(f);
      const r = renderer.domElement.getBoundingClientRect();
      const ndc = new THREE.Vector2(((s.x - r.left) / r.width) * 2 - 1, -((s.y - r.top) / r.height) * 2 + 1);
      raycaster.setFromCamera(ndc, camera);
      const hit = raycaster.intersectObject(surface, false)[0];
      if (hit && state.labels[triangleFace[hit.faceIndex]] === patch) return f;
    }
    return -1;
  },
  markerScreenX(i) {
    const r = canvas.getBoundingClientRect();
    return r.left + toX(state.markers[i]) * r.width / canvas.width;
  },
  valueScreenX(v) {
    const r = canvas.getBoundingClientRect();
    return r.left + toX(v) * r.width / canvas.width;
  },
  histogramScreenY() { const r = canvas.getBoundingClientRect(); return r.top + r.height / 2; },
  requestPreview,
  previewPaintMs() { const t = performance.now(); paintPatch(state.selectedPatch); flush(); return performance.now() - t; },
};

// ---- start ----------------------------------------------------------------------------------------
// ?view=only shows the 3D view alone (the manual's pictures)
if (new URLSearchParams(location.search).get('view') === 'only') $('panel').style.display = 'none';
(async () => {
  try {
    const t = [performance.now()];
    const m = await api('mesh');
    t.push(performance.now());
    $('file').textContent = `${m.file}: ${m.face_offsets.length - 1} faces, ${m.number_of_g1_patches} G1 patches`;
    buildMesh(m);
    t.push(performance.now());
    updatePatches(m);
    resize();
    t.push(performance.now());
    paint();
    drawHistogram();
    t.push(performance.now());
    window.spLoadTimings = { fetch_and_parse_ms: t[1] - t[0], build_ms: t[2] - t[1], patches_and_first_frame_ms: t[3] - t[2], paint_ms: t[4] - t[3] };
    window.spReady = true;
  } catch (err) { setStatus(err.message, true); }
})();
