// The static world of one map, in our frame (x east, y north, z up, metres):
// the ground, the workspace's bounds, the obstacles as their shapes shaded by
// height, the start, and the region goals are drawn from. The scene format is
// docs/scene-format.md (a box turns about z by yaw_deg; a cylinder stands
// from z_min to z_max; a sphere is a centre and a radius).
import * as THREE from 'three';

export const OUTCOME_COLOURS = {
  success: 0x1e963c,
  collision: 0xd22828,
  out_of_bounds: 0xf09614,
  timeout: 0x787878,
  running: 0x787878,
};

const UNIT_BOX = new THREE.BoxGeometry(1, 1, 1);
// three's cylinder stands along y; ours along z.
const UNIT_CYLINDER = new THREE.CylinderGeometry(1, 1, 1, 20).rotateX(Math.PI / 2);
const UNIT_SPHERE = new THREE.SphereGeometry(1, 18, 12);

/** The height an obstacle's top reaches. */
function top(o) {
  if (o.type === 'box') return o.center[2] + o.half_extents[2];
  if (o.type === 'cylinder') return o.z_max;
  return o.center[2] + o.radius;
}

/** Light and warm for low obstacles, dark blue-grey for the tallest. */
export function shade(height, tallest) {
  const f = Math.min(1, Math.max(0, height / Math.max(tallest, 1e-9)));
  const mix = (lo, hi) => (lo + (hi - lo) * f) / 255;
  return new THREE.Color(mix(226, 64), mix(214, 76), mix(184, 112));
}

/** Position, turn and size of a unit shape placed as `o` (at displacement `d`). */
export function placement(o, d = [0, 0, 0]) {
  const m = new THREE.Matrix4();
  const q = new THREE.Quaternion();
  if (o.type === 'box') {
    q.setFromAxisAngle(new THREE.Vector3(0, 0, 1), ((o.yaw_deg || 0) * Math.PI) / 180);
    const h = o.half_extents;
    m.compose(new THREE.Vector3(o.center[0] + d[0], o.center[1] + d[1], o.center[2] + d[2]), q,
      new THREE.Vector3(2 * h[0], 2 * h[1], 2 * h[2]));
  } else if (o.type === 'cylinder') {
    m.compose(new THREE.Vector3(o.center[0] + d[0], o.center[1] + d[1], 0.5 * (o.z_min + o.z_max) + d[2]), q,
      new THREE.Vector3(o.radius, o.radius, o.z_max - o.z_min));
  } else {
    m.compose(new THREE.Vector3(o.center[0] + d[0], o.center[1] + d[1], o.center[2] + d[2]), q,
      new THREE.Vector3(o.radius, o.radius, o.radius));
  }
  return m;
}

export function unitGeometry(type) {
  return type === 'box' ? UNIT_BOX : type === 'cylinder' ? UNIT_CYLINDER : UNIT_SPHERE;
}

/** One instanced mesh per shape type; returns the group and how many were drawn. */
function obstacles(scene) {
  const group = new THREE.Group();
  group.name = 'obstacles';
  const tallest = Math.max(...scene.obstacles.map(top));
  let drawn = 0;
  for (const type of ['box', 'cylinder', 'sphere']) {
    const list = scene.obstacles.filter((o) => o.type === type);
    if (!list.length) continue;
    const mesh = new THREE.InstancedMesh(unitGeometry(type), new THREE.MeshLambertMaterial(), list.length);
    list.forEach((o, i) => {
      mesh.setMatrixAt(i, placement(o));
      mesh.setColorAt(i, shade(top(o), tallest));
    });
    mesh.instanceMatrix.needsUpdate = true;
    mesh.instanceColor.needsUpdate = true;
    group.add(mesh);
    drawn += list.length;
  }
  return { group, drawn };
}

function line(points, colour, opacity = 1) {
  const g = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2])));
  return new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity }));
}

/** The region goals are drawn from (docs/scene-format.md, `goal`). */
function goalRegion(scene) {
  const g = scene.goal;
  const [sx, sy] = scene.start;
  if (g.type === 'ring') {
    const pts = [];
    for (let i = 0; i <= 128; i++) {
      const b = (2 * Math.PI * i) / 128;
      pts.push([sx + g.radius * Math.cos(b), sy + g.radius * Math.sin(b), g.altitude]);
    }
    return line(pts, 0x1e963c, 0.6);
  }
  if (g.type === 'square_boundary') {
    const h = g.half;
    return line([[sx - h, sy - h, g.altitude], [sx + h, sy - h, g.altitude], [sx + h, sy + h, g.altitude],
      [sx - h, sy + h, g.altitude], [sx - h, sy - h, g.altitude]], 0x1e963c, 0.6);
  }
  const p = g.position;
  const m = new THREE.Mesh(new THREE.SphereGeometry(0.6, 12, 8), new THREE.MeshBasicMaterial({ color: 0x1e963c }));
  m.position.set(p[0], p[1], p[2]);
  return m;
}

/** A three.js scene holding the static world of `view` (one `scenes[i]`
 * entry of the page data); `stats.obstacles` counts what was drawn. */
export function buildWorld(view) {
  const scene = view.scene;
  const root = new THREE.Scene();
  root.background = new THREE.Color(0xdfe8ee);
  root.add(new THREE.HemisphereLight(0xffffff, 0x8a8f80, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.4);
  sun.position.set(0.4, -0.6, 1);
  root.add(sun);

  const w = scene.workspace;
  const [cx, cy] = [(w.x[0] + w.x[1]) / 2, (w.y[0] + w.y[1]) / 2];
  const [lx, ly] = [w.x[1] - w.x[0], w.y[1] - w.y[0]];
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(lx * 1.1, ly * 1.1),
    new THREE.MeshLambertMaterial({ color: 0xc4c4b8 }));
  ground.position.set(cx, cy, -0.01);
  ground.name = 'ground';
  root.add(ground);

  const bounds = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(lx, ly, w.z[1] - w.z[0])),
    new THREE.LineBasicMaterial({ color: 0x4060a0, transparent: true, opacity: 0.5 }));
  bounds.position.set(cx, cy, (w.z[0] + w.z[1]) / 2);
  bounds.name = 'workspace';
  root.add(bounds);

  const obs = obstacles(scene);
  root.add(obs.group);

  const start = new THREE.Mesh(new THREE.ConeGeometry(0.8, 2, 16).rotateX(Math.PI / 2),
    new THREE.MeshLambertMaterial({ color: 0x2070d0 }));
  start.position.set(scene.start[0], scene.start[1], scene.start[2]);
  start.name = 'start';
  root.add(start);
  root.add(goalRegion(scene));
  return { root, stats: { obstacles: obs.drawn }, extent: Math.max(lx, ly), centre: [cx, cy] };
}

/** The moving obstacles of `scene` as meshes placed at path time 0; a
 * replay moves them by each step's displacement (`placement(shape, d)`). */
export function moverMeshes(scene) {
  return (scene.movers || []).map((mv) => {
    const mesh = new THREE.Mesh(unitGeometry(mv.shape.type), new THREE.MeshLambertMaterial({ color: 0x7a4fb0 }));
    mesh.matrixAutoUpdate = false;
    mesh.matrix.copy(placement(mv.shape));
    return { shape: mv.shape, mesh };
  });
}
