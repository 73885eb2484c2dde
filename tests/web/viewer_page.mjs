// Drives the browser viewer for web_page_test.cpp: consumes build/web (index.html + .js +
// .wasm) and Debian's chromium; produces, in OUT, the canvas's pixels after each step as
// NAME.rgba (little-endian uint32 width, height, then RGBA rows, top row first), a page
// screenshot NAME.png to look at, and result.json with what the page said. The C++ test
// judges the pixels with the project's own comparison code.
//   node tests/web/viewer_page.mjs WEB_DIR OUT_DIR
import { chromium } from 'playwright-core';
import { createServer } from 'node:http';
import { mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, extname, normalize } from 'node:path';
import { deflateSync } from 'node:zlib';

const [webDir, outDir] = process.argv.slice(2);
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm' };

// A static server on 127.0.0.1 (the page fetches its .wasm, which file:// forbids). The .wasm
// is held back a moment, as a slow network would, so that the loading indicator can be seen.
const server = createServer(async (req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
  if (path.endsWith('.wasm')) await new Promise((ok) => setTimeout(ok, 1500));
  try {
    const body = readFileSync(join(webDir, path === '/' ? 'index.html' : path));
    res.writeHead(200, { 'Content-Type': types[extname(path)] || 'application/octet-stream' });
    res.end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}/index.html`;
const url = base + '?size=256x256';

// A PNG of one colour, for the OBJ's map_Kd (zlib is node's own).
function solidPng(w, h, rgba) {
  const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (buf) => { let c = 0xffffffff; for (const b of buf) c = crcTable[(c ^ b) & 255] ^ (c >>> 8); return (c ^ 0xffffffff) >>> 0; };
  const chunk = (type, data) => {
    const out = Buffer.alloc(12 + data.length);
    out.writeUInt32BE(data.length, 0);
    out.write(type, 4, 'latin1');
    data.copy(out, 8);
    out.writeUInt32BE(crc(out.subarray(4, 8 + data.length)), 8 + data.length);
    return out;
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0); ihdr.writeUInt32BE(h, 4); ihdr[8] = 8; ihdr[9] = 6;
  const rows = Buffer.alloc(h * (1 + 4 * w));
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) rows.set(rgba, y * (1 + 4 * w) + 1 + 4 * x);
  return Buffer.concat([Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr), chunk('IDAT', deflateSync(rows)), chunk('IEND', Buffer.alloc(0))]);
}

// A binary glTF (.glb) of one square facing +z, 20 units wide, baseColorFactor blue, no texture.
function blueSquareGlb() {
  const positions = new Float32Array([-10, -10, 0, 10, -10, 0, 10, 10, 0, -10, 10, 0]);
  const normals = new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]);
  const indices = new Uint16Array([0, 1, 2, 0, 2, 3]);
  const bin = Buffer.concat([Buffer.from(positions.buffer), Buffer.from(normals.buffer), Buffer.from(indices.buffer), Buffer.alloc(4)]);
  const json = Buffer.from(JSON.stringify({
    asset: { version: '2.0' }, scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, material: 0 }] }],
    materials: [{ pbrMetallicRoughness: { baseColorFactor: [0, 0, 1, 1], metallicFactor: 0 } }],
    buffers: [{ byteLength: bin.length }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 48 }, { buffer: 0, byteOffset: 48, byteLength: 48 },
                  { buffer: 0, byteOffset: 96, byteLength: 12 }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 4, type: 'VEC3', min: [-10, -10, 0], max: [10, 10, 0] },
                { bufferView: 1, componentType: 5126, count: 4, type: 'VEC3' },
                { bufferView: 2, componentType: 5123, count: 6, type: 'SCALAR' }],
  }));
  const jsonChunk = Buffer.concat([json, Buffer.alloc((4 - (json.length % 4)) % 4, 0x20)]);
  const header = Buffer.alloc(12), jh = Buffer.alloc(8), bh = Buffer.alloc(8);
  header.write('glTF', 0, 'latin1'); header.writeUInt32LE(2, 4); header.writeUInt32LE(12 + 8 + jsonChunk.length + 8 + bin.length, 8);
  jh.writeUInt32LE(jsonChunk.length, 0); jh.write('JSON', 4, 'latin1');
  bh.writeUInt32LE(bin.length, 0); bh.write('BIN\0', 4, 'latin1');
  return Buffer.concat([header, jh, jsonChunk, bh, bin]);
}

// Whether anything on the page is wider than its box (a sideways scrollbar).
const overflow = () => [document.documentElement, document.getElementById('panel'), ...document.querySelectorAll('fieldset')]
  .filter((e) => e.scrollWidth > e.clientWidth + 1).map((e) => (e.id || e.tagName) + ' ' + e.scrollWidth + '>' + e.clientWidth);

const profile = mkdtempSync(join(tmpdir(), 'phong-chromium-'));
const result = { console: [] };
let context;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: false, // the flags below ask for the new headless mode themselves
    args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
           '--disable-background-networking', '--disable-quic', '--no-first-run', '--disable-component-update',
           '--disable-sync'],
    viewport: { width: 700, height: 600 },
    acceptDownloads: true,
  });
  const page = context.pages()[0] || (await context.newPage());
  page.on('console', (m) => result.console.push(m.text()));
  page.on('pageerror', (e) => result.console.push('pageerror: ' + e.message));
  result.failedRequests = [];
  page.on('response', (r) => { if (r.status() >= 400) result.failedRequests.push(r.status() + ' ' + r.url()); });
  await page.goto(url);
  // While the .wasm is on its way: the indicator is up, saying what is happening.
  result.loadingBefore = await page.$eval('#loading', (el) => ({ hidden: el.hidden, text: el.textContent,
                                                               visible: el.getBoundingClientRect().width > 0 }));
  await page.waitForFunction(() => window.phongReady === true, null, { timeout: 60000 });
  result.loadingAfter = await page.$eval('#loading', (el) => ({ hidden: el.hidden, visible: el.offsetParent !== null }));

  const capture = async (name) => {
    const b64 = await page.evaluate(() => {
      const p = Module._phong_capture();
      const w = Module._phong_capture_width(), h = Module._phong_capture_height();
      const bytes = new Uint8Array(8 + w * h * 4);
      new DataView(bytes.buffer).setUint32(0, w, true);
      new DataView(bytes.buffer).setUint32(4, h, true);
      bytes.set(Module.HEAPU8.subarray(p, p + w * h * 4), 8);
      let s = '';
      for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
      return btoa(s);
    });
    writeFileSync(join(outDir, name + '.rgba'), Buffer.from(b64, 'base64'));
    await page.screenshot({ path: join(outDir, name + '.png') });
  };

  await capture('teapot');
  // The shininess slider, moved as a user moves it: its value, then the input event.
  await page.$eval('#ctl-sh', (el) => { el.value = '60'; el.dispatchEvent(new Event('input')); });
  await capture('shininess60');
  result.shownShininess = await page.evaluate(() => document.getElementById('val-sh').textContent);
  result.shownSd = await page.evaluate(() => document.getElementById('val-light0.sd').textContent);

  // The wheel over the canvas: one notch up zooms in, then two notches down end one notch out.
  const box = await page.$eval('#canvas', (el) => { const r = el.getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; });
  await page.mouse.move(box[0], box[1]);
  await page.mouse.wheel(0, -100);
  await capture('wheelIn');
  await page.mouse.wheel(0, 200);
  await capture('wheelOut');

  const obj = ['mtllib box.mtl', 'v -10 -10 0', 'v 10 -10 0', 'v 10 10 0', 'v -10 10 0',
               'vt 0 0', 'vt 1 0', 'vt 1 1', 'vt 0 1', 'vn 0 0 1', 'usemtl green',
               'f 1/1/1 2/2/1 3/3/1', 'f 1/1/1 3/3/1 4/4/1', ''].join('\n');
  const mtl = 'newmtl green\nKd 1 1 1\nmap_Kd green.png\n';
  await page.setInputFiles('#file', [
    { name: 'box.obj', mimeType: 'text/plain', buffer: Buffer.from(obj) },
    { name: 'box.mtl', mimeType: 'text/plain', buffer: Buffer.from(mtl) },
    { name: 'green.png', mimeType: 'image/png', buffer: solidPng(4, 4, [0, 255, 0, 255]) },
  ]);
  await page.waitForFunction(() => window.phongLoaded >= 1, null, { timeout: 30000 });
  result.loadStatus = await page.$eval('#status', (el) => el.textContent);
  await capture('obj');

  // A .glb dropped on the view, as a user drags it from a file manager.
  const glb = blueSquareGlb().toString('base64');
  await page.evaluate((b64) => {
    const bytes = Uint8Array.from(atob(b64), (ch) => ch.charCodeAt(0));
    const dt = new DataTransfer();
    dt.items.add(new File([bytes], 'square.glb', { type: 'model/gltf-binary' }));
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, glb);
  await page.waitForFunction(() => window.phongLoaded >= 2, null, { timeout: 30000 });
  result.dropStatus = await page.$eval('#status', (el) => el.textContent);
  await capture('glb');

  // The save button downloads the view as a PNG.
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), page.click('#save')]);
  result.savedName = download.suggestedFilename();
  await download.saveAs(join(outDir, 'saved.png'));

  // The page at its default size (800x600) in a 1280x800 window: nothing overflows sideways.
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(base);
  await page.waitForFunction(() => window.phongReady === true, null, { timeout: 60000 });
  result.overflow = await page.evaluate(overflow);
  await page.screenshot({ path: join(outDir, 'page1280.png') });
  result.ok = true;
} catch (e) {
  result.error = String(e && e.stack ? e.stack : e);
} finally {
  writeFileSync(join(outDir, 'result.json'), JSON.stringify(result, null, 2));
  if (context) await context.close();
  server.close();
  rmSync(profile, { recursive: true, force: true });
}
process.exit(result.ok ? 0 : 1);
