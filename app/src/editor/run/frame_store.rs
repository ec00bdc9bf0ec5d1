use quakesway_sim::runner::Frame;

/// The frames of a run kept for scrubbing, at the output rate while they fit
/// in `capacity`; beyond that every other frame is dropped and only every
/// second one taken from then on, so a long run costs at most `capacity`
/// frames of memory and stays evenly spaced in time.
#[derive(Clone, Debug)]
pub struct FrameStore {
    frames: Vec<Frame>,
    capacity: usize,
    stride: u64,
    offered: u64,
}

impl FrameStore {
    /// About 30 MB for six operators: 200 s at 100 Hz before decimating.
    pub const DEFAULT_CAPACITY: usize = 20_000;

    /// An empty store of at most `capacity` frames (at least 2).
    pub fn new(capacity: usize) -> Self {
        Self {
            frames: Vec::new(),
            capacity: capacity.max(2),
            stride: 1,
            offered: 0,
        }
    }

    /// Offers the next output-rate frame.
    pub fn push(&mut self, frame: &Frame) {
        let index = self.offered;
        self.offered += 1;
        if !index.is_multiple_of(self.stride) {
            return;
        }
        if self.frames.len() == self.capacity {
            // Keep frames 0, 2, 4, … of those held: they are the multiples of the doubled stride.
            let mut k = 0;
            self.frames.retain(|_| {
                k += 1;
                k % 2 == 1
            });
            self.stride *= 2;
            if !index.is_multiple_of(self.stride) {
                return;
            }
        }
        self.frames.push(frame.clone());
    }

    /// The frames held, in time order.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// How many output-rate frames one held frame stands for.
    pub fn stride(&self) -> u64 {
        self.stride
    }

    /// Whether no frame is held.
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// The index of the last frame at or before `secs` (the first one before the start).
    pub fn index_at(&self, secs: f64) -> Option<usize> {
        if self.frames.is_empty() {
            return None;
        }
        let after = self.frames.partition_point(|f| f.time_secs <= secs + 1e-9);
        Some(after.saturating_sub(1))
    }

    /// The frame shown at time `secs`.
    pub fn at(&self, secs: f64) -> Option<&Frame> {
        self.index_at(secs).map(|i| &self.frames[i])
    }

    /// Time of the last frame held, s.
    pub fn end_secs(&self) -> f64 {
        self.frames.last().map_or(0.0, |f| f.time_secs)
    }
}

#[cfg(test)]
mod tests {
    use quakesway_sim::runner::Frame;

    use super::FrameStore;

    fn frame(i: u64) -> Frame {
        Frame {
            step: i,
            time_secs: i as f64 * 0.01,
            on_output_rate: true,
            ..Frame::default()
        }
    }

    #[test]
    fn decimation_keeps_evenly_spaced_frames_within_capacity() {
        let mut store = FrameStore::new(4);
        for i in 0..20 {
            store.push(&frame(i));
            assert!(store.frames().len() <= 4);
        }
        let steps: Vec<u64> = store.frames().iter().map(|f| f.step).collect();
        assert_eq!(steps, [0, 8, 16]);
        assert_eq!(store.stride(), 8);
        assert_eq!(store.at(0.1).map(|f| f.step), Some(8));
        assert_eq!(store.at(-1.0).map(|f| f.step), Some(0));
        assert_eq!(store.at(99.0).map(|f| f.step), Some(16));
    }
}
