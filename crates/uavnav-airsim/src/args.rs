//! A call's msgpack arguments read as typed values (missing or nil optional
//! ones taking AirSim's defaults), the checks on them, and an answer record
//! written as AirSim writes it. Errors are the one-line messages the client
//! receives as `RPCError`.

use rmpv::Value;
use serde::de::DeserializeOwned;

/// A record as AirSim sends it: a msgpack map keyed by field name.
pub fn record<T: serde::Serialize>(x: &T) -> Result<Value, String> {
    let bytes = rmp_serde::to_vec_named(x).map_err(|e| e.to_string())?;
    rmpv::decode::read_value(&mut bytes.as_slice()).map_err(|e| e.to_string())
}

pub fn arg<T: DeserializeOwned>(p: &[Value], i: usize) -> Result<T, String> {
    let v = p.get(i).ok_or_else(|| format!("argument {i} is missing"))?;
    rmpv::ext::from_value(v.clone()).map_err(|e| format!("argument {i} ({v}): {e}"))
}

pub fn arg_or<T: DeserializeOwned>(p: &[Value], i: usize, default: T) -> Result<T, String> {
    match p.get(i) {
        None | Some(Value::Nil) => Ok(default),
        Some(_) => arg(p, i),
    }
}

pub fn finite(what: &str, x: f64) -> Result<f64, String> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(format!("{what} = {x} is not allowed: expected a finite number >= 0"))
    }
}

/// A `move*` duration or timeout, cut to what one call may run.
pub fn duration(x: f64) -> Result<f64, String> {
    if x >= 0.0 && !x.is_nan() {
        Ok(x.min(crate::limits::MAX_SECONDS))
    } else {
        Err(format!("duration = {x} is not allowed: expected a number >= 0 (seconds)"))
    }
}

pub fn positive(what: &str, x: f64) -> Result<f64, String> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{what} = {x} is not allowed: expected a finite number > 0"))
    }
}
