// The parts of three.js (npm `three`) that report.html's 3D view uses, bundled by scripts/setup
// with esbuild into one classic script (.node/report/three-viewer.js): a page opened from disk
// (file://) may not import ES modules from other files, but may load a classic <script src>.
// `run` copies the bundle into DIR/report-assets/; no copy of three.js is committed.
import {
  AnimationMixer, Box3, Color, DirectionalLight, HemisphereLight, LoopRepeat, PerspectiveCamera, Scene,
  SRGBColorSpace, Vector3, WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

window.SCREWMESH_THREE = {
  AnimationMixer, Box3, Color, DirectionalLight, HemisphereLight, LoopRepeat, PerspectiveCamera, Scene,
  SRGBColorSpace, Vector3, WebGLRenderer, GLTFLoader, OrbitControls,
};
