// ctest report_browser (issue 18): every run sample's report.html opened from disk (file://) in
// headless Chromium (Debian's /usr/bin/chromium driven by npm playwright-core, both installed by
// scripts/setup; without them this test fails, it never skips). For each page: no console error
// and no failed load; the 3D canvas is not blank; a linkage moves between two screenshots a
// second apart, and the slider sets the angle and pauses it there (a cylindroid task stands
// still); every cell that names a pointer into report.json or manifest.json holds exactly that
// value, every value of report.json is shown, and every figure is shown at its size.
// Usage: node report_browser.js SCREWMESH_EXE SOURCE_DIR [SAMPLE.json...] (default: every run sample)
'use strict';
const { execFileSync } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

const [exe, source, ...only] = process.argv.slice(2);
let chromium;
try {
  ({ chromium } = require(path.join(source, '.node', 'node_modules', 'playwright-core')));
} catch (e) {
  console.error('playwright-core is not installed (scripts/setup: npm install --prefix .node playwright-core)');
  process.exit(1);
}
const browserPath = process.env.SCREWMESH_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(browserPath)) {
  console.error(browserPath + ' is not installed (scripts/setup installs Debian chromium)');
  process.exit(1);
}

let passed = 0, failed = 0;
const check = (ok, what) => {
  if (ok) ++passed;
  else {
    ++failed;
    console.log('FAIL ' + what);
  }
};

// The value at a JSON pointer ("/a/0/b"), or undefined.
const at = (doc, ptr) => ptr.split('/').slice(1).map((k) => k.replace(/~1/g, '/').replace(/~0/g, '~'))
  .reduce((v, k) => (v === undefined || v === null ? undefined : v[k]), doc);
// Every leaf pointer of report.json as report_tables.cpp walks it (an array of numbers is one).
const leaves = (v, ptr, out) => {
  const numbers = Array.isArray(v) && v.length > 0 && v.every((e) => typeof e === 'number');
  if (v !== null && typeof v === 'object' && !Array.isArray(v)) for (const k of Object.keys(v)) leaves(v[k], ptr + '/' + k, out);
  else if (Array.isArray(v) && !numbers && v.length > 0) v.forEach((e, i) => leaves(e, ptr + '/' + i, out));
  else out.push(ptr);
  return out;
};
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

// Two screenshots (PNG) compared by the browser itself, in a page of its own, so that only two
// numbers cross over: the share of a's pixels more than 24 levels (any channel) from the
// background (its corner pixel), and the share that differ by more than 24 levels from b's.
async function compare(decoder, a, b) {
  return decoder.evaluate(async ([a64, b64]) => {
    const decode = async (b64) => {
      const img = new Image();
      img.src = 'data:image/png;base64,' + b64;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height);
    };
    const pi = await decode(a64), p = pi.data, q = (await decode(b64)).data;
    const far = (x, i, y, j) => Math.abs(x[i] - y[j]) > 24 || Math.abs(x[i + 1] - y[j + 1]) > 24 || Math.abs(x[i + 2] - y[j + 2]) > 24;
    let drawn = 0, changed = 0, top = Infinity, bottom = -Infinity;
    for (let i = 0; i < p.length; i += 4) {
      if (far(p, i, p, 0)) {
        ++drawn;
        const row = Math.floor(i / 4 / pi.width);
        top = Math.min(top, row);
        bottom = Math.max(bottom, row);
      }
      if (q.length === p.length && far(p, i, q, i)) ++changed;
    }
    // middle: the drawn rows' middle as a fraction of the height (0.5: centred).
    return { drawn: drawn / (p.length / 4), changed: q.length === p.length ? changed / (p.length / 4) : 1,
             middle: (top + bottom) / 2 / pi.height };
  }, [a.toString('base64'), b.toString('base64')]);
}
const pct = (x) => (100 * x).toFixed(2) + '%';

async function checkReport(browser, decoder, dir) {
  const name = path.basename(dir), t0 = Date.now();
  const report = JSON.parse(fs.readFileSync(path.join(dir, 'report.json'), 'utf8'));
  const manifest = JSON.parse(fs.readFileSync(path.join(dir, 'manifest.json'), 'utf8'));
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
  page.on('pageerror', (e) => errors.push('page: ' + e.message));
  page.on('requestfailed', (r) => errors.push('load: ' + r.url() + ' ' + (r.failure() || {}).errorText));
  await page.goto('file://' + path.join(dir, 'report.html'), { waitUntil: 'load' });
  await page.waitForFunction(() => window.SCREWMESH_VIEWER && (window.SCREWMESH_VIEWER.ready || window.SCREWMESH_VIEWER.error),
    null, { timeout: 60000 }).catch(() => errors.push('the 3D view never drew a frame'));
  const viewer = await page.evaluate(() => window.SCREWMESH_VIEWER || null);
  check(viewer && viewer.ready && !viewer.error, name + ': 3D view ready (' + JSON.stringify(viewer) + ')');

  // The canvas is not blank; a linkage moves, a cylindroid stands still.
  const canvas = page.locator('#view-canvas');
  const moves = (await page.locator('#angle').count()) > 0;
  const a = await canvas.screenshot();
  await page.waitForTimeout(1000);
  const ab = await compare(decoder, a, await canvas.screenshot());
  check(ab.drawn > 0.01, name + ': canvas not blank (' + pct(ab.drawn) + ' drawn)');
  // Issue 27: framed by its bounding sphere, the model is centred (the second sample's sat in the upper half).
  check(Math.abs(ab.middle - 0.5) < 0.12, name + ': the model is centred in the canvas (its middle at ' + pct(ab.middle) + ' of the height)');
  // A linkage moves when the run wrote its motion; a cylindroid task has no linkage. A run whose
  // report.json has an assembly has links and a collision-free range (else it exits 3), so it
  // must have written motion.glb; a synthesis without links (no assembly) may stand still.
  const expectMoves = fs.existsSync(path.join(dir, 'motion.glb'));
  const linkage = 'assembly' in report && report.assembly.collision_free_ranges_deg.length > 0;
  check(!linkage || expectMoves, name + ': a linkage (report.json assembly) has its motion.glb');
  if ('synthesis' in report && !expectMoves) console.log('  note: ' + name + ' wrote no motion.glb: its view stands still');
  check(!expectMoves || 'synthesis' in report, name + ': only a synthesis has a motion');
  check(moves === expectMoves, name + ': the view ' + (expectMoves ? 'has' : 'has no') + ' play/pause and angle slider');
  if (!moves) check((await page.locator('#still').count()) === 1, name + ': the page says why the view stands still');
  if (expectMoves) {
    check(ab.changed > 0.002, name + ': the linkage moves in a second (' + pct(ab.changed) + ' changed)');
    // The slider sets the angle and pauses the motion there.
    const setAngle = (fraction) => page.evaluate((f) => {
      const s = document.getElementById('angle');
      s.value = Number(s.min) + f * (Number(s.max) - Number(s.min));
      s.dispatchEvent(new Event('input'));
    }, fraction);
    await setAngle(0);
    await page.waitForTimeout(200);
    const c = await canvas.screenshot();
    await setAngle(0.5);
    await page.waitForTimeout(200);
    const d = await canvas.screenshot();
    await page.waitForTimeout(600);
    const cd = await compare(decoder, c, d), de = await compare(decoder, d, await canvas.screenshot());
    check(cd.changed > 0.002, name + ': the slider moves the linkage (' + pct(cd.changed) + ' changed)');
    check(de.changed < 0.0005, name + ': paused at the slider\'s angle (' + pct(de.changed) + ' changed)');
    check(!(await page.evaluate(() => window.SCREWMESH_VIEWER.playing)), name + ': the slider paused the motion');
  } else {
    check(ab.changed < 0.0005, name + ': the view stands still (' + pct(ab.changed) + ' changed)');
  }

  // The tables hold report.json's and manifest.json's values, exactly.
  const cells = await page.evaluate(() => Array.from(document.querySelectorAll('[data-ptr], [data-manifest]'))
    .map((c) => ({ ptr: c.dataset.ptr, mptr: c.dataset.manifest, text: c.getAttribute('title') ?? c.textContent,
      shown: c.textContent })));
  let wrong = 0;
  const shown = new Set();
  for (const c of cells) {
    if (c.ptr !== undefined) {
      shown.add(c.ptr);
      const v = at(report, c.ptr);
      const ok = typeof v === 'string' ? c.text === v : (() => { try { return same(JSON.parse(c.text), v); } catch (e) { return false; } })();
      if (!ok && ++wrong <= 5) console.log('  ' + name + ': ' + c.ptr + ' shows ' + c.text + ', report.json holds ' + JSON.stringify(v));
      // Issue 27: the cell shows the digits that matter (29.999999999999993 as 30), the full value on hover.
      if (typeof v === 'number' && !/residual/.test(c.ptr)) {
        const near = Math.abs(Number(c.shown) - v) <= 1e-9 * Math.max(1, Math.abs(v));
        if (!(near && c.shown.replace(/[-.e+]/g, '').replace(/^0+/, '').length <= 12) && ++wrong <= 5)
          console.log('  ' + name + ': ' + c.ptr + ' shows ' + c.shown + ' for ' + v);
      }
    } else {
      const v = at(manifest, c.mptr);
      const ok = typeof v === 'boolean' ? c.text === (v ? '\u2713 valid' : '\u2717 invalid') : same(JSON.parse(c.text), v);
      if (!ok && ++wrong <= 5) console.log('  ' + name + ': manifest ' + c.mptr + ' shows ' + c.text);
    }
  }
  check(cells.length > 0 && wrong === 0, name + ': ' + cells.length + ' cells hold report.json\'s and manifest.json\'s values (' + wrong + ' wrong)');
  const missing = leaves(report, '', []).filter((p) => !shown.has(p) && p !== '/description' && p !== '/task_kind');
  check(missing.length === 0, name + ': every value of report.json is shown (missing: ' + missing.slice(0, 5).join(', ') + ')');
  const triangles = await page.locator('[data-manifest$="/triangles"]').count();
  check(triangles === manifest.outputs.length, name + ': every mesh file is listed (' + triangles + ' of ' + manifest.outputs.length + ')');
  // Every figure: a PNG shown at its size, an SVG shown, a PDF linked.
  const shownFigures = await page.evaluate(() => ({
    images: Object.fromEntries(Array.from(document.querySelectorAll('#figures img'))
      .map((i) => [decodeURIComponent(i.getAttribute('src')), [i.naturalWidth, i.naturalHeight]])),
    links: Array.from(document.querySelectorAll('#figures a')).map((a) => decodeURIComponent(a.getAttribute('href'))),
  }));
  const badFigures = manifest.figures.filter((f) => {
    const src = f.path, img = shownFigures.images[src];
    if (f.path.endsWith('.png')) return !img || img[0] !== f.width || img[1] !== f.height;
    if (f.path.endsWith('.svg')) return !img || img[0] === 0;
    return !shownFigures.links.includes(src);
  });
  check(badFigures.length === 0, name + ': every figure is shown (not: ' + badFigures.map((f) => f.path).join(', ') + ')');
  // Issue 27: at a 1200 px window no table scrolls sideways (the relative screws' `kind` hid there).
  await page.setViewportSize({ width: 1200, height: 900 });
  const wide = await page.evaluate(() => Array.from(document.querySelectorAll('table'))
    .filter((t) => t.scrollWidth > t.clientWidth + 1 || t.getBoundingClientRect().right > document.documentElement.clientWidth + 1)
    .map((t) => (t.closest('section') || t).id + ' ' + t.scrollWidth + ' px'));
  check(wide.length === 0, name + ': no table is wider than a 1200 px window (' + wide.slice(0, 5).join(', ') + ')');
  check(errors.length === 0, name + ': no console error nor failed load (' + errors.slice(0, 5).join('; ') + ')');
  await page.close();
  console.log('  ' + name + ': ' + ((Date.now() - t0) / 1000).toFixed(1) + ' s in the browser');
}

(async () => {
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'screwmesh-report-'));
  try {
    const samples = only.length ? only.map((s) => path.resolve(s)) : [path.join(source, 'samples', 'default.json')].concat(
      fs.readdirSync(path.join(source, 'samples')).filter((f) => f.startsWith('run_')).sort()
        .map((f) => path.join(source, 'samples', f)));
    // One batch: each sample into a folder of its own (output/include/screwmesh/output/batch_folders.h), both cores.
    execFileSync(exe, ['run'].concat(samples, ['--out', path.join(work, 'out')]), { stdio: ['ignore', 'ignore', 'inherit'] });
    const browser = await chromium.launch({ executablePath: browserPath,
      args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'] });  // WebGL without a GPU
    const decoder = await browser.newPage();
    for (const s of samples) await checkReport(browser, decoder, path.join(work, 'out', path.basename(s, '.json')));
    await browser.close();
  } catch (e) {
    ++failed;
    console.log('FAIL ' + (e && e.stack ? e.stack : e));
  } finally {
    fs.rmSync(work, { recursive: true, force: true });
  }
  console.log(passed + ' passed, ' + failed + ' failed');
  process.exit(failed ? 1 : 0);
})();
