// End-to-end test of the interactive tool in headless Chromium (Debian's), driven by playwright-core.
//   node test_browser.mjs TOOL INPUT OUTPUT_DIR
// 1. starts `TOOL serve INPUT --g2 off --port 0` (patches = G1 patches, so that the CLI's
//    --markers P:... names the same patch); 2. clicks a patch whose histogram has automatic
//    markers; 3. drags a marker below the histogram's range; 4. checks that the previewed count
//    changed and equals the server's count for the markers now shown; 5. applies, undoes and redoes;
//    6. exports the labels and checks them against `TOOL partition INPUT --g2 off --markers P:...`;
//    7. saves OUTPUT_DIR/interactive_tool.png. Exit 77 (skipped, loudly) without Chromium or playwright-core.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';

const [tool, input, outDir] = process.argv.slice(2);
fs.mkdirSync(outDir, { recursive: true });
const chromiumPath = ['/usr/bin/chromium', '/usr/bin/chromium-browser'].find((p) => fs.existsSync(p));
let chromium;
try {
  const require = createRequire(path.join(path.dirname(new URL(import.meta.url).pathname), '../tools/web/package.json'));
  ({ chromium } = require('playwright-core'));
} catch (e) { /* reported below */ }
if (!chromiumPath || !chromium) {
  console.log(`\n*** SKIPPED: ${!chromiumPath ? 'Debian chromium is not installed' : 'playwright-core is not installed (scripts/setup_web.sh)'}; the browser test did not run ***\n`);
  process.exit(77);
}

let failures = 0;
const check = (ok, what) => { console.log((ok ? 'ok   ' : 'FAIL ') + what); if (!ok) failures++; };

const server = spawn(tool, ['serve', input, '--g2', 'off', '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve, reject) => {
  let out = '';
  server.stdout.on('data', (d) => { out += d; const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//); if (m) resolve(m[0]); });
  server.on('exit', (c) => reject(new Error('the server exited with ' + c)));
  setTimeout(() => reject(new Error('the server did not start')), 60000);
});
const api = async (p, body) => (await fetch(url + 'api/' + p, body === undefined ? {} : { method: 'POST', body: JSON.stringify(body) })).json();

const userData = fs.mkdtempSync(path.join(os.tmpdir(), 'sp-chromium-'));
const context = await chromium.launchPersistentContext(userData, {
  executablePath: chromiumPath, headless: true, viewport: { width: 1280, height: 800 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--use-gl=swiftshader', '--enable-unsafe-swiftshader'] });
try {
  const page = context.pages()[0] || await context.newPage();
  page.on('pageerror', (e) => { console.log('page error: ' + e.message); failures++; });
  await page.goto(url);
  await page.waitForFunction(() => window.spReady === true, null, { timeout: 60000 });
  const settled = () => page.waitForFunction(() => !window.spState.requestInFlight && !window.spState.pendingPreview && window.spState.previewCount !== null, null, { timeout: 30000 });

  // 2. a patch with automatic markers, clicked in the view
  const { patches } = await api('patches');
  let patch = -1;
  for (const p of patches.slice().sort((a, b) => b.faces - a.faces)) {
    const h = await api(`histogram?patch=${p.id}&type=mean`);
    if (h.markers.length > 0) { patch = p.id; break; }
  }
  check(patch >= 0, `a patch with automatic markers: ${patch}`);
  const face = await page.evaluate((p) => window.spDebug.visibleFaceOf(p), patch);
  check(face >= 0, `a visible face of patch ${patch}: ${face}`);
  const at = await page.evaluate((f) => window.spDebug.faceScreenPosition(f), face);
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction((p) => window.spState.selectedPatch === p, patch, { timeout: 10000 });
  await settled();
  const before = await page.evaluate(() => ({ count: window.spState.previewCount, markers: window.spState.markers.slice() }));
  check(before.count >= 2, `clicking selects patch ${patch}; automatic markers ${JSON.stringify(before.markers)} preview ${before.count} sub-patches`);

  // 3. drag the first marker across the histogram until the split changes; every position's
  //    previewed count must be the server's count for the markers shown
  const y = await page.evaluate(() => window.spDebug.histogramScreenY());
  let after = null;
  for (const fraction of [0.5, 0.25, 0.75, 0.1, 0.9, 0.02]) {
    const x0 = await page.evaluate(() => window.spDebug.markerScreenX(0));
    const x1 = await page.evaluate((t) => { const h = window.spState.histogram, a = h.spline_x[0], b = h.spline_x[h.spline_x.length - 1];
                                            return window.spDebug.valueScreenX(a + t * (b - a)); }, fraction);
    await page.mouse.move(x0, y);
    await page.mouse.down();
    for (let i = 1; i <= 10; ++i) await page.mouse.move(x0 + (x1 - x0) * i / 10, y);
    await page.mouse.up();
    await settled();
    const now = await page.evaluate(() => ({ count: window.spState.previewCount, markers: window.spState.markers.slice(), ms: window.spState.lastPreviewRoundTripMs }));
    const expected = await api('preview', { patch, type: 'mean', markers: now.markers });
    check(now.count === expected.number_of_sub_patches,
          `drag to ${fraction} of the range: markers ${JSON.stringify(now.markers)}, preview ${now.count} sub-patches (server: ${expected.number_of_sub_patches}); round trip ${now.ms.toFixed(0)} ms`);
    if (now.count !== before.count && now.count >= 2) { after = now; break; }
  }
  check(after !== null, `a drag changed the previewed count (was ${before.count})`);
  if (after === null) throw new Error('no drag changed the split');

  // 5. apply, undo, redo
  const n0 = patches.length;
  await page.click('#apply');
  await page.waitForFunction((n) => window.spState.patches.length !== n, n0, { timeout: 10000 });
  const n1 = await page.evaluate(() => window.spState.patches.length);
  check(n1 === n0 + after.count - 1, `apply: ${n0} -> ${n1} patches`);
  await page.click('#undo');
  await page.waitForFunction((n) => window.spState.patches.length === n, n0, { timeout: 10000 });
  check(true, `undo: back to ${n0} patches`);
  await page.click('#redo');
  await page.waitForFunction((n) => window.spState.patches.length === n, n1, { timeout: 10000 });
  check(true, `redo: ${n1} patches`);

  // 6. the exported labels against the CLI with the same markers (equal up to renumbering)
  const exported = (await (await fetch(url + 'api/export?format=labels')).text()).trim().split('\n').map(Number);
  const labelsFile = path.join(outDir, 'cli.labels');
  const cli = spawnSync(tool, ['partition', input, '--g2', 'off', '--markers', `${patch}:${after.markers.join(',')}`, '--labels', labelsFile, '--quiet']);
  check(cli.status === 0, 'the CLI runs with the same markers');
  const reference = fs.readFileSync(labelsFile, 'utf8').trim().split('\n').map(Number);
  const forward = new Map(), backward = new Map();
  let bijective = exported.length === reference.length;
  for (let i = 0; bijective && i < exported.length; ++i) {
    if ((forward.has(exported[i]) && forward.get(exported[i]) !== reference[i]) ||
        (backward.has(reference[i]) && backward.get(reference[i]) !== exported[i])) bijective = false;
    forward.set(exported[i], reference[i]); backward.set(reference[i], exported[i]);
  }
  check(bijective, `exported labels (${exported.length} faces, ${forward.size} patches) = the CLI's up to renumbering`);

  // 7. the picture
  await page.click('#auto-markers');
  await settled();
  const shot = path.join(outDir, 'interactive_tool.png');
  await page.screenshot({ path: shot });
  check(fs.statSync(shot).size > 10000, 'screenshot ' + shot);

  // regression: responses are never compressed (httplib's brotli took 65 s on a 30 MB mesh)
  const plain = await fetch(url + 'api/mesh', { headers: { 'Accept-Encoding': 'gzip, deflate, br' } });
  await plain.arrayBuffer();
  check(plain.headers.get('content-encoding') === null, 'the mesh is sent uncompressed although the client accepts br');

  // malformed requests get a 4xx and the server stays up
  const bad = await fetch(url + 'api/preview', { method: 'POST', body: '{"patch": -3' });
  check(bad.status === 400 && (await api('patches')).patches.length === n1, 'malformed JSON: 400, the server keeps running');
} finally {
  await context.close();
  server.kill('SIGINT');
  fs.rmSync(userData, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed` : 'browser test passed');
process.exit(failures ? 1 : 0);
