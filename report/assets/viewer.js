// report.html's 3D view (compiled into screwmesh, cli/report_html.cpp): the glb of
// window.SCREWMESH_VIEW (report-assets/view.js, base64, so that nothing is fetched from disk)
// drawn with the three.js bundle (report-assets/three-viewer.js, window.SCREWMESH_THREE). A
// linkage plays its animation "cycle" with play/pause and a slider for the input angle θ; a task
// with no linkage stands still. window.SCREWMESH_VIEWER tells a test when the first frame is drawn.
(function () {
  'use strict';
  const T = window.SCREWMESH_THREE, view = window.SCREWMESH_VIEW;
  const canvas = document.getElementById('view-canvas');
  const state = window.SCREWMESH_VIEWER = { ready: false, playing: false, error: null };
  const fail = (what) => {
    state.error = String(what);
    const p = document.createElement('p');
    p.className = 'fail';
    p.textContent = '3D view: ' + state.error;
    canvas.parentNode.appendChild(p);
  };
  if (!T || !view || !canvas) return fail('three.js or the model is missing from report-assets/');

  // The glb's bytes from base64.
  const binary = atob(view.glb);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);

  let renderer;
  try {
    renderer = new T.WebGLRenderer({ canvas, antialias: true });
  } catch (e) {
    return fail('this browser gives no WebGL (' + (e && e.message ? e.message : e) + ')');
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new T.Scene();
  scene.background = new T.Color(0xf4f5f7);
  scene.add(new T.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
  const camera = new T.PerspectiveCamera(35, 1, 1e-4, 100);
  const key = new T.DirectionalLight(0xffffff, 2.2);
  key.position.set(1, 2, 3);
  camera.add(key);  // the key light turns with the camera, so every side can be seen lit
  scene.add(camera);
  const controls = new T.OrbitControls(camera, canvas);

  const resize = () => {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * renderer.getPixelRatio()) || canvas.height !== Math.round(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(1, h);
      camera.updateProjectionMatrix();
    }
  };

  // Input angle θ (degrees) ↔ animation time, through the keys (view.theta_deg, one per key time).
  const interpolate = (xs, ys, x) => {
    if (x <= xs[0]) return ys[0];
    for (let i = 1; i < xs.length; ++i)
      if (x <= xs[i]) return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - xs[i - 1]) / ((xs[i] - xs[i - 1]) || 1);
    return ys[ys.length - 1];
  };

  new T.GLTFLoader().parse(bytes.buffer, '', (gltf) => {
    const root = gltf.scene;
    scene.add(root);
    const clip = view.moves ? gltf.animations.find((a) => a.name === 'cycle') : null;
    if (view.moves && !clip) return fail(view.source + ' has no animation "cycle"');
    const mixer = clip ? new T.AnimationMixer(root) : null;
    if (mixer) mixer.clipAction(clip).play();

    // Frame the camera on the bounding sphere of everything the motion sweeps, at every key of the
    // cycle: the sphere fits the narrower of the two fields of view, so no pose leaves the canvas.
    const box = new T.Box3();
    const keys = clip ? clip.tracks[0].times : [0];
    for (const t of keys) {
      if (mixer) mixer.setTime(t);
      root.updateMatrixWorld(true);
      box.union(new T.Box3().setFromObject(root));
    }
    if (mixer) mixer.setTime(0);
    resize();  // the canvas's aspect, not the camera's initial 1
    // The box's bounding sphere: its centre, half its diagonal (the bundle has no T.Sphere).
    const centre = box.getCenter(new T.Vector3());
    const radius = Math.max(box.getSize(new T.Vector3()).length() / 2, 1e-6);
    const half = Math.min((camera.fov * Math.PI) / 360, Math.atan(Math.tan((camera.fov * Math.PI) / 360) * camera.aspect));
    const distance = (radius / Math.sin(half)) * 1.05;
    camera.position.copy(centre).add(new T.Vector3(1.0, 0.7, 1.3).normalize().multiplyScalar(distance));
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();

    let time = 0;
    const slider = document.getElementById('angle'), shown = document.getElementById('angle-value');
    const button = document.getElementById('play');
    const times = clip ? Array.from(clip.tracks[0].times) : [];
    const thetas = clip && view.theta_deg.length === times.length ? view.theta_deg : times;
    const showTime = () => {
      mixer.setTime(time);
      const theta = interpolate(times, thetas, time);
      slider.value = theta;
      shown.textContent = 'θ = ' + theta.toFixed(1) + (thetas === times ? ' s' : '°');
    };
    if (clip) {
      slider.min = thetas[0];
      slider.max = thetas[thetas.length - 1];
      state.playing = true;
      button.addEventListener('click', () => {
        state.playing = !state.playing;
        button.textContent = state.playing ? 'Pause' : 'Play';
      });
      slider.addEventListener('input', () => {  // dragging the angle pauses the motion there
        state.playing = false;
        button.textContent = 'Play';
        time = interpolate(thetas, times, Number(slider.value));
        showTime();
      });
      showTime();
    }
    let last = performance.now();
    const frame = (now) => {
      const dt = (now - last) / 1000;
      last = now;
      if (clip && state.playing) {
        time = (time + dt) % clip.duration;
        showTime();
      }
      resize();
      controls.update();
      renderer.render(scene, camera);
      state.ready = true;
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }, (error) => fail(error && error.message ? error.message : error));
})();
