//! Ground motion: reading records, JMA intensity, synthetic records, scaling and rotation (MODEL.md §5).
