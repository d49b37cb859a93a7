// The web page (build-web/, scripts/build-web.sh) in Debian's headless Chromium, driven by
// puppeteer-core: it loads clean and draws, matches `rotlab capture` of the same state, a real
// mouse drag gives what `rotlab calc arcball` gives, the keys work, a bad link says so, a
// finger drags and pinches on a phone and a tablet (Chromium's touch emulation), #pane=
// shows one pane alone, and a key file opened from the Demos menu or dropped on the canvas
// loads as `--keys` loads it, with the command line's messages.
//   ROTLAB_WEB_DIR=build-web ROTLAB_BIN=build/rotlab node --test tests/web/page.test.mjs
// (tests/web/run.sh sets these up.)
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const webDir = process.env.ROTLAB_WEB_DIR ?? 'build-web';
const rotlab = process.env.ROTLAB_BIN ?? 'build/rotlab';
const here = path.dirname(new URL(import.meta.url).pathname);
const demoStateText = readFileSync(path.join(here, 'demo-state.json'), 'utf8');
const work = mkdtempSync(path.join(tmpdir(), 'rotlab-web-test-'));

let server;
let baseUrl;
let browser;

before(async () => {
  // python3 -m http.server on a free port (0: the OS picks; it prints the one it got).
  server = spawn('/usr/bin/python3', ['-u', '-m', 'http.server', '0', '--bind', '127.0.0.1'],
                 { cwd: webDir, stdio: ['ignore', 'pipe', 'pipe'] });
  const port = await new Promise((resolve, reject) => {
    let seen = '';
    const timer = setTimeout(() => reject(new Error(`http.server did not start: ${seen}`)), 10000);
    server.stdout.on('data', (chunk) => {
      seen += chunk;
      const match = /port (\d+)/.exec(seen);
      if (match) { clearTimeout(timer); resolve(Number(match[1])); }
    });
    server.on('exit', (code) => reject(new Error(`http.server exited ${code}: ${seen}`)));
  });
  baseUrl = `http://127.0.0.1:${port}/index.html`;
  browser = await puppeteer.launch({
    executablePath: '/usr/bin/chromium',
    headless: true,
    userDataDir: path.join(work, 'profile'),
    args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           '--no-first-run'],
  });
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.kill();
  if (!process.env.ROTLAB_KEEP_WORK) rmSync(work, { recursive: true, force: true });  // kept for a look
});

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const stateHash = (jsonText) => '#state=' + encodeURIComponent(jsonText);

// A page at 1600x900 CSS px, devicePixelRatio 1, with its console errors collected.
async function openPage(hash = '') {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setViewport({ width: 1600, height: 900, deviceScaleFactor: 1 });
  const start = Date.now();
  await page.goto(baseUrl + hash);
  await page.waitForFunction(() => window.Module && Module.firstFrameMs !== undefined,
                             { timeout: 20000 });
  return { page, errors, loadMs: Date.now() - start };
}

// A page address's fragment `#name=value&…` as { name: decoded value }.
function linkParts(hash) {
  const parts = {};
  for (const part of hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    parts[part.slice(0, eq)] = decodeURIComponent(part.slice(eq + 1));
  }
  return parts;
}

// The state the page's address carries now.
async function hashState(page) {
  const hash = await page.evaluate(() => location.hash);
  assert.ok(hash.startsWith('#state='), `hash is ${hash.slice(0, 40)}`);
  return JSON.parse(linkParts(hash).state);
}

// Reads `read()` every 50 ms until `accept` of it is defined, and returns that; after 5 s
// fails with `failure(last read)`. The page answers within a frame or two, but a loaded
// machine can stall a frame.
async function poll(read, accept, failure) {
  const deadline = Date.now() + 5000;
  for (;;) {
    const value = await read();
    const accepted = accept(value);
    if (accepted !== undefined) return accepted;
    if (Date.now() > deadline) assert.fail(failure(value));
    await sleep(50);
  }
}

// Waits until the address carries a state for which `predicate` holds (the page writes it
// within 0.25 s plus a frame).
function waitForHashState(page, predicate, what) {
  return poll(() => page.evaluate(() => location.hash), (hash) => {
    if (!hash.startsWith('#state=')) return undefined;
    const state = JSON.parse(linkParts(hash).state);
    return predicate(state) ? state : undefined;
  }, (hash) => `the hash never showed ${what}: ${decodeURIComponent(hash)}`);
}

// Waits until the system clipboard holds text for which `predicate` holds (the page copies on
// the frame after the input, and the Clipboard API's write is asynchronous).
function waitForClipboard(page, predicate, what) {
  return poll(() => page.evaluate(() => navigator.clipboard.readText()),
              (text) => (predicate(text) ? text : undefined),
              (text) => `the clipboard never held ${what}: ${text.slice(0, 80)}`);
}

// Pixels of a PNG (ImageMagick's `convert` to raw RGB).
function rgbOf(pngPath) {
  return execFileSync('convert', [pngPath, '-alpha', 'off', '-depth', '8', 'rgb:-'],
                      { maxBuffer: 64 << 20 });
}

// The page's message box: its text, whether it shows, and its height (one line is < 40 px).
function pageMessage(page) {
  return page.$eval('#message', (box) => ({
    text: box.textContent, shown: getComputedStyle(box).display !== 'none',
    height: box.getBoundingClientRect().height }));
}

test('the page loads with no console errors and draws its first frame within 3 s', async () => {
  // Navigation start → first frame drawn (performance.now() at the end of the first
  // ui::Frame::run), from a fresh browser context (no HTTP or compiled-code cache). The best
  // of up to five loads: the machine is shared, and one load can lose the CPU to another
  // process (the first also starts Chromium's renderer and GPU processes).
  const firstFrames = [];
  for (let i = 0; i < 5; ++i) {
    const context = await browser.createBrowserContext();
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(e.message));
    await page.setViewport({ width: 1600, height: 900, deviceScaleFactor: 1 });
    await page.goto(baseUrl);
    await page.waitForFunction(() => window.Module && Module.firstFrameMs !== undefined, { timeout: 20000 });
    firstFrames.push(await page.evaluate(() => Module.firstFrameMs));
    if (i === 0) {
      await sleep(300);
      const shot = path.join(work, 'first.png');
      await page.screenshot({ path: shot });
      const rgb = rgbOf(shot);
      // Drawn: the background (28, 31, 36), the cube's faces and the text make far more than
      // a few distinct colours.
      const colours = new Set();
      for (let k = 0; k < rgb.length; k += 3 * 97) colours.add((rgb[k] << 16) | (rgb[k + 1] << 8) | rgb[k + 2]);
      assert.ok(colours.size > 50, `only ${colours.size} colours: the page did not draw`);
    }
    assert.deepEqual(errors, []);
    await context.close();
    if (firstFrames[i] < 3000) break;
  }
  console.log(`first frame at ${firstFrames.map((t) => t.toFixed(0)).join(', ')} ms after navigation start`);
  assert.ok(Math.min(...firstFrames) < 3000, `first frame at ${firstFrames} ms`);
});

test('at 1600x900, devicePixelRatio 1, the page shows the picture `rotlab capture` makes of the same state', async () => {
  const { page, errors } = await openPage(stateHash(demoStateText));
  await sleep(500);
  const webPng = path.join(work, 'web.png');
  await page.screenshot({ path: webPng });
  await page.close();
  const statePath = path.join(work, 'demo-state.json');
  writeFileSync(statePath, demoStateText);
  const capturePng = path.join(work, 'capture.png');
  execFileSync(rotlab, ['capture', '--size', '1600x900', '--state', statePath, '-o', capturePng],
               { env: { ...process.env, DISPLAY: '' } });
  assertSamePicture(webPng, capturePng);
  assert.deepEqual(errors, []);
});

// Where the page's "Copy link" button sits at 1600x900, font 18 (after "Reset eye" and
// "Frame all", in the inspector's State section), with 3 px to spare on each side.
const copyLinkButtonRect = [1440, 851, 88, 32];

// The page's screenshot and the capture's PNG show one picture. Tolerance: SwiftShader and
// llvmpipe rasterize triangle edges and line ends differently (which pixel centres a slanted
// edge covers) and round the lit faces' colours apart by a few levels, so a pixel counts as
// different only past 24 levels (of 255) in some channel, and those may be at most 0.07% of the
// picture (1008 pixels; measured: 330–371, all on the cube's and the lines' edges). The text
// comes from the same font atlas and the panels from the same layout, so a missing button (the
// inspector's "Frame all": ~2000 pixels), a moved line of numbers (~3000) or a shifted pane
// fails. The page's one extra
// widget, the inspector's "Copy link" button, is left out by its rectangle (the toolbar's Demos
// menu is in both: the page carries the demos too).
function assertSamePicture(webPng, capturePng) {
  const web = rgbOf(webPng);
  const native = rgbOf(capturePng);
  assert.equal(web.length, native.length);
  const inside = ([bx, by, bw, bh], x, y) => x >= bx && x < bx + bw && y >= by && y < by + bh;
  let different = 0;
  let largest = 0;
  for (let p = 0, i = 0; i < web.length; ++p, i += 3) {
    const x = p % 1600, y = Math.floor(p / 1600);
    if (inside(copyLinkButtonRect, x, y)) continue;
    const d = Math.max(Math.abs(web[i] - native[i]), Math.abs(web[i + 1] - native[i + 1]),
                       Math.abs(web[i + 2] - native[i + 2]));
    largest = Math.max(largest, d);
    if (d > 24) ++different;
  }
  const fraction = different / (1600 * 900);
  console.log(`pixels differing by > 24 levels: ${different} (${(100 * fraction).toFixed(3)}%), largest ${largest}`);
  assert.ok(fraction <= 0.0007, `${(100 * fraction).toFixed(3)}% of the pixels differ`);
}

test('#demo=NAME opens the demo: its state and card, the picture `rotlab capture --demo` makes', async () => {
  // hemisphere-crossing replays a drag: the page's replay (wasm) must land where the native one does.
  const name = 'hemisphere-crossing';
  const { page, errors } = await openPage('#demo=' + name);
  await sleep(500);
  const webPng = path.join(work, 'web-demo.png');
  await page.screenshot({ path: webPng });
  const message = await page.$eval('#message', (box) => getComputedStyle(box).display !== 'none');
  assert.ok(!message, 'no message for a good demo');
  // The demo replays its drag over several frames: wait for its end (last_drag in the link)
  // before stepping on, or the step can land while the replay still runs.
  const state = await waitForHashState(page, (s) => s.last_drag != null, 'the replayed drag');
  await sleep(300);
  // The page's Demos menu is the window's: → steps to the next demo in the menu's order.
  await page.keyboard.press('ArrowRight');
  await waitForHashState(page, (s) => s.drag_style === 'trackball', 'the next demo, arcball-trackball-loop');
  await page.close();
  const capturePng = path.join(work, 'capture-demo.png');
  const statePath = path.join(work, 'capture-demo.json');
  execFileSync(rotlab, ['capture', '--size', '1600x900', '--demo', name, '-o', capturePng,
                        '--state-out', statePath], { env: { ...process.env, DISPLAY: '' } });
  const native = JSON.parse(readFileSync(statePath, 'utf8'));
  const close = (a, b, what) => a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) < 1e-12, `${what}: ${a} vs ${b}`));
  close(state.keys[1].q, native.keys[1].q, 'key b');  // version 2: a list of keys
  close(state.last_drag.quat, native.last_drag.quat, 'last_drag');
  assert.equal(state.path, 'long');
  // The card is in the picture (the capture draws it): the two pictures agree.
  assertSamePicture(webPng, capturePng);
  assert.deepEqual(errors, []);
});

test('#demo= with a name the page does not know shows one line and the default state', async () => {
  const { page, errors } = await openPage('#demo=no-such-demo');
  const message = await page.$eval('#message', (box) => ({
    text: box.textContent, shown: getComputedStyle(box).display !== 'none',
    height: box.getBoundingClientRect().height }));
  assert.ok(message.shown, 'a message');
  assert.match(message.text, /unknown demo 'no-such-demo'/);
  assert.match(message.text, /default state/);
  assert.ok(!message.text.includes('\n') && message.height < 40, 'the message is one line');
  const state = await waitForHashState(page, () => true, 'a state');
  assert.equal(state.time, 0.5, 'the default state');
  assert.equal(state.keys[0].q.join(), '1,0,0,0');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a real mouse drag in the quaternion pane gives the last_drag and key that `rotlab calc arcball` and the capture replay give', async () => {
  const { page, errors } = await openPage(stateHash(demoStateText));
  await sleep(300);
  const circle = await page.evaluate(() => Module.ccall('rotlab_quat_pane_arcball_circle', 'string'));
  const [cx, cy, r] = circle.split(' ').map(Number);
  assert.ok(r > 20, `circle ${circle}`);
  const from = [Math.round(cx + 0.2 * r), Math.round(cy - 0.1 * r)];
  const to = [Math.round(cx + 0.55 * r), Math.round(cy + 0.3 * r)];
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(...to, { steps: 6 });
  await page.mouse.up();
  const state = await waitForHashState(page, (s) => s.last_drag, 'a last_drag');
  await page.close();

  const calc = JSON.parse(execFileSync(rotlab, ['calc', 'arcball', '--center', `${cx},${cy}`,
    '--radius', `${r}`, '--from', from.join(','), '--to', to.join(','), '--json'], { encoding: 'utf8' }));
  const close = (a, b, what) => {
    assert.equal(a.length, b.length, what);
    a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) < 1e-9, `${what}: ${a} vs ${b}`));
  };
  close(state.last_drag.v0, calc.v0, 'v0');
  close(state.last_drag.v1, calc.v1, 'v1');
  close(state.last_drag.quat, calc.quat, 'quat');

  // The key the drag moved: the capture host replaying the same pixels from the same state.
  const statePath = path.join(work, 'drag-state.json');
  writeFileSync(statePath, demoStateText);
  const inputPath = path.join(work, 'drag.input');
  writeFileSync(inputPath, `0 left press ${from[0]} ${from[1]}\n1 left move ${to[0]} ${to[1]}\n` +
                           `2 left release ${to[0]} ${to[1]}\n`);
  const outPath = path.join(work, 'drag-out.json');
  execFileSync(rotlab, ['capture', '--size', '1600x900', '--state', statePath, '--input', inputPath,
    '--frames', '3', '--state-out', outPath, '-o', path.join(work, 'drag.png')],
    { env: { ...process.env, DISPLAY: '' } });
  const replay = JSON.parse(readFileSync(outPath, 'utf8'));
  close(state.keys[1].q, replay.keys[1].q, 'key b');
  close(state.keys[0].q, replay.keys[0].q, 'key a');
  close(state.last_drag.quat, replay.last_drag.quat, 'replayed last_drag');
  assert.deepEqual(errors, []);
});

test('keys I, A, P and Space do what they do in the window', async () => {
  const { page, errors } = await openPage(stateHash(demoStateText));
  await sleep(300);
  // I hides the inspector: its column (right of the panes) turns into the quaternion pane.
  const inspectorColumn = async () => {
    const shot = path.join(work, 'keys.png');
    await page.screenshot({ path: shot, clip: { x: 1250, y: 80, width: 340, height: 120 } });
    return rgbOf(shot);
  };
  const shown = await inspectorColumn();
  await page.keyboard.press('i');
  await sleep(300);
  const hidden = await inspectorColumn();
  let changed = 0;
  for (let i = 0; i < shown.length; i += 3) if (shown[i] !== hidden[i] || shown[i + 2] !== hidden[i + 2]) ++changed;
  assert.ok(changed > shown.length / 3 / 20, `I changed only ${changed} pixels of the inspector`);

  await page.keyboard.press('a');
  await waitForHashState(page, (s) => s.target === 'key' && s.selected === 0, 'target a');
  await page.keyboard.press('p');
  await waitForHashState(page, (s) => s.path === 'long', 'path long');
  const before = (await hashState(page)).time;
  await page.keyboard.press(' ');
  const playing = await waitForHashState(page, (s) => s.time !== before, 'α moving');
  await page.keyboard.press(' ');
  await sleep(600);
  const paused = (await hashState(page)).time;
  await sleep(600);
  assert.equal((await hashState(page)).time, paused, 'α still moves after the second Space');
  assert.notEqual(playing.time, before);
  // Esc and Ctrl+Q: nothing harmful; the page still runs and answers keys.
  await page.keyboard.press('Escape');
  await page.keyboard.down('Control');
  await page.keyboard.press('q');
  await page.keyboard.up('Control');
  await page.keyboard.press('a');  // (already a) then b: the page still reads keys
  await page.keyboard.press('b');
  await waitForHashState(page, (s) => s.target === 'key' && s.selected === 1, 'target b after Esc and Ctrl+Q');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a key pressed and released between two animation frames still acts, Ctrl+C too', async () => {
  // The browser can deliver a key's press and release before the next animation frame (a
  // fast typist, a loaded machine); here the page's loop is paused to make that certain.
  const { page, errors } = await openPage(stateHash(demoStateText));
  await sleep(300);
  const before = await hashState(page);
  await page.evaluate(() => Module.pauseMainLoop());
  await page.keyboard.press('p');
  await page.evaluate(() => Module.resumeMainLoop());
  await waitForHashState(page, (s) => s.path !== before.path, `the path toggled from ${before.path}`);
  await page.evaluate(() => Module.pauseMainLoop());
  await page.keyboard.down('Control');
  await page.keyboard.press('c');
  await page.keyboard.up('Control');
  await page.evaluate(() => Module.resumeMainLoop());
  // The frame's copy lands in the page-side clipboard at once (the system's is asynchronous).
  await page.waitForFunction(() => (Module.clipboardText || '').startsWith('{'), { timeout: 5000 });
  assert.equal(JSON.parse(await page.evaluate(() => Module.clipboardText)).path,
               before.path === 'long' ? 'short' : 'long');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a bad or truncated link starts from the default state and says what was wrong in one line', async () => {
  const truncated = stateHash(demoStateText).slice(0, 60);  // cut inside a %-escape or the JSON
  for (const [hash, expected] of [[truncated, /link's state/],
                                  [stateHash('{"version": 1, "alpha": "half"}'), /alpha/],
                                  [stateHash('{"version": 1, "keys": {"a": {"q": [0, 0, 0, 0]}}}'), /keys\.a\.q/],
                                  ['#nonsense', /#state=/]]) {
    const { page, errors } = await openPage(hash);
    const message = await pageMessage(page);
    assert.ok(message.shown, `no message for ${hash}`);
    assert.match(message.text, expected);
    assert.match(message.text, /default state/);
    assert.ok(!message.text.includes('\n') && message.height < 40, 'the message is one line');
    const state = await waitForHashState(page, () => true, 'a state');
    assert.equal(state.time, 0.5, 'the default state');
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('the canvas follows the window size and devicePixelRatio (crisp on HiDPI)', async () => {
  const page = await browser.newPage();
  await page.setViewport({ width: 1000, height: 600, deviceScaleFactor: 2 });
  await page.goto(baseUrl);
  await page.waitForFunction(() => window.Module && Module.firstFrameMs !== undefined, { timeout: 20000 });
  const size = () => page.evaluate(() => [Module.canvas.width, Module.canvas.height]);
  await page.waitForFunction(() => Module.canvas.width === 2000, { timeout: 5000 });
  assert.deepEqual(await size(), [2000, 1200]);
  // The font is in logical (CSS) pixels: a fresh start is 18 at any ratio, its glyphs
  // rasterized at 36 device pixels.
  assert.equal((await waitForHashState(page, () => true, 'a state')).font_size, 18);
  await page.setViewport({ width: 1200, height: 700, deviceScaleFactor: 2 });
  await page.waitForFunction(() => Module.canvas.width === 2400, { timeout: 5000 });
  assert.deepEqual(await size(), [2400, 1400]);
  await page.close();
});

test('"Copy link" puts the address that carries the state on the clipboard, Ctrl+C the JSON', async () => {
  const { page, errors } = await openPage(stateHash(demoStateText));
  await browser.defaultBrowserContext().overridePermissions(new URL(baseUrl).origin,
                                                            ['clipboard-read', 'clipboard-write']);
  await sleep(300);
  await page.keyboard.press('a');  // a change the link must carry at once
  const [bx, by, bw, bh] = copyLinkButtonRect;
  await page.mouse.click(bx + bw / 2, by + bh / 2);
  const copied = await waitForClipboard(page, (text) => text.startsWith(baseUrl + '#state='),
                                        'the page\'s link');
  const state = JSON.parse(decodeURIComponent(copied.slice(copied.indexOf('#state=') + 7)));
  assert.equal(state.target, 'key');
  assert.equal(state.selected, 0);
  assert.equal(state.time, 0.3);
  // Ctrl+C puts the state's JSON itself on the system clipboard, as in the window.
  await page.keyboard.down('Control');
  await page.keyboard.press('c');
  await page.keyboard.up('Control');
  const json = JSON.parse(await waitForClipboard(page, (text) => text.startsWith('{'),
                                                 'the state\'s JSON'));
  assert.equal(json.target, 'key');
  assert.equal(json.selected, 0);
  assert.equal(json.version, 3);
  assert.deepEqual(errors, []);
  await page.close();
});

// The arcball circle of the quaternion pane, in CSS pixels ([] when the pane is not shown).
async function quatCircle(page) {
  const text = await page.evaluate(() => Module.ccall('rotlab_quat_pane_arcball_circle', 'string'));
  return text ? text.split(' ').map(Number) : [];
}

// A rectangle of the page's layout in CSS pixels, [x, y, w, h]: 'tabs', 'toolbar', or a
// pane's 3D view 'matrix', 'euler', 'quat'.
async function layoutRect(page, which) {
  return (await page.evaluate((name) => Module.ccall('rotlab_layout_rect', 'string', ['string'], [name]), which))
    .split(' ').map(Number);
}

// `rotlab calc arcball` for a drag from `from` to `to` on the circle [cx, cy, r].
function calcArcball([cx, cy, r], from, to) {
  return JSON.parse(execFileSync(rotlab, ['calc', 'arcball', '--center', `${cx},${cy}`,
    '--radius', `${r}`, '--from', from.join(','), '--to', to.join(','), '--json'], { encoding: 'utf8' }));
}

function assertClose(a, b, what, tolerance = 1e-9) {
  assert.equal(a.length, b.length, what);
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) < tolerance, `${what}: ${a} vs ${b}`));
}

test('at devicePixelRatio 2 the page is laid out in CSS pixels and a mouse drag lands where `rotlab calc arcball` says', async () => {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setViewport({ width: 1000, height: 600, deviceScaleFactor: 2 });
  await page.goto(baseUrl + stateHash(demoStateText));
  await page.waitForFunction(() => window.Module && Module.firstFrameMs !== undefined, { timeout: 20000 });
  await sleep(300);
  const circle = await quatCircle(page);
  const [cx, cy, r] = circle;
  // The quaternion pane is the right-hand of three in a 1000 CSS px page (not of 2000).
  assert.ok(cx > 500 && cx < 1000 && r > 20, `circle ${circle}`);
  const from = [Math.round(cx - 0.3 * r), Math.round(cy + 0.2 * r)];
  const to = [Math.round(cx + 0.4 * r), Math.round(cy - 0.25 * r)];
  await page.mouse.move(...from);
  await page.mouse.down();
  await page.mouse.move(...to, { steps: 5 });
  await page.mouse.up();
  const state = await waitForHashState(page, (s) => s.last_drag, 'a last_drag');
  const calc = calcArcball(circle, from, to);
  assertClose(state.last_drag.v0, calc.v0, 'v0');
  assertClose(state.last_drag.v1, calc.v1, 'v1');
  assert.deepEqual(errors, []);
  await page.close();
});

// A phone and a tablet, as Chromium emulates them (touch events, no mouse).
const devices = [
  { name: 'phone', viewport: { width: 390, height: 844, deviceScaleFactor: 3, isMobile: true, hasTouch: true } },
  { name: 'tablet', viewport: { width: 1180, height: 820, deviceScaleFactor: 2, isMobile: true, hasTouch: true } },
];

// A page on `device`, its console errors and the mouse events that reach the window collected
// (a touch must make none: the browser's emulated mouse events would press a second time).
async function openDevicePage(device, hash) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setViewport(device.viewport);
  await page.goto(baseUrl + hash);
  await page.waitForFunction(() => window.Module && Module.firstFrameMs !== undefined, { timeout: 20000 });
  await page.evaluate(() => {
    window.mouseEventsSeen = 0;
    for (const type of ['mousedown', 'mouseup', 'click']) {
      window.addEventListener(type, () => { ++window.mouseEventsSeen; }, true);
    }
  });
  const cdp = await page.createCDPSession();
  // Touch points in CSS pixels, [x, y] each, id = the index; [] lifts every finger.
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', {
    type, touchPoints: points.map(([x, y], id) => ({ x, y, id, radiusX: 1, radiusY: 1, force: 1 })) });
  await sleep(300);
  return { page, errors, touch };
}

// One finger from `from` to `to` in `steps` moves, a frame or so apart.
async function fingerDrag(touch, from, to, steps = 6) {
  await touch('touchStart', [from]);
  await sleep(60);
  for (let i = 1; i <= steps; ++i) {
    const t = i / steps;
    await touch('touchMove', [[from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1])]]);
    await sleep(20);
  }
  await touch('touchEnd', []);
}

for (const device of devices) {
  const { width, height, deviceScaleFactor } = device.viewport;
  const size = `${width}x${height}@${deviceScaleFactor}`;

  test(`${device.name} ${size}: a one-finger drag in the quaternion pane turns the key as the mouse would, and the page does not scroll`, async () => {
    const { page, errors, touch } = await openDevicePage(device, stateHash(demoStateText));
    const circle = await quatCircle(page);
    const [cx, cy, r] = circle;
    assert.ok(r > 20 && cx > 0 && cx < width, `circle ${circle}`);
    await page.screenshot({ path: path.join(work, `${device.name}-before.png`) });
    const from = [Math.round(cx + 0.2 * r), Math.round(cy - 0.1 * r)];
    const to = [Math.round(cx + 0.55 * r), Math.round(cy + 0.3 * r)];
    await touch('touchStart', [from]);
    await sleep(60);
    for (let i = 1; i <= 6; ++i) {
      const t = i / 6;
      await touch('touchMove', [[Math.round(from[0] + t * (to[0] - from[0])), Math.round(from[1] + t * (to[1] - from[1]))]]);
      await sleep(20);
    }
    await page.screenshot({ path: path.join(work, `${device.name}-dragging.png`) });
    await touch('touchEnd', []);
    const state = await waitForHashState(page, (s) => s.last_drag, 'a last_drag');
    const calc = calcArcball(circle, from, to);
    assertClose(state.last_drag.v0, calc.v0, 'v0');
    assertClose(state.last_drag.v1, calc.v1, 'v1');
    assertClose(state.last_drag.quat, calc.quat, 'quat');
    assert.ok(Math.abs(state.keys[1].q[0] - 0.5) > 1e-3, `key b did not turn: ${state.keys[1].q}`);
    await page.screenshot({ path: path.join(work, `${device.name}-after.png`) });
    assert.deepEqual(await page.evaluate(() => [window.scrollX, window.scrollY, window.visualViewport.scale]),
                     [0, 0, 1], 'the page scrolled or zoomed');
    assert.equal(await page.evaluate(() => window.mouseEventsSeen), 0, 'a touch made mouse events');
    assert.deepEqual(errors, []);
    await page.close();
  });

  test(`${device.name} ${size}: a two-finger pinch zooms the eye and turns nothing`, async () => {
    const { page, errors, touch } = await openDevicePage(device, stateHash(demoStateText));
    const [cx, cy, r] = await quatCircle(page);
    const before = await waitForHashState(page, () => true, 'a state');
    const distance = (s) => Math.hypot(...s.eye.t);
    // The first finger lands a few frames before the second (its press is applied, then undone).
    const spread = Math.min(0.4 * r, 60);
    await touch('touchStart', [[cx - spread / 2, cy]]);
    await sleep(80);
    await touch('touchStart', [[cx - spread / 2, cy], [cx + spread / 2, cy]]);
    await sleep(60);
    for (let i = 1; i <= 8; ++i) {  // twice as far apart
      const half = spread / 2 * (1 + i / 8);
      await touch('touchMove', [[cx - half, cy], [cx + half, cy]]);
      await sleep(20);
    }
    await touch('touchEnd', []);
    // The wheel's zoom: the picture grew with the fingers, so the eye ends half as far. The
    // link follows a settled state, so on a loaded machine it may show the pinch half done
    // first: wait for the end.
    const halved = (s) => Math.abs(distance(s) / distance(before) - 0.5) < 1e-6;
    const after = await waitForHashState(page, halved, 'the eye at half its distance');
    assert.ok(halved(after), `eye distance ${distance(before)} → ${distance(after)}`);
    assertClose(after.keys[1].q, before.keys[1].q, 'key b (a pinch turns nothing)');
    assert.equal(await page.evaluate(() => window.mouseEventsSeen), 0, 'a touch made mouse events');
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('phone: a double tap in the pane frames the keys as key F does, and turns nothing', async () => {
  const { page, errors, touch } = await openDevicePage(devices[0], stateHash(demoStateText));
  const before = await waitForHashState(page, () => true, 'a state');
  const [x, y, w, h] = await layoutRect(page, 'quat');
  const at = [x + 0.5 * w, y + 0.4 * h];
  for (let tap = 0; tap < 2; ++tap) {  // two taps 40 ms apart (a double tap: within 0.3 s)
    await touch('touchStart', [at]);
    await touch('touchEnd', []);
    await sleep(40);
  }
  const moved = (s) => s.eye.t.some((v, i) => v !== before.eye.t[i]);
  const tapped = await waitForHashState(page, moved, 'the eye moved');
  assert.deepEqual(tapped.eye.q, before.eye.q, 'the eye keeps its turn');
  assert.deepEqual(tapped.keys, before.keys, 'the keys stay');
  assert.equal(await page.evaluate(() => window.mouseEventsSeen), 0, 'a touch made mouse events');
  await page.close();
  // Key F on the same state frames the same eye.
  const keyed = await openDevicePage(devices[0], stateHash(demoStateText));
  await keyed.page.keyboard.press('f');
  const framed = await waitForHashState(keyed.page, moved, 'the eye framed by F');
  assertClose(tapped.eye.t, framed.eye.t, 'the eye a double tap and F give');
  assert.deepEqual(errors, []);
  assert.deepEqual(keyed.errors, []);
  await keyed.page.close();
});

test('phone: the tab strip takes a tap on a tab and a swipe to the next one', async () => {
  const { page, errors, touch } = await openDevicePage(devices[0], stateHash(demoStateText));
  const [x, y, w, h] = await layoutRect(page, 'tabs');
  assert.ok(h > 0 && w > 300, `tabs ${x} ${y} ${w} ${h}`);
  assert.ok((await quatCircle(page)).length === 3, 'the quaternion pane first');
  // A tap on the second tab (Euler): the quaternion pane goes.
  await touch('touchStart', [[x + w * 1.5 / 4, y + h / 2]]);
  await touch('touchEnd', []);
  await poll(() => quatCircle(page), (c) => (c.length === 0 ? true : undefined),
             (c) => `the Euler tab did not open: circle ${c}`);
  await page.screenshot({ path: path.join(work, 'phone-euler-tab.png') });
  // A swipe leftwards on the strip: the next tab, the quaternion pane; again: S³.
  await fingerDrag(touch, [x + 0.8 * w, y + h / 2], [x + 0.3 * w, y + h / 2]);
  await poll(() => quatCircle(page), (c) => (c.length === 3 ? true : undefined),
             () => 'the swipe did not open the quaternion tab');
  await fingerDrag(touch, [x + 0.8 * w, y + h / 2], [x + 0.3 * w, y + h / 2]);
  await waitForHashState(page, (s) => s.s3_view === true, 'the S³ tab');
  await page.screenshot({ path: path.join(work, 'phone-s3-tab.png') });
  assert.equal(await page.evaluate(() => window.mouseEventsSeen), 0, 'a touch made mouse events');
  assert.deepEqual(errors, []);
  await page.close();
});

test('#pane=quat alone shows the quaternion pane filling the page, live, and the link keeps pane=quat', async () => {
  const { page, errors } = await openPage('#pane=quat');
  await sleep(300);
  await page.screenshot({ path: path.join(work, 'pane-quat.png') });
  const message = await page.$eval('#message', (box) => getComputedStyle(box).display !== 'none');
  assert.ok(!message, 'no message for #pane=quat');
  // Alone: the quaternion pane's 3D view from the page's left edge, over half its width and
  // most of its height (its numbers beside it), no other pane, no tabs; its circle centred in it.
  const [x, y, w, h] = await layoutRect(page, 'quat');
  assert.ok(x === 0 && w > 800 && h > 0.8 * 900, `the quaternion pane is ${[x, y, w, h]}`);
  assert.deepEqual(await layoutRect(page, 'matrix'), [0, 0, 0, 0]);
  assert.deepEqual(await layoutRect(page, 'euler'), [0, 0, 0, 0]);
  assert.equal((await layoutRect(page, 'tabs'))[3], 0, 'no tab strip with pane=');
  const [cx, cy, r] = await quatCircle(page);
  assert.ok(Math.abs(cx - (x + w / 2)) <= 1 && r > 150, `the circle ${cx}, ${r}`);
  let hash = await poll(() => page.evaluate(() => location.hash),
                        (h) => (h.startsWith('#state=') ? h : undefined), (h) => `hash ${h}`);
  assert.equal(linkParts(hash).pane, 'quat');
  // Live: a mouse drag turns the key, and the link written back keeps pane=quat.
  await page.mouse.move(cx + 0.2 * r, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 0.5 * r, cy + 0.3 * r, { steps: 4 });
  await page.mouse.up();
  const state = await waitForHashState(page, (s) => s.last_drag, 'a last_drag');
  hash = await page.evaluate(() => location.hash);
  assert.equal(linkParts(hash).pane, 'quat');
  assert.ok(state.keys[1].q.join() !== '1,0,0,0');
  assert.deepEqual(errors, []);
  await page.close();
  // On the phone: the S³ view alone, across the width, no tabs.
  const phone = await openDevicePage(devices[0], '#pane=s3');
  await phone.page.screenshot({ path: path.join(work, 'phone-pane-s3.png') });
  const quat = await layoutRect(phone.page, 'quat');
  assert.ok(quat[0] === 0 && quat[2] === 390, `the pane is ${quat}`);
  assert.equal((await layoutRect(phone.page, 'tabs'))[3], 0, 'no tab strip with pane=');
  hash = await poll(() => phone.page.evaluate(() => location.hash),
                    (h) => (h.startsWith('#state=') ? h : undefined), (h) => `hash ${h}`);
  assert.equal(linkParts(hash).pane, 's3');
  assert.equal(JSON.parse(linkParts(hash).state).s3_view, true);
  assert.deepEqual(phone.errors, []);
  await phone.page.close();
});

test('#pane= with an unknown pane or an unknown part says so in one line', async () => {
  for (const [hash, expected] of [['#pane=side', /pane= is 'side', expected matrix, euler, quat or s3/],
                                  ['#pane=quat&zoom=2', /'zoom=2'/]]) {
    const { page, errors } = await openPage(hash);
    const message = await pageMessage(page);
    assert.ok(message.shown, `no message for ${hash}`);
    assert.match(message.text, expected);
    assert.ok(message.height < 40, 'the message is one line');
    const link = await poll(() => page.evaluate(() => location.hash),
                            (h) => (h.startsWith('#state=') ? h : undefined), (h) => `hash ${h}`);
    assert.equal(linkParts(link).pane, undefined, 'no pane= after a bad link');
    assert.deepEqual(errors, []);
    await page.close();
  }
});

// A recording in TUM's layout (200 poses at uneven times), the docs' picture's.
const recordingPath = path.join(here, '..', '..', 'docs', 'recorded-trajectory.tum.txt');

// Where the toolbar's "Demos ▾" button sits at 1600x900, font 18 (the second toolbar row's
// last group), and its menu's first item, the page's "Open keys…".
const demosButton = [965, 55];
const openKeysItem = [1060, 75];

// What `rotlab capture --keys NAME` says of the key file `file`, run in its folder (so the
// messages name it as the page does): its exit status and stderr lines without "rotlab: ".
function cliKeyMessages(file) {
  const run = spawnSync(rotlab, ['capture', '--keys', path.basename(file), '--size', '160x90',
                                 '-o', path.join(work, 'keys-cli.png')],
                        { cwd: path.dirname(file), env: { ...process.env, DISPLAY: '' }, encoding: 'utf8' });
  return { status: run.status, lines: run.stderr.split('\n').filter((l) => l).map((l) => l.replace(/^rotlab: /, '')) };
}

// The keys and key_times `rotlab capture --keys FILE --state-out` loads.
function cliKeysState(file) {
  const out = path.join(work, 'keys-cli.json');
  execFileSync(rotlab, ['capture', '--keys', file, '--size', '160x90', '-o', path.join(work, 'keys-cli.png'),
                        '--state-out', out], { env: { ...process.env, DISPLAY: '' } });
  return JSON.parse(readFileSync(out, 'utf8'));
}

function assertSameKeys(state, native) {
  assert.equal(state.keys.length, native.keys.length);
  state.keys.forEach((key, k) => {
    assertClose(key.q, native.keys[k].q, `key ${k} q`, 1e-12);
    assertClose(key.t, native.keys[k].t, `key ${k} t`, 1e-12);
  });
  assertClose(state.key_times, native.key_times, 'key_times', 1e-9);
}

test('"Open keys…" in the Demos menu picks a key file: a TUM recording loads its keys at their times, as --keys loads it', async () => {
  const { page, errors } = await openPage();
  await sleep(300);
  await page.mouse.click(...demosButton);
  await sleep(300);
  const [chooser] = await Promise.all([page.waitForFileChooser({ timeout: 5000 }), page.mouse.click(...openKeysItem)]);
  await chooser.accept([recordingPath]);
  const state = await waitForHashState(page, (s) => s.keys.length === 200, 'the recording\'s 200 keys');
  assertSameKeys(state, cliKeysState(recordingPath));
  assert.ok(state.key_times[199] > 9 && state.key_times[199] < 11, `the times in seconds: ${state.key_times[199]}`);
  assert.ok(!(await pageMessage(page)).shown, 'a good file says nothing');
  await sleep(300);
  const shot = path.join(work, 'web-keys.png');
  await page.screenshot({ path: shot });
  console.log(`the page after opening ${path.basename(recordingPath)}: ${shot}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a key file dropped on the canvas loads as "Open keys…" loads it', async () => {
  const { page, errors } = await openPage('#demo=short-way');
  await sleep(300);
  const text = readFileSync(recordingPath, 'utf8');
  await page.evaluate((contents) => {
    const files = new DataTransfer();
    files.items.add(new File([contents], 'recorded-trajectory.tum.txt', { type: 'text/plain' }));
    const canvas = document.getElementById('canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: files, bubbles: true, cancelable: true }));
    }
  }, text);
  const state = await waitForHashState(page, (s) => s.keys.length === 200, 'the dropped recording\'s keys');
  assertSameKeys(state, cliKeysState(recordingPath));
  assert.deepEqual(errors, []);
  await page.close();
});

test('a recording too long for an address leaves the address without a state and says so once', async () => {
  // 12,000 TUM poses (about 1.6 MiB as a link): the page opens them, its address holds none.
  const rows = ['# timestamp tx ty tz qx qy qz qw'];
  for (let k = 0; k < 12000; ++k) {
    const a = 0.001 * k;
    rows.push(`${(100 + 0.03 * k).toFixed(4)} ${Math.cos(a).toFixed(4)} 0.1000 ${Math.sin(a).toFixed(4)} 0 ${Math.sin(a / 2).toFixed(6)} 0 ${Math.cos(a / 2).toFixed(6)}`);
  }
  const file = path.join(work, 'long-recording.tum.txt');
  writeFileSync(file, rows.join('\n') + '\n');
  const { page, errors } = await openPage('#demo=short-way');
  await sleep(300);
  const input = await page.$('#keys-file');
  await input.uploadFile(file);
  const message = await poll(() => pageMessage(page), (m) => (m.shown && /address keeps no state/.test(m.text) ? m : undefined),
                             (m) => `no message about the address: ${m && m.text}`);
  assert.equal(message.text, 'the address keeps no state: 12000 keys make a link longer than 1 MiB (Ctrl+C copies the state)');
  const hash = await poll(() => page.evaluate(() => location.hash), (h) => (h === '' ? h : undefined),
                          (h) => `the address still holds ${String(h).slice(0, 40)}`);
  assert.equal(hash, '');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a bad key file shows the command line\'s one-line message and keeps the state; warnings show as the command line prints them', async () => {
  const bad = path.join(work, 'bad-keys.txt');
  writeFileSync(bad, '# timestamp tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 zero 1\n');
  const cli = cliKeyMessages(bad);
  assert.equal(cli.status, 2);
  assert.equal(cli.lines.length, 1, cli.lines.join('\n'));
  assert.match(cli.lines[0], /^bad-keys\.txt:3 /);
  const { page, errors } = await openPage(stateHash(demoStateText));
  // The state as the page writes it back into its address (version 3: keys as a list), once
  // its first settled frame has; the refused file must leave exactly that.
  const before = await waitForHashState(page, (s) => Array.isArray(s.keys), 'the page\'s own state in its address');
  const input = await page.$('#keys-file');
  await input.uploadFile(bad);
  const message = await poll(() => pageMessage(page), (m) => (m.shown ? m : undefined), () => 'no message for a bad file');
  assert.equal(message.text, cli.lines[0]);
  assert.ok(message.height < 40, 'the message is one line');
  await sleep(600);
  assert.deepEqual((await hashState(page)).keys, before.keys, 'a refused file changes nothing');

  // A repeated time: the row dropped, one warning, the rest loaded.
  const repeated = path.join(work, 'repeated-keys.txt');
  writeFileSync(repeated, '1.0 0 0 0 0 0 0 1\n1.5 0 0 0 0 0 0.28 0.96\n1.5 0 0 0 0 0 0.6 0.8\n2.0 0 0 0 0 0 0.6 0.8\n');
  const warned = cliKeyMessages(repeated);
  assert.equal(warned.status, 0);
  assert.equal(warned.lines.length, 1, warned.lines.join('\n'));
  assert.match(warned.lines[0], /^warning: repeated-keys\.txt:3: .*repeats/);
  await input.uploadFile(repeated);
  const state = await waitForHashState(page, (s) => s.keys.length === 3, 'the three kept keys');
  assert.deepEqual(state.key_times, [0, 0.5, 1]);
  assert.equal((await pageMessage(page)).text, warned.lines[0]);
  assert.deepEqual(errors, []);
  await page.close();
});
