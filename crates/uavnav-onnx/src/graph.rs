//! A small builder over ONNX's protobuf types (the `onnx-protobuf` crate):
//! named constants, nodes with fresh output names, typed inputs and
//! outputs. Everything the exporter writes goes through here, so the
//! graph's conventions (f32 values, a symbolic batch dimension, opset
//! [`OPSET`]) live in one place.

use onnx_protobuf::attribute_proto::AttributeType;
use onnx_protobuf::tensor_proto::DataType;
use onnx_protobuf::tensor_shape_proto::{dimension, Dimension};
use onnx_protobuf::type_proto::{self, Value};
use onnx_protobuf::{AttributeProto, GraphProto, NodeProto, TensorProto, TensorShapeProto, TypeProto, ValueInfoProto};

/// The default-domain opset the graph is written for: 17 keeps the axes
/// of `ReduceMax`/`ReduceMin` as attributes (18 moved them to inputs) and
/// is read by ONNX Runtime, tract and TensorRT alike.
pub const OPSET: i64 = 17;

/// One dimension of an input or output: the batch (symbolic) or a size.
#[derive(Clone, Copy, Debug)]
pub enum Dim {
    Batch,
    Fixed(usize),
}

/// A graph under construction.
#[derive(Debug, Default)]
pub struct Graph {
    proto: GraphProto,
    fresh: usize,
    /// The names of the named constants written so far.
    named: std::collections::HashSet<String>,
}

impl Graph {
    pub fn new(name: &str) -> Self {
        let mut proto = GraphProto::new();
        proto.name = name.to_string();
        Graph { proto, fresh: 0, named: Default::default() }
    }

    /// A float input of the given shape.
    pub fn input(&mut self, name: &str, dims: &[Dim], doc: &str) -> String {
        self.proto.input.push(value_info(name, dims, doc));
        name.to_string()
    }

    /// Marks `value` as the graph output `name` (renamed by an `Identity`).
    pub fn output(&mut self, name: &str, value: &str, dims: &[Dim], doc: &str) {
        self.node_into("Identity", &[value], vec![], name);
        self.proto.output.push(value_info(name, dims, doc));
    }

    /// A float constant (an initializer) of shape `dims`, written once per
    /// name: a second call with the name refers to the first (shared weights).
    pub fn constant(&mut self, name: &str, dims: &[usize], data: &[f32]) -> String {
        if !self.named.insert(name.to_string()) {
            return name.to_string();
        }
        debug_assert_eq!(dims.iter().product::<usize>(), data.len(), "{name}: shape and data disagree");
        let mut t = TensorProto::new();
        t.name = name.to_string();
        t.data_type = DataType::FLOAT as i32;
        t.dims = dims.iter().map(|&d| d as i64).collect();
        t.float_data = data.to_vec();
        self.proto.initializer.push(t);
        name.to_string()
    }

    /// A one-dimensional int64 constant (axes, shapes, slice bounds).
    pub fn ints(&mut self, name: &str, data: &[i64]) -> String {
        let mut t = TensorProto::new();
        t.name = self.fresh_name(name);
        t.data_type = DataType::INT64 as i32;
        t.dims = vec![data.len() as i64];
        t.int64_data = data.to_vec();
        let n = t.name.clone();
        self.proto.initializer.push(t);
        n
    }

    /// A float scalar constant (shape `[]`, broadcast by the element-wise ops).
    pub fn scalar(&mut self, name: &str, x: f32) -> String {
        let name = self.fresh_name(name);
        self.constant(&name, &[], &[x])
    }

    /// A node of `op` on `inputs`; returns its one output's fresh name.
    pub fn node(&mut self, op: &str, inputs: &[&str], attributes: Vec<AttributeProto>) -> String {
        let out = self.fresh_name(&op.to_lowercase());
        self.node_into(op, inputs, attributes, &out);
        out
    }

    fn node_into(&mut self, op: &str, inputs: &[&str], attributes: Vec<AttributeProto>, out: &str) {
        let mut n = NodeProto::new();
        n.op_type = op.to_string();
        n.name = format!("{out}_node");
        n.input = inputs.iter().map(|s| s.to_string()).collect();
        n.output = vec![out.to_string()];
        n.attribute = attributes;
        self.proto.node.push(n);
    }

    fn fresh_name(&mut self, stem: &str) -> String {
        self.fresh += 1;
        format!("{stem}_{}", self.fresh)
    }

    pub fn into_proto(self) -> GraphProto {
        self.proto
    }
}

fn value_info(name: &str, dims: &[Dim], doc: &str) -> ValueInfoProto {
    let mut shape = TensorShapeProto::new();
    for d in dims {
        let mut dim = Dimension::new();
        dim.value = Some(match *d {
            Dim::Batch => dimension::Value::DimParam("batch".into()),
            Dim::Fixed(n) => dimension::Value::DimValue(n as i64),
        });
        shape.dim.push(dim);
    }
    let mut tensor = type_proto::Tensor::new();
    tensor.elem_type = DataType::FLOAT as i32;
    tensor.shape = Some(shape).into();
    let mut ty = TypeProto::new();
    ty.value = Some(Value::TensorType(tensor));
    let mut v = ValueInfoProto::new();
    v.name = name.to_string();
    v.doc_string = doc.to_string();
    v.type_ = Some(ty).into();
    v
}

/// An integer attribute.
pub fn int(name: &str, i: i64) -> AttributeProto {
    let mut a = AttributeProto::new();
    a.name = name.to_string();
    a.type_ = AttributeType::INT.into();
    a.i = i;
    a
}

/// A list-of-integers attribute.
pub fn ints(name: &str, v: &[i64]) -> AttributeProto {
    let mut a = AttributeProto::new();
    a.name = name.to_string();
    a.type_ = AttributeType::INTS.into();
    a.ints = v.to_vec();
    a
}
