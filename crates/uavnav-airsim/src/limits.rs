//! What one request to the server may ask, so that a hostile or broken
//! client cannot make it store a pose it cannot fly, or spend memory and
//! time without bound: a request's size in bytes (read through a counter:
//! a length header is never trusted to allocate), its number of images,
//! the simulated time one call may run, and finite numbers only. Each
//! refusal is an RPC error naming the value and the limit; a request past
//! the size limit ends its connection (its rest cannot be skipped safely).

use rmpv::Value;

/// The limits of one request (`uavnav airsim-server --max-request-bytes,
/// --max-images`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Bytes of one msgpack message (AirSim's calls take well under 1 KiB;
    /// a decoded message can take about 32× its bytes in memory).
    pub max_request_bytes: u64,
    /// Images one `simGetImages` call may ask for.
    pub max_images: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { max_request_bytes: 1 << 20, max_images: 16 }
    }
}

/// Simulated seconds one call may run: a `move*` command's duration or
/// timeout is cut to it (AirSim's "forever" is 3e38 s), a
/// `simContinueForTime` beyond it is refused.
pub const MAX_SECONDS: f64 = 3600.0;

/// The first number in `params` that is not finite, with where it is
/// (`argument 0.position.x_val`).
pub fn non_finite(params: &[Value]) -> Option<(String, f64)> {
    params.iter().enumerate().find_map(|(i, v)| find(v, format!("argument {i}")))
}

fn find(v: &Value, at: String) -> Option<(String, f64)> {
    match v {
        Value::F32(x) if !x.is_finite() => Some((at, *x as f64)),
        Value::F64(x) if !x.is_finite() => Some((at, *x)),
        Value::Array(items) => items.iter().enumerate().find_map(|(i, x)| find(x, format!("{at}[{i}]"))),
        Value::Map(entries) => entries.iter().find_map(|(k, x)| {
            let key = k.as_str().map_or_else(|| k.to_string(), str::to_string);
            find(x, format!("{at}.{key}"))
        }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_number_that_is_not_finite_is_named_by_its_place() {
        let pose = Value::Map(vec![
            ("position".into(), Value::Map(vec![("x_val".into(), 1.0.into()), ("y_val".into(), f64::NAN.into())])),
            ("orientation".into(), Value::Array(vec![Value::F32(f32::INFINITY)])),
        ]);
        let (at, x) = non_finite(&[true.into(), pose]).unwrap();
        assert_eq!(at, "argument 1.position.y_val");
        assert!(x.is_nan());
        assert_eq!(
            non_finite(&[Value::Array(vec![0.into(), Value::F32(f32::NEG_INFINITY)])]).unwrap().0,
            "argument 0[1]"
        );
        assert_eq!(non_finite(&[1.5.into(), "nan".into(), Value::Map(vec![])]), None);
    }
}
