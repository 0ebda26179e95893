//! A blocking msgpack-RPC client for an AirSim server (AirSim, Colosseum,
//! or `uavnav airsim-server`): what our `airsim` env backend speaks. A call
//! can be sent without waiting for its answer (`send`, later `wait`), as the
//! Python client's `*Async` calls are: a paused server answers a `move*`
//! call only once `simContinueForTime` has run it out.

use crate::rpc::{self, Incoming, RpcError};
use rmpv::Value;
use serde::de::DeserializeOwned;
use std::collections::HashMap;
use std::io::{BufReader, BufWriter};
use std::net::{TcpStream, ToSocketAddrs};
use std::time::Duration;

#[derive(Debug, thiserror::Error)]
pub enum ClientError {
    #[error("cannot reach the AirSim server at {addr}: {message}")]
    Connect { addr: String, message: String },
    #[error("AirSim call {method} failed: {message}")]
    Call { method: String, message: String },
    #[error("AirSim call {method} answered {answer}, which is not what AirSim answers: {message}")]
    Answer { method: String, answer: String, message: String },
    #[error("the connection to the AirSim server failed: {0}")]
    Transport(#[from] RpcError),
}

pub struct Client {
    addr: String,
    input: BufReader<TcpStream>,
    output: BufWriter<TcpStream>,
    next_id: u32,
    /// Answers read while waiting for another call's, by msgid.
    early: HashMap<u32, Result<Value, Value>>,
    /// Method names of the calls sent and not yet answered, by msgid.
    sent: HashMap<u32, String>,
}

impl Client {
    /// Connects, with `timeout` for the connection and for every answer.
    pub fn connect(host: &str, port: u16, timeout: Duration) -> Result<Self, ClientError> {
        let addr = format!("{host}:{port}");
        let fail = |message: String| ClientError::Connect { addr: addr.clone(), message };
        let target = addr.to_socket_addrs().map_err(|e| fail(e.to_string()))?.next();
        let target = target.ok_or_else(|| fail("the name resolves to no address".into()))?;
        let stream = TcpStream::connect_timeout(&target, timeout).map_err(|e| fail(e.to_string()))?;
        let _ = stream.set_nodelay(true);
        stream.set_read_timeout(Some(timeout)).map_err(|e| fail(e.to_string()))?;
        let input = BufReader::new(stream.try_clone().map_err(|e| fail(e.to_string()))?);
        Ok(Client {
            addr,
            input,
            output: BufWriter::new(stream),
            next_id: 0,
            early: HashMap::new(),
            sent: HashMap::new(),
        })
    }

    pub fn addr(&self) -> &str {
        &self.addr
    }

    /// Sends a call; its answer is read by [`Client::wait`].
    pub fn send(&mut self, method: &str, params: Vec<Value>) -> Result<u32, ClientError> {
        let id = self.next_id;
        self.next_id = self.next_id.wrapping_add(1);
        rpc::request(&mut self.output, id, method, params)?;
        self.sent.insert(id, method.to_string());
        Ok(id)
    }

    /// The answer to call `id`, keeping the answers to others that come first.
    pub fn wait(&mut self, id: u32) -> Result<Value, ClientError> {
        let method = self.sent.remove(&id).unwrap_or_default();
        let outcome = loop {
            if let Some(o) = self.early.remove(&id) {
                break o;
            }
            match rpc::read(&mut self.input)? {
                Incoming::Response { msgid, outcome } if msgid == id => break outcome,
                Incoming::Response { msgid, outcome } => {
                    self.early.insert(msgid, outcome);
                }
                // A server's notification to its client: nothing we use.
                Incoming::Notification { .. } => {}
                Incoming::Request { method, .. } => {
                    return Err(RpcError::Malformed(format!("the server sent a request ({method})")).into())
                }
            }
        };
        outcome.map_err(|e| ClientError::Call {
            method,
            message: e.as_str().map_or_else(|| e.to_string(), str::to_string),
        })
    }

    /// A call and its answer, read as `T`.
    pub fn call<T: DeserializeOwned>(&mut self, method: &str, params: Vec<Value>) -> Result<T, ClientError> {
        let id = self.send(method, params)?;
        let v = self.wait(id)?;
        rmpv::ext::from_value(v.clone()).map_err(|e| ClientError::Answer {
            method: method.to_string(),
            answer: short(&v),
            message: e.to_string(),
        })
    }
}

/// A value for an error line: at most 120 characters.
fn short(v: &Value) -> String {
    let s = v.to_string();
    match s.char_indices().nth(120) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s,
    }
}
