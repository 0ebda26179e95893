//! From the node's inputs to the policy's observation: the depth image on
//! the trained pinhole (`camera.rs`), its band risks (Eq. 7) — or for a
//! policy that sees cells (a grid or an image) each cell's least pixel
//! depth, quantised to 8 bits — then the state of Eq. 9 or 13 from the
//! state estimate, the goal and the command in force — the simulator's
//! own functions (`DepthCamera::band_risks_of_image`, `cells_of_image`,
//! `grid_features`, `task::state::write_state`), so the observation is the
//! one the policy saw in training for the same image and pose. A cell's
//! minimum over pixels is what a real camera gives; the simulator trained
//! on the exact minimum over the cell's solid angle, which also keeps a
//! pole thinner than the pixels' spacing (docs/ros2.md).

use crate::camera::{CameraError, Intrinsics, Reprojection};
use crate::depth_image::{decode, ImageError};
use crate::msgs::sensor::{CameraInfo, Image};
use glam::DVec3;
use uavnav_sim::sensor::DepthCamera;
use uavnav_sim::task::state::{write_state, Relative};
use uavnav_sim::task::TaskConfig;

/// What the state of Eq. 9/13 is made of besides the image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// x, y, z in the world (ENU = ours), metres.
    pub position: DVec3,
    /// ψ, radians, counter-clockwise from +x.
    pub yaw: f64,
    pub goal: DVec3,
    /// d₀: the horizontal distance from where the flight to this goal began.
    pub d0: f64,
    /// The command in force: v_xy, v_z (m/s), as in training (the last
    /// setpoint sent; 0, 0 at the start).
    pub command: [f64; 2],
}

pub struct FrontEnd {
    task: TaskConfig,
    camera: DepthCamera,
    reprojection: Reprojection,
    depth: Vec<f64>,
    image: Vec<f64>,
    risks: Vec<f64>,
    /// With cells: their least depths and what the policy sees of them.
    cells: Vec<f64>,
    features: Vec<f64>,
}

impl FrontEnd {
    /// For a policy trained with `task` and `camera`, fed by the camera
    /// `info` describes (refused if it cannot stand in for the trained one).
    pub fn new(task: &TaskConfig, camera: &DepthCamera, info: &CameraInfo) -> Result<FrontEnd, CameraError> {
        let reprojection = Reprojection::new(Intrinsics::from_camera_info(info)?, camera)?;
        Ok(FrontEnd {
            task: task.clone(),
            camera: *camera,
            reprojection,
            depth: Vec::new(),
            image: vec![0.0; camera.width * camera.height],
            risks: vec![0.0; camera.bands],
            cells: Vec::new(),
            features: Vec::new(),
        })
    }

    pub fn camera(&self) -> &Intrinsics {
        self.reprojection.source()
    }

    /// The observation of `image` at `s` into `out` (the policy's obs_dim).
    pub fn observe(&mut self, image: &Image, s: &Estimate, out: &mut [f32]) -> Result<(), ImageError> {
        decode(image, self.reprojection.source(), &mut self.depth)?;
        self.reprojection.apply(&self.depth, &mut self.image);
        self.camera.band_risks_of_image(&self.image, &mut self.risks);
        let visual = match self.camera.observation.cells() {
            None => &self.risks,
            Some(_) => {
                let (rows, cols) = self.camera.grid();
                self.cells.resize(rows * cols, 0.0);
                self.features.resize(rows * cols, 0.0);
                self.camera.cells_of_image(&self.image, rows, cols, &mut self.cells);
                self.camera.grid_features(&self.cells, &mut self.features);
                &self.features
            }
        };
        let rel = Relative::new(s.position, s.yaw, s.goal);
        write_state(&self.task, visual, &rel, s.d0, s.command[0], s.command[1], out);
        Ok(())
    }

    /// The band risks of the last image observed.
    pub fn risks(&self) -> &[f64] {
        &self.risks
    }
}
