// The side panel: for the selected episode at step k, the pose, the band
// risks p1..pn (Eq. 7) as bars, the action taken at k and the reward terms
// of Eq. 20-24 for the step k -> k+1, and on a quadrotor its attitude and
// motor commands — each column of the page data's `steps` record
// (rollout.rs, StepLog) — and with a grid or image observation the cells
// the policy saw (replay.rs, CellsView).
import { OUTCOME_COLOURS } from './scene.js';
import { attitudeAt, yawAt } from './flight.js';

const TERMS = ['goal', 'obstacle', 'altitude', 'heading', 'terminal'];
const ACTIONS = { 3: ['v_xy', 'v_z', 'ω'], 2: ['v', 'ω'] };
// The motors' order (crates/uavnav-sim/src/vehicle/motors.rs, PX4's quad X).
const MOTORS = ['1 front right', '2 back left', '3 front left', '4 back right'];

function esc(s) {
  return String(s).replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c]);
}

function fmt(x, d = 3) {
  return x === undefined || x === null ? '—' : Number(x).toFixed(d);
}

/** A bar of `x` over [0, 1] (risks) or centred over [-1, 1] (actions). */
function bar(label, x, signed) {
  const v = Math.max(signed ? -1 : 0, Math.min(1, x));
  const style = signed
    ? v >= 0 ? `left:50%;width:${50 * v}%` : `left:${50 + 50 * v}%;width:${-50 * v}%`
    : `left:0;width:${100 * v}%`;
  const cls = signed && v < 0 ? 'fill neg' : 'fill';
  return `<div class="bar"><span>${esc(label)}</span><div class="track"><div class="${cls}" style="${style}"></div></div>` +
    `<span class="num">${fmt(x)}</span></div>`;
}

/** The cells a grid or image policy saw at step k: each its nearest depth
 * over the range in 8 bits, drawn dark (near) to light (far). */
function cells(c, k) {
  const levels = cellLevels(c, k);
  let h = `<h2>what the policy saw: its ${esc(c.kind)}, ${c.rows} × ${c.cols} cells (dark: near)</h2>`;
  h += `<div class="cells" style="display:grid;grid-template-columns:repeat(${c.cols},1fr);gap:1px;max-width:320px">`;
  levels.forEach((v, i) => {
    const d = ((15 * v) / 255).toFixed(1);
    h += `<div title="row ${Math.floor(i / c.cols)}, column ${i % c.cols}: ${d} m" ` +
      `style="aspect-ratio:1;background:rgb(${v},${v},${v})"></div>`;
  });
  return h + '</div>';
}

/** Step k's levels (0..255) of a cells record, row by row. */
export function cellLevels(c, k) {
  const s = c.levels[Math.min(k, c.levels.length - 1)];
  const out = [];
  for (let i = 0; i < s.length; i += 2) out.push(parseInt(s.slice(i, i + 2), 16));
  return out;
}

function hex(c) {
  return '#' + c.toString(16).padStart(6, '0');
}

export function legend() {
  return '<div class="legend">' + Object.entries(OUTCOME_COLOURS).filter(([k]) => k !== 'running')
    .map(([k, c]) => `<span style="background:${hex(c)}"></span>${k.replace(/_/g, ' ')}`).join('') + '</div>';
}

/** The panel column of one flight at its step. */
export function column(flight, dt) {
  const ep = flight.episode;
  const k = flight.step;
  const p = ep.trajectory[k];
  let h = `<h2>${esc(flight.run.label)}</h2>`;
  h += `<div>episode #${ep.index} (seed ${ep.seed}): <b style="color:${hex(OUTCOME_COLOURS[ep.outcome])}">` +
    `${esc(ep.outcome.replace(/_/g, ' '))}</b> after ${ep.length} steps, normalised return ${fmt(ep.normalized_return)}</div>`;
  h += `<h2>pose at step ${k} (t = ${fmt(k * dt, 1)} s)</h2>`;
  h += `<div>x ${fmt(p[0], 2)} m, y ${fmt(p[1], 2)} m, z ${fmt(p[2], 2)} m, ψ ${fmt((yawAt(ep, k) * 180) / Math.PI, 1)}°</div>`;
  if (!ep.steps) {
    h += '<div class="note">This episode has no per-step records (runs made before they were recorded keep none, ' +
      'and publications keep them for the first ten test episodes of seed 0 only): the page shows the track ' +
      'only (no band risks, actions or reward terms), and ψ follows the track.</div>';
    return h;
  }
  const s = ep.steps;
  if (s.roll && s.roll.length) {
    const [roll, pitch] = attitudeAt(ep, k);
    const deg = (x) => fmt((x * 180) / Math.PI, 1);
    h += `<h2>attitude and motors at step ${k}</h2>`;
    h += `<div>roll φ ${deg(roll)}°, pitch θ ${deg(pitch)}° (positive θ: nose down)</div>`;
    h += '<div class="note">the last speed command of each motor in the period, as a fraction of ω_max</div>';
    s.motors[k].forEach((m, i) => { h += bar(MOTORS[i], m, false); });
  }
  h += '<h2>band risks p₁…p' + s.risks[k].length + ' (Eq. 7)</h2>';
  s.risks[k].forEach((r, i) => { h += bar(`p${i + 1}`, r, false); });
  if (ep.cells) h += cells(ep.cells, k);
  if (k < ep.length) {
    const a = s.action[k];
    const names = ACTIONS[a.length] || a.map((_, i) => `a${i + 1}`);
    h += `<h2>action at step ${k} (in [-1, 1])</h2>`;
    a.forEach((x, i) => { h += bar(names[i], x, true); });
    const t = s.terms[k];
    h += `<h2>reward terms, step ${k} → ${k + 1} (Eq. 20–24, unweighted)</h2>`;
    t.forEach((x, i) => { h += `<div class="bar"><span>${TERMS[i]}</span><span></span><span class="num">${fmt(x)}</span></div>`; });
    h += `<div class="bar"><span><b>sum</b></span><span></span><span class="num"><b>${fmt(t.reduce((u, v) => u + v, 0))}</b></span></div>`;
  } else {
    h += '<h2>final state</h2><div>no action: the episode ended here.</div>';
  }
  return h;
}
