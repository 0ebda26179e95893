//! Top-view pictures of an episode, for Gymnasium's `render_mode="rgb_array"`:
//! the obstacles as a height map over the workspace, the goal, and the
//! vehicle with its heading. Pixels are RGB, row-major, row 0 at the top
//! (north, +y), as image arrays are read.

use crate::world::World;
use glam::{DVec2, DVec3};

/// An RGB picture, `height × width × 3` bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<u8>,
}

pub const GROUND: [u8; 3] = [236, 234, 222];
/// An obstacle whose top is at or above the vehicle: it blocks level flight.
pub const BLOCKING: [u8; 3] = [64, 68, 88];
pub const GOAL: [u8; 3] = [40, 160, 60];
pub const VEHICLE: [u8; 3] = [210, 40, 40];
/// A moving obstacle, where it is at the picture's instant.
pub const MOVER: [u8; 3] = [230, 140, 30];

impl Image {
    pub fn new(width: usize, height: usize, fill: [u8; 3]) -> Self {
        Image { width, height, rgb: fill.repeat(width * height) }
    }

    pub fn pixel(&self, col: usize, row: usize) -> [u8; 3] {
        let i = 3 * (row * self.width + col);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    fn put(&mut self, col: i64, row: i64, c: [u8; 3]) {
        if col >= 0 && row >= 0 && (col as usize) < self.width && (row as usize) < self.height {
            let i = 3 * (row as usize * self.width + col as usize);
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    /// A filled disc of radius `r` pixels centred on pixel coordinates `c`.
    pub fn disc(&mut self, c: DVec2, r: f64, colour: [u8; 3]) {
        let r = r.max(0.5);
        for row in (c.y - r).floor() as i64..=(c.y + r).ceil() as i64 {
            for col in (c.x - r).floor() as i64..=(c.x + r).ceil() as i64 {
                if (DVec2::new(col as f64 + 0.5, row as f64 + 0.5) - c).length() <= r {
                    self.put(col, row, colour);
                }
            }
        }
    }

    /// A line `w` pixels wide from `a` to `b` (pixel coordinates).
    pub fn line(&mut self, a: DVec2, b: DVec2, w: f64, colour: [u8; 3]) {
        let n = ((b - a).length().ceil() as usize).max(1) * 2;
        for k in 0..=n {
            self.disc(a.lerp(b, k as f64 / n as f64), w / 2.0, colour);
        }
    }
}

/// Maps the workspace's xy rectangle into a `width × height` picture,
/// keeping the aspect ratio (one scale for both axes), centred.
#[derive(Clone, Copy, Debug)]
pub struct TopViewFrame {
    min: DVec2,
    max: DVec2,
    /// Pixels per metre.
    pub scale: f64,
    offset: DVec2,
}

impl TopViewFrame {
    pub fn new(min: DVec2, max: DVec2, width: usize, height: usize) -> Self {
        let span = (max - min).max(DVec2::splat(1e-9));
        let scale = (width as f64 / span.x).min(height as f64 / span.y);
        let offset = (DVec2::new(width as f64, height as f64) - span * scale) / 2.0;
        TopViewFrame { min, max, scale, offset }
    }

    /// Pixel coordinates (column, row; continuous) of a world point.
    pub fn to_pixel(&self, p: DVec2) -> DVec2 {
        DVec2::new(self.offset.x + (p.x - self.min.x) * self.scale, self.offset.y + (self.max.y - p.y) * self.scale)
    }

    /// The world point at the centre of a pixel.
    pub fn to_world(&self, col: usize, row: usize) -> DVec2 {
        DVec2::new(
            self.min.x + (col as f64 + 0.5 - self.offset.x) / self.scale,
            self.max.y - (row as f64 + 0.5 - self.offset.y) / self.scale,
        )
    }
}

/// The shade of a pixel whose tallest obstacle top is `top` metres
/// (0: bare ground) when the vehicle flies at `altitude`: blocking
/// obstacles are dark, lower ones lighter the lower they are.
pub fn shade(top: f64, altitude: f64) -> [u8; 3] {
    if top <= 0.0 {
        GROUND
    } else if top >= altitude {
        BLOCKING
    } else {
        let f = (top / altitude.max(1e-9)).clamp(0.0, 1.0);
        let mix = |lo: u8, hi: u8| (lo as f64 + (hi as f64 - lo as f64) * f).round() as u8;
        [mix(196, 112), mix(196, 116), mix(184, 136)]
    }
}

/// The top view of `world` at episode time `t` (movers drawn where they
/// are then) with the vehicle at `pos` heading `yaw` and the goal at `goal`
/// (drawn with radius `goal_radius` metres).
#[allow(clippy::too_many_arguments)]
pub fn top_view(
    world: &World,
    t: f64,
    pos: DVec3,
    yaw: f64,
    goal: DVec3,
    goal_radius: f64,
    width: usize,
    height: usize,
) -> Image {
    let ws = &world.scene.workspace;
    let frame = TopViewFrame::new(ws.min_xy(), ws.max_xy(), width, height);
    let mut img = Image::new(width, height, [255, 255, 255]);
    let mut scratch = crate::world::Scratch::default();
    for row in 0..height {
        for col in 0..width {
            let p = frame.to_world(col, row);
            if p.x < ws.x[0] || p.x > ws.x[1] || p.y < ws.y[0] || p.y > ws.y[1] {
                continue;
            }
            img.put(col as i64, row as i64, shade(world.top_height(p, &mut scratch), pos.z));
        }
    }
    for m in &world.scene.movers {
        let b = m.at(t).aabb();
        let c = frame.to_pixel(((b.min + b.max) * 0.5).truncate());
        let r = 0.5 * (b.max - b.min).truncate().max_element() * frame.scale;
        img.disc(c, r.max(1.5), MOVER);
    }
    let g = frame.to_pixel(goal.truncate());
    img.disc(g, (goal_radius * frame.scale).max(3.0), GOAL);
    let v = frame.to_pixel(pos.truncate());
    let len = (0.03 * width.min(height) as f64).max(6.0);
    // Pixel rows grow southwards, so the heading's y flips.
    img.line(v, v + DVec2::new(yaw.cos(), -yaw.sin()) * len, 2.0, VEHICLE);
    img.disc(v, (0.012 * width.min(height) as f64).max(2.5), VEHICLE);
    img
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_round_trips_and_keeps_aspect() {
        // A 200 m × 100 m workspace in a 100 × 100 picture: 0.5 px/m, centred vertically.
        let f = TopViewFrame::new(DVec2::new(-100.0, 0.0), DVec2::new(100.0, 100.0), 100, 100);
        assert_eq!(f.scale, 0.5);
        assert_eq!(f.to_pixel(DVec2::new(-100.0, 100.0)), DVec2::new(0.0, 25.0));
        assert_eq!(f.to_pixel(DVec2::new(100.0, 0.0)), DVec2::new(100.0, 75.0));
        assert_eq!(f.to_world(0, 25), DVec2::new(-99.0, 99.0));
    }

    #[test]
    fn top_view_puts_obstacles_goal_and_vehicle_where_they_are() {
        use crate::geometry::{Cylinder, Primitive, Sphere};
        use crate::scene::{GoalSpec, Scene, Workspace};
        // A 100 m square at 1 px/m: world (x, y) is pixel (x + 50, 50 - y).
        let tall =
            Primitive::Cylinder(Cylinder { center: DVec2::new(20.0, 20.0), radius: 5.0, z_min: 0.0, z_max: 30.0 });
        let low = Primitive::Sphere(Sphere { center: DVec3::new(-20.0, -20.0, 1.0), radius: 3.0 });
        let scene = Scene {
            name: "t".into(),
            workspace: Workspace { x: [-50.0, 50.0], y: [-50.0, 50.0], z: [0.0, 40.0] },
            start: DVec3::new(0.0, 0.0, 5.0),
            start_yaw: 0.0,
            goal: GoalSpec::Fixed { position: DVec3::new(-30.0, 30.0, 5.0) },
            obstacles: vec![tall, low],
            movers: Vec::new(),
        };
        let world = World::new(scene);
        let img = top_view(&world, 0.0, DVec3::new(0.0, 0.0, 5.0), 0.0, DVec3::new(-30.0, 30.0, 5.0), 1.0, 100, 100);
        assert_eq!(img.pixel(70, 30), BLOCKING); // the cylinder's centre, (20, 20)
        assert_eq!(img.pixel(70, 33), BLOCKING); // (20.5, 16.5): 3.5 m from its axis
        assert_eq!(img.pixel(70, 36), GROUND); // (20.5, 13.5): 6.5 m from its axis
                                               // The pixel centre (-19.5, -20.5) is 0.5 m off the sphere's axis in x and y: its top there is 1 + √8.5 m, below the 5 m flight.
        assert_eq!(img.pixel(30, 70), shade(1.0 + 8.5f64.sqrt(), 5.0));
        assert_eq!(img.pixel(20, 20), GOAL); // (-30, 30)
        assert_eq!(img.pixel(50, 50), VEHICLE);
        assert_eq!(img.pixel(56, 50), VEHICLE); // the heading line points east (yaw 0)
        assert_eq!(img.pixel(50, 56), GROUND);
        assert_eq!(img.pixel(10, 90), GROUND);
    }

    #[test]
    fn shades_by_height_against_altitude() {
        assert_eq!(shade(0.0, 5.0), GROUND);
        assert_eq!(shade(5.0, 5.0), BLOCKING);
        assert_eq!(shade(2.5, 5.0), [154, 156, 160]);
    }
}
