//! msgpack-RPC on a byte stream, both sides (the server's and our client's): a request is `[0, msgid, method, params]`,
//! a notification `[2, method, params]`, a response `[1, msgid, error,
//! result]` with `error` nil on success. AirSim's server (rpclib) reports a
//! failed or unknown call as an error string; the Python client raises it
//! as `msgpackrpc.error.RPCError`.

use rmpv::Value;
use std::io::{Read, Write};

/// One incoming message.
#[derive(Clone, Debug, PartialEq)]
pub enum Incoming {
    Request {
        msgid: u32,
        method: String,
        params: Vec<Value>,
    },
    Notification {
        method: String,
        params: Vec<Value>,
    },
    /// The answer to request `msgid` (what a client reads).
    Response {
        msgid: u32,
        outcome: Result<Value, Value>,
    },
}

#[derive(Debug, thiserror::Error)]
pub enum RpcError {
    /// The peer closed the stream between messages.
    #[error("the connection closed")]
    Closed,
    /// No message within the stream's read timeout.
    #[error("no answer within the timeout")]
    Timeout,
    #[error("cannot read a msgpack message: {0}")]
    Decode(String),
    /// A message longer than the reader's limit (`limits.rs`).
    #[error("a message is longer than {0} bytes, the limit (--max-request-bytes)")]
    TooLong(u64),
    #[error("not a msgpack-RPC message: {0}")]
    Malformed(String),
    #[error("cannot write: {0}")]
    Io(#[from] std::io::Error),
}

/// Reads the next message; `Closed` at a clean end of stream.
pub fn read(r: &mut impl Read) -> Result<Incoming, RpcError> {
    read_at_most(r, u64::MAX)
}

/// Reads the next message of at most `max_bytes` bytes, counted as they
/// arrive (a length header only says how much is to come); `TooLong` past it.
pub fn read_at_most(r: &mut impl Read, max_bytes: u64) -> Result<Incoming, RpcError> {
    let mut counted = r.take(max_bytes);
    let decoded = rmpv::decode::read_value(&mut counted);
    if decoded.is_err() && counted.limit() == 0 {
        return Err(RpcError::TooLong(max_bytes));
    }
    let v = match decoded {
        Ok(v) => v,
        Err(rmpv::decode::Error::InvalidMarkerRead(e)) if e.kind() == std::io::ErrorKind::UnexpectedEof => {
            return Err(RpcError::Closed)
        }
        Err(rmpv::decode::Error::InvalidMarkerRead(e) | rmpv::decode::Error::InvalidDataRead(e))
            if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) =>
        {
            return Err(RpcError::Timeout)
        }
        Err(e) => return Err(RpcError::Decode(e.to_string())),
    };
    let Value::Array(items) = &v else { return Err(RpcError::Malformed(format!("{v}"))) };
    let params = |p: &Value| match p {
        Value::Array(a) => Ok(a.clone()),
        other => Err(RpcError::Malformed(format!("params {other} is not an array"))),
    };
    let name = |m: &Value| m.as_str().map(str::to_string).ok_or_else(|| RpcError::Malformed(format!("method {m}")));
    match items.as_slice() {
        [kind, id, method, p] if kind.as_u64() == Some(0) => Ok(Incoming::Request {
            msgid: id
                .as_u64()
                .and_then(|x| u32::try_from(x).ok())
                .ok_or_else(|| RpcError::Malformed(format!("msgid {id}")))?,
            method: name(method)?,
            params: params(p)?,
        }),
        [kind, id, error, result] if kind.as_u64() == Some(1) => Ok(Incoming::Response {
            msgid: id
                .as_u64()
                .and_then(|x| u32::try_from(x).ok())
                .ok_or_else(|| RpcError::Malformed(format!("msgid {id}")))?,
            outcome: if error.is_nil() { Ok(result.clone()) } else { Err(error.clone()) },
        }),
        [kind, method, p] if kind.as_u64() == Some(2) => {
            Ok(Incoming::Notification { method: name(method)?, params: params(p)? })
        }
        _ => Err(RpcError::Malformed(format!("{v}"))),
    }
}

/// Writes request `msgid`, a call of `method` with `params`.
pub fn request(w: &mut impl Write, msgid: u32, method: &str, params: Vec<Value>) -> Result<(), RpcError> {
    write(w, &Value::Array(vec![Value::from(0), Value::from(msgid), Value::from(method), Value::Array(params)]))
}

fn write(w: &mut impl Write, msg: &Value) -> Result<(), RpcError> {
    let mut buf = Vec::new();
    rmpv::encode::write_value(&mut buf, msg).map_err(|e| RpcError::Io(std::io::Error::other(e)))?;
    w.write_all(&buf)?;
    w.flush()?;
    Ok(())
}

/// Writes the response to request `msgid`: `Ok(result)` or `Err(message)`.
pub fn respond(w: &mut impl Write, msgid: u32, outcome: Result<Value, String>) -> Result<(), RpcError> {
    let (error, result) = match outcome {
        Ok(v) => (Value::Nil, v),
        Err(e) => (Value::from(e), Value::Nil),
    };
    write(w, &Value::Array(vec![Value::from(1), Value::from(msgid), error, result]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_reads_back_and_a_response_is_the_four_element_form() {
        let mut buf = Vec::new();
        let req = Value::Array(vec![0.into(), 7.into(), "ping".into(), Value::Array(vec![])]);
        rmpv::encode::write_value(&mut buf, &req).unwrap();
        let got = read(&mut buf.as_slice()).unwrap();
        assert_eq!(got, Incoming::Request { msgid: 7, method: "ping".into(), params: vec![] });
        assert!(matches!(read(&mut [].as_slice()), Err(RpcError::Closed)));

        let mut out = Vec::new();
        respond(&mut out, 7, Ok(Value::Boolean(true))).unwrap();
        // fixarray(4), 1, 7, nil, true — by the msgpack spec.
        assert_eq!(out, [0x94, 0x01, 0x07, 0xc0, 0xc3]);
        let mut out = Vec::new();
        respond(&mut out, 8, Err("no".into())).unwrap();
        assert_eq!(out, [0x94, 0x01, 0x08, 0xa2, b'n', b'o', 0xc0]);
        // And a client reads them back as responses.
        assert_eq!(
            read(&mut out.as_slice()).unwrap(),
            Incoming::Response { msgid: 8, outcome: Err(Value::from("no")) }
        );
        let mut req = Vec::new();
        request(&mut req, 9, "ping", vec![]).unwrap();
        assert_eq!(req, [0x94, 0x00, 0x09, 0xa4, b'p', b'i', b'n', b'g', 0x90]);
    }
}
