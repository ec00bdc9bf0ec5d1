use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context as _, bail};
use quakesway_sim::study::CasePlan;

use super::{ResultDir, StudyManifest};
use crate::output::write_atomically;

/// Arguments of `quakesway study submit`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("engine").required(true).args(["slurm", "k8s"])))]
pub struct SubmitArgs {
    /// The study file.
    pub study: PathBuf,
    /// The output directory, on a file system every node shares.
    #[arg(long)]
    pub out: PathBuf,
    /// Write a Slurm job array running `study run` per task, and a `study
    /// collect` job that waits for it, and submit both with sbatch.
    #[arg(long)]
    pub slurm: bool,
    /// Write a Kubernetes Indexed Job manifest instead (apply it with kubectl).
    #[arg(long)]
    pub k8s: bool,
    /// Array tasks (Slurm) or completions (Kubernetes) [default: the cases, at most 100].
    #[arg(long, value_name = "N")]
    pub array_size: Option<u64>,
    /// Cores per task; each task runs that many cases at once.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub cpus_per_task: u32,
    /// Slurm partition.
    #[arg(long)]
    pub partition: Option<String>,
    /// Container image with quakesway on its PATH (Kubernetes).
    #[arg(long, default_value = "quakesway:latest")]
    pub image: String,
    /// PersistentVolumeClaim holding the study and its output directory (Kubernetes).
    #[arg(long, default_value = "quakesway-studies")]
    pub claim: String,
    /// Where the claim is mounted in the pods: a directory holding the study
    /// and --out, at the same paths as here [default: their common directory].
    #[arg(long, value_name = "DIR")]
    pub mount_path: Option<PathBuf>,
    /// Write the scripts and print what would be submitted, without submitting.
    #[arg(long)]
    pub dry_run: bool,
}

/// Single-quotes a word for the shell.
fn quote(path: &Path) -> String {
    format!("'{}'", path.to_string_lossy().replace('\'', r"'\''"))
}

/// `quakesway study submit`.
pub fn run(args: &SubmitArgs) -> anyhow::Result<()> {
    let plan = CasePlan::new(&args.study)?;
    if plan.is_empty() {
        bail!("{} has no cases", args.study.display());
    }
    let tasks = args.array_size.unwrap_or(plan.len().min(100));
    if tasks == 0 || tasks > plan.len() {
        bail!("--array-size {tasks}: must be between 1 and the {} cases", plan.len());
    }
    if args.cpus_per_task == 0 {
        bail!("--cpus-per-task must be at least 1");
    }
    let out = std::path::absolute(&args.out).context("cannot make --out absolute")?;
    let dir = ResultDir::new(&out);
    dir.prepare(&StudyManifest::of(&plan))?;
    let submit_dir = out.join("submit");
    std::fs::create_dir_all(submit_dir.join("logs"))
        .with_context(|| format!("cannot create {}", submit_dir.display()))?;
    if args.slurm {
        slurm(args, &plan, &out, &submit_dir, tasks)
    } else {
        kubernetes(args, &plan, &out, &submit_dir, tasks)
    }
}

fn slurm(args: &SubmitArgs, plan: &CasePlan, out: &Path, submit_dir: &Path, tasks: u64) -> anyhow::Result<()> {
    let exe = std::env::current_exe().context("cannot find the quakesway binary")?;
    let partition = args
        .partition
        .as_ref()
        .map(|p| format!("#SBATCH --partition={p}\n"))
        .unwrap_or_default();
    let logs = submit_dir.join("logs");
    let run = format!(
        "#!/bin/bash\n\
         # Written by `quakesway study submit --slurm`: one array task per shard of\n\
         # the study; each task runs every {tasks}-th case from its index (Slurm's\n\
         # array variables give the shard), resuming where an earlier try stopped.\n\
         #SBATCH --job-name=quakesway-{name}\n\
         #SBATCH --array=0-{last}\n\
         #SBATCH --cpus-per-task={cpus}\n\
         #SBATCH --output={logs}/run-%A_%a.log\n\
         {partition}\
         set -euo pipefail\n\
         exec {exe} study run {study} --out {out} --threads \"${{SLURM_CPUS_PER_TASK:-{cpus}}}\"\n",
        name = plan.name,
        last = tasks - 1,
        cpus = args.cpus_per_task,
        logs = logs.display(),
        exe = quote(&exe),
        study = quote(&plan.study_path),
        out = quote(out),
    );
    let collect = format!(
        "#!/bin/bash\n\
         # Written by `quakesway study submit --slurm`: merges what the array wrote,\n\
         # once every task has ended (afterany: it reports the cases that are missing).\n\
         #SBATCH --job-name=quakesway-{name}-collect\n\
         #SBATCH --cpus-per-task={cpus}\n\
         #SBATCH --output={logs}/collect-%j.log\n\
         {partition}\
         set -euo pipefail\n\
         exec {exe} study collect {out}\n",
        name = plan.name,
        cpus = args.cpus_per_task,
        logs = logs.display(),
        exe = quote(&exe),
        out = quote(out),
    );
    let run_path = submit_dir.join("run.sbatch");
    let collect_path = submit_dir.join("collect.sbatch");
    write_atomically(&run_path, run.as_bytes())?;
    write_atomically(&collect_path, collect.as_bytes())?;
    println!(
        "wrote {} ({tasks} array tasks over {} cases) and {}",
        run_path.display(),
        plan.len(),
        collect_path.display()
    );
    if args.dry_run {
        println!("would run: sbatch --parsable {}", run_path.display());
        println!(
            "then:      sbatch --parsable --dependency=afterany:<array job id> {}",
            collect_path.display()
        );
        return Ok(());
    }
    let array_id = sbatch(&[run_path.as_os_str()])?;
    let dependency = format!("--dependency=afterany:{array_id}");
    let collect_id = sbatch(&[dependency.as_ref(), collect_path.as_os_str()])?;
    println!(
        "submitted the array as job {array_id} and the collect job as {collect_id}; results in {}",
        out.display()
    );
    Ok(())
}

/// Runs `sbatch --parsable ARGS` and returns the job id it prints.
fn sbatch(args: &[&std::ffi::OsStr]) -> anyhow::Result<String> {
    let output = Command::new("sbatch")
        .arg("--parsable")
        .args(args)
        .output()
        .context("cannot run sbatch: is Slurm installed here? (--dry-run writes the scripts only)")?;
    if !output.status.success() {
        bail!("sbatch failed: {}", String::from_utf8_lossy(&output.stderr).trim());
    }
    // `--parsable` prints `id` or `id;cluster`.
    let text = String::from_utf8_lossy(&output.stdout);
    let id = text.trim().split(';').next().unwrap_or_default().to_owned();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        bail!("sbatch printed no job id: {}", text.trim());
    }
    Ok(id)
}

fn kubernetes(args: &SubmitArgs, plan: &CasePlan, out: &Path, submit_dir: &Path, tasks: u64) -> anyhow::Result<()> {
    let name: String = format!("quakesway-{}", plan.name)
        .to_lowercase()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .take(50)
        .collect();
    let json = |s: &str| serde_json::to_string(s).unwrap_or_default();
    let study = plan.study_path.to_string_lossy();
    let out_text = out.to_string_lossy();
    // The claim is mounted so that the paths here hold inside the pods too.
    let mount = match &args.mount_path {
        Some(m) => std::path::absolute(m).context("cannot make --mount-path absolute")?,
        None => plan
            .study_path
            .ancestors()
            .find(|a| out.starts_with(a))
            .map(Path::to_owned)
            .unwrap_or_default(),
    };
    if mount.parent().is_none() {
        bail!(
            "the study {} and --out {} share no directory but /: give --mount-path",
            plan.study_path.display(),
            out.display()
        );
    }
    for (what, path) in [("the study", plan.study_path.as_path()), ("--out", out)] {
        if !path.starts_with(&mount) {
            bail!(
                "{what} {} is not under --mount-path {}",
                path.display(),
                mount.display()
            );
        }
    }
    let mount = mount.to_string_lossy();
    let manifest = format!(
        "# Written by `quakesway study submit --k8s`: an Indexed Job with one\n\
         # completion per shard; each pod runs `study run` on the cases of its\n\
         # JOB_COMPLETION_INDEX, then `study collect` after the Job completes.\n\
         # kubectl apply -f {path}\n\
         # kubectl wait --for=condition=complete --timeout=24h job/{name}\n\
         apiVersion: batch/v1\n\
         kind: Job\n\
         metadata:\n\
         \x20 name: {name}\n\
         spec:\n\
         \x20 completionMode: Indexed\n\
         \x20 completions: {tasks}\n\
         \x20 parallelism: {tasks}\n\
         \x20 backoffLimitPerIndex: 2\n\
         \x20 template:\n\
         \x20   spec:\n\
         \x20     restartPolicy: Never\n\
         \x20     containers:\n\
         \x20       - name: study\n\
         \x20         image: {image}\n\
         \x20         command: [\"quakesway\", \"study\", \"run\", {study}, \"--out\", {out}, \"--completions\", \"{tasks}\", \"--threads\", \"{cpus}\"]\n\
         \x20         resources:\n\
         \x20           requests:\n\
         \x20             cpu: \"{cpus}\"\n\
         \x20         volumeMounts:\n\
         \x20           - name: studies\n\
         \x20             mountPath: {mount}\n\
         \x20     volumes:\n\
         \x20       - name: studies\n\
         \x20         persistentVolumeClaim:\n\
         \x20           claimName: {claim}\n",
        path = submit_dir.join("job.yaml").display(),
        image = json(&args.image),
        study = json(&study),
        out = json(&out_text),
        cpus = args.cpus_per_task,
        mount = json(&mount),
        claim = json(&args.claim),
    );
    let path = submit_dir.join("job.yaml");
    write_atomically(&path, manifest.as_bytes())?;
    println!(
        "wrote {} ({tasks} completions over {} cases)",
        path.display(),
        plan.len()
    );
    println!("apply it with: kubectl apply -f {}", path.display());
    println!(
        "then, when `kubectl wait --for=condition=complete job/{name}` returns: quakesway study collect {}",
        out.display()
    );
    Ok(())
}
