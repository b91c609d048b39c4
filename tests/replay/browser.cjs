// Shared by the browser tests: Debian's chromium, headless and offline, driven by
// puppeteer-core from the build's npm tree (COGRASP_VIEWER_MODULES), with a fresh
// profile per run. puppeteer-core never downloads a browser.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { createRequire } = require('module');

function puppeteer() {
  const modules = process.env.COGRASP_VIEWER_MODULES;
  if (!modules) throw new Error('COGRASP_VIEWER_MODULES is not set (the build\'s viewer/node_modules)');
  return createRequire(path.join(modules, 'noop.js'))('puppeteer-core');
}

// Launches chromium; returns { browser, close } (close also removes the profile).
async function launch() {
  const executablePath = process.env.COGRASP_CHROMIUM || '/usr/bin/chromium';
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'cograsp-chromium-'));
  const browser = await puppeteer().launch({
    executablePath,
    headless: true,
    timeout: 60000,
    protocolTimeout: 400000,  // a waitForFunction is one protocol call: as long as the longest wait
    userDataDir: profile,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--disable-dev-shm-usage', '--use-gl=angle', '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader', '--window-size=1280,900'],
  });
  return {
    browser,
    async close() {
      await browser.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

// A page that records console errors, page errors and every network request
// that is not file: / data: / blob: (the replay page must fetch nothing).
async function openPage(browser, url) {
  const page = await browser.newPage();
  page.setDefaultTimeout(30000);
  await page.setViewport({ width: 1280, height: 900 });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!/^(file|data|blob):/.test(u) && !(url.startsWith('http://127.0.0.1') && u.startsWith(url.split('/').slice(0, 3).join('/')))) {
      problems.push(`network request: ${u}`);
    }
  });
  return { page, problems };
}

function check(condition, message) {
  if (!condition) throw new Error(message);
  console.log(`ok: ${message}`);
}

async function main(body, seconds = 150) {
  const timer = setTimeout(() => { console.error(`FAIL: time-out after ${seconds} s`); process.exit(1); }, seconds * 1000);
  try {
    await body();
    clearTimeout(timer);
    console.log('PASS');
  } catch (e) {
    console.error(`FAIL: ${e.stack || e}${e.cause ? `\ncaused by: ${e.cause.stack || e.cause}` : ''}`);
    process.exit(1);
  }
}

module.exports = { launch, openPage, check, main };
