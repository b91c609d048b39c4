#pragma once
/// @file The page cograsp-watch serves: plain DOM and a 2-D canvas, no external
/// resource. It follows /events (server-sent events, one JSON object each) and
/// keeps, per trial, the agents discovered and their states, the hypotheses as
/// they arrive (palm positions, top view), the observations and executed grasps,
/// and the result. Test contract on <body>: data-cograsp-watch-connected="true",
/// data-cograsp-watch-agents="<agents seen>", data-cograsp-watch-results="<results>".

namespace cograsp {

inline constexpr const char kWatchPage[] = R"cograsp_page(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>cograsp-watch</title>
<link rel="icon" href="data:,">
<style>
body { font: 13px/1.4 system-ui, sans-serif; margin: 14px; color: #222; }
table { border-collapse: collapse; margin: 4px 0 10px; }
td, th { border: 1px solid #ccc; padding: 2px 8px; text-align: left; }
th { background: #eee; }
.state-executed { background: #dff3df; } .state-failed, .state-lost { background: #f8d8d8; }
.state-preplanning, .state-postplanning { background: #fff3c4; }
#log { font: 11px monospace; max-height: 220px; overflow-y: auto; background: #fafafa; border: 1px solid #ddd; padding: 4px; }
canvas { border: 1px solid #ccc; }
.ok { color: #176c17; } .aborted { color: #a00; }
</style></head>
<body data-cograsp-watch-connected="false" data-cograsp-watch-agents="0" data-cograsp-watch-results="0">
<h1>cograsp-watch <span id="conn">(connecting)</span></h1>
<h2>Agents</h2>
<table id="agents"><tr><th>agent</th><th>hand</th><th>state</th><th>trial</th><th>hypotheses</th><th>executed</th><th>observed by</th></tr></table>
<h2>Hypotheses (palm positions, top view x–y)</h2>
<canvas id="plot" width="360" height="360"></canvas>
<h2>Results</h2>
<table id="results"><tr><th>trial</th><th>status</th><th>choices</th><th>GO</th><th>reason</th></tr></table>
<h2>Events</h2>
<div id="log"></div>
<script>
'use strict';
const colours = ['#2659e6', '#1fa64d', '#9933cc', '#e6b800', '#e64d80', '#00a3a3'];
const agents = new Map();  // id -> {hand, state, trial, hypotheses: [poses], executed, observedBy: Set}
const results = [];
function agent(id) {
  if (!agents.has(id)) agents.set(id, { hand: '', state: '', trial: '', poses: [], executed: null, observedBy: new Set(), colour: colours[agents.size % colours.length] });
  return agents.get(id);
}
function cell(text) { const td = document.createElement('td'); td.textContent = text; return td; }
function render() {
  const table = document.getElementById('agents');
  while (table.rows.length > 1) table.deleteRow(1);
  for (const [id, a] of agents) {
    const tr = table.insertRow();
    tr.className = 'state-' + a.state;
    tr.dataset.agent = id;
    const name = cell(id); name.style.color = a.colour; name.style.fontWeight = 'bold';
    tr.append(name, cell(a.hand), cell(a.state), cell(a.trial), cell(String(a.poses.length)),
      cell(a.executed ? '#' + a.executed.index : ''), cell([...a.observedBy].join(', ')));
  }
  const rt = document.getElementById('results');
  while (rt.rows.length > 1) rt.deleteRow(1);
  for (const r of results) {
    const tr = rt.insertRow();
    const status = cell(r.status); status.className = r.status;
    tr.append(cell(r.trial_id), status, cell(r.agent_ids.map((id, k) => id + ' #' + r.choices[k]).join(', ')),
      cell(r.agent_ids.map((id, k) => id + ' #' + r.go_choices[k]).join(', ')), cell(r.reason));
  }
  const b = document.body.dataset;
  b.cograspWatchAgents = String(agents.size);
  b.cograspWatchResults = String(results.length);
  plot();
}
function plot() {
  const c = document.getElementById('plot'), ctx = c.getContext('2d');
  ctx.clearRect(0, 0, c.width, c.height);
  let r = 1e-3;
  for (const a of agents.values()) for (const p of a.poses) r = Math.max(r, Math.abs(p[0]), Math.abs(p[1]));
  const s = (c.width / 2 - 10) / r, X = (x) => c.width / 2 + x * s, Y = (y) => c.height / 2 - y * s;
  ctx.strokeStyle = '#ddd'; ctx.beginPath(); ctx.moveTo(0, c.height / 2); ctx.lineTo(c.width, c.height / 2);
  ctx.moveTo(c.width / 2, 0); ctx.lineTo(c.width / 2, c.height); ctx.stroke();
  for (const a of agents.values()) {
    ctx.fillStyle = a.colour;
    for (const p of a.poses) { ctx.globalAlpha = 0.5; ctx.fillRect(X(p[0]) - 2, Y(p[1]) - 2, 4, 4); }
    ctx.globalAlpha = 1;
    if (a.executed) { ctx.beginPath(); ctx.arc(X(a.executed.pose[0]), Y(a.executed.pose[1]), 7, 0, 7); ctx.strokeStyle = a.colour; ctx.lineWidth = 2; ctx.stroke(); }
  }
}
function logLine(e) {
  const div = document.getElementById('log');
  const line = document.createElement('div');
  const what = e.type === 'hypotheses' ? e.count + ' hypotheses' : e.type === 'status' ? e.state
    : e.type === 'executed' ? 'executed #' + e.index : e.type === 'observation' ? e.recipient + ' observed ' + e.observed
    : e.type === 'result' ? e.status + (e.reason ? ': ' + e.reason : '') : '';
  line.textContent = e.t.toFixed(3) + ' s  ' + e.type + '  ' + (e.agent_id || '') + ' ' + (e.trial_id || '') + '  ' + what;
  div.append(line);
  div.scrollTop = div.scrollHeight;
}
function handle(e) {
  if (e.type === 'status') { const a = agent(e.agent_id); a.hand = e.hand; a.state = e.state; if (e.trial_id) a.trial = e.trial_id; }
  else if (e.type === 'lost') { agent(e.agent_id).state = 'lost'; }
  else if (e.type === 'trial') { for (const a of agents.values()) { a.poses = []; a.executed = null; a.observedBy.clear(); } }
  else if (e.type === 'hypotheses') { const a = agent(e.agent_id); a.poses = e.poses; a.trial = e.trial_id; }
  else if (e.type === 'executed') { agent(e.agent_id).executed = { index: e.index, pose: e.pose }; }
  else if (e.type === 'observation') { agent(e.observed).observedBy.add(e.recipient); }
  else if (e.type === 'result') { results.push(e); }
  logLine(e);
  render();
}
const source = new EventSource('/events');
source.onopen = () => { document.getElementById('conn').textContent = '(live)'; document.body.dataset.cograspWatchConnected = 'true'; };
source.onerror = () => { document.getElementById('conn').textContent = '(disconnected, retrying)'; };
source.onmessage = (m) => handle(JSON.parse(m.data));
</script>
</body></html>
)cograsp_page";

}  // namespace cograsp
