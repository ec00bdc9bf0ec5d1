use anyhow::{Context as _, bail};

/// The part of a study one process runs: the cases whose id is `index`
/// modulo `count`, so shards of any count interleave over records and levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// 0-based.
    pub index: u64,
    /// How many shards, at least 1.
    pub count: u64,
}

impl Shard {
    /// The whole study.
    pub const ALL: Self = Self { index: 0, count: 1 };

    /// Parses `I/N`, 0 ≤ I < N.
    pub fn parse(text: &str) -> anyhow::Result<Self> {
        let (i, n) = text
            .split_once('/')
            .with_context(|| format!("--shard {text}: write it as I/N, e.g. 0/4"))?;
        let index: u64 = i
            .trim()
            .parse()
            .with_context(|| format!("--shard {text}: {i} is not a whole number"))?;
        let count: u64 = n
            .trim()
            .parse()
            .with_context(|| format!("--shard {text}: {n} is not a whole number"))?;
        Self::new(index, count).with_context(|| format!("--shard {text}"))
    }

    fn new(index: u64, count: u64) -> anyhow::Result<Self> {
        if count == 0 {
            bail!("the shard count must be at least 1");
        }
        if index >= count {
            bail!("shard index {index} must be below the count {count} (indices start at 0)");
        }
        Ok(Self { index, count })
    }

    /// The shard an array job's engine gives this task, read through `var`:
    /// Slurm (`SLURM_ARRAY_TASK_ID` with `SLURM_ARRAY_TASK_COUNT`, or with
    /// `SLURM_ARRAY_TASK_MIN`/`MAX`), a Kubernetes Indexed Job
    /// (`JOB_COMPLETION_INDEX`, with `completions` or `JOB_COMPLETIONS`), or
    /// AWS Batch (`AWS_BATCH_JOB_ARRAY_INDEX` with `AWS_BATCH_JOB_ARRAY_SIZE`).
    /// `None` outside an array job.
    pub fn from_env(var: impl Fn(&str) -> Option<String>, completions: Option<u64>) -> anyhow::Result<Option<Self>> {
        let number = |name: &str| -> anyhow::Result<Option<u64>> {
            match var(name) {
                None => Ok(None),
                Some(v) if v.trim().is_empty() => Ok(None),
                Some(v) => v
                    .trim()
                    .parse()
                    .map(Some)
                    .with_context(|| format!("{name}={v} is not a whole number")),
            }
        };
        if let Some(id) = number("SLURM_ARRAY_TASK_ID")? {
            let min = number("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
            let count = match (number("SLURM_ARRAY_TASK_COUNT")?, number("SLURM_ARRAY_TASK_MAX")?) {
                (Some(c), _) => c,
                (None, Some(max)) if max >= min => max - min + 1,
                _ => bail!("SLURM_ARRAY_TASK_ID is set but neither SLURM_ARRAY_TASK_COUNT nor SLURM_ARRAY_TASK_MAX is"),
            };
            let index = id
                .checked_sub(min)
                .with_context(|| format!("SLURM_ARRAY_TASK_ID {id} is below SLURM_ARRAY_TASK_MIN {min}"))?;
            return Self::new(index, count)
                .context("from the Slurm array variables")
                .map(Some);
        }
        if let Some(index) = number("JOB_COMPLETION_INDEX")? {
            let count = match completions {
                Some(c) => c,
                None => number("JOB_COMPLETIONS")?.context(
                    "JOB_COMPLETION_INDEX is set: give the Job's completions with --completions N (or JOB_COMPLETIONS)",
                )?,
            };
            return Self::new(index, count)
                .context("from the Kubernetes Indexed Job")
                .map(Some);
        }
        if let Some(index) = number("AWS_BATCH_JOB_ARRAY_INDEX")? {
            let count = number("AWS_BATCH_JOB_ARRAY_SIZE")?
                .context("AWS_BATCH_JOB_ARRAY_INDEX is set but AWS_BATCH_JOB_ARRAY_SIZE is not")?;
            return Self::new(index, count)
                .context("from the AWS Batch array variables")
                .map(Some);
        }
        Ok(None)
    }

    /// Whether case `id` is this shard's.
    pub fn contains(&self, id: u64) -> bool {
        id % self.count == self.index
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |name| pairs.iter().find(|(k, _)| *k == name).map(|(_, v)| (*v).to_owned())
    }

    #[test]
    fn parses_flags_and_every_engines_variables() {
        assert_eq!(Shard::parse("2/5").unwrap(), Shard { index: 2, count: 5 });
        assert!(Shard::parse("5/5").is_err() && Shard::parse("1/0").is_err() && Shard::parse("x").is_err());
        let slurm = env(&[("SLURM_ARRAY_TASK_ID", "3"), ("SLURM_ARRAY_TASK_COUNT", "4")]);
        assert_eq!(
            Shard::from_env(slurm, None).unwrap(),
            Some(Shard { index: 3, count: 4 })
        );
        // `--array=1-8`: ids 1..=8 are shards 0..8.
        let from_one = env(&[
            ("SLURM_ARRAY_TASK_ID", "8"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_MAX", "8"),
        ]);
        assert_eq!(
            Shard::from_env(from_one, None).unwrap(),
            Some(Shard { index: 7, count: 8 })
        );
        let k8s = env(&[("JOB_COMPLETION_INDEX", "1")]);
        assert!(Shard::from_env(&k8s, None).is_err(), "the completions count is needed");
        assert_eq!(
            Shard::from_env(&k8s, Some(3)).unwrap(),
            Some(Shard { index: 1, count: 3 })
        );
        let aws = env(&[("AWS_BATCH_JOB_ARRAY_INDEX", "0"), ("AWS_BATCH_JOB_ARRAY_SIZE", "2")]);
        assert_eq!(Shard::from_env(aws, None).unwrap(), Some(Shard { index: 0, count: 2 }));
        assert_eq!(Shard::from_env(env(&[]), None).unwrap(), None);
        let bad = env(&[("SLURM_ARRAY_TASK_ID", "4"), ("SLURM_ARRAY_TASK_COUNT", "4")]);
        assert!(Shard::from_env(bad, None).is_err());
    }

    #[test]
    fn shards_cover_every_case_once() {
        let shards: Vec<Shard> = (0..3).map(|i| Shard { index: i, count: 3 }).collect();
        for id in 0..100 {
            assert_eq!(shards.iter().filter(|s| s.contains(id)).count(), 1);
        }
    }
}
