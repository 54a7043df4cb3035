// The G1 in a three.js view: a scene with a grid and lights, an orbit camera, and the robot loaded
// from the server's URDF and meshes. Shared by the live view (main.js) and the study page (study.js).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';

export const token = new URLSearchParams(location.search).get('token');
export const withToken = (path) => (token ? `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}` : path);

/// A 3D view in `el`; `view.world` is z-up like the robot's (ROS) frame.
export function makeView(el, { background = 0xf2f3f5 } = {}) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  el.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(background);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
  camera.position.set(2.6, 1.6, 2.6);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0.8, 0);
  controls.update();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 6, 2);
  scene.add(sun);
  scene.add(new THREE.GridHelper(10, 20, 0x888888, 0xcccccc));
  const world = new THREE.Group();
  world.rotation.x = -Math.PI / 2;  // z-up (ROS) inside a y-up scene
  scene.add(world);
  // Drawn on demand (a new pose, a camera move, a resize), at most once per animation frame: a
  // software-rendered WebGL view drawn continuously takes a whole core.
  let pending = false;
  const render = () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      renderer.render(scene, camera);
    });
  };
  controls.addEventListener('change', render);
  const resize = () => {
    const w = el.clientWidth, h = el.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    render();
  };
  window.addEventListener('resize', resize);
  resize();
  return { renderer, scene, camera, controls, world, resize, render };
}

/// Loads the G1 into `world`; resolves with the robot. Every request carries the token.
export function loadG1(world) {
  const loader = new URDFLoader();
  loader.packages = '';
  loader.manager.setURLModifier((url) => (url.startsWith('data:') || url.startsWith('blob:') ? url : withToken(url)));
  return new Promise((resolve, reject) => {
    loader.load('robot/g1_29dof_rev_1_0.urdf', (robot) => {
      robot.traverse((o) => {
        if (o.isMesh) o.material = new THREE.MeshStandardMaterial({ color: 0xb8bcc4, metalness: 0.2, roughness: 0.6 });
      });
      world.add(robot);
      resolve(robot);
    }, undefined, reject);
  });
}

/// Puts the robot in a pose {root: [x, y, z], quat: [x, y, z, w], q: [29]} (joint names in `joints`).
export function applyPose(robot, joints, f) {
  robot.position.set(f.root[0], f.root[1], f.root[2]);
  robot.quaternion.set(f.quat[0], f.quat[1], f.quat[2], f.quat[3]);
  for (let i = 0; i < joints.length; ++i) if (robot.joints[joints[i]]) robot.joints[joints[i]].setJointValue(f.q[i]);
}

/// A motion CSV: 36 numbers a row, no header (root x y z, quaternion x y z w, 29 joint angles).
export function parseMotionCsv(text) {
  const rows = [];
  for (const [i, line] of text.split(/\r?\n/).entries()) {
    if (!line.trim()) continue;
    const v = line.split(',').map(Number);
    if (v.length !== 36 || v.some((x) => !Number.isFinite(x))) throw new Error(`line ${i + 1}: expected 36 numbers`);
    rows.push({ root: v.slice(0, 3), quat: v.slice(3, 7), q: v.slice(7) });
  }
  if (!rows.length) throw new Error('no frames');
  return rows;
}
