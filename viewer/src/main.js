// The replay page of `uavnav view`: reads the page data (replay.rs, format
// FORMAT), draws the selected run's episode over its map (one side, or two
// side by side in one canvas with one shared camera), plays, pauses and
// scrubs it, and writes what it drew into #report (JSON) for the browser
// tests (tests/python/test_view.py).
//
// The URL's hash selects: #run=I&episode=N&step=K&compare=J (N the test
// episode's index, J another run), so that a view can be shared as a link.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { buildWorld, moverMeshes } from './scene.js';
import { Flight } from './flight.js';
import { cellLevels, column, legend } from './panel.js';

const FORMAT = 1;
const $ = (id) => document.getElementById(id);
const data = JSON.parse($('uavnav-data').textContent);

function hashParams() {
  const out = {};
  for (const kv of location.hash.replace(/^#/, '').split('&')) {
    const [k, v] = kv.split('=');
    if (k && v !== undefined && v !== '' && !Number.isNaN(Number(v))) out[k] = Number(v);
  }
  return out;
}

/** One side of the view: a run's episode over that episode's map. */
class Side {
  constructor(runIndex, episodeIndex) {
    const run = data.runs[runIndex];
    const at = run.episodes.findIndex((e) => e.index === episodeIndex);
    this.missing = at < 0 ? `${run.label} has no test episode #${episodeIndex}` : null;
    const ep = run.episodes[Math.max(0, at)];
    this.view = data.scenes[ep.scene];
    this.world = buildWorld(this.view);
    // The run's episodes on the same map (one map unless maps were randomised).
    const same = { label: run.label, episodes: run.episodes.filter((e) => e.scene === ep.scene) };
    this.flight = new Flight(this.world, this.view, same);
    this.flight.select(same.episodes.indexOf(ep));
    if (this.missing) this.flight.group.visible = false;
  }

  dispose() {
    this.world.root.traverse((o) => {
      if (o.material) o.material.dispose();
      if (o.geometry && !o.geometry.parameters) o.geometry.dispose();
    });
  }
}

const state = { sides: [], step: 0, playing: false, frames: 0, last: 0, webgl: true };
let renderer, camera, controls;

function setupRenderer() {
  const view = $('view');
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    state.webgl = false;
    view.insertAdjacentHTML('beforeend', `<div class="note">WebGL is not available here (${e.message}).</div>`);
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  camera = new THREE.PerspectiveCamera(50, 1, 0.1, 5000);
  camera.up.set(0, 0, 1);
  controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = true;
  window.addEventListener('resize', resize);
  resize();
}

function resize() {
  if (!renderer) return;
  const v = $('view');
  renderer.setSize(v.clientWidth, v.clientHeight, false);
}

/** Looks at the start from behind and above, at a distance that shows the
 * neighbourhood (the whole map for a scene without a run). */
function frame(world, scene, whole) {
  const e = world.extent;
  const [sx, sy, sz] = scene.start;
  const d = whole ? 0.9 * e : Math.min(0.9 * e, 45);
  const yaw = scene.start_yaw_deg ? (scene.start_yaw_deg * Math.PI) / 180 : 0;
  controls.target.set(sx, sy, sz);
  camera.position.set(sx - d * Math.cos(yaw) * 0.8, sy - d * Math.sin(yaw) * 0.8 - 0.3 * d, sz + 0.6 * d);
  camera.far = 10 * e;
  controls.update();
}

/** With "follow" on, the view moves with the first side's UAV. */
function follow() {
  if (!controls || !$('follow').checked || !state.sides.length) return;
  const p = state.sides[0].flight.uav.position;
  const d = new THREE.Vector3().subVectors(p, controls.target);
  controls.target.add(d);
  camera.position.add(d);
}

function render() {
  if (!renderer) return;
  const w = renderer.domElement.width / renderer.getPixelRatio();
  const h = renderer.domElement.height / renderer.getPixelRatio();
  const roots = state.sides.length ? state.sides.map((s) => s.world.root) : [state.sceneOnly.root];
  renderer.setScissorTest(true);
  roots.forEach((root, i) => {
    const x = (i * w) / roots.length;
    renderer.setViewport(x, 0, w / roots.length, h);
    renderer.setScissor(x, 0, w / roots.length, h);
    camera.aspect = w / roots.length / h;
    camera.updateProjectionMatrix();
    renderer.render(root, camera);
  });
  state.frames += 1;
}

function dt() {
  return state.sides.length ? state.sides[0].view.dt : 0.1;
}

function report() {
  const sides = state.sides.map((s) => ({
    run: s.flight.run.label,
    episode: s.flight.episode.index,
    seed: s.flight.episode.seed,
    step: s.flight.step,
    trajectories: s.missing ? 0 : s.flight.tracks.length,
    obstacles: s.world.stats.obstacles,
    movers: s.flight.movers.length,
    first_mover: s.flight.movers.length ? s.flight.moverPosition(0) : null,
    pose: s.missing ? null : s.flight.pose(),
    cells: s.missing || !s.flight.episode.cells ? null : cellLevels(s.flight.episode.cells, s.flight.step),
    missing: s.missing,
  }));
  const r = { format: data.format, webgl: state.webgl, frames: state.frames, runs: data.runs.length, sides,
    obstacles: sides.length ? sides[0].obstacles : state.sceneOnly ? state.sceneOnly.stats.obstacles : 0 };
  $('report').textContent = JSON.stringify(r);
  window.uavnavReport = r;
}

function updatePanel() {
  const p = $('panel');
  if (!state.sides.length) return;
  const cols = state.sides.map((s) => (s.missing ? `<div class="note">${s.missing}</div>` : column(s.flight, dt())));
  p.innerHTML = legend() + `<div class="cols ${cols.length > 1 ? 'two' : ''}">` + cols.map((c) => `<div>${c}</div>`).join('') + '</div>';
  const longest = Math.max(...state.sides.map((s) => s.flight.episode.length));
  $('clock').textContent = `step ${state.step} / ${longest}   t = ${(state.step * dt()).toFixed(1)} s`;
}

function setStep(k) {
  const longest = Math.max(...state.sides.map((s) => s.flight.episode.length));
  state.step = Math.max(0, Math.min(Math.round(k), longest));
  state.sides.forEach((s) => s.flight.setStep(state.step));
  follow();
  $('step').max = String(longest);
  $('step').value = String(state.step);
  updatePanel();
  render();
  report();
}

function select(runIndex, episodeIndex, compareIndex, step) {
  state.sides.forEach((s) => s.dispose());
  state.sides = [new Side(runIndex, episodeIndex)];
  if (compareIndex !== undefined && compareIndex >= 0 && compareIndex !== runIndex) {
    state.sides.push(new Side(compareIndex, episodeIndex));
  }
  $('tag-a').textContent = state.sides[0].flight.run.label;
  $('tag-b').style.display = state.sides.length > 1 ? 'block' : 'none';
  if (state.sides.length > 1) $('tag-b').textContent = state.sides[1].missing || state.sides[1].flight.run.label;
  if (renderer) frame(state.sides[0].world, state.sides[0].view.scene);
  setStep(step || 0);
  history.replaceState(null, '', `#run=${runIndex}&episode=${episodeIndex}&step=${state.step}` +
    (state.sides.length > 1 ? `&compare=${compareIndex}` : ''));
}

function options(el, items) {
  el.innerHTML = items.map(([v, label]) => `<option value="${v}">${label}</option>`).join('');
}

function controlsUi(initial) {
  const runSel = $('run'), epSel = $('episode'), cmpSel = $('compare');
  options(runSel, data.runs.map((r, i) => [i, r.label]));
  const fillEpisodes = (ri) => options(epSel, data.runs[ri].episodes.map((e) =>
    [e.index, `#${e.index} ${e.outcome.replace(/_/g, ' ')} (${e.length} steps)`]));
  options(cmpSel, [[-1, '—'], ...data.runs.map((r, i) => [i, r.label])]);
  const apply = () => select(Number(runSel.value), Number(epSel.value), Number(cmpSel.value), 0);
  runSel.addEventListener('change', () => { fillEpisodes(Number(runSel.value)); apply(); });
  epSel.addEventListener('change', apply);
  cmpSel.addEventListener('change', apply);
  $('step').addEventListener('input', (e) => { state.playing = false; $('play').textContent = 'play'; setStep(Number(e.target.value)); });
  $('play').addEventListener('click', () => {
    const longest = Math.max(...state.sides.map((s) => s.flight.episode.length));
    if (!state.playing && state.step >= longest) setStep(0);
    state.playing = !state.playing;
    state.last = performance.now();
    state.acc = state.step;
    $('play').textContent = state.playing ? 'pause' : 'play';
  });
  const ri = Math.min(Math.max(0, initial.run || 0), data.runs.length - 1);
  runSel.value = String(ri);
  fillEpisodes(ri);
  const eps = data.runs[ri].episodes.map((e) => e.index);
  const ep = eps.includes(initial.episode) ? initial.episode : eps[0];
  epSel.value = String(ep);
  cmpSel.value = String(initial.compare !== undefined && initial.compare < data.runs.length ? initial.compare : -1);
  select(ri, ep, Number(cmpSel.value), initial.step || 0);
}

function loop(now) {
  if (state.playing) {
    const speed = Number($('speed').value);
    state.acc += ((now - state.last) / 1000 / dt()) * speed;
    state.last = now;
    const longest = Math.max(...state.sides.map((s) => s.flight.episode.length));
    if (state.acc >= longest) { state.playing = false; $('play').textContent = 'play'; }
    setStep(Math.min(state.acc, longest));
  } else if (controls) {
    controls.update();
    render();
    if (!state.sides.length) report();
  }
  requestAnimationFrame(loop);
}

/** A map without a run (`uavnav scene show --3d`). */
function sceneOnly() {
  for (const id of ['run', 'episode', 'compare', 'follow']) $(id).parentElement.style.display = 'none';
  document.querySelector('footer').style.display = 'none';
  $('tag-a').style.display = 'none';
  const view = data.scenes[0];
  const world = buildWorld(view);
  moverMeshes(view.scene).forEach((m) => world.root.add(m.mesh));
  state.sceneOnly = world;
  const s = view.scene;
  const movers = s.movers && s.movers.length ? `, ${s.movers.length} moving (purple, where they are at time 0)` : '';
  $('panel').innerHTML = `<h2>${s.name}</h2><div>${s.obstacles.length} obstacles${movers}</div>` +
    `<div>workspace x [${s.workspace.x.join(', ')}], y [${s.workspace.y.join(', ')}], z [${s.workspace.z.join(', ')}] m</div>` +
    '<div>Blue cone: the start; green line: where goals are drawn. Drag to turn, scroll to zoom.</div>';
  if (renderer) frame(world, s, true);
  render();
  report();
  requestAnimationFrame(loop);
}

function main() {
  $('title').textContent = data.title;
  if (data.format !== FORMAT) {
    $('panel').innerHTML = `<div class="note">This page's data is format ${data.format}; this viewer reads format ${FORMAT}.</div>`;
    return;
  }
  setupRenderer();
  if (!data.runs.length) return sceneOnly();
  controlsUi(hashParams());
  requestAnimationFrame(loop);
}

main();
