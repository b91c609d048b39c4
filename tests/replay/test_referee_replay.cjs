// The referee's replay page (no browser):
//   node test_referee_replay.cjs TRIAL.yaml OUT
//   node test_referee_replay.cjs --alone TRIAL.yaml OUT
// Runs launch_scripts/run_trial.sh TRIAL over DDS into OUT and checks that the
// referee wrote OUT/<trial>/replay.html beside result.json: run_trial.sh prints
// its path; the page is self-contained (no http(s) src or href); its embedded
// scene JSON has result.json's agents, hypothesis counts, choices, GO tuple and
// the referee's timeline (every agent last seen EXECUTED, with latencies).
// --alone: runs only the referee (COGRASP_REFEREE), on a domain of its own, so
// that the trial ends aborted in discovery; its page has the abort's record,
// both agents, no hypotheses, no choice and no state seen.
// Environment: COGRASP_RUN_TRIAL (run_trial.sh), COGRASP_BUILD, COGRASP_REFEREE.
'use strict';
const fs = require('fs');
const path = require('path');
const { spawnSync } = require('child_process');

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok' : 'FAIL'} - ${what}`);
  if (!ok) failures += 1;
}

const alone = process.argv[2] === '--alone';
const [trial, out] = process.argv.slice(alone ? 3 : 2);
fs.rmSync(out, { recursive: true, force: true });
const run = alone
  ? spawnSync(process.env.COGRASP_REFEREE, ['--trial', trial, '--results', out,
    '--domain', process.env.COGRASP_DOMAIN],
  { encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] })
  : spawnSync('bash', [process.env.COGRASP_RUN_TRIAL, '--out', out, trial],
    { encoding: 'utf8', env: { ...process.env }, stdio: ['ignore', 'pipe', 'inherit'] });
process.stdout.write(run.stdout || '');
check(run.status === (alone ? 3 : 0), `exit code ${run.status}`);
const lines = fs.readFileSync(path.join(out, 'results.jsonl'), 'utf8').trim().split('\n');
const id = JSON.parse(lines[lines.length - 1]).trial;
const dir = path.join(out, id);
const record = JSON.parse(fs.readFileSync(path.join(dir, 'result.json'), 'utf8'));
const page = path.join(dir, 'replay.html');
check(fs.existsSync(page), `${page} exists`);
const printed = (run.stdout || '').split('\n').filter((l) => l.startsWith('replay: '));
if (!alone) {
  check(printed.length === 1 && path.resolve(printed[0].slice(8)) === path.resolve(page),
    `run_trial.sh prints the page's path: ${printed.join(' | ')}`);
}

const html = fs.readFileSync(page, 'utf8');
const remote = html.match(/(src|href)\s*=\s*["']?\s*(https?:)?\/\//gi) || [];
check(remote.length === 0, `no network src/href (${remote.length} found)`);
const m = html.match(/<script type="application\/json" id="cograsp-scene">([\s\S]*?)<\/script>/);
check(m !== null, 'the page embeds the scene JSON');
const scene = JSON.parse(m[1].replace(/<\\\//g, '</'));
check(scene.format === 'cograsp-replay/1', `scene format ${scene.format}`);
check(scene.record.trial === record.trial && scene.record.status === record.status &&
  scene.record.attempt === record.attempt, `scene record is result.json (${record.trial}, ${record.status})`);
check(scene.agents.length === record.agents.length,
  `${scene.agents.length} agents (result.json: ${record.agents.length})`);
check(scene.record.reason === record.reason, `scene reason "${scene.record.reason}"`);
if (alone) {
  check(record.status === 'aborted' && /did not appear/.test(record.reason), `aborted: ${record.reason}`);
  scene.agents.forEach((s, k) => {
    const t = scene.timeline.agents[k];
    check(s.hypotheses.length === 0 && s.choice === -1 && s.observations.length === 0,
      `agent ${s.id}: nothing drawn (${s.hypotheses.length} hypotheses, choice ${s.choice})`);
    check(t.state === null && t.hypotheses_s === null, `timeline: agent ${t.id} never heard`);
  });
  check(scene.go === null && scene.matrix === null, 'no GO, no heatmap');
}
if (!alone) record.agents.forEach((a, k) => {
  const s = scene.agents[k] || { hypotheses: [] };
  check(s.id === a.id, `agent ${k} is ${s.id} (result.json: ${a.id})`);
  check(s.hypotheses.length === a.hypotheses,
    `agent ${a.id}: ${s.hypotheses.length} hypotheses (result.json: ${a.hypotheses})`);
  check(s.choice === a.choice, `agent ${a.id}: choice ${s.choice} (result.json: ${a.choice})`);
  check(s.observations.length === k, `agent ${a.id} observed ${s.observations.length} earlier agents`);
  const t = (scene.timeline.agents || [])[k] || {};
  check(t.id === a.id && t.state === 'EXECUTED', `timeline: agent ${a.id} last seen ${t.state}`);
  check(typeof t.hypotheses_s === 'number' && typeof t.executed_s === 'number',
    `timeline: agent ${a.id} latencies ${t.hypotheses_s}, ${t.executed_s}`);
});
if (record.status === 'ok') {
  const go = record.agents.map((a) => record.go[a.id]);
  check(scene.go !== null && JSON.stringify(scene.go.tuple) === JSON.stringify(go),
    `GO tuple ${scene.go && JSON.stringify(scene.go.tuple)} (result.json: ${JSON.stringify(go)})`);
  if (record.agents.length === 2) {
    check(scene.matrix !== null && scene.matrix.rows === record.agents[0].hypotheses &&
      scene.matrix.cols === record.agents[1].hypotheses, 'heatmap of every pair of the true hands');
  }
}
if (failures > 0) {
  console.log(`${failures} check(s) failed`);
  process.exit(1);
}
console.log('all checks passed');
