//! `uavnav-tensorboard`: TensorBoard event files, scalars against steps, readable by
//! TensorBoard's own loader. No maintained crate writes the format, so this
//! is the format itself: TensorFlow's `Event` protobuf (the fields we use,
//! by `prost`'s derive) in TFRecord framing — a little-endian u64 length,
//! its masked CRC-32C, the bytes, their masked CRC-32C.
//!
//! A resumed run writes a new file that opens with a `SessionLog START` at
//! the first step after the checkpoint: TensorBoard then drops what earlier
//! files logged from that step on (the steps the run does again), as it
//! does for TensorFlow's own restarts. The JSONL logs stay what reports read.

#![deny(clippy::unwrap_used)]

use prost::Message;
use std::io::Write;
use std::path::{Path, PathBuf};

/// An event file that cannot be created or written, in one line.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("{}: {message}", path.display())]
pub struct EventError {
    pub path: PathBuf,
    pub message: String,
}

fn err(path: &Path, message: String) -> EventError {
    EventError { path: path.to_path_buf(), message }
}

/// `tensorflow.Event`: wall time, step, and one of its payloads.
#[derive(Clone, PartialEq, Message)]
struct Event {
    #[prost(double, tag = "1")]
    wall_time: f64,
    #[prost(int64, tag = "2")]
    step: i64,
    #[prost(string, optional, tag = "3")]
    file_version: Option<String>,
    #[prost(message, optional, tag = "5")]
    summary: Option<Summary>,
    // (6 is the deprecated `log_message`.)
    #[prost(message, optional, tag = "7")]
    session_log: Option<SessionLog>,
}

#[derive(Clone, PartialEq, Message)]
struct Summary {
    #[prost(message, repeated, tag = "1")]
    value: Vec<Value>,
}

/// `Summary.Value` with a `simple_value`. The value is a member of a oneof
/// in TensorFlow's message, so it must be written even when it is 0 (an
/// absent member is no value): hence `optional`, which prost always encodes.
#[derive(Clone, PartialEq, Message)]
struct Value {
    #[prost(string, tag = "1")]
    tag: String,
    #[prost(float, optional, tag = "2")]
    simple_value: Option<f32>,
}

#[derive(Clone, PartialEq, Message)]
struct SessionLog {
    /// 1 = START.
    #[prost(int32, tag = "1")]
    status: i32,
}

/// TFRecord's CRC: CRC-32C, rotated right by 15 bits, plus a constant.
fn masked_crc(bytes: &[u8]) -> u32 {
    let c = crc32c::crc32c(bytes);
    c.rotate_right(15).wrapping_add(0xa282_ead8)
}

/// One TFRecord around `data`.
fn record(data: &[u8]) -> Vec<u8> {
    let len = (data.len() as u64).to_le_bytes();
    let mut out = Vec::with_capacity(data.len() + 16);
    out.extend_from_slice(&len);
    out.extend_from_slice(&masked_crc(&len).to_le_bytes());
    out.extend_from_slice(data);
    out.extend_from_slice(&masked_crc(data).to_le_bytes());
    out
}

/// An open event file of a run's `tb/` folder; every write is flushed.
#[derive(Debug)]
pub struct EventFile {
    path: PathBuf,
    file: std::fs::File,
}

impl EventFile {
    /// A new file in `dir` for a session whose first env step is `step`
    /// (0 for a new run): named so that it sorts after the run's earlier
    /// files (TensorBoard reads them in name order), opening with the file
    /// version and, for a resumed session, the restart marker.
    pub fn create(dir: &Path, step: u64) -> Result<Self, EventError> {
        std::fs::create_dir_all(dir).map_err(|e| err(dir, format!("cannot create: {e}")))?;
        let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
        let path = dir.join(format!("events.out.tfevents.{secs:010}.uavnav.from{step:012}"));
        let file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .map_err(|e| err(&path, format!("cannot create: {e}")))?;
        let mut f = EventFile { path, file };
        f.write(Event { file_version: Some("brain.Event:2".into()), ..event(0) })?;
        if step > 0 {
            f.write(Event { session_log: Some(SessionLog { status: 1 }), ..event(step) })?;
        }
        Ok(f)
    }

    /// Scalars `(tag, value)` at env step `step`.
    pub fn scalars(&mut self, step: u64, values: &[(String, f64)]) -> Result<(), EventError> {
        let value = values.iter().map(|(tag, v)| Value { tag: tag.clone(), simple_value: Some(*v as f32) }).collect();
        self.write(Event { summary: Some(Summary { value }), ..event(step) })
    }

    fn write(&mut self, e: Event) -> Result<(), EventError> {
        let bytes = record(&e.encode_to_vec());
        self.file
            .write_all(&bytes)
            .and_then(|_| self.file.flush())
            .map_err(|e| err(&self.path, format!("cannot write: {e}")))
    }
}

fn event(step: u64) -> Event {
    let wall_time = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64());
    Event { wall_time, step: step as i64, ..Default::default() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masked_crc_of_known_values() {
        // CRC-32C("123456789") = 0xE3069283 (the standard check value).
        assert_eq!(crc32c::crc32c(b"123456789"), 0xE306_9283);
        // Rotated right by 15 and offset, worked out by hand: 0xC78AB0E5.
        assert_eq!(masked_crc(b"123456789"), 0xC78A_B0E5);
    }

    #[test]
    fn a_record_frames_its_bytes() {
        let r = record(b"abc");
        assert_eq!(&r[..8], &3u64.to_le_bytes());
        assert_eq!(&r[12..15], b"abc");
        assert_eq!(r.len(), 8 + 4 + 3 + 4);
        assert_eq!(u32::from_le_bytes(r[15..19].try_into().unwrap()), masked_crc(b"abc"));
    }
}
