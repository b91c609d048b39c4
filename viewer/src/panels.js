// The page around the 3-D view: status, per-agent toggles, legend, GO, the
// screenshot button (side bar); the pair-quality heatmap, the DDS timeline and
// the result table (bottom).
import { STYLE } from './style.js';
import { agentColor, css, qualityColor, GO_COLOR, SELECTED_COLOR, COLLISION_CSS, NOT_CLOSURE_CSS } from './colors.js';

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function fmt(x, digits = 4) {
  if (x === null || x === undefined) return '–';
  if (typeof x !== 'number') return String(x);
  return Number.isInteger(x) ? String(x) : x.toPrecision(digits);
}

function swatch(color, opacity = 1) {
  const s = el('span', { class: 'cg-swatch' });
  s.style.background = css(color);
  s.style.opacity = String(opacity);
  return s;
}

function toggle(view, label, group, checked = true) {
  const box = el('input', { type: 'checkbox', 'data-group': group });
  box.checked = checked;
  box.addEventListener('change', () => view.setVisible(group, box.checked));
  view.setVisible(group, checked);
  return el('label', {}, box, label);
}

function sideBar(view, scene, side) {
  const r = scene.record || {};
  side.append(el('h1', { text: `Trial ${r.trial || '?'}` }));
  side.append(el('div', { text: `${r.method || ''} · ${r.metric || ''} · ${r.object || ''} · P_S ${fmt(r.ps, 3)} · seed ${r.seed ?? ''}` }));
  if (r.status === 'aborted') {
    side.append(el('div', { class: 'cg-banner cg-aborted', id: 'cg-status' },
      el('b', { text: 'Aborted: ' }), r.reason || 'no reason recorded',
      el('div', { class: 'cg-small', text: 'Shown: what had happened up to the abort.' })));
  } else {
    side.append(el('div', { class: 'cg-banner cg-ok', id: 'cg-status',
      text: `ok: achieved ${fmt(r.achieved_quality)} vs GO ${fmt(r.go_quality)} (${fmt(r.percent_from_go, 3)} % from GO)` }));
  }

  side.append(el('h2', { text: 'Agents' }));
  view.agents.forEach((a, k) => {
    const hand = (scene.hands[a.hand] || {}).name || '?';
    const row = el('div', { class: 'cg-agent' });
    row.append(el('div', {}, swatch(agentColor(k)), el('b', { text: a.id }),
      ` ${hand} · ${a.hypotheses.length} hypotheses · ${a.choice >= 0 ? `executed #${a.choice}` : 'did not execute'}`));
    row.append(toggle(view, 'hypotheses', `hypotheses:${k}`),
      toggle(view, 'executed', `executed:${k}`), toggle(view, 'contacts', `contacts:${k}`));
    if ((a.observations || []).length) row.append(toggle(view, 'observed', `observed:${k}`));
    side.append(row);
  });

  side.append(el('h2', { text: 'GO (referee optimum)' }));
  if (scene.go) {
    const parts = scene.go.tuple.map((index, k) => `${view.agents[k].id} #${index}`);
    side.append(el('div', { id: 'cg-go', text: `(${parts.join(', ')}) · quality ${fmt(r.go_quality)}` }));
    side.append(toggle(view, 'show GO hands', 'go'));
  } else {
    side.append(el('div', { id: 'cg-go', text: 'not computed' }));
  }

  side.append(el('h2', { text: 'Legend' }));
  const select = el('select', { id: 'cg-color-key' });
  for (const [key, label] of [['rho', `single-hand ${scene.quality_label || 'quality'}`],
    ['signed', 'single-hand signed quality (rho − d_Q+)'], ['epsilon', 'single-hand epsilon']]) {
    const option = el('option', { value: key, text: label });
    if (key === view.colorKey) option.selected = true;
    select.append(option);
  }
  const rangeText = el('div', { class: 'cg-small' });
  const showRange = () => {
    const [lo, hi] = view.range;
    rangeText.textContent = `${fmt(lo, 3)} … ${fmt(hi, 3)}; grey: no value (rho: not force closure); stick: approach (palm z) in the agent colour`;
  };
  select.addEventListener('change', () => { view.colorGlyphs(select.value); showRange(); });
  side.append(el('div', {}, 'palm glyph colour: ', select), el('div', { class: 'cg-ramp' }), rangeText);
  showRange();
  side.append(el('div', {}, swatch(agentColor(0)), 'executed hand (agent colour), red dots: contacts, cones: friction'));
  side.append(el('div', {}, swatch(agentColor(1), 0.4), 'wireframe: an earlier hand as the later agent observed it (noisy pose)'));
  side.append(el('div', {}, swatch(GO_COLOR, 0.5), 'GO hands'));
  side.append(el('div', {}, swatch(SELECTED_COLOR, 0.5), 'pair selected in the heatmap'));
  side.append(el('div', { class: 'cg-small', text: 'Drag: rotate · right-drag: pan · wheel: zoom · axes: object frame (x red, y green, z blue)' }));

  side.append(el('h2', { text: 'Picture' }));
  const button = el('button', { id: 'cg-screenshot', text: 'Screenshot (PNG)' });
  button.addEventListener('click', () => {
    const a = el('a', { href: view.screenshot(), download: `${r.trial || 'replay'}.png` });
    document.body.append(a);
    a.click();
    a.remove();
  });
  side.append(button);
}

function heatmap(view, scene, host) {
  const m = scene.matrix;
  const box = el('div', { id: 'cg-heatmap-box' });
  host.append(box);
  if (!m) {
    box.append(el('h2', { text: 'Pair quality' }), el('div', { class: 'cg-small',
      text: 'No joint-quality matrix in this record (cograsp-plan writes one for two agents).' }));
    return;
  }
  const rowId = view.agents[m.row_agent].id, colId = view.agents[m.col_agent].id;
  box.append(el('h2', { text: `Pair quality (${scene.quality_label}): rows ${rowId}, columns ${colId}` }));
  const cell = Math.max(2, Math.min(8, Math.floor(360 / Math.max(m.rows, m.cols))));
  const canvas = el('canvas', { id: 'cg-heatmap', width: String(m.cols * cell), height: String(m.rows * cell) });
  box.append(canvas);
  const info = el('div', { id: 'cg-pair', class: 'cg-small', text: 'Click a cell to show that pair in 3-D.' });
  box.append(info);
  const tip = el('div', { id: 'cg-tooltip' });
  document.body.append(tip);

  let lo = Infinity, hi = -Infinity;
  m.rho.forEach((v, n) => { if (m.status[n] === 'ok' && v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); } });
  if (!isFinite(lo)) { lo = 0; hi = 1; }
  if (hi <= lo) hi = lo + 1e-9;
  const ctx = canvas.getContext('2d');
  for (let i = 0; i < m.rows; ++i) {
    for (let j = 0; j < m.cols; ++j) {
      const n = i * m.cols + j;
      ctx.fillStyle = m.status[n] === 'ok' ? css(qualityColor((m.rho[n] - lo) / (hi - lo)))
        : m.status[n] === 'collision' ? COLLISION_CSS : NOT_CLOSURE_CSS;
      ctx.fillRect(j * cell, i * cell, cell, cell);
    }
  }
  const mark = (i, j, color) => {
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.strokeRect(j * cell - 2, i * cell - 2, cell + 4, cell + 4);
  };
  if (scene.go) mark(scene.go.tuple[m.row_agent], scene.go.tuple[m.col_agent], css(GO_COLOR));
  const ci = view.agents[m.row_agent].choice, cj = view.agents[m.col_agent].choice;
  if (ci >= 0 && cj >= 0) mark(ci, cj, css(agentColor(0)));
  box.append(el('div', { class: 'cg-small' }, swatch(GO_COLOR), 'GO ', swatch(agentColor(0)), 'chosen ',
    swatch(0x5b1a1a), 'collision ', swatch(0xd9d9d9), 'not force closure'));

  const describe = (i, j) => {
    const n = i * m.cols + j;
    return `${rowId} #${i} × ${colId} #${j}\n${m.status[n]}  ${scene.quality_label} ${fmt(m.rho[n])}` +
      `  signed ${fmt(m.signed[n])}`;
  };
  const cellAt = (ev) => {
    const rect = canvas.getBoundingClientRect();
    const j = Math.floor((ev.clientX - rect.left) / rect.width * m.cols);
    const i = Math.floor((ev.clientY - rect.top) / rect.height * m.rows);
    return i >= 0 && j >= 0 && i < m.rows && j < m.cols ? [i, j] : null;
  };
  canvas.addEventListener('mousemove', (ev) => {
    const c = cellAt(ev);
    if (!c) { tip.style.display = 'none'; return; }
    tip.textContent = describe(c[0], c[1]);
    tip.style.left = `${ev.clientX + 14}px`;
    tip.style.top = `${ev.clientY + 10}px`;
    tip.style.display = 'block';
  });
  canvas.addEventListener('mouseleave', () => { tip.style.display = 'none'; });
  canvas.addEventListener('click', (ev) => {
    const c = cellAt(ev);
    if (!c) return;
    view.selectPair(c[0], c[1]);
    info.textContent = `selected: ${describe(c[0], c[1]).replace('\n', ' · ')}`;
  });
}

// The timeline of a DDS run, reconstructed from the record's durations:
// discovery, every agent's pre-planning (in parallel), then the turns in order,
// with the measured message latencies, and the abort if there was one. A page
// written by the referee also has scene.timeline: per agent the last state it
// saw and the latencies it measured (an aborted record has no latencies).
function timeline(scene, host) {
  const r = scene.record || {};
  if (r.runner !== 'dds' && r.latencies === undefined && r.discovery_seconds === undefined) return;
  const box = el('div', { id: 'cg-timeline' }, el('h2', { text: 'Timeline (DDS run)' }));
  host.append(box);
  const agents = r.agents || [];
  const discovery = r.discovery_seconds || 0;
  const preplanEnd = discovery + Math.max(0, ...agents.map((a) => a.preplan_seconds || 0));
  let t = preplanEnd;
  const rows = agents.map((a) => {
    const row = { id: a.id, preplan: [discovery, discovery + (a.preplan_seconds || 0)], turn: [t, t + (a.decide_seconds || 0)] };
    t += a.decide_seconds || 0;
    return row;
  });
  const total = Math.max(r.seconds || 0, t, 1e-3);
  const W = 460, H = 22 * rows.length + 34, X = (s) => 70 + (W - 80) * s / total;
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('width', W); svg.setAttribute('height', H);
  const add = (tag, attrs, text) => {
    const e = document.createElementNS(ns, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (text) e.textContent = text;
    svg.append(e);
  };
  add('rect', { x: X(0), y: 4, width: X(discovery) - X(0), height: 22 * rows.length, fill: '#eee' });
  rows.forEach((row, k) => {
    const y = 6 + 22 * k;
    add('text', { x: 2, y: y + 12, 'font-size': 11 }, row.id);
    add('rect', { x: X(row.preplan[0]), y, width: Math.max(1, X(row.preplan[1]) - X(row.preplan[0])), height: 14, fill: css(agentColor(k)), opacity: 0.45 });
    add('rect', { x: X(row.turn[0]), y, width: Math.max(2, X(row.turn[1]) - X(row.turn[0])), height: 14, fill: css(agentColor(k)) });
  });
  if (r.status === 'aborted') {
    add('line', { x1: X(total), x2: X(total), y1: 2, y2: H - 26, stroke: '#c00', 'stroke-width': 2 });
    add('text', { x: X(total) - 40, y: H - 14, fill: '#c00', 'font-size': 11 }, 'abort');
  }
  add('text', { x: 70, y: H - 2, 'font-size': 10, fill: '#666' },
    `0 s … ${fmt(total, 3)} s · grey: discovery · light: pre-planning · dark: decision turn`);
  box.append(svg);
  const lat = r.latencies || {};
  const seen = {};
  for (const a of (scene.timeline && scene.timeline.agents) || []) seen[a.id] = a;
  const table = el('table', { class: 'cg-table', id: 'cg-timeline-table' }, el('tr', {}, el('th', { text: 'agent' }),
    el('th', { text: 'last state' }), el('th', { text: 'hypotheses msg s' }), el('th', { text: 'executed msg s' }),
    el('th', { text: 'observation s' })));
  for (const a of agents) {
    const s = seen[a.id] || {};
    const l = { hypotheses_s: s.hypotheses_s, executed_s: s.executed_s, ...(lat[a.id] || {}) };
    const state = s.state ? `${s.state}${s.message && s.state === 'FAILED' ? `: ${s.message}` : ''}` : undefined;
    table.append(el('tr', {}, el('td', { text: a.id }), el('td', { text: fmt(state) }),
      el('td', { text: fmt(l.hypotheses_s, 3) }), el('td', { text: fmt(l.executed_s, 3) }),
      el('td', { text: fmt(l.observation_s, 3) })));
  }
  box.append(table);
  if (r.status === 'aborted') box.append(el('div', { class: 'cg-banner cg-aborted', text: `stopped: ${r.reason || ''}` }));
}

function resultTable(scene, host) {
  const r = scene.record || {};
  const box = el('div', { id: 'cg-result' }, el('h2', { text: 'Result' }));
  host.append(box);
  const summary = el('table', { class: 'cg-table' });
  const rows = [['status', r.status], ['method', r.method], ['metric', r.metric], ['GO quality', r.go_quality],
    ['achieved quality', r.achieved_quality], ['achieved status', r.achieved_status], ['% from GO', r.percent_from_go],
    ['GO epsilon', r.go_epsilon], ['achieved epsilon', r.achieved_epsilon],
    ['pairs evaluated', r.pairs_evaluated !== undefined ? `${r.pairs_evaluated} of ${r.pairs_total}` : undefined],
    ['seconds', r.seconds]];
  for (const [k, v] of rows) if (v !== undefined) summary.append(el('tr', {}, el('td', { text: k }), el('td', { text: fmt(v) })));
  box.append(summary);
  const head = ['agent', 'hand', 'choice', 'GO', 'score', 'evaluations', 'hypotheses', 'candidates', 'pre-plan s', 'decide s'];
  const agents = el('table', { class: 'cg-table', id: 'cg-agents' }, el('tr', {}, ...head.map((h) => el('th', { text: h }))));
  for (const a of r.agents || []) {
    const go = r.go ? r.go[a.id] : undefined;
    agents.append(el('tr', {}, ...[a.id, a.hand, a.choice, go, a.score, a.evaluations, a.hypotheses, a.candidates,
      a.preplan_seconds, a.decide_seconds].map((v) => el('td', { text: fmt(v, 3) }))));
  }
  box.append(el('div', { style: 'height:6px' }), agents);
}

export function buildPanels(view, scene) {
  document.head.append(el('style', { text: STYLE }));
  sideBar(view, scene, document.getElementById('cg-side'));
  const bottom = document.getElementById('cg-bottom');
  heatmap(view, scene, bottom);
  timeline(scene, bottom);
  resultTable(scene, bottom);
  view.resize();
  view.frame();
  view.render();
}
