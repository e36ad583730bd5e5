// Renders the manual's pictures with our own tools: the interactive page in headless Chromium.
//   node doc/render_figures.mjs TOOL OUT_DIR
// part_<name>_g1.png / part_<name>_g2.png: a bundled part coloured by patch after G1 (--g2 off)
// and after the default automatic G2; interactive_tool.png: the tool with a patch selected.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';

const [tool, outDir] = process.argv.slice(2);
const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const { chromium } = createRequire(path.join(root, 'tools/web/package.json'))('playwright-core');
fs.mkdirSync(outDir, { recursive: true });

async function withServer(args, f) {
  const server = spawn(tool, ['serve', ...args, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
  const url = await new Promise((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (d) => { out += d; const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//); if (m) resolve(m[0]); });
    server.on('exit', (c) => reject(new Error('server exited ' + c)));
  });
  try { await f(url); } finally { server.kill('SIGINT'); }
}

const userData = fs.mkdtempSync(path.join(os.tmpdir(), 'sp-figures-'));
const context = await chromium.launchPersistentContext(userData, {
  executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 900, height: 640 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--use-gl=swiftshader', '--enable-unsafe-swiftshader'] });
const page = context.pages()[0] || await context.newPage();
const ready = () => page.waitForFunction(() => window.spReady === true, null, { timeout: 60000 });
try {
  for (const name of ['box_fillet', 'plate_holes']) {
    for (const [stage, args] of [['g1', ['--g2', 'off']], ['g2', []]]) {
      await withServer([path.join(root, 'examples/data', name + '.off'), ...args], async (url) => {
        await page.goto(url + '?view=only');
        await ready();
        await page.screenshot({ path: path.join(outDir, `part_${name}_${stage}.png`) });
      });
    }
  }
  await page.setViewportSize({ width: 1280, height: 800 });
  await withServer([path.join(root, 'examples/data/plate_holes.off'), '--g2', 'off'], async (url) => {
    await page.goto(url);
    await ready();
    await page.evaluate(() => document.querySelector('#patch-list tbody tr[data-id="1"]').click());
    await page.waitForFunction(() => window.spState.previewCount !== null && !window.spState.requestInFlight, null, { timeout: 30000 });
    await page.screenshot({ path: path.join(outDir, 'interactive_tool.png') });
  });
} finally {
  await context.close();
  fs.rmSync(userData, { recursive: true, force: true });
}
console.log('wrote the pictures to ' + outDir);
