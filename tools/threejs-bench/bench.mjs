// Runs page/bench.js in Debian's headless Chromium (through playwright-core,
// which brings no browser of its own) once per GL backend, and prints one
// line per size and antialiasing mode in `facsrig bench`'s own format, so
// tools/bench-compare.py-style parsing works on both.
//
//   node bench.mjs --model F.glb [--size 1280x720 512x512] [--aa none fxaa msaa]
//                  [--frames 120] [--backend angle-gl swiftshader ...] [--stills DIR]
import { chromium } from 'playwright-core';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));

// Which GL Chromium's GPU process uses. `angle-gl-egl` puts ANGLE on Mesa's
// OpenGL through EGL (llvmpipe, no X display needed); `angle-vulkan` on Mesa's
// Vulkan (lavapipe, llvmpipe's Vulkan driver: Debian's mesa-vulkan-drivers);
// `swiftshader` is Chromium's own software renderer. (`--use-angle=gl`, GLX,
// falls back to SwiftShader here without an X display.)
const BACKENDS = {
  'angle-gl-egl': ['--use-gl=angle', '--use-angle=gl-egl'],
  'angle-vulkan': ['--use-gl=angle', '--use-angle=vulkan', '--enable-features=Vulkan'],
  'swiftshader': ['--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
};
const COMMON = ['--ignore-gpu-blocklist', '--disable-gpu-vsync', '--disable-frame-rate-limit',
  '--disable-gpu-driver-bug-workarounds', '--no-sandbox', '--enable-webgl'];

function parseArgs(argv) {
  const o = { model: null, sizes: ['1280x720', '512x512'], aa: ['none', 'fxaa', 'msaa'], frames: 120,
    backends: ['angle-gl-egl'], stills: null, chromium: '/usr/bin/chromium' };
  const lists = { '--size': 'sizes', '--aa': 'aa', '--backend': 'backends' };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (lists[a]) {
      const v = [];
      while (i + 1 < argv.length && !argv[i + 1].startsWith('--')) v.push(argv[++i]);
      o[lists[a]] = v;
    } else if (a === '--model') o.model = argv[++i];
    else if (a === '--frames') o.frames = Number(argv[++i]);
    else if (a === '--stills') o.stills = argv[++i];
    else if (a === '--chromium') o.chromium = argv[++i];
    else throw new Error(`bench.mjs: unknown argument '${a}'`);
  }
  if (!o.model) throw new Error('bench.mjs: --model F.glb is needed');
  if (!fs.existsSync(o.model)) throw new Error(`bench.mjs: --model ${o.model}: no such file`);
  for (const b of o.backends) if (!BACKENDS[b]) throw new Error(`bench.mjs: --backend '${b}': expected one of ${Object.keys(BACKENDS).join(', ')}`);
  for (const a of o.aa) if (!['none', 'fxaa', 'msaa'].includes(a)) throw new Error(`bench.mjs: --aa '${a}': expected none, fxaa or msaa`);
  o.sizeList = o.sizes.map((s) => {
    const m = /^(\d+)x(\d+)$/.exec(s);
    if (!m) throw new Error(`bench.mjs: --size '${s}': expected WxH`);
    return [Number(m[1]), Number(m[2])];
  });
  return o;
}

// The page, three from node_modules and the model, on 127.0.0.1 only.
function serve(modelPath) {
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.glb': 'model/gltf-binary' };
  const server = http.createServer((req, res) => {
    const url = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let file = url === '/model.glb' ? modelPath
      : url.startsWith('/node_modules/') ? path.join(here, url) : path.join(here, 'page', url === '/' ? 'index.html' : url);
    if (!path.resolve(file).startsWith(here) && file !== modelPath) file = '';
    fs.readFile(file, (err, data) => {
      if (err) { res.writeHead(404); res.end(); return; }
      res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(data);
    });
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// CPU time (user + system) of every process below this one: the browser.
function descendants(root) {
  const kids = new Map();
  for (const d of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = fs.readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
      kids.set(Number(d), { ppid: Number(f[1]), ticks: Number(f[11]) + Number(f[12]) });
    } catch { /* gone */ }
  }
  let total = 0;
  const stack = [root];
  while (stack.length) {
    const p = stack.pop();
    for (const [pid, k] of kids) if (k.ppid === p) { total += k.ticks; stack.push(pid); }
  }
  return total * 10;  // USER_HZ is 100 on Linux: 10 ms a tick
}

async function runBackend(o, name, port) {
  const browser = await chromium.launch({ executablePath: o.chromium, headless: true,
    args: [...COMMON, ...BACKENDS[name]], env: { ...process.env, LP_NUM_THREADS: process.env.LP_NUM_THREADS || '2' } });
  try {
    const page = await browser.newPage();
    const log = [];
    page.on('console', (m) => log.push(m.text()));
    page.on('pageerror', (e) => log.push(String(e)));
    await page.exposeFunction('browserCpuMs', () => descendants(process.pid));
    await page.goto(`http://127.0.0.1:${port}/`);
    await page.waitForFunction(() => typeof window.runBench === 'function', null, { timeout: 60000 });
    return await page.evaluate((opts) => window.runBench(opts),
      { model: '/model.glb', sizes: o.sizeList, aa: o.aa, frames: o.frames, stills: !!o.stills });
  } catch (e) {
    throw new Error(`${name}: ${e.message.split('\n')[0]}`);
  } finally {
    await browser.close();
  }
}

function report(name, r, o) {
  console.log(`three.js bench [${name}]: three r${r.three}; ${r.model.vertices} vertices, ${r.model.triangles} triangles, ` +
    `${r.model.targets} morph targets; ${r.info.renderer} (${r.info.vendor}; ${r.info.version}); ` +
    `${o.frames} frames each, gl.readPixels every frame`);
  for (const row of r.results) {
    const f = (x) => `${x.fps.toFixed(1).padStart(6)} fps (cpu ${x.cpuMs.toFixed(1).padStart(5)} ms)`;
    console.log(`  ${row.size.padEnd(9)} aa ${row.aa.padEnd(4)}  static ${f(row.static)}  morph ${f(row.morph)}` +
      (row.aa === 'msaa' ? `  [${row.samples} samples]` : ''));
    if (o.stills && row.png) {
      fs.mkdirSync(o.stills, { recursive: true });
      const file = path.join(o.stills, `three-${name}-${row.size}-${row.aa}.png`);
      fs.writeFileSync(file, Buffer.from(row.png.split(',')[1], 'base64'));
    }
  }
}

const o = parseArgs(process.argv.slice(2));
const server = await serve(path.resolve(o.model));
let failed = 0;
for (const name of o.backends) {
  try {
    report(name, await runBackend(o, name, server.address().port), o);
  } catch (e) {
    console.log(`three.js bench [${name}]: failed: ${e.message}`);
    ++failed;
  }
}
server.close();
process.exit(failed === o.backends.length ? 1 : 0);
