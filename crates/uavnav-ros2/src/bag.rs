//! A rosbag2 recording: one MCAP file (profile `ros2`, each message its CDR
//! bytes on a channel whose schema is its `.msg` definition) and the
//! `metadata.yaml` that `ros2 bag` and `rosbags` open a bag by (format
//! version 5, ROS 2 Humble's). The metadata is written as JSON, which is
//! YAML's flow style and read by every YAML reader. A bag is written under
//! `DIR.partial/` and renamed to `DIR` when it is finished, so a killed
//! recording never leaves a bag that looks whole.

use crate::msgs::{definitions, to_cdr, Message};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum BagError {
    #[error("{0}: already exists; a recording never replaces one (choose another --record directory)")]
    Exists(PathBuf),
    #[error("{path}: {message}")]
    Io { path: PathBuf, message: String },
}

fn io(path: &Path) -> impl Fn(String) -> BagError + '_ {
    move |message| BagError::Io { path: path.to_path_buf(), message }
}

/// A channel of a bag: its topic, type and count.
struct Channel {
    id: u16,
    topic: String,
    type_name: String,
    count: u64,
}

/// A rosbag2 being recorded (`Bag::create`, `write`, `finish`).
pub struct Bag {
    dir: PathBuf,
    partial: PathBuf,
    file: String,
    mcap: mcap::Writer<BufWriter<File>>,
    channels: Vec<Channel>,
    times: Option<(u64, u64)>,
}

/// A channel's handle (`Bag::channel`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ChannelId(usize);

impl Bag {
    /// A new bag at `dir`, which must not exist; a `DIR.partial` left by a
    /// killed recording is replaced.
    pub fn create(dir: &Path) -> Result<Bag, BagError> {
        if dir.exists() {
            return Err(BagError::Exists(dir.to_path_buf()));
        }
        let name = dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "bag".into());
        let partial = dir.with_file_name(format!("{name}.partial"));
        if partial.exists() {
            std::fs::remove_dir_all(&partial).map_err(|e| io(&partial)(e.to_string()))?;
        }
        std::fs::create_dir_all(&partial).map_err(|e| io(&partial)(e.to_string()))?;
        let file = format!("{name}_0.mcap");
        let path = partial.join(&file);
        let out = BufWriter::new(File::create(&path).map_err(|e| io(&path)(e.to_string()))?);
        let mcap = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("uavnav ", env!("CARGO_PKG_VERSION")))
            .compression(None)
            .create(out)
            .map_err(|e| io(&path)(e.to_string()))?;
        Ok(Bag { dir: dir.to_path_buf(), partial, file, mcap, channels: Vec::new(), times: None })
    }

    /// The channel of `topic` carrying `M` (its schema from `definitions`).
    pub fn channel<M: Message>(&mut self, topic: &str) -> Result<ChannelId, BagError> {
        let type_name = format!("{}/msg/{}", M::PACKAGE, M::NAME);
        let path = self.partial.join(&self.file);
        let def = definitions::schema(&format!("{}/{}", M::PACKAGE, M::NAME))
            .ok_or_else(|| io(&path)(format!("{type_name} has no definition to record")))?;
        let schema =
            self.mcap.add_schema(&type_name, "ros2msg", def.as_bytes()).map_err(|e| io(&path)(e.to_string()))?;
        let meta = BTreeMap::from([("offered_qos_profiles".to_string(), String::new())]);
        let id = self.mcap.add_channel(schema, topic, "cdr", &meta).map_err(|e| io(&path)(e.to_string()))?;
        self.channels.push(Channel { id, topic: topic.to_string(), type_name, count: 0 });
        Ok(ChannelId(self.channels.len() - 1))
    }

    /// `m` on channel `c`, logged at `time_ns` (simulated time, ns).
    pub fn write<M: Message>(&mut self, c: ChannelId, m: &M, time_ns: u64) -> Result<(), BagError> {
        let ch = &mut self.channels[c.0];
        let header = mcap::records::MessageHeader {
            channel_id: ch.id,
            sequence: ch.count as u32,
            log_time: time_ns,
            publish_time: time_ns,
        };
        ch.count += 1;
        self.times = Some(self.times.map_or((time_ns, time_ns), |(a, b)| (a.min(time_ns), b.max(time_ns))));
        let path = self.partial.join(&self.file);
        self.mcap.write_to_known_channel(&header, &to_cdr(m)).map_err(|e| io(&path)(e.to_string()))
    }

    /// Ends the MCAP file, writes `metadata.yaml` and moves the bag to its
    /// directory; returns it.
    pub fn finish(mut self) -> Result<PathBuf, BagError> {
        let path = self.partial.join(&self.file);
        self.mcap.finish().map_err(|e| io(&path)(e.to_string()))?;
        let mut out = self.mcap.into_inner();
        out.flush().map_err(|e| io(&path)(e.to_string()))?;
        out.get_ref().sync_all().map_err(|e| io(&path)(e.to_string()))?;
        let (start, end) = self.times.unwrap_or((0, 0));
        let count: u64 = self.channels.iter().map(|c| c.count).sum();
        let meta = Metadata {
            rosbag2_bagfile_information: Info {
                version: 5,
                storage_identifier: "mcap",
                duration: Nanoseconds { nanoseconds: end - start },
                starting_time: SinceEpoch { nanoseconds_since_epoch: start },
                message_count: count,
                topics_with_message_count: self
                    .channels
                    .iter()
                    .map(|c| TopicCount {
                        topic_metadata: Topic {
                            name: &c.topic,
                            r#type: &c.type_name,
                            serialization_format: "cdr",
                            offered_qos_profiles: "",
                        },
                        message_count: c.count,
                    })
                    .collect(),
                compression_format: "",
                compression_mode: "",
                relative_file_paths: vec![&self.file],
                files: vec![FileInfo {
                    path: &self.file,
                    starting_time: SinceEpoch { nanoseconds_since_epoch: start },
                    duration: Nanoseconds { nanoseconds: end - start },
                    message_count: count,
                }],
            },
        };
        let yaml = self.partial.join("metadata.yaml");
        let text = serde_json::to_string_pretty(&meta).map_err(|e| io(&yaml)(e.to_string()))?;
        std::fs::write(&yaml, text + "\n").map_err(|e| io(&yaml)(e.to_string()))?;
        std::fs::rename(&self.partial, &self.dir).map_err(|e| io(&self.dir)(e.to_string()))?;
        Ok(self.dir)
    }
}

#[derive(Serialize)]
struct Metadata<'a> {
    rosbag2_bagfile_information: Info<'a>,
}

#[derive(Serialize)]
struct Info<'a> {
    version: u32,
    storage_identifier: &'a str,
    duration: Nanoseconds,
    starting_time: SinceEpoch,
    message_count: u64,
    topics_with_message_count: Vec<TopicCount<'a>>,
    compression_format: &'a str,
    compression_mode: &'a str,
    relative_file_paths: Vec<&'a str>,
    files: Vec<FileInfo<'a>>,
}

#[derive(Serialize)]
struct Nanoseconds {
    nanoseconds: u64,
}

#[derive(Serialize)]
struct SinceEpoch {
    nanoseconds_since_epoch: u64,
}

#[derive(Serialize)]
struct TopicCount<'a> {
    topic_metadata: Topic<'a>,
    message_count: u64,
}

#[derive(Serialize)]
struct Topic<'a> {
    name: &'a str,
    r#type: &'a str,
    serialization_format: &'a str,
    offered_qos_profiles: &'a str,
}

#[derive(Serialize)]
struct FileInfo<'a> {
    path: &'a str,
    starting_time: SinceEpoch,
    duration: Nanoseconds,
    message_count: u64,
}
