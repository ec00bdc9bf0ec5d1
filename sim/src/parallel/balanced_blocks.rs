/// Consecutive indices cut into blocks with as many busy ones in each (to
/// one): where each block starts, and where the last ends. Inside a step
/// control window only the operators at the contact step do anything, and
/// they stand together in a few places (a crowd's rows by its desks):
/// halves of the index range, or blocks of a fixed length, would leave one
/// thread most of them (BENCHMARKS.md, 2026-12-22). Whatever the blocks,
/// each operator's numbers are its own, so the results are the same.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BalancedBlocks {
    starts: [usize; Self::MOST_BLOCKS + 1],
    count: usize,
}

impl BalancedBlocks {
    /// Blocks, at most: enough for two threads to even out their shares,
    /// and for a few more to share at all.
    pub(crate) const MOST_BLOCKS: usize = 32;
    /// Busy indices per block, at least: fewer cost more to hand out than
    /// their work takes.
    pub(crate) const LEAST_BUSY_PER_BLOCK: usize = 16;

    /// The blocks of the indices of `busy`, which says of each whether it is busy.
    pub(crate) fn of(busy: impl Iterator<Item = bool> + Clone) -> Self {
        Self::of_at_least(busy, Self::LEAST_BUSY_PER_BLOCK)
    }

    /// [`Self::of`] with at least `least` busy indices per block, for busy
    /// ones that each take more work than those of [`Self::of`].
    pub(crate) fn of_at_least(busy: impl Iterator<Item = bool> + Clone, least: usize) -> Self {
        let total = busy.clone().filter(|&b| b).count();
        let blocks = (total / least.max(1)).clamp(1, Self::MOST_BLOCKS);
        let mut starts = [0; Self::MOST_BLOCKS + 1];
        let (mut count, mut seen, mut len) = (1, 0, 0);
        for (i, b) in busy.enumerate() {
            len = i + 1;
            // Block `count - 1` ends after the busy index that makes its
            // share: `count` blocks' worth of `total / blocks`.
            if b {
                seen += 1;
                if count < blocks && seen * blocks >= count * total {
                    starts[count] = i + 1;
                    count += 1;
                }
            }
        }
        starts[count] = len;
        Self {
            starts,
            count: count + 1,
        }
    }

    /// Where each block starts, and where the last ends.
    pub(crate) fn starts(&self) -> &[usize] {
        &self.starts[..self.count]
    }
}

#[cfg(test)]
mod tests {
    use super::BalancedBlocks;

    fn blocks(busy: &[bool]) -> Vec<usize> {
        BalancedBlocks::of(busy.iter().copied()).starts().to_vec()
    }

    #[test]
    fn the_blocks_cover_every_index_once_in_order() {
        for n in [0, 1, 5, 31, 32, 33, 100, 1000, 5000] {
            for every in [1, 2, 3, 7, 50] {
                let busy: Vec<bool> = (0..n).map(|i| i % every == 0).collect();
                let starts = blocks(&busy);
                assert_eq!(starts.first(), Some(&0), "n {n}");
                assert_eq!(starts.last(), Some(&n), "n {n}");
                assert!(starts.windows(2).all(|w| w[0] <= w[1]), "n {n}: {starts:?}");
                assert!(starts.len() - 1 <= BalancedBlocks::MOST_BLOCKS);
            }
        }
    }

    #[test]
    fn busy_indices_standing_together_are_shared_out_evenly() {
        // A crowd's 1000 operators, 140 at the contact step in seven rows of
        // 20, as in the bench crowd near its end.
        let busy: Vec<bool> = (0..1000).map(|i| (i / 32) % 4 == 1 && i % 32 < 20).collect();
        let total = busy.iter().filter(|&&b| b).count();
        let starts = blocks(&busy);
        let shares: Vec<usize> = starts
            .windows(2)
            .map(|w| busy[w[0]..w[1]].iter().filter(|&&b| b).count())
            .collect();
        assert_eq!(shares.len(), total / BalancedBlocks::LEAST_BUSY_PER_BLOCK);
        let (least, most) = (shares.iter().min().unwrap(), shares.iter().max().unwrap());
        assert!(most - least <= 1, "{shares:?}");
    }

    #[test]
    fn nothing_busy_is_one_block() {
        assert_eq!(blocks(&[false; 10]), vec![0, 10]);
        assert_eq!(blocks(&[]), vec![0, 0]);
    }
}
