// One run's flights over a world: every chosen test episode's trajectory
// coloured by outcome (the selected one bright, the others faint), and for
// the selected episode the UAV at a step, its camera frustum, the goal with
// its acceptance radius, and the moving obstacles where they were then.
import * as THREE from 'three';
import { OUTCOME_COLOURS, moverMeshes, placement } from './scene.js';

/** Roll φ and pitch θ at step k (a rigid-body vehicle's), else level. */
export function attitudeAt(ep, k) {
  const s = ep.steps;
  return s && s.roll && s.roll.length ? [s.roll[k], s.pitch[k]] : [0, 0];
}

/** ψ at step k: recorded, or (older runs) the track's heading. */
export function yawAt(ep, k) {
  if (ep.steps) return ep.steps.yaw[k];
  const t = ep.trajectory;
  const a = t[Math.max(0, Math.min(k, t.length - 2))];
  const b = t[Math.max(1, Math.min(k + 1, t.length - 1))];
  return Math.atan2(b[1] - a[1], b[0] - a[0]);
}

function uavModel() {
  const g = new THREE.Group();
  const body = new THREE.MeshLambertMaterial({ color: 0x202020 });
  g.add(new THREE.Mesh(new THREE.BoxGeometry(1.2, 0.12, 0.08).rotateZ(Math.PI / 4), body));
  g.add(new THREE.Mesh(new THREE.BoxGeometry(1.2, 0.12, 0.08).rotateZ(-Math.PI / 4), body));
  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.18, 0.6, 10).rotateZ(-Math.PI / 2),
    new THREE.MeshLambertMaterial({ color: 0xe04010 }));
  nose.position.x = 0.55;
  g.add(nose);
  return g;
}

/** The camera's viewing pyramid in the body frame (x forward, z up), out to `depth`. */
function frustum(camera, depth) {
  const th = Math.tan((camera.hfov_deg * Math.PI) / 360);
  const tv = (th * camera.height) / camera.width;
  const c = [[depth, depth * th, depth * tv], [depth, -depth * th, depth * tv],
    [depth, -depth * th, -depth * tv], [depth, depth * th, -depth * tv]];
  const seg = [];
  for (let i = 0; i < 4; i++) seg.push([0, 0, 0], c[i], c[i], c[(i + 1) % 4]);
  const g = new THREE.BufferGeometry().setFromPoints(seg.map((p) => new THREE.Vector3(...p)));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0xe04010, transparent: true, opacity: 0.7 }));
}

export class Flight {
  /** `world` from buildWorld, `view` its scenes[] entry, `run` a runs[] entry. */
  constructor(world, view, run) {
    this.view = view;
    this.run = run;
    this.group = new THREE.Group();
    this.group.name = `flights ${run.label}`;
    world.root.add(this.group);
    this.tracks = run.episodes.map((ep) => {
      const g = new THREE.BufferGeometry().setFromPoints(ep.trajectory.map((p) => new THREE.Vector3(...p)));
      const m = new THREE.LineBasicMaterial({ color: OUTCOME_COLOURS[ep.outcome], transparent: true, opacity: 0.3 });
      const l = new THREE.Line(g, m);
      this.group.add(l);
      return l;
    });
    // The UAV turns by its whole attitude (Z-Y-X: ψ, then θ, then φ); the
    // camera's frustum with it when the camera is fixed to the body, else
    // gimballed level at the heading.
    this.uav = uavModel();
    this.uav.rotation.order = 'ZYX';
    this.group.add(this.uav);
    this.camera = frustum(view.camera, Math.min(view.camera.range, 15));
    this.camera.rotation.order = 'ZYX';
    this.group.add(this.camera);
    this.goal = new THREE.Mesh(new THREE.SphereGeometry(1, 20, 14),
      new THREE.MeshLambertMaterial({ color: 0x1e963c, transparent: true, opacity: 0.35 }));
    this.group.add(this.goal);
    this.movers = moverMeshes(view.scene);
    this.movers.forEach((m) => this.group.add(m.mesh));
    this.episode = null;
  }

  /** Shows episode `i` of the run (an index into run.episodes). */
  select(i) {
    this.episode = this.run.episodes[i];
    this.tracks.forEach((l, j) => {
      l.material.opacity = j === i ? 1 : 0.35;
    });
    const ep = this.episode;
    // The selected track as a tube: WebGL draws lines one pixel wide.
    if (this.tube) {
      this.group.remove(this.tube);
      this.tube.geometry.dispose();
    }
    if (ep.trajectory.length > 1) {
      const curve = new THREE.CatmullRomCurve3(ep.trajectory.map((p) => new THREE.Vector3(...p)), false, 'centripetal');
      this.tube = new THREE.Mesh(new THREE.TubeGeometry(curve, ep.trajectory.length, 0.12, 6, false),
        new THREE.MeshLambertMaterial({ color: OUTCOME_COLOURS[ep.outcome] }));
      this.group.add(this.tube);
    }
    this.goal.position.set(...ep.goal);
    this.goal.scale.setScalar(this.view.accept_radius);
    this.setStep(0);
  }

  /** Puts the UAV and the movers where they were at step k (0..length). */
  setStep(k) {
    const ep = this.episode;
    const s = Math.max(0, Math.min(k, ep.trajectory.length - 1));
    this.step = s;
    const [roll, pitch] = attitudeAt(ep, s);
    const yaw = yawAt(ep, s);
    this.uav.position.set(...ep.trajectory[s]);
    this.uav.rotation.set(roll, pitch, yaw);
    this.camera.position.copy(this.uav.position);
    if (this.view.camera_on_body) this.camera.rotation.set(roll, pitch, yaw);
    else this.camera.rotation.set(0, 0, yaw);
    this.movers.forEach((m, j) => {
      const d = ep.movers.length ? ep.movers[Math.min(s, ep.movers.length - 1)][j] : [0, 0, 0];
      m.mesh.matrix.copy(placement(m.shape, d));
    });
  }

  /** Where mover j's shape is drawn (its matrix's translation). */
  moverPosition(j) {
    const e = this.movers[j].mesh.matrix.elements;
    return [e[12], e[13], e[14]];
  }

  /** What the page reports for tests: the UAV object's pose as drawn, and
   * where its camera's frustum looks (the direction of its x axis). */
  pose() {
    const p = this.uav.position;
    const r = this.uav.rotation;
    const look = new THREE.Vector3(1, 0, 0).applyEuler(this.camera.rotation);
    return { x: p.x, y: p.y, z: p.z, roll: r.x, pitch: r.y, yaw: r.z, camera: [look.x, look.y, look.z] };
  }
}
