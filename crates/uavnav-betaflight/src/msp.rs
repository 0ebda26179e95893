//! The MultiWii Serial Protocol (v1) on the SITL's UART1 (TCP 5761), for
//! the one question we ask it: `MSP_STATUS_EX` (150) — is it armed, in
//! ANGLE mode, and what holds arming off. Frames are `$M<`, payload size,
//! command, payload, and the XOR of size, command and payload; answers
//! start `$M>` (`$M!` for a command it does not know).

/// `MSP_STATUS_EX`.
pub const STATUS_EX: u8 = 150;

/// A request for `cmd` with no payload.
pub fn request(cmd: u8) -> [u8; 6] {
    [b'$', b'M', b'<', 0, cmd, cmd]
}

/// The names of Betaflight's arming-disable flags, bit by bit
/// (`fc/runtime_config.h`, as its CLI `status` prints them).
const FLAG_NAMES: [&str; 29] = [
    "NOGYRO",
    "FAILSAFE",
    "RXLOSS",
    "NOTDISARMED",
    "BOXFAILSAFE",
    "RUNAWAY",
    "CRASH",
    "THROTTLE",
    "ANGLE",
    "BOOTGRACE",
    "NOPREARM",
    "LOAD",
    "CALIB",
    "CLI",
    "CMS",
    "BST",
    "MSP",
    "PARALYZE",
    "GPS",
    "RESCUE",
    "DSHOTTELEM",
    "REBOOT",
    "DSHOTBITBANG",
    "ACCCALIB",
    "MOTORPROTOCOL",
    "CRASHFLIP",
    "ALTHOLD",
    "POSHOLD",
    "ARMSWITCH",
];

/// What `MSP_STATUS_EX` says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Status {
    /// The flight-mode bits in the order of its active boxes: bit 0 is
    /// ARM (always active), bit 1 ANGLE (active with an accelerometer).
    modes: u32,
    /// Why it will not arm: one bit per reason.
    arming_disabled: u32,
}

impl Status {
    pub fn armed(&self) -> bool {
        self.modes & 1 != 0
    }

    pub fn angle_mode(&self) -> bool {
        self.modes & 2 != 0
    }

    /// Whether nothing but the ARM switch itself holds arming off.
    pub fn may_arm(&self) -> bool {
        self.arming_disabled & !(1 << 28) == 0
    }

    /// The reasons arming is held off, as the CLI names them.
    pub fn reasons(&self) -> String {
        let names: Vec<&str> = FLAG_NAMES
            .iter()
            .enumerate()
            .filter(|(bit, _)| self.arming_disabled >> bit & 1 != 0)
            .map(|(_, n)| *n)
            .collect();
        if names.is_empty() {
            "none".into()
        } else {
            names.join(" ")
        }
    }
}

/// Finds the first complete `STATUS_EX` answer in `bytes`: the status and
/// how many bytes it and what came before it took. `None` while it is
/// incomplete; other frames and noise before it are skipped.
pub fn parse_status(bytes: &[u8]) -> Option<(Status, usize)> {
    let mut from = 0;
    while let Some(i) = bytes[from..].windows(3).position(|w| w == b"$M>").map(|i| from + i) {
        let (size, cmd) = (*bytes.get(i + 3)? as usize, *bytes.get(i + 4)?);
        let payload = bytes.get(i + 5..i + 5 + size)?;
        let checksum = *bytes.get(i + 5 + size)?;
        let sum = payload.iter().fold(size as u8 ^ cmd, |x, b| x ^ b);
        from = i + 6 + size;
        if cmd != STATUS_EX || sum != checksum {
            continue;
        }
        // u16 cycle time, u16 I²C errors, u16 sensors, u32 modes, u8 PID
        // profile, u16 load, u8 profile count, u8 rate profile, then a
        // count of further mode bytes, those bytes, a flag count and the
        // u32 arming-disable flags.
        let u32_at = |k: usize| payload.get(k..k + 4).map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]));
        let extra = *payload.get(15)? as usize;
        let status = Status { modes: u32_at(6)?, arming_disabled: u32_at(16 + extra + 1)? };
        return Some((status, from));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An answer framed by hand: its checksum the XOR of size, command and
    /// payload.
    fn answer(cmd: u8, payload: &[u8]) -> Vec<u8> {
        let mut f = vec![b'$', b'M', b'>', payload.len() as u8, cmd];
        f.extend_from_slice(payload);
        f.push(payload.iter().fold(payload.len() as u8 ^ cmd, |x, b| x ^ b));
        f
    }

    fn status_payload(modes: u32, extra: &[u8], flags: u32) -> Vec<u8> {
        let mut p = vec![0xe8, 0x03, 0, 0, 0x21, 0];
        p.extend(modes.to_le_bytes());
        p.extend([0, 5, 0, 4, 0, extra.len() as u8]);
        p.extend(extra);
        p.push(29);
        p.extend(flags.to_le_bytes());
        p.extend([0, 0, 0, 4]);
        p
    }

    #[test]
    fn the_request_is_framed_with_its_checksum() {
        assert_eq!(request(STATUS_EX), [36, 77, 60, 0, 150, 150]);
    }

    #[test]
    fn status_by_hand() {
        // RXLOSS (bit 2) and CALIB (bit 12), disarmed, ANGLE on, one extra
        // mode byte; another frame and noise before it.
        let mut bytes = b"xx".to_vec();
        bytes.extend(answer(101, &[1, 2, 3]));
        bytes.extend(answer(STATUS_EX, &status_payload(0b10, &[0xff], (1 << 2) | (1 << 12))));
        let (s, used) = parse_status(&bytes).unwrap();
        assert_eq!(used, bytes.len());
        assert!(!s.armed() && s.angle_mode() && !s.may_arm());
        assert_eq!(s.reasons(), "RXLOSS CALIB");
        // Only the switch held off: may arm; then armed.
        let (s, _) = parse_status(&answer(STATUS_EX, &status_payload(0b01, &[], 1 << 28))).unwrap();
        assert!(s.armed() && s.may_arm() && s.reasons() == "ARMSWITCH");
    }

    #[test]
    fn incomplete_or_corrupt_answers_are_not_read() {
        let full = answer(STATUS_EX, &status_payload(1, &[], 0));
        assert!(parse_status(&full[..full.len() - 1]).is_none());
        let mut bad = full.clone();
        bad[8] ^= 1;
        assert!(parse_status(&bad).is_none());
    }
}
