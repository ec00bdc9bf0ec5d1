use std::sync::Arc;

use rerun::external::arrow::array::{ArrayRef, FixedSizeListArray, Float32Array, Float64Array};
use rerun::external::arrow::datatypes::DataType;
use rerun::{
    ComponentDescriptor, Loggable as _, SerializationResult, SerializedComponentBatch, SerializedComponentColumn,
};

/// Component columns built straight from flat buffers, for the per-frame
/// data: the same Arrow layout as the archetype builders make, without a
/// value object (or a heap allocation, for line strips) per row.
pub(crate) struct ArrowColumns;

impl ArrowColumns {
    /// `f32` 3-vectors (positions, translations), `per_row` of them per row.
    pub fn vec3(
        flat: Vec<f32>,
        per_row: usize,
        descriptor: ComponentDescriptor,
    ) -> SerializationResult<SerializedComponentColumn> {
        let rows = flat.len() / (3 * per_row.max(1));
        SerializedComponentBatch::new(Self::vec3_array(flat), descriptor)
            .partitioned(std::iter::repeat_n(per_row, rows))
    }

    /// `f64` scalars, `per_row` of them per row.
    pub fn scalars(values: Vec<f64>, per_row: usize) -> SerializationResult<SerializedComponentColumn> {
        let rows = values.len() / per_row.max(1);
        let array: ArrayRef = Arc::new(Float64Array::from(values));
        SerializedComponentBatch::new(array, rerun::Scalars::descriptor_scalars())
            .partitioned(std::iter::repeat_n(per_row, rows))
    }

    fn vec3_array(flat: Vec<f32>) -> ArrayRef {
        let DataType::FixedSizeList(field, 3) = rerun::datatypes::Vec3D::arrow_datatype() else {
            unreachable!("a 3-vector is a fixed-size list of 3 floats")
        };
        Arc::new(FixedSizeListArray::new(
            field,
            3,
            Arc::new(Float32Array::from(flat)),
            None,
        ))
    }
}
