// The web page's speed in Debian's headless Chromium (scripts/bench-web.sh runs this):
// load to first frame (median of RUNS fresh loads) and the frame time of the full UI beside
// Dear ImGui's demo window (bench/web_frame_bench.cpp), both at 1600x900, devicePixelRatio 1.
//   node tests/web/bench.mjs WEB_DIR [RUNS]
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const webDir = process.argv[2] ?? 'build-web';
const runs = Number(process.argv[3] ?? 5);
const work = mkdtempSync(path.join(tmpdir(), 'rotlab-web-bench-'));
const server = spawn('/usr/bin/python3', ['-u', '-m', 'http.server', '0', '--bind', '127.0.0.1'],
                     { cwd: webDir, stdio: ['ignore', 'pipe', 'ignore'] });
const port = await new Promise((resolve) => {
  let seen = '';
  server.stdout.on('data', (c) => { seen += c; const m = /port (\d+)/.exec(seen); if (m) resolve(m[1]); });
});
const browser = await puppeteer.launch({
  executablePath: '/usr/bin/chromium', headless: true, userDataDir: path.join(work, 'profile'),
  args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--no-first-run'],
});
try {
  const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  const firstFrames = [];
  for (let i = 0; i < runs; ++i) {
    // A fresh context each time: no HTTP cache, no compiled-code cache from the last load.
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    await page.setViewport({ width: 1600, height: 900, deviceScaleFactor: 1 });
    await page.goto(`http://127.0.0.1:${port}/index.html`);
    await page.waitForFunction(() => window.Module && Module.firstFrameMs !== undefined, { timeout: 60000 });
    firstFrames.push(await page.evaluate(() => Module.firstFrameMs));
    await context.close();
  }
  console.log(`load to first frame (navigation start → first frame drawn), median of ${runs}: ` +
              `${median(firstFrames).toFixed(0)} ms   (goal 2000 ms; all: ${firstFrames.map((t) => t.toFixed(0)).join(' ')})`);

  const page = await browser.newPage();
  await page.setViewport({ width: 1600, height: 900, deviceScaleFactor: 1 });
  await page.goto(`http://127.0.0.1:${port}/bench/rotlab_bench.html`);
  await page.waitForFunction(() => window.Module && Module.benchResult, { timeout: 180000, polling: 500 });
  const r = await page.evaluate(() => Module.benchResult);
  console.log(`frame ${r.width}x${r.height}, input to glFinish, median of ${r.frames}: full rotlab UI ` +
              `${r.full_ms.toFixed(2)} ms, Dear ImGui demo window ${r.demo_ms.toFixed(2)} ms, ` +
              `ratio ${(r.full_ms / r.demo_ms).toFixed(2)}x   (goal ≤ 2.5x)`);
  console.log(`  of which up to the last GL call (CPU: WASM + WebGL calls): full ${r.full_submit_ms.toFixed(2)} ms, ` +
              `demo ${r.demo_submit_ms.toFixed(2)} ms, ratio ${(r.full_submit_ms / r.demo_submit_ms).toFixed(2)}x`);
} finally {
  await browser.close();
  server.kill();
  rmSync(work, { recursive: true, force: true });
}
