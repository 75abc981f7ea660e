#pragma once
/// The page's own scripts (apps/report/page.cpp inlines them after three.js).
namespace asmplan::report {

/// Installed first in <head>: records console errors and uncaught exceptions for the self-test.
inline constexpr const char* kErrorHookJs = R"JS(
window.reportErrors = [];
(function () {
  const original = console.error.bind(console);
  console.error = function (...args) { window.reportErrors.push(args.map(String).join(' ')); original(...args); };
  window.addEventListener('error', e => window.reportErrors.push(String(e.message || e.type)), true);
  window.addEventListener('unhandledrejection', e => window.reportErrors.push('unhandled rejection: ' + String(e.reason)));
})();
)JS";

/// The 3-D view (parts of the GLB shown in plan order up to the slider's step) and the self-test.
inline constexpr const char* kViewerJs = R"JS(
(function () {
  const data = JSON.parse(document.getElementById('report-data').textContent);
  const viewer = window.reportViewer = { loaded: false, meshes: 0, drawn: -1 };
  const box = document.getElementById('viewer');
  const slider = document.getElementById('step-slider');
  const stepLabel = document.getElementById('step-label');
  function bytesOf(base64) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return bytes.buffer;
  }
  if (box && data.glb) {
    const width = box.clientWidth || 800, height = box.clientHeight || 420;
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(width, height);
    renderer.setClearColor(0xffffff);
    box.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    const camera = new THREE.PerspectiveCamera(35, width / height, 1, 1e6);
    camera.up.set(0, 0, 1);  // asmplan's assemblies are z up
    scene.add(new THREE.AmbientLight(0xffffff, 0.45));
    const light = new THREE.DirectionalLight(0xffffff, 0.7);
    camera.add(light);
    scene.add(camera);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    const draw = () => { renderer.render(scene, camera); viewer.drawn = renderer.info.render.calls; };
    controls.addEventListener('change', draw);
    const parts = [];
    function showSteps(count) {
      parts.forEach((object, i) => { object.visible = i < count; });
      if (stepLabel) stepLabel.textContent = count + ' / ' + parts.length + ': ' + (data.order[count - 1] || '');
      draw();
    }
    new THREE.GLTFLoader().parse(bytesOf(data.glb), '', gltf => {
      const root = gltf.scene;
      root.traverse(object => {
        if (!object.isMesh) return;
        // Lambert with flat normals: the exported meshes carry no normals, and glTF's default
        // metallic material renders black without an environment map.
        object.material = new THREE.MeshLambertMaterial({ color: object.material.color, flatShading: true,
                                                          side: THREE.DoubleSide });
        viewer.meshes += 1;
      });
      scene.add(root);
      data.order.forEach(name => { const object = root.getObjectByName(name); if (object) parts.push(object); });
      const bounds = new THREE.Box3().setFromObject(root);
      const centre = bounds.getCenter(new THREE.Vector3());
      const radius = bounds.getSize(new THREE.Vector3()).length() / 2;
      camera.position.copy(centre).add(new THREE.Vector3(1, -1.6, 1.1).normalize().multiplyScalar(radius * 3.2));
      camera.near = radius / 100; camera.far = radius * 100; camera.updateProjectionMatrix();
      controls.target.copy(centre);
      controls.update();
      if (slider) {
        slider.max = String(parts.length);
        slider.value = String(parts.length);
        slider.addEventListener('input', () => showSteps(Number(slider.value)));
      }
      showSteps(parts.length);
      viewer.loaded = parts.length === data.order.length && parts.length > 0;
      selfTest();
    }, error => { window.reportErrors.push('glTF: ' + String(error && error.message || error)); selfTest(); });
  } else {
    selfTest();
  }

  // #selftest: what the browser test checks, as JSON in <pre id="selftest-result">.
  function selfTest() {
    if (location.hash !== '#selftest') return;
    // Pictures are data URIs: decoded once the window's load event has fired.
    if (document.readyState !== 'complete') { window.addEventListener('load', selfTest); return; }
    const result = { errors: window.reportErrors, pictures: [], viewer: { loaded: viewer.loaded, meshes: viewer.meshes },
                     pareto: Array.from(document.querySelectorAll('svg.pareto-plot')).map(svg => svg.querySelectorAll('circle.marker').length),
                     rates: Array.from(document.querySelectorAll('svg.rate-plot')).map(svg => svg.querySelectorAll('rect.bar').length),
                     planners: Array.from(document.querySelectorAll('svg.planner-plot')).map(svg => [svg.querySelectorAll('rect.bar').length,
                                                                                                    svg.querySelectorAll('line.error-bar').length]),
                     absent: Array.from(document.querySelectorAll('.absent')).map(e => e.closest('section').id) };
    document.querySelectorAll('img.picture').forEach(img => result.pictures.push({ id: img.dataset.id,
      decoded: img.complete && img.naturalWidth > 0, width: img.naturalWidth, height: img.naturalHeight,
      expected: [Number(img.dataset.width), Number(img.dataset.height)] }));
    if (slider && viewer.loaded) {
      const drawn = [];
      for (const value of [1, Math.ceil(Number(slider.max) / 2), Number(slider.max)]) {
        slider.value = String(value);
        slider.dispatchEvent(new Event('input'));
        drawn.push([value, viewer.drawn]);
      }
      result.viewer.drawn = drawn;
    }
    const out = document.createElement('pre');
    out.id = 'selftest-result';
    out.textContent = JSON.stringify(result);
    document.body.appendChild(out);
  }
})();
)JS";

}  // namespace asmplan::report
