use std::path::Path;

use anyhow::Context as _;
use arrow_array::RecordBatch;
use parquet::arrow::ArrowWriter;
use parquet::file::properties::WriterProperties;

use crate::output::AtomicFile;

/// Rows per row group: a few MB of columns, so readers can skip and stream.
const ROW_GROUP_ROWS: usize = 65_536;

/// Writes `batch` as a Parquet file, atomically. Uncompressed, and with
/// nothing in the file that depends on when or where it was written, so
/// the same results give the same bytes.
pub fn write_parquet(path: &Path, batch: &RecordBatch) -> anyhow::Result<()> {
    let mut file = AtomicFile::create(path)?;
    let props = WriterProperties::builder()
        .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
        .build();
    let mut writer = ArrowWriter::try_new(file.writer(), batch.schema(), Some(props))
        .with_context(|| format!("cannot start {}", path.display()))?;
    writer
        .write(batch)
        .with_context(|| format!("cannot write {}", path.display()))?;
    writer
        .close()
        .with_context(|| format!("cannot finish {}", path.display()))?;
    file.commit()
}
