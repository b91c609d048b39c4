// Browser test of a replay page written by cograsp-plan:
//   node test_replay_page.cjs DIR [--screenshot OUT.png]
// DIR holds replay.html and result.json. Checks: the page renders from file://
// with no console error and no network request; <body> carries the test contract
// with the numbers of result.json; clicking heatmap cells changes the selected
// pair; the screenshot of the 3-D view is not blank (pixel variance).
'use strict';
const fs = require('fs');
const path = require('path');
const { launch, openPage, check, main } = require('./browser.cjs');

main(async () => {
  const dir = process.argv[2];
  const shot = process.argv.indexOf('--screenshot') > 0 ? process.argv[process.argv.indexOf('--screenshot') + 1] : null;
  const record = JSON.parse(fs.readFileSync(path.join(dir, 'result.json'), 'utf8'));
  const expectedAgents = record.agents.length;
  const expectedGlyphs = record.agents.reduce((n, a) => n + a.hypotheses, 0);
  const chromium = await launch();
  try {
    const url = `file://${path.resolve(dir, 'replay.html')}`;
    const { page, problems } = await openPage(chromium.browser, url);
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForSelector('body[data-cograsp-ready="true"]', { timeout: 30000 });
    const attrs = await page.evaluate(() => ({ ...document.body.dataset }));
    check(attrs.cograspAgents === String(expectedAgents), `data-cograsp-agents = ${attrs.cograspAgents} (result.json: ${expectedAgents})`);
    check(attrs.cograspHypotheses === String(expectedGlyphs), `data-cograsp-hypotheses = ${attrs.cograspHypotheses} (result.json: ${expectedGlyphs})`);
    if (shot) {
      await page.screenshot({ path: shot });
      console.log(`wrote ${shot}`);
    }
    const toggles = await page.$$eval('#cg-side input[type=checkbox]', (b) => b.length);
    check(toggles >= 3 * expectedAgents, `${toggles} layer toggles for ${expectedAgents} agents`);
    const rows = await page.$$eval('#cg-agents tr', (r) => r.length - 1);
    check(rows === expectedAgents, `result table has ${rows} agent rows`);

    if (expectedAgents === 2 && record.status === 'ok') {
      const rect = await page.$eval('#cg-heatmap', (c) => {
        const r = c.getBoundingClientRect();
        return { x: r.left, y: r.top, w: r.width, h: r.height };
      });
      const cells = await page.evaluate(() => [window.cograspReplay.data.matrix.rows, window.cograspReplay.data.matrix.cols]);
      const clickCell = async (i, j) => {
        await page.mouse.click(rect.x + (j + 0.5) * rect.w / cells[1], rect.y + (i + 0.5) * rect.h / cells[0]);
        return page.evaluate(() => document.body.dataset.cograspSelected);
      };
      check((await page.evaluate(() => document.body.dataset.cograspSelected)) === undefined, 'no pair selected at first');
      const first = await clickCell(1, 2);
      check(first === '1,2', `clicking cell (1, 2) selects pair ${first}`);
      const second = await clickCell(cells[0] - 1, 0);
      check(second === `${cells[0] - 1},0`, `clicking cell (${cells[0] - 1}, 0) selects pair ${second}`);
      const shown = await page.evaluate(() => window.cograspReplay.groups.selected.children.length);
      check(shown >= 2, `the selected pair is drawn (${shown} objects)`);
      const info = await page.$eval('#cg-pair', (e) => e.textContent);
      check(info.includes(`#${cells[0] - 1}`) && info.includes('#0'), `pair info reads "${info}"`);
    }

    // The screenshot button's picture: luminance variance of the WebGL canvas.
    const stats = await page.evaluate(async () => {
      const url = window.cograspReplay.screenshot();
      const img = new Image();
      await new Promise((ok, fail) => { img.onload = ok; img.onerror = fail; img.src = url; });
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      const d = ctx.getImageData(0, 0, c.width, c.height).data;
      let n = 0, sum = 0, sum2 = 0;
      const colours = new Set();
      for (let p = 0; p < d.length; p += 4 * 7) {
        const y = 0.299 * d[p] + 0.587 * d[p + 1] + 0.114 * d[p + 2];
        n += 1; sum += y; sum2 += y * y;
        colours.add((d[p] >> 4) << 8 | (d[p + 1] >> 4) << 4 | (d[p + 2] >> 4));
      }
      const mean = sum / n;
      return { width: c.width, height: c.height, variance: sum2 / n - mean * mean, colours: colours.size };
    });
    check(stats.width > 100 && stats.height > 100, `screenshot is ${stats.width} x ${stats.height}`);
    check(stats.variance > 50 && stats.colours > 8,
      `screenshot is not blank (luminance variance ${stats.variance.toFixed(1)}, ${stats.colours} colours)`);
    check(problems.length === 0, `no console error or network request${problems.length ? ': ' + problems.join('; ') : ''}`);
  } finally {
    await chromium.close();
  }
});
