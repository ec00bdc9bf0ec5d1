//! How work on the operators is cut up for threads, the same numbers on any cut.

mod balanced_blocks;

pub(crate) use balanced_blocks::BalancedBlocks;
