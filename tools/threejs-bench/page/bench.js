// The three.js side of the comparison: what a user would write to show a
// glb face in a browser, timed the way `facsrig bench` times itself (render,
// then gl.readPixels of the whole frame, every frame).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { EffectComposer } from 'three/addons/postprocessing/EffectComposer.js';
import { RenderPass } from 'three/addons/postprocessing/RenderPass.js';
import { OutputPass } from 'three/addons/postprocessing/OutputPass.js';
import { FXAAPass } from 'three/addons/postprocessing/FXAAPass.js';

// facsrig's frameBounds (src/render/camera.cpp) for the front view: a 22 degree
// vertical field of view, a touch from above, the bounding box plus 8 %.
function frameFront(camera, box, aspect) {
  const fov = 22;
  const forward = new THREE.Vector3(0, -0.04, -1).normalize();
  const right = new THREE.Vector3().crossVectors(forward, new THREE.Vector3(0, 1, 0)).normalize();
  const up = new THREE.Vector3().crossVectors(right, forward);
  const center = box.getCenter(new THREE.Vector3());
  let halfW = 0, halfH = 0, halfD = 0;
  for (let k = 0; k < 8; ++k) {
    const p = new THREE.Vector3(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y,
                                k & 4 ? box.max.z : box.min.z).sub(center);
    halfW = Math.max(halfW, Math.abs(p.dot(right)));
    halfH = Math.max(halfH, Math.abs(p.dot(up)));
    halfD = Math.max(halfD, Math.abs(p.dot(forward)));
  }
  const t = Math.tan(THREE.MathUtils.degToRad(fov) / 2);
  const dist = Math.max(halfH * 1.08 / t, halfW * 1.08 / (t * aspect)) + halfD;
  camera.fov = fov;
  camera.aspect = aspect;
  camera.near = Math.max(dist - halfD * 2.5, dist * 0.05);
  camera.far = dist + halfD * 3 + 0.01;
  camera.position.copy(center).addScaledVector(forward, -dist);
  camera.up.copy(up);
  camera.lookAt(center);
  camera.updateProjectionMatrix();
  return { right, up, back: forward.clone().negate() };
}

// facsrig's lights (Renderer::setLights): warm key above left, cool fill
// right, rim behind, sky/ground ambient. three.js divides irradiance by pi
// in its Lambert term, so intensities are scaled by pi to match.
function addLights(scene, camera, axes) {
  const dir = (r, u, b) => new THREE.Vector3().addScaledVector(axes.right, r).addScaledVector(axes.up, u)
    .addScaledVector(axes.back, b).normalize();
  const lights = [
    [dir(-0.7, 0.55, 0.55), new THREE.Color(1.0, 0.95, 0.88), 1.75],
    [dir(0.8, 0.05, 0.6), new THREE.Color(0.78, 0.84, 0.95), 0.42],
    [dir(0.45, 0.55, -0.7), new THREE.Color(1.0, 0.98, 0.95), 0.9],
  ];
  const target = camera.position.clone().addScaledVector(axes.back, -1);
  for (const [d, color, intensity] of lights) {
    const l = new THREE.DirectionalLight(color, intensity * Math.PI);
    l.position.copy(target).add(d);
    l.target.position.copy(target);
    scene.add(l, l.target);
  }
  scene.add(new THREE.HemisphereLight(new THREE.Color(0.17, 0.18, 0.21), new THREE.Color(0.085, 0.07, 0.06), Math.PI));
}

function rendererInfo(gl) {
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  return {
    vendor: ext ? gl.getParameter(ext.UNMASKED_VENDOR_WEBGL) : gl.getParameter(gl.VENDOR),
    renderer: ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
    version: gl.getParameter(gl.VERSION),
    samples: gl.getParameter(gl.SAMPLES),
  };
}

// One renderer (one WebGL context: MSAA is a context attribute) per size and
// antialiasing mode. `fxaa` is three's FXAAPass after the OutputPass, as in
// three's own FXAA example; `msaa` is the context's antialias: true.
function makeView(scene, mesh, box, width, height, aa) {
  const canvas = document.createElement('canvas');
  document.body.appendChild(canvas);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: aa === 'msaa', powerPreference: 'high-performance' });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  const camera = new THREE.PerspectiveCamera();
  const view = { canvas, renderer, camera, draw: () => renderer.render(scene, camera) };
  if (aa === 'fxaa') {
    const composer = new EffectComposer(renderer);
    composer.addPass(new RenderPass(scene, camera));
    composer.addPass(new OutputPass());
    const fxaa = new FXAAPass();
    composer.addPass(fxaa);
    composer.setSize(width, height);
    view.draw = () => composer.render();
    view.composer = composer;
  }
  view.axes = frameFront(camera, box, width / height);
  return view;
}

function setWeights(mesh, frame, morph) {
  const w = mesh.morphTargetInfluences;
  // The same curve as `facsrig bench`: every target, every frame, 0.05..0.95.
  for (let t = 0; t < w.length; ++t) w[t] = morph ? 0.5 + 0.45 * Math.sin(0.07 * frame + 0.9 * t) : 0;
}

// Render and read back `frames` frames; wall ms per frame, and the browser's
// CPU ms per frame (all its processes), asked of the runner around the loop.
async function timeLoop(view, mesh, frames, morph, pixels, w, h) {
  const gl = view.renderer.getContext();
  const warm = 10;
  for (let f = 0; f < warm; ++f) {
    setWeights(mesh, f, morph);
    view.draw();
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  }
  const cpu0 = await window.browserCpuMs();
  const t0 = performance.now();
  for (let f = 0; f < frames; ++f) {
    setWeights(mesh, warm + f, morph);
    view.draw();
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  }
  const wall = (performance.now() - t0) / frames;
  const cpu = ((await window.browserCpuMs()) - cpu0) / frames;
  return { fps: 1000 / wall, wallMs: wall, cpuMs: cpu };
}

async function loadModel(url) {
  const gltf = await new GLTFLoader().loadAsync(url);
  let mesh = null, vertices = 0, triangles = 0;
  gltf.scene.traverse((o) => {
    if (!o.isMesh) return;
    if (o.morphTargetInfluences && (!mesh || o.morphTargetInfluences.length > mesh.morphTargetInfluences.length)) mesh = o;
    vertices += o.geometry.attributes.position.count;
    triangles += (o.geometry.index ? o.geometry.index.count : o.geometry.attributes.position.count) / 3;
    // Keep the file's colour and roughness, but as the material a user picks.
    const m = o.material;
    o.material = new THREE.MeshStandardMaterial({ color: m.color, roughness: m.roughness, metalness: m.metalness,
                                                 map: m.map, normalMap: m.normalMap, side: m.side });
  });
  if (!mesh) throw new Error(`${url}: no mesh with morph targets`);
  // The rest pose's box, as facsrig frames it (three's own geometry box
  // also spans every morph target's extent, which would frame wider).
  gltf.scene.updateMatrixWorld(true);
  const box = new THREE.Box3();
  gltf.scene.traverse((o) => {
    if (o.isMesh) box.union(new THREE.Box3().setFromBufferAttribute(o.geometry.attributes.position).applyMatrix4(o.matrixWorld));
  });
  return { scene: gltf.scene, mesh, box, vertices, triangles, targets: mesh.morphTargetInfluences.length };
}

// Renders one neutral still as PNG data, to hold against `facsrig render`.
function still(view, mesh) {
  setWeights(mesh, 0, false);
  view.draw();
  return view.canvas.toDataURL('image/png');
}

window.runBench = async function (opts) {
  const model = await loadModel(opts.model);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0.42, 0.43, 0.45);
  scene.add(model.scene);
  const results = [];
  let info = null;
  for (const [w, h] of opts.sizes) {
    for (const aa of opts.aa) {
      const view = makeView(scene, model.mesh, model.box, w, h, aa);
      addLights(scene, view.camera, view.axes);
      info = info || rendererInfo(view.renderer.getContext());
      const pixels = new Uint8Array(w * h * 4);
      const row = { size: `${w}x${h}`, aa, samples: view.renderer.getContext().getParameter(view.renderer.getContext().SAMPLES) };
      row.static = await timeLoop(view, model.mesh, opts.frames, false, pixels, w, h);
      row.morph = await timeLoop(view, model.mesh, opts.frames, true, pixels, w, h);
      if (opts.stills) row.png = still(view, model.mesh);
      results.push(row);
      scene.children.filter((c) => c.isLight).forEach((l) => { scene.remove(l); if (l.target) scene.remove(l.target); });
      if (view.composer) view.composer.dispose();
      view.renderer.dispose();
      view.renderer.forceContextLoss();
      view.canvas.remove();
    }
  }
  return { info, model: { vertices: model.vertices, triangles: model.triangles, targets: model.targets }, results, three: THREE.REVISION };
};
