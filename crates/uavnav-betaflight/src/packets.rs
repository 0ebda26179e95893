//! Betaflight SITL's UDP packets (`src/platform/SIMULATOR/target/SITL/
//! target.h` of firmware 4.6), little-endian C structs, and the frames they
//! are in. Our world is ENU with the body FLU; the SITL's state packet
//! wants the body rates and the accelerometer's specific force in FRD and
//! the attitude as the rotation FRD → NED (the Gazebo/ArduPilot
//! convention its plugin used). Motor outputs come back in [0, 1], in
//! PX4's quad-X order, ours (the SITL remaps its own motor order to it).

use glam::{DMat3, DQuat, DVec3};
use uavnav_sim::vehicle::rigid_body::Body;

/// State in: UDP to port 9003 (`fdm_packet`, 18 doubles).
pub const STATE_PORT: u16 = 9003;
/// RC in: UDP to port 9004 (`rc_packet`).
pub const RC_PORT: u16 = 9004;
/// Motor outputs out: UDP from the SITL to port 9002 (`servo_packet`).
pub const SERVO_PORT: u16 = 9002;
/// UART1 (MSP and the CLI) as a TCP server.
pub const CLI_PORT: u16 = 5761;

/// Sea-level pressure (Pa) and its fall with height (ρ g, Pa/m).
const P0: f64 = 101_325.0;
const DP_DZ: f64 = 1.225 * 9.80665;

/// ENU → NED and FLU → FRD: both swap or flip axes, rotations of 180°.
const ENU_TO_NED: DMat3 = DMat3::from_cols_array(&[0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0]);
const FLU_TO_FRD: DMat3 = DMat3::from_cols_array(&[1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0]);

/// A body vector in FLU as FRD.
pub fn frd(v: DVec3) -> DVec3 {
    FLU_TO_FRD * v
}

/// The attitude FLU → ENU as FRD → NED.
pub fn ned_attitude(q: DQuat) -> DQuat {
    // R_ned_frd = M_enu→ned · R_enu_flu · M_frd→flu (M_frd→flu = M_flu→frd).
    DQuat::from_mat3(&(ENU_TO_NED * DMat3::from_quat(q) * FLU_TO_FRD)).normalize()
}

/// The state packet of `body` at sim time `t`, its accelerometer reading
/// the specific force `specific_force` (world).
pub fn state(t: f64, body: &Body, specific_force: DVec3) -> [u8; 144] {
    let q = body.q;
    let gyro = frd(body.w);
    let accel = frd(q.inverse() * specific_force);
    let att = ned_attitude(q);
    // With USE_VIRTUAL_GPS the SITL reads position as (longitude,
    // latitude, altitude) and velocity as ENU; it flies no GPS mode here.
    let v = body.v;
    // timestamp, gyro (3), accelerometer (3), attitude (w, x, y, z),
    // velocity (3), position (3), pressure.
    let fields = [t]
        .into_iter()
        .chain(gyro.to_array())
        .chain(accel.to_array())
        .chain([att.w, att.x, att.y, att.z])
        .chain(v.to_array())
        .chain([0.0, 0.0, body.p.z, P0 - DP_DZ * body.p.z]);
    let mut out = [0u8; 144];
    for (chunk, f) in out.chunks_exact_mut(8).zip(fields) {
        chunk.copy_from_slice(&f.to_le_bytes());
    }
    out
}

/// RC channels, µs (1000–2000): roll, pitch, throttle, yaw (Betaflight's
/// default AETR map), then the aux switches.
pub const CHANNELS: usize = 16;

/// The RC packet at sim time `t`.
pub fn rc(t: f64, channels: &[u16; CHANNELS]) -> [u8; 40] {
    let mut out = [0u8; 40];
    out[..8].copy_from_slice(&t.to_le_bytes());
    for (chunk, c) in out[8..].chunks_exact_mut(2).zip(channels) {
        chunk.copy_from_slice(&c.to_le_bytes());
    }
    out
}

/// The motor outputs of a servo packet (4 floats), if it is one.
pub fn servo(bytes: &[u8]) -> Option<[f64; 4]> {
    if bytes.len() != 16 {
        return None;
    }
    let mut out = [0.0; 4];
    for (o, chunk) in out.iter_mut().zip(bytes.chunks_exact(4)) {
        *o = f32::from_le_bytes([chunk[0], chunk[1], chunk[2], chunk[3]]) as f64;
    }
    out.iter().all(|u| u.is_finite()).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doubles(b: &[u8]) -> Vec<f64> {
        b.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect()
    }

    /// Level at rest the accelerometer reads −g on FRD's z (a specific
    /// force of +g up), the attitude is NED's identity at heading north; a
    /// roll to the right (FLU: about +x) is a positive FRD roll rate.
    #[test]
    fn frames_by_hand() {
        // Heading north in ENU is yaw 90° (from east towards north).
        let body =
            Body { w: DVec3::new(0.1, 0.2, 0.3), ..Body::at_rest(DVec3::new(0.0, 0.0, 2.0), 90f64.to_radians()) };
        let f = doubles(&state(1.5, &body, DVec3::new(0.0, 0.0, 9.81)));
        assert_eq!(f[0], 1.5);
        assert_eq!(&f[1..4], &[0.1, -0.2, -0.3]);
        assert!((f[4]).abs() < 1e-12 && (f[5]).abs() < 1e-12 && (f[6] + 9.81).abs() < 1e-12);
        let att = DQuat::from_xyzw(f[8], f[9], f[10], f[7]);
        assert!(att.angle_between(DQuat::IDENTITY) < 1e-9, "{att:?}");
        assert!((f[16] - 2.0).abs() < 1e-12 && (f[17] - (P0 - DP_DZ * 2.0)).abs() < 1e-9);
        // Heading east (yaw 0 in ENU) is NED yaw +90°: FRD x along NED y.
        let east = ned_attitude(DQuat::IDENTITY);
        assert!((east * DVec3::X - DVec3::Y).length() < 1e-12);
        // Nose up by 10° in ENU is a nose-up pitch in NED: FRD x gains −z (up).
        let up = ned_attitude(DQuat::from_rotation_y(-10f64.to_radians()));
        assert!(((up * DVec3::X).z + 10f64.to_radians().sin()).abs() < 1e-12);
    }

    #[test]
    fn rc_and_servo_layouts() {
        let mut ch = [1500u16; CHANNELS];
        ch[2] = 1000;
        let b = rc(2.0, &ch);
        assert_eq!(f64::from_le_bytes(b[..8].try_into().unwrap()), 2.0);
        assert_eq!(u16::from_le_bytes([b[12], b[13]]), 1000);
        let mut s = Vec::new();
        for u in [0.1f32, 0.2, 0.3, 0.4] {
            s.extend(u.to_le_bytes());
        }
        assert_eq!(servo(&s).unwrap().map(|u| (u * 10.0).round()), [1.0, 2.0, 3.0, 4.0]);
        assert!(servo(&s[..12]).is_none());
        // Hostile packets: too long, or a motor output that is not finite.
        assert!(servo(&[s.as_slice(), &[0u8; 4]].concat()).is_none());
        for bad in [f32::NAN, f32::INFINITY] {
            s[4..8].copy_from_slice(&bad.to_le_bytes());
            assert!(servo(&s).is_none(), "{bad} was taken");
        }
    }
}
