// Browser test of cograsp-watch:
//   node test_watch.cjs TRIAL.yaml OUT
// Starts cograsp-watch on a fresh DDS domain (port chosen by the system), opens
// its page in chromium, runs launch_scripts/run_trial.sh TRIAL on that domain,
// and checks that the page shows both agents (with their hypotheses) and then
// the trial's result, the same as the referee's result.json. Environment:
// COGRASP_WATCH (the program), COGRASP_RUN_TRIAL (run_trial.sh), COGRASP_BUILD.
'use strict';
const fs = require('fs');
const path = require('path');
const { spawn } = require('child_process');
const { launch, openPage, check, main } = require('./browser.cjs');

// Resolves with the first line of @p child's stdout, or rejects after @p ms.
function firstLine(child, ms) {
  return new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`no output within ${ms} ms`)), ms);
    child.stdout.on('data', (d) => {
      text += d;
      if (text.includes('\n')) { clearTimeout(timer); resolve(text.split('\n')[0].trim()); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`exited with ${code}`)); });
  });
}

// Resolves with @p child's exit code, or rejects after @p ms.
function exitOf(child, ms) {
  return new Promise((resolve, reject) => {
    if (child.exitCode !== null) { resolve(child.exitCode); return; }
    const timer = setTimeout(() => reject(new Error(`still running after ${ms} ms`)), ms);
    child.on('exit', (code, signal) => { clearTimeout(timer); resolve(code === null ? signal : code); });
  });
}

main(async () => {
  const [trial, out] = process.argv.slice(2);
  const domain = process.env.COGRASP_DOMAIN;  // the test's own (tests/replay/CMakeLists.txt)
  fs.rmSync(out, { recursive: true, force: true });
  fs.mkdirSync(out, { recursive: true });
  const watch = spawn(process.env.COGRASP_WATCH, ['--domain', domain, '--port', '0'],
    { stdio: ['ignore', 'pipe', 'inherit'] });
  let run = null;
  const chromium = await launch();
  try {
    const url = await firstLine(watch, 30000);
    check(/^http:\/\/127\.0\.0\.1:\d+\/$/.test(url), `cograsp-watch serves ${url} (domain ${domain})`);
    const { page, problems } = await openPage(chromium.browser, url);
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForSelector('body[data-cograsp-watch-connected="true"]', { timeout: 30000 });
    check(true, 'the page is connected to the event stream');

    run = spawn('bash', [process.env.COGRASP_RUN_TRIAL, '--domain', domain, '--out', out, trial],
      { stdio: ['ignore', 'inherit', 'inherit'], env: { ...process.env } });
    await page.waitForSelector('body[data-cograsp-watch-agents="2"]', { timeout: 60000 });
    const ids = await page.$$eval('#agents tr[data-agent]', (rows) => rows.map((r) => r.dataset.agent));
    check(ids.length === 2, `the page shows both agents: ${ids.join(', ')}`);
    await page.waitForFunction(() => Number(document.body.dataset.cograspWatchResults) >= 1, { timeout: 240000 });
    const code = await exitOf(run, 60000);
    check(code === 0, `run_trial.sh exit code ${code}`);
    const trialId = fs.readdirSync(out).find((d) => fs.existsSync(path.join(out, d, 'result.json')));
    const record = JSON.parse(fs.readFileSync(path.join(out, trialId, 'result.json'), 'utf8'));
    const row = await page.$eval('#results tr:nth-child(2)', (tr) => [...tr.cells].map((c) => c.textContent));
    check(row[0] === record.trial && row[1] === record.status, `result row "${row.slice(0, 2).join(' ')}" matches result.json`);
    const choices = record.agents.map((a) => `${a.id} #${a.choice}`).join(', ');
    check(row[2] === choices, `choices "${row[2]}" match result.json (${choices})`);
    const counts = await page.$$eval('#agents tr[data-agent]', (rows) => rows.map((r) => [r.dataset.agent, r.cells[4].textContent]));
    for (const [id, n] of counts) {
      const a = record.agents.find((x) => x.id === id);
      check(a && String(a.hypotheses) === n, `${id}: ${n} hypotheses arrived (result.json: ${a ? a.hypotheses : '?'})`);
    }
    check(problems.length === 0, `no console error or foreign request${problems.length ? ': ' + problems.join('; ') : ''}`);
  } finally {
    if (run && run.exitCode === null) { run.kill('SIGTERM'); await exitOf(run, 20000).catch(() => {}); }
    await chromium.close();
    watch.kill('SIGTERM');
    const code = await exitOf(watch, 20000);
    console.log(`cograsp-watch exit ${code}`);
  }
}, 380);
