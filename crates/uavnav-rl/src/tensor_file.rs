//! Named tensors in safetensors files: the format of weights, replay buffers
//! and exported models (PyTorch and SB3 read it).

use crate::file_error::{err, FileError};
use safetensors::{Dtype, SafeTensors};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use uavnav_nn::Scalar;

/// Named tensors, ready to be written.
#[derive(Default)]
pub struct TensorFile {
    entries: BTreeMap<String, (Dtype, Vec<usize>, Vec<u8>)>,
}

impl TensorFile {
    pub fn put<T: Scalar>(&mut self, name: &str, shape: Vec<usize>, v: &[T]) {
        self.entries.insert(name.to_string(), (T::DTYPE, shape, T::to_le_bytes_vec(v)));
    }
    pub fn put_u64(&mut self, name: &str, v: &[u64]) {
        self.entries
            .insert(name.to_string(), (Dtype::U64, vec![v.len()], v.iter().flat_map(|x| x.to_le_bytes()).collect()));
    }
    pub fn put_u8(&mut self, name: &str, shape: Vec<usize>, v: &[u8]) {
        self.entries.insert(name.to_string(), (Dtype::U8, shape, v.to_vec()));
    }
    pub fn put_f64(&mut self, name: &str, v: &[f64]) {
        self.put::<f64>(name, vec![v.len()], v);
    }

    /// Writes the file and syncs it to disk.
    pub fn write(&self, path: &Path) -> Result<(), FileError> {
        let views: Vec<(String, safetensors::tensor::TensorView)> = self
            .entries
            .iter()
            .map(|(n, (d, s, b))| {
                Ok((
                    n.clone(),
                    safetensors::tensor::TensorView::new(*d, s.clone(), b).map_err(|e| err(path, e.to_string()))?,
                ))
            })
            .collect::<Result<_, FileError>>()?;
        let bytes = safetensors::serialize(views, None).map_err(|e| err(path, e.to_string()))?;
        write_synced(path, &bytes).map_err(|e| err(path, format!("cannot write: {e}")))
    }
}

/// A safetensors file read back, with checks that name the file.
pub struct Loaded {
    path: PathBuf,
    bytes: Vec<u8>,
}

impl Loaded {
    pub fn open(path: &Path) -> Result<Self, FileError> {
        let bytes = std::fs::read(path).map_err(|e| err(path, format!("cannot read: {e}")))?;
        SafeTensors::deserialize(&bytes).map_err(|e| err(path, format!("not a valid safetensors file ({e})")))?;
        Ok(Loaded { path: path.to_path_buf(), bytes })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    fn view(&self, name: &str, dtype: Dtype, len: usize) -> Result<Vec<u8>, FileError> {
        let (shape, data) = self.view_any(name, dtype)?;
        let n: usize = shape.iter().product();
        if n != len {
            return Err(err(&self.path, format!("tensor `{name}` has {n} values, expected {len}")));
        }
        Ok(data)
    }

    /// A tensor of any shape: its shape and bytes.
    fn view_any(&self, name: &str, dtype: Dtype) -> Result<(Vec<usize>, Vec<u8>), FileError> {
        let st = SafeTensors::deserialize(&self.bytes).map_err(|e| err(&self.path, e.to_string()))?;
        let t = st.tensor(name).map_err(|_| err(&self.path, format!("tensor `{name}` is missing")))?;
        if t.dtype() != dtype {
            return Err(err(&self.path, format!("tensor `{name}` is {:?}, expected {dtype:?}", t.dtype())));
        }
        Ok((t.shape().to_vec(), t.data().to_vec()))
    }

    /// A `[rows × row_len]` tensor of bytes, any number of rows.
    pub fn get_u8_rows(&self, name: &str, row_len: usize) -> Result<Vec<u8>, FileError> {
        let (shape, data) = self.view_any(name, Dtype::U8)?;
        if shape.len() != 2 || shape[1] != row_len {
            return Err(err(&self.path, format!("tensor `{name}` has shape {shape:?}, expected [rows, {row_len}]")));
        }
        Ok(data)
    }

    /// A one-dimensional tensor of u64, any length.
    pub fn get_u64_any(&self, name: &str) -> Result<Vec<u64>, FileError> {
        let (_, data) = self.view_any(name, Dtype::U64)?;
        Ok(data
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().expect("chunks_exact gives 8 bytes")))
            .collect())
    }

    /// A tensor of `len` finite values.
    pub fn get<T: Scalar>(&self, name: &str, len: usize) -> Result<Vec<T>, FileError> {
        let v = T::from_le_bytes_slice(&self.view(name, T::DTYPE, len)?);
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(err(&self.path, format!("tensor `{name}` holds a non-finite value at index {i}")));
        }
        Ok(v)
    }

    pub fn get_u64(&self, name: &str, len: usize) -> Result<Vec<u64>, FileError> {
        Ok(self
            .view(name, Dtype::U64, len)?
            .chunks_exact(8)
            .map(|c| u64::from_le_bytes(c.try_into().expect("chunks_exact gives 8 bytes")))
            .collect())
    }
}

pub fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let mut f = std::fs::File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}
