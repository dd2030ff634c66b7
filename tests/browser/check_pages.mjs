// Opens HTML pages in headless Chromium (playwright-core driving Debian's /usr/bin/chromium) and
// checks, for each page:
//   - it renders: a screenshot of the page is not blank (more than one colour over a share of it);
//   - every image and script loads: no failed request (a missing file on file:// fails with
//     net::ERR_FILE_NOT_FOUND), no HTTP status >= 400, every <img> decoded, no console error and
//     no uncaught exception;
//   - with "#viewer" after the path: the 3D viewer set data-frames-loaded to its frame count
//     (> 0) and its WebGL canvas drew something;
//   - with "#has=SELECTOR": the page has at least one element matching SELECTOR.
// Usage: node check_pages.mjs [--screens DIR] PAGE.html[#viewer|#has=SELECTOR] ...
// Prints one line per check and "N passed, M failed"; exits 1 on any failure.
import { mkdirSync } from 'node:fs';
import { resolve, basename } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const args = process.argv.slice(2);
let screens = null;
const pages = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--screens') screens = args[++i];
  else pages.push(args[i]);
}
if (screens) mkdirSync(screens, { recursive: true });

// Share of pixels that differ from the most common colour, and the number of distinct colours,
// of a PNG screenshot, measured in the page itself (no image library needed in node).
async function inkOf(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const counts = new Map();
    for (let i = 0; i < d.length; i += 4) {
      const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      counts.set(k, (counts.get(k) || 0) + 1);
    }
    let top = 0;
    for (const n of counts.values()) top = Math.max(top, n);
    return { ink: 1 - top / (d.length / 4), colours: counts.size };
  }, png.toString('base64'));
}

let passed = 0, failed = 0;
function check(name, ok, detail) {
  if (ok) ++passed; else ++failed;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  // No GPU here: WebGL runs on SwiftShader. No network: the background services are off, so that
  // Chromium does not try to reach its own hosts.
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--no-first-run', '--disable-quic'],
});
try {
  for (const spec of pages) {
    const at = spec.indexOf('#');
    const path = at < 0 ? spec : spec.slice(0, at);
    const fragment = at < 0 ? '' : spec.slice(at + 1);
    const name = basename(path);
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error') problems.push('console error: ' + m.text()); });
    page.on('pageerror', (e) => problems.push('uncaught: ' + e.message));
    page.on('requestfailed', (r) => problems.push(`failed: ${r.url()} (${r.failure()?.errorText})`));
    page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
    await page.goto(pathToFileURL(resolve(path)).href, { waitUntil: 'load' });
    // Lazy images load only near the viewport: load them all, so a missing one is found.
    await page.evaluate(() => document.querySelectorAll('img[loading=lazy]').forEach((i) => { i.loading = 'eager'; }));
    await page.waitForLoadState('networkidle');
    const broken = await page.evaluate(async () => {
      const imgs = [...document.images];
      await Promise.all(imgs.map((i) => (i.complete ? null : new Promise((r) => { i.onload = i.onerror = r; }))));
      return imgs.filter((i) => i.naturalWidth === 0).map((i) => i.getAttribute('src'));
    });
    check(`${name}: every image decoded`, broken.length === 0, broken.slice(0, 5).join(', '));
    if (fragment && fragment.startsWith('has=')) {
      const selector = fragment.slice(4);
      const n = await page.locator(selector).count();
      check(`${name}: has ${selector}`, n > 0, `${n} found`);
    }
    if (fragment === 'viewer') {
      let frames = null;
      try {
        await page.waitForSelector('#viewer[data-frames-loaded]', { timeout: 30000 });
        frames = Number(await page.getAttribute('#viewer', 'data-frames-loaded'));
      } catch (e) {
        problems.push('viewer: ' + e.message.split('\n')[0]);
      }
      check(`${name}: 3D viewer loaded its frames`, frames > 0, `data-frames-loaded=${frames}`);
      const canvas = await page.$('#viewer canvas');
      const shot = canvas ? await canvas.screenshot() : null;
      const ink = shot ? await inkOf(page, shot) : { ink: 0, colours: 0 };
      check(`${name}: 3D viewer drew the skeletons`, ink.ink > 0.002 && ink.colours > 3,
            `${(100 * ink.ink).toFixed(2)}% ink, ${ink.colours} colours`);
    }
    const shot = await page.screenshot({ fullPage: false });
    if (screens) await page.screenshot({ path: `${screens}/${name}.png`, fullPage: true });
    const ink = await inkOf(page, shot);
    check(`${name}: screenshot not blank`, ink.ink > 0.01 && ink.colours > 16,
          `${(100 * ink.ink).toFixed(1)}% ink, ${ink.colours} colours`);
    check(`${name}: no failed load, no console error`, problems.length === 0, problems.slice(0, 5).join(' | '));
    await page.close();
  }
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
