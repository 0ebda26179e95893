"""The observation front end of an exported policy, in NumPy: what a flight
stack computes from its depth image and state estimate to feed a model
exported without ``--front-end`` (``uavnav export RUN --format onnx``).

It is the reference for docs/export.md and is tested against the
simulator's own observation (tests/python/test_export.py). The parameters
come from the model's metadata, e.g. with ONNX Runtime::

    session = onnxruntime.InferenceSession("policy.onnx")
    front = FrontEnd.from_metadata(session.get_modelmeta().custom_metadata_map)
    obs = front.observation(depth, position, yaw, goal, start_distance, command)
    action = session.run(None, {"observation": obs[None]})[0][0]
"""

from __future__ import annotations

import json
import math

import numpy as np


class FrontEnd:
    """The band risks of Eq. 7 (or, for a policy that sees a grid or an
    image, its cells) and the normalised state of Eq. 9 (3D) or Eq. 13
    (2D), each component clipped to [0, 1]."""

    def __init__(self, camera: dict, task: dict):
        self.width, self.height = int(camera["width"]), int(camera["height"])
        self.range, self.bands = float(camera["range"]), int(camera["bands"])
        # "all" rows (the default) or the rows above the horizon only.
        self.rows = self.height // 2 if camera.get("rows") == "above_horizon" else self.height
        # "bands" (the default), "grid" (5 x 5 by default) or "image" (12 x 16).
        self.seen = camera.get("observation", "bands")
        default = [12, 16] if self.seen == "image" else [5, 5]
        self.cells_shape = tuple(camera.get("cells") or default)
        self.three_d = task["mode"] == "3d"
        self.dz_scale, self.v_xy_max, self.v_z_max = task["dz_scale"], task["v_xy_max"], task["v_z_max"]

    @classmethod
    def from_metadata(cls, props: dict) -> "FrontEnd":
        """From an exported model's metadata properties (``uavnav.camera``, ``uavnav.task``)."""
        return cls(json.loads(props["uavnav.camera"]), json.loads(props["uavnav.task"]))

    def band_risks(self, depth: np.ndarray) -> np.ndarray:
        """``1 - min(d, range)/range`` per band over its columns and the rows
        read; ``depth`` is ``(height, width)`` planar depth in metres, invalid
        pixels as NaN or at least the range."""
        d = np.asarray(depth, dtype=np.float64)
        if d.shape != (self.height, self.width):
            raise ValueError(f"depth has shape {d.shape}: expected ({self.height}, {self.width})")
        d = np.where(np.isnan(d), self.range, np.minimum(d, self.range))[: self.rows]
        d_min = d.reshape(self.rows, self.bands, self.width // self.bands).min(axis=(0, 2))
        return np.clip(1.0 - d_min / self.range, 0.0, 1.0)

    def cells(self, depth: np.ndarray) -> np.ndarray:
        """A grid's or an image's cells from the image: each the least depth
        of the pixels whose centres it holds (pixel (i, j) of the rows read
        is in cell (floor((i + 1/2) rows / R), floor((j + 1/2) cols / W))),
        over the range, quantised to round(255 x)/255. The simulator trains
        on the exact minimum over each cell's solid angle, which is never
        farther and also keeps a pole between two pixels' rays."""
        d = np.asarray(depth, dtype=np.float64)
        if d.shape != (self.height, self.width):
            raise ValueError(f"depth has shape {d.shape}: expected ({self.height}, {self.width})")
        d = np.where(np.isnan(d), self.range, np.minimum(d, self.range))[: self.rows]
        rows, cols = self.cells_shape
        r = (2 * np.arange(self.rows) + 1) * rows // (2 * self.rows)
        c = (2 * np.arange(self.width) + 1) * cols // (2 * self.width)
        out = np.full(rows * cols, self.range)
        np.minimum.at(out, (r[:, None] * cols + c[None, :]).ravel(), d.ravel())
        return np.round(255.0 * np.clip(out / self.range, 0.0, 1.0)) / 255.0

    def observation(self, depth, position, yaw, goal, start_distance, command) -> np.ndarray:
        """The float32 observation: risks (or cells), then d_xy, [dz], dpsi, v_xy, [v_z]
        (metadata ``uavnav.observation``). ``position`` and ``goal`` are x, y, z
        in metres, ``yaw`` in radians, ``start_distance`` d_0 in metres,
        ``command`` the velocity command in force (v_xy, v_z) in m/s."""
        (x, y, z), (xg, yg, zg) = position, goal
        dx, dy = xg - x, yg - y
        # Eq. 12, wrapped into (-pi, pi].
        dpsi = math.remainder(math.atan2(dy, dx) - yaw, 2.0 * math.pi)
        if dpsi <= -math.pi:
            dpsi += 2.0 * math.pi
        state = [math.hypot(dx, dy) / start_distance]
        if self.three_d:
            state.append((z - zg) / (2.0 * self.dz_scale) + 0.5)
        state += [dpsi / (2.0 * math.pi) + 0.5, command[0] / self.v_xy_max]
        if self.three_d:
            state.append(command[1] / (2.0 * self.v_z_max) + 0.5)
        visual = self.band_risks(depth) if self.seen == "bands" else self.cells(depth)
        out = np.concatenate([visual, np.clip(state, 0.0, 1.0)])
        return out.astype(np.float32)
